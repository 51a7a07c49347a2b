#pragma once
// Line-grid calibration of the colour cameras (line-grid document §2.2.2-2.2.3, §3.1): the dark
// straight lines of the 3D pattern found by the Hough transform in (rho, theta), each refined by
// a least-squares fit to the pixels of its band, their "+" intersections matched to the
// pattern's known 3D points, then the 12-parameter matrix (ProjectionMatrix.h).
//
//   LineGridPattern3d pattern = readLineGridPattern(session + "/calibration/linegrid_points.json");
//   GridDetection det = detectLineGrid(image, LineGridDetectOptions{});
//   CameraCalibration cal = calibrateCamera(det, pattern, nominalCamera, LineGridCalibOptions{});
//
// Frames and units: pattern points in the world frame (mm); pixels (u, v) with (0, 0) at the
// centre of the top-left pixel; `nominal` cameras carry T_world_camera (camera -> world, mm).
#include <Eigen/Core>
#include <QJsonObject>
#include <QString>
#include <optional>
#include <vector>

#include "geometry/ProjectionMatrix.h"
#include "core/Stage.h"
#include "geometry/Camera.h"
#include "io/Images.h"

namespace pedis::calibration {

/// The pattern's faces and intersections as listed in linegrid_points.json ("pattern").
struct PatternFace {
    QString name;
    Eigen::Vector3d origin_mm, axisA, axisB;  ///< world frame; axisA x axisB = outward normal
    double sizeA_mm = 0, sizeB_mm = 0;
    Eigen::Vector2d hiddenMin_mm{1, 1}, hiddenMax_mm{0, 0};  ///< covered part, empty if min > max
};
struct PatternPoint {
    int id = 0, face = 0;
    Eigen::Vector3d world_mm;
};
struct LineGridPattern3d {
    double spacing_mm = 20, lineWidth_mm = 3;
    std::vector<PatternFace> faces;
    std::vector<PatternPoint> points;
};
/// Reads the "pattern" object of linegrid_points.json. Throws pedis::Error naming the file.
LineGridPattern3d readLineGridPattern(const QString& path);

struct LineGridDetectOptions {
    double inkMaxIntensity = 0.30;  ///< HSI intensity below which a pixel is ink (lines are dark)
    int houghMinVotes = 60;         ///< Hough accumulator threshold (pixels on a line)
    double houghThetaStep_deg = 0.25;
    double minLineSeparation_px = 6;  ///< Hough peaks closer than this (and < 2 deg) are one line
    double fitHalfWidth_px = 6;     ///< band around a Hough line used by the least-squares fit
    double armLength_px = 10;       ///< a "+" junction needs ink this far along all four arms
    double minCrossingAngle_deg = 15;
};

struct DetectedLine {
    Eigen::Vector3d abc = Eigen::Vector3d::Zero();  ///< a u + b v + c = 0 with a^2 + b^2 = 1
    double rho_px = 0, theta_rad = 0;               ///< the Hough peak it came from
    int votes = 0;
    int fittedPixels = 0;
};
struct GridDetection {
    int width = 0, height = 0;
    std::vector<DetectedLine> lines;
    std::vector<Eigen::Vector2d> intersections;  ///< "+" junctions, px
};

/// Hough lines and their intersections. Throws pedis::Error ("pattern not found") when the
/// image has no dark lines.
GridDetection detectLineGrid(const io::RgbImage& image, const LineGridDetectOptions& options, const QString& camera);

struct LineGridCalibOptions {
    QString method = QStringLiteral("normalised_svd");  ///< or "m34_lu" (the document's)
    bool refine = true;           ///< minimise the reprojection error after the linear solution
    int minIntersections = 12;    ///< fewer matched points is an error
    double matchRadius_px = 3;    ///< final matching radius
    double initialRadius_px = 12; ///< first matching radius (after the shift vote)
    double maxShift_px = 150;     ///< largest image shift of the nominal pose's prediction
    double minFaceCosine = 0.3;   ///< faces seen more obliquely are not predicted
    QString distortion = QStringLiteral("none");  ///< or "radial": k1, k2 refined after the DLT
};

/// One camera's calibration.
struct CameraCalibration {
    QString camera;
    geometry::Camera calibrated;         ///< intrinsics and T_world_camera from eq. 3
    geometry::Matrix34 M = geometry::Matrix34::Zero();       ///< scaled to m34 = 1
    std::vector<geometry::Correspondence> matches;
    int linesDetected = 0, intersectionsDetected = 0;
    double rms_px = 0, max_px = 0;  ///< with the distortion model when one was refined
    double linearRms_px = 0;        ///< of the 12-parameter matrix alone (no distortion)
    double orthonormalityError = 0;
    QString method;
};

/// Matches `detection` to `pattern` starting from the nominal pose and solves M. Throws
/// pedis::Error (too few intersections, coplanar points).
CameraCalibration calibrateCamera(const GridDetection& detection, const LineGridPattern3d& pattern,
                                  const geometry::Camera& nominal, const LineGridCalibOptions& options);

/// Stage product: every camera of the session.
struct ColourCalibration : core::Data {
    QString session;
    std::vector<CameraCalibration> cameras;
    double rms_px = 0;  ///< over every camera's matches
    /// "saved" (the wizard's calibration/linegrid_calibration.json, `date` UTC ISO) or "images".
    QString source;
    QString date;
    QString summary() const override;
    QJsonObject toJson() const;  ///< {"rms_px":.., "method":.., "cameras":[{name, rms_px, ...}]}
};
/// The inverse of toJson (the matches are not stored: `matches` stays empty). Throws
/// pedis::Error naming the bad field.
ColourCalibration colourCalibrationFromJson(const QJsonObject& json);
/// The session's calibration/linegrid_calibration.json, or nullopt when absent. Throws
/// pedis::Error when it is unreadable.
std::optional<ColourCalibration> readSavedColourCalibration(const QString& sessionDir);

struct LineGridStageOptions : LineGridDetectOptions, LineGridCalibOptions {
    QString session;  ///< colour session folder (session.json, calibration/linegrid_*.png)
    bool useSaved = true;  ///< reuse calibration/linegrid_calibration.json when the session has it
    static void describe(core::OptionBinder<LineGridStageOptions>& b) {
        b.text("session", &LineGridStageOptions::session, "Colour session folder (calibration/linegrid_<camera>.png)");
        b.flag("use_saved", &LineGridStageOptions::useSaved,
               "Use the calibration the wizard saved; off: calibrate again from the session's "
               "line-grid images");
        b.choice("method", &LineGridStageOptions::method, {"normalised_svd", "m34_lu"},
                 "Linear solver: normalised DLT with SVD (default, well conditioned) or the line-grid "
                 "document's m34 = 1 with LU (§2.2.1)");
        b.flag("refine", &LineGridStageOptions::refine, "Minimise the reprojection error after the linear solution");
        b.choice("distortion", &LineGridStageOptions::distortion, {"none", "radial"},
                 "Lens model: none (the document's pinhole, §3.1) or radial (k1, k2 refined with OpenCV's "
                 "calibrateCamera from the linear solution; the silhouettes are then undistorted)");
        b.integer("min_intersections", &LineGridStageOptions::minIntersections, "", 6, 1000,
                  "Fewest matched intersections per camera (§2.2.1: 11 unknowns need 6 points)");
        b.real("match_radius_px", &LineGridStageOptions::matchRadius_px, "px", 0.5, 20,
               "Largest distance of a detected intersection from its predicted 3D point");
        b.real("initial_radius_px", &LineGridStageOptions::initialRadius_px, "px", 1, 50,
               "First matching radius, after the vote on the nominal pose's image shift");
        b.real("max_shift_px", &LineGridStageOptions::maxShift_px, "px", 0, 1000,
               "Largest image shift between the nominal pose's prediction and the image");
        b.real("min_face_cosine", &LineGridStageOptions::minFaceCosine, "", 0, 1,
               "Pattern faces seen more obliquely than this cosine are not used");
        b.real("ink_max_intensity", &LineGridStageOptions::inkMaxIntensity, "", 0.02, 0.9,
               "HSI intensity below which a pixel belongs to a dark line (§2.2.3: threshold)");
        b.integer("hough_min_votes", &LineGridStageOptions::houghMinVotes, "px", 10, 2000,
                  "Hough accumulator threshold (§2.2.3: maxima of Hough[rho, theta])");
        b.real("hough_theta_step_deg", &LineGridStageOptions::houghThetaStep_deg, "deg", 0.05, 2,
               "Angular resolution of the Hough table (theta in [0, pi))");
        b.real("min_line_separation_px", &LineGridStageOptions::minLineSeparation_px, "px", 1, 50,
               "Hough peaks closer than this (and within 2 deg) are one line");
        b.real("fit_half_width_px", &LineGridStageOptions::fitHalfWidth_px, "px", 1, 30,
               "Half width of the band around a Hough line fitted by least squares");
        b.real("arm_length_px", &LineGridStageOptions::armLength_px, "px", 2, 50,
               "An intersection needs ink this far along its four arms");
        b.real("min_crossing_angle_deg", &LineGridStageOptions::minCrossingAngle_deg, "deg", 1, 89,
               "Lines crossing at a smaller angle are not intersected");
    }
};

class LineGridCalibrationStage
    : public core::TypedStage<LineGridCalibrationStage, LineGridStageOptions, ColourCalibration> {
public:
    QString typeName() const override { return QStringLiteral("calibration.linegrid"); }
    QString title() const override;
    QString validate() const override;
    std::shared_ptr<const ColourCalibration> compute(core::StageContext& ctx) const override;
};

/// The rig cameras recorded in `session`/session.json (nominal poses), in order. Throws
/// pedis::Error when the file or a camera is missing.
std::vector<geometry::Camera> sessionCameras(const QString& session);

}  // namespace pedis::calibration
