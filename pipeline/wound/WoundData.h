#pragma once
// Data products of the wound reconstruction and measurement stages (ulcer document ch. 2-3).
//
//   calibration (CameraCalibration) -> two_view (TwoViewReconstruction, baseline units)
//     -> scale (TwoViewReconstruction, mm) -> mesh (geometry::MeshData) -> measure (WoundMeasurements)
//
// Frames and units (every 3D product of these stages):
// - "camera_1": the OpenCV frame of the first photo's camera (x right, y down, z forward); the
//   document's first camera "at the origin looking along the z-axis" (eq. 2.44-2.45).
// - T_camera2_camera1 maps camera-1 coordinates to camera-2 coordinates (p_2 = T * p_1), i.e.
//   the document's [R2 | t2] of eq. 2.46.
// - Lengths: before the marker scale the reconstruction is in "baseline units" (|t2| = 1,
//   monocular SfM has no scale, §2); after it, millimetres (unitToMm = 1).
// - Pixels: "photo" pixels are those of the JPEG file (lens distortion present); "undistorted"
//   pixels are those after removing the distortion with the same K (u = fx x/z + cx, §2.3
//   eq. 2.5-2.6). (0, 0) is the centre of the top-left pixel.
#include <Eigen/Geometry>
#include <QJsonObject>
#include <QMap>
#include <QString>
#include <QStringList>
#include <vector>

#include "core/Stage.h"
#include "geometry/Camera.h"
#include "geometry/Mesh.h"

namespace pedis::wound {

/// Intrinsics of the phone camera from chessboard photos (§2.2, §3.1).
struct CameraCalibration : core::Data {
    geometry::Intrinsics intrinsics;  ///< K and k1, k2, p1, p2 (k3 when enabled)
    double rms_px = 0;                ///< RMS reprojection error over every corner (OpenCV's)
    std::vector<double> perViewRms_px;
    QStringList images;               ///< photos whose board was found (absolute paths)
    QStringList rejected;             ///< photos without a complete board
    int cols = 9, rows = 6;           ///< inner corners
    double square_mm = 10;
    QString source;                   ///< folder calibrated or camera file loaded
    QString calibratedUtc;            ///< when it was made (ISO 8601 UTC); "" when not recorded
    QString camera = QStringLiteral("phone");  ///< the calibrated camera's name
    QString summary() const override;
};

/// The camera file (`pedis-cli calibrate chessboard --out camera.json`): geometry::toJson of the
/// camera plus "calibration": {rms_px, per_view_rms_px, images, rejected, pattern, and
/// calibrated_utc when known}.
QJsonObject toJson(const CameraCalibration& c);
/// Throws pedis::Error naming the missing field.
CameraCalibration calibrationFromJson(const QJsonObject& json);
/// Reads / writes (atomically) a camera file. Throw pedis::Error.
CameraCalibration readCameraFile(const QString& path);
void writeCameraFile(const CameraCalibration& c, const QString& path);

/// A photo beyond the first pair (photo 3, 4, ...), registered to it (TwoViewReconstruction.h).
struct ExtraView {
    QString photo;                    ///< absolute path
    Eigen::Isometry3d T_camera_camera1 = Eigen::Isometry3d::Identity();  ///< p_k = T * p_1, units as the points
    int tracked = 0;                  ///< photo-1 points tracked into this photo (KLT, forward-backward)
    int inliers = 0;                  ///< PnP RANSAC inliers
};

/// Reprojection residual of one photo over the points it sees (undistorted px).
struct ViewResidual {
    int points = 0;
    double rms_px = 0;
};

/// What the bundle adjustment did (BundleAdjustment.h); wound.json "bundle_adjustment".
struct BundleReport {
    bool run = false;
    QString note;  ///< why it did not run, or the solver's termination
    int photos = 0, points = 0, observations = 0, iterations = 0;
    double initialRms_px = 0, finalRms_px = 0;  ///< over every observation (undistorted px)
    int droppedObservations = 0;  ///< photos 3+ observations reprojecting too far afterwards
    int removedPoints = 0;        ///< points whose photo-1 or photo-2 residual was too large
    QJsonObject toJson() const;
};

/// Two-view structure from motion (§2.3-2.9), then possibly scaled by the marker.
struct TwoViewReconstruction : core::Data {
    geometry::Intrinsics intrinsics;  ///< the calibrated camera of both photos
    Eigen::Isometry3d T_camera2_camera1 = Eigen::Isometry3d::Identity();  ///< units as the points
    QString photo1, photo2;           ///< absolute paths
    QString outlineMask;              ///< photo-1 wound outline used for the ROI ("" when none)

    std::vector<Eigen::Vector3d> points_camera1;  ///< triangulated points (units below)
    std::vector<Eigen::Vector2d> pixels1, pixels2;  ///< undistorted pixels of each point
    std::vector<geometry::Rgb8> colours;          ///< from the undistorted first photo

