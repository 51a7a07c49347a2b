#pragma once
// The 12-parameter projection matrix of the line-grid document (§2.2.1, eq. 1-3): linear
// estimation from 3D-2D correspondences, its decomposition into intrinsics and extrinsics, and
// the reprojection error.
//
//   std::vector<Correspondence> c = ...;            // world mm <-> pixel
//   checkCorrespondences(c, "colour_1", 12);          // throws on too few / coplanar points
//   Matrix34 M = solveProjection(c, DltMethod::NormalisedSvd);
//   M = refineProjection(M, c);                        // minimises the reprojection error
//   DecomposedProjection d = decomposeProjection(M);   // eq. 3
//   double rms = reprojectionRms(M, c);
//
// Frames and units everywhere below: world points in mm in the rig's world frame; pixels (u, v)
// with (0, 0) at the centre of the top-left pixel; s (u, v, 1)^T = M (X, Y, Z, 1)^T. The camera
// frame follows OpenCV (x right, y down, z forward): M = K [R | t] with R, t mapping world to
// camera (R_camera_world, t_camera_world), i.e. T_world_camera = [R | t]^-1.
//
// Two linear solvers:
//  - M34Lu: the document's (§2.2.1): m34 fixed to 1, the remaining 11 unknowns from the 2N
//    equations by least squares (normal equations solved by LU decomposition).
//  - NormalisedSvd (default): Hartley's normalised DLT, points translated and scaled to unit
//    mean distance, the 12 entries as the right singular vector of the smallest singular value,
//    then de-normalised. Default because it does not assume m34 != 0 (m34 = t_z vanishes when
//    the world origin lies in the camera's focal plane) and it is well conditioned whatever the
//    units (pixels of ~1000 against mm of ~100 make the m34 = 1 normal equations lose about six
//    digits). On the simulated rig both agree to < 0.01 px; refineProjection removes what is
//    left of the algebraic bias.
#include <Eigen/Core>
#include <QString>
#include <vector>

#include "geometry/Camera.h"

namespace pedis::geometry {

using Matrix34 = Eigen::Matrix<double, 3, 4>;

struct Correspondence {
    Eigen::Vector3d world_mm = Eigen::Vector3d::Zero();  ///< world frame, mm
    Eigen::Vector2d pixel = Eigen::Vector2d::Zero();     ///< (u, v) px
    int pointId = -1;                                    ///< pattern point id, -1 if none
};

enum class DltMethod { M34Lu, NormalisedSvd };
/// "m34_lu" / "normalised_svd"; parseDltMethod throws pedis::Error for other names.
QString dltMethodName(DltMethod method);
DltMethod parseDltMethod(const QString& name);

/// Throws pedis::Error naming `camera` when there are fewer than max(6, minPoints)
/// correspondences or when the world points are (nearly) coplanar or collinear (the DLT has
/// then no unique solution: the calibration pattern must show at least two non-parallel planes).
void checkCorrespondences(const std::vector<Correspondence>& c, const QString& camera, int minPoints);

/// Linear solution (see the file comment), scaled so that m34 = 1 when m34 != 0.
/// Throws pedis::Error for fewer than 6 correspondences or a singular system.
Matrix34 solveProjection(const std::vector<Correspondence>& c, DltMethod method);

/// Gauss-Newton/Levenberg-Marquardt on the 11 free parameters (m34 fixed by scale) minimising
/// the sum of squared pixel distances. Returns the input if no step improves it.
Matrix34 refineProjection(const Matrix34& M, const std::vector<Correspondence>& c, int iterations = 20);

/// Optional refinement with radial distortion (the document's §3.1 leaves it out): OpenCV's
/// calibrateCamera on the (non-coplanar) 3D pattern points of this one view, started from eq. 3
/// applied to M (CALIB_USE_INTRINSIC_GUESS), estimating fx, fy, cx, cy, k1, k2 and the pose
/// (tangential terms and k3 fixed at 0). `M` of the result maps world points to *undistorted*
/// pixels: images are undistorted (k1, k2) before they are compared with M's projections.
struct RadialRefinement {
    Matrix34 M = Matrix34::Zero();  ///< K [R | t], scaled to m34 = 1
    double k1 = 0, k2 = 0;          ///< OpenCV's radial coefficients (normalised image coordinates)
    double rms_px = 0, max_px = 0;  ///< reprojection error with the distortion applied
};
/// `width` x `height`: the image size in px. Throws pedis::Error for fewer than 8 points.
RadialRefinement refineWithRadialDistortion(const Matrix34& M, const std::vector<Correspondence>& c, int width,
                                            int height);
/// Pixel of world point X (mm) through M followed by OpenCV's radial distortion (k1, k2) about
/// the principal point of eq. 3.
Eigen::Vector2d projectDistorted(const Matrix34& M, double k1, double k2, const Eigen::Vector3d& X);

/// Root mean square and maximum of the pixel distances between M X and the observed pixels.
double reprojectionRms(const Matrix34& M, const std::vector<Correspondence>& c, double* max_px = nullptr);

/// Eq. 3 of the document on M scaled to ||m3|| = 1 with the sign that gives det(R) = +1:
///   r3 = m3, u0 = m1.m3, v0 = m2.m3, au = ||m1 x m3||, av = ||m2 x m3||,
///   r1 = (m1 - u0 m3)/au, r2 = (m2 - v0 m3)/av, tx = (m14 - u0 m34)/au,
///   ty = (m24 - v0 m34)/av, tz = m34.
/// The document writes au = -||m1 x m3|| for its image axes (u growing to the left); with
/// OpenCV's axes (u to the right) au is positive. R is then re-orthonormalised (the nearest
/// rotation, by SVD); `orthonormalityError` is ||R_raw^T R_raw - I|| before that (0 for an exact
/// pinhole M; large values mean skewed pixels or a bad calibration).
struct DecomposedProjection {
    Eigen::Matrix3d K = Eigen::Matrix3d::Identity();  ///< [au 0 u0; 0 av v0; 0 0 1], px
    Eigen::Matrix3d R_camera_world = Eigen::Matrix3d::Identity();
    Eigen::Vector3d t_camera_world_mm = Eigen::Vector3d::Zero();
    double orthonormalityError = 0;
};
DecomposedProjection decomposeProjection(const Matrix34& M);

/// A camera (intrinsics from K, T_world_camera from R, t) named `name`, of `width` x `height` px.
geometry::Camera cameraFromProjection(const Matrix34& M, int width, int height, const QString& name);

}  // namespace pedis::geometry