    /// Photos 3, 4, ...: pose and, per point, its undistorted pixel there (NaN: not seen).
    std::vector<ExtraView> extraViews;
    std::vector<std::vector<Eigen::Vector2d>> pixelsExtra;  ///< [extra view][point]
    std::vector<ViewResidual> viewResiduals;  ///< photo 1, 2, 3, ... after the joint refinement
    BundleReport bundle;                      ///< the bundle adjustment of all photos
    std::vector<int> surfacePhotos;  ///< photos (1-based) whose matches make the points; empty: all

    QString scaleSource = QStringLiteral("none");  ///< "marker" (mm) or "none" (baseline units)
    double unitsToMm = 0;             ///< 1 after the marker scale; 0 while relative only
    double scaleFactor = 1;           ///< factor applied to the baseline units by the scale stage

    // Statistics (the "reconstruction" block of wound.json).
    int corners = 0;                  ///< Shi-Tomasi corners of the first photo (§2.4)
    int tracked = 0;                  ///< KLT tracks passing the forward-backward check (§2.5)
    int inliers = 0;                  ///< epipolar inliers (§2.6)
    int densePoints = 0;              ///< points after densification, triangulation, clean-up
    int stereoPoints = 0;             ///< points from the dense epipolar matching (DenseStereo.h)
    int denseCorners = 0, denseTracked = 0, denseEpipolar = 0, triangulated = 0;  ///< §2.8-2.9 steps
    double rotationDeg = 0;           ///< angle of the relative rotation R2
    double medianParallaxDeg = 0;     ///< median triangulation angle of the dense points
    double reprojectionRms_px = 0;    ///< RMS reprojection error of the dense points
    QString essentialMethod;          ///< "five_point" or "eight_point"

    // Marker (scale stage).
    std::vector<Eigen::Vector3d> markerCorners_camera1;  ///< the four corners, same units
    double markerSideMeasured = 0;    ///< mean side of the triangulated marker, baseline units
    double markerSideSpread = 0;      ///< (max - min) / mean of its four sides
    double poseDifferenceDeg = 0;     ///< rotation between the marker's and the epipolar pose

    bool metric() const { return scaleSource != QLatin1String("none"); }
    int viewCount() const { return 2 + int(extraViews.size()); }
    /// Pose of photo `k` (0-based; T_camera2_camera1 for 1, identity for 0).
    Eigen::Isometry3d pose(int k) const;
    /// Undistorted pixel of point `i` in photo `k` (NaN when not seen there).
    Eigen::Vector2d pixel(int k, std::size_t i) const;
    /// Reprojection residuals of every photo over the points it sees (fills viewResiduals).
    void computeViewResiduals();
    QJsonObject statsJson() const;
    QString summary() const override;
};

/// Results of the 3D measurement stage (§2.10, domain.md "Wound assessment").
struct WoundMeasurements : core::Data {
    bool metric = false;        ///< false: relative shape only, no mm/cm2/cm3 values
    QString message;            ///< why the values are missing when !metric
    double area_cm2 = 0;        ///< skin surface inside the wound edge (on the reference surface)
    double perimeter_mm = 0;    ///< length of the wound edge on the skin
    double length_mm = 0;       ///< largest distance between two edge points
    double width_mm = 0;        ///< largest extent perpendicular to the length (tangent plane)
    double maxDepth_mm = 0;     ///< deepest bed point below the reference surface
    double volume_cm3 = 0;      ///< between the reference surface and the bed
    double lw_cm2 = 0;          ///< length x width
    double kundin_cm2 = 0;      ///< length x width x pi / 4
    double bedArea_cm2 = 0;     ///< the bed's own surface (floor and walls)
    double referenceRms_mm = 0; ///< RMS residual of the reference surface fit to the skin ring
    int ringPixels = 0, woundPixels = 0;
    // Relative shape (always filled): ratios without units.
    double lengthToWidth = 0, depthToLength = 0;
    QJsonObject reconstruction; ///< TwoViewReconstruction::statsJson()
    /// wound.json: {"scale_source", "area_cm2", ..., "reconstruction":{...}}; without a metric
    /// scale only "scale_source":"none", "relative" and "message".
    QJsonObject toJson() const;
    QString summary() const override;
};

/// What a wound session folder (session.json kind "wound") names: photos, calibration photos,
/// the outline mask of photo 1 and the marker. Throws pedis::Error for a folder without a
/// readable session.json or without two photos.
struct WoundSessionFiles {
    QString folder;
    QStringList photos;              ///< absolute paths
    QStringList photoCameras;        ///< the rig camera of each photo ("" when not named)
    QMap<QString, geometry::Intrinsics> rigCameras;  ///< session.json rig: intrinsics by camera name
    QString calibrationFolder;       ///< absolute, "" when none
    int cols = 9, rows = 6;
    double square_mm = 10;
    QString outline1;                ///< masks/photo_1_outline.png when present, else ""
    bool hasMarker = false;
    QString markerDictionary = QStringLiteral("DICT_4X4_50");
    int markerId = 0;
    double markerSide_mm = 0;
};
WoundSessionFiles readWoundSession(const QString& folder);
/// Empty when `calibrated` can be the camera the session's photos name in its rig (same size, fx
/// within 5 %); otherwise a message naming the photo, both cameras and what to do.
QString differentCamera(const geometry::Intrinsics& calibrated, const WoundSessionFiles& session);

}  // namespace pedis::wound
