#pragma once
// Extrinsic calibration of the RGB-D rig with the tower-type block (RGB-D document §3.3):
//   Step 1  the five circular marks of the block side facing each camera, found in the averaged
//           IR image by a circular Hough transform (radii 12-30 px) and ordered as the document
//           numbers them: 1 top, 2-3 middle left/right, 4-5 bottom left/right as the camera sees
//           them;
//   Step 2  their 3D points in the camera frame (median depth of a small disc around each centre,
//           back-projected with the camera intrinsics; the document's eq. 1 only when the camera
//           has no intrinsics);
//   Step 3-4  T_world_camera from the 5 point pairs by Horn's closed-form unit-quaternion method
//           (eq. 3-9), the marks' world coordinates coming from the block's drawing.
// The per-mark residuals |T p_c - p_w| and their means are the document's §5.1 evaluation.
//
// Frames: world and camera frames as in geometry/Camera.h (mm, right-handed; the document's
// left-handed frame is not used).
//
//   acquisition::AverageOptions a; a.session = dir; a.capture = "calibration/tower";
//   TowerCalibration cal = calibrateTower(acquisition::averageCapture(a), {});
//   acquisition::AveragedCapture feet = acquisition::averageCapture(feetOptions);
//   applyCalibration(feet, cal);  // before reconstruction::depthToClouds
#include <QJsonObject>
#include <QString>
#include <array>
#include <functional>
#include <optional>
#include <vector>

#include "acquisition/RgbdCapture.h"
#include "core/Stage.h"
#include "geometry/Camera.h"
#include "calibration/tower/TowerBlock.h"

namespace pedis::calibration {

struct TowerCalibrationOptions {
    int minRadius_px = 12;  ///< §3.3 Step 1: "minimum detection radius 12"
    int maxRadius_px = 30;  ///< "maximum detection radius 30"
    double cannyThreshold = 60;      ///< HoughCircles param1 (upper Canny threshold)
    double accumulatorThreshold = 14;  ///< HoughCircles param2 (votes for a centre)
    double minContrast = 40;   ///< grey levels: white inside and around minus black ring
    int maxCandidates = 14;    ///< circles tried in groups of five (the best-fitting group wins)
    int depthDiscRadius_px = 4;  ///< depth is the median of the valid pixels of this disc
    double maxMeanResidual_mm = 3;  ///< fail above this mean residual (per camera)
    double documentHfov_deg = 71.5;  ///< eq. 1, only for cameras without intrinsics
    double documentVfov_deg = 55;

    template <class O>
    static void describe(core::OptionBinder<O>& b) {
        b.integer("min_radius_px", &TowerCalibrationOptions::minRadius_px, "px", 1, 200,
                  "Smallest mark radius searched (RGB-D document §3.3: 12)");
        b.integer("max_radius_px", &TowerCalibrationOptions::maxRadius_px, "px", 2, 400,
                  "Largest mark radius searched (RGB-D document §3.3: 30)");
        b.real("canny_threshold", &TowerCalibrationOptions::cannyThreshold, "", 1, 500,
               "Upper Canny threshold of the circular Hough transform");
        b.real("accumulator_threshold", &TowerCalibrationOptions::accumulatorThreshold, "", 1, 500,
               "Votes a circle centre needs in the Hough accumulator");
        b.real("min_contrast", &TowerCalibrationOptions::minContrast, "grey levels", 0, 255,
               "A mark's black ring must be this much darker than its white inside and surround");
        b.integer("max_candidates", &TowerCalibrationOptions::maxCandidates, "", 5, 25,
                  "Best circles tried as groups of five marks");
        b.integer("depth_disc_radius_px", &TowerCalibrationOptions::depthDiscRadius_px, "px", 0, 20,
                  "Depth of a mark: median of the valid depths within this radius of its centre");
        b.real("max_mean_residual_mm", &TowerCalibrationOptions::maxMeanResidual_mm, "mm", 0.01, 100,
               "A camera whose mean mark residual is above this fails (document §5.1: 0.95 mm)");
        b.real("document_hfov_deg", &TowerCalibrationOptions::documentHfov_deg, "deg", 1, 179,
               "Horizontal field of view of eq. 1, used only for cameras without intrinsics");
        b.real("document_vfov_deg", &TowerCalibrationOptions::documentVfov_deg, "deg", 1, 179,
               "Vertical field of view of eq. 1, used only for cameras without intrinsics");
    }
};

/// One mark as seen by one camera.
struct TowerMark {
    int number = 0;                     ///< 1-5, the document's numbering
    Eigen::Vector2d pixel{0, 0};        ///< centre in the IR image (px)
    double radius_px = 0;               ///< Hough radius
    double depth_mm = 0;                ///< median depth around the centre
    Eigen::Vector3d camera_mm{0, 0, 0}; ///< 3D point, camera frame
    Eigen::Vector3d world_mm{0, 0, 0};  ///< the block drawing's coordinate
    double residual_mm = 0;             ///< |T_world_camera * camera_mm - world_mm|
};

struct CameraTowerCalibration {
    QString camera;  ///< "camera_1"
    QString serial;
    int side = 0;    ///< the block side it faces (calibration::TowerBlock numbering)
    int ringsFound = 0;  ///< black rings with depth found by the Hough transform (>= 5)
    std::array<TowerMark, 5> marks;
    Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
    double meanResidual_mm = 0;
    double maxResidual_mm = 0;
};

struct TowerCalibration : core::Data {
    std::vector<CameraTowerCalibration> cameras;
    double meanResidual_mm = 0;  ///< over all marks of all cameras (§5.1 "mean distance")
    /// Where the poses come from: "saved" (the wizard's calibration/tower_calibration.json) or
    /// "tower frames" (computed from the session's tower capture); `date` (UTC, ISO) when saved.
    QString source;
    QString date;
    QString summary() const override;
    /// The camera's entry, or nullptr.
    const CameraTowerCalibration* find(const QString& camera) const;
};

/// Horn's closed-form absolute orientation with unit quaternions (RGB-D document eq. 3-9;
/// B.K.P. Horn, J. Opt. Soc. Am. A 4(4), 1987): the rigid T minimising sum |T from_i - to_i|².
/// The translation is T = m_to - R m_from (the document's eq. 9 prints "m_c - R m_c", a typo;
/// and its eq. 8 element (3,2) should read 2(q2 q3 + q0 q1)). Needs >= 3 non-collinear points.
Eigen::Isometry3d hornAbsoluteOrientation(const std::vector<Eigen::Vector3d>& from,
                                          const std::vector<Eigen::Vector3d>& to);

/// World (mm) of mark `mark` (1-5, the document's numbering: 2 and 4 on the left as the facing
/// camera sees them) on side `side` of the block, from the block's dimensions.
Eigen::Vector3d towerMarkWorld(const calibration::TowerBlock& block, int side, int mark);
/// The side whose outward normal points most nearly towards the camera (from its nominal pose:
/// the rig drawing is good to a few degrees, which is all this needs).
int facingSide(const calibration::TowerBlock& block, const Eigen::Isometry3d& T_world_camera);

/// Camera-frame point (mm) of pixel (u, v) at depth z: the intrinsics when the camera has them,
/// else the document's eq. 1 with (u0, v0) the image centre (the document's u0 = 420 cannot be
/// the centre of a 640-pixel-wide image; 320 is meant).
Eigen::Vector3d backProjectMark(const geometry::Camera& camera, double u, double v, double z_mm,
                                const TowerCalibrationOptions& o);

/// Steps 1-4 for one view. Throws pedis::Error naming the camera.
CameraTowerCalibration calibrateCamera(const acquisition::AveragedView& view,
                                       const TowerCalibrationOptions& o,
                                       const calibration::TowerBlock& block = {});
/// All views of the tower capture. Throws pedis::Error naming the camera that failed.
TowerCalibration calibrateTower(const acquisition::AveragedCapture& capture,
                                const TowerCalibrationOptions& o,
                                const calibration::TowerBlock& block = {},
                                core::Progress& progress = core::Progress::none());

/// Replaces each view's T_world_camera by the calibrated one (matched by camera name). Throws
/// pedis::Error when a view has no calibration or its serial differs from the calibrated one.
void applyCalibration(acquisition::AveragedCapture& capture, const TowerCalibration& calibration);

/// {"method": "tower", "units": "mm", "mean_residual_mm", "cameras": [{camera, serial, side,
///  T_world_camera_mm (4x4 rows), rings_found, mean_residual_mm, max_residual_mm, marks: [{number, pixel_px,
///  radius_px, depth_mm, camera_mm, world_mm, residual_mm}]}]}
QJsonObject toJson(const TowerCalibration& calibration);
/// Throws pedis::Error naming the bad field.
TowerCalibration towerCalibrationFromJson(const QJsonObject& json);

class TowerCalibrationStage
    : public core::TypedStage<TowerCalibrationStage, TowerCalibrationOptions, TowerCalibration> {
public:
    QString typeName() const override { return QStringLiteral("calibration.tower"); }
    QString title() const override;
    QString validate() const override;
    QList<core::InputPort> inputs() const override {
        return {core::port<acquisition::AveragedCapture>("capture")};
    }
    std::shared_ptr<const TowerCalibration> compute(core::StageContext& ctx) const override;
};

/// Options of "calibration.session_tower": the tower options (for the fallback) plus where.
struct SessionTowerOptions : TowerCalibrationOptions {
    QString session;       ///< session folder
    bool useSaved = true;  ///< reuse calibration/tower_calibration.json when the session has it
    int maxFrames = 60;    ///< tower frames averaged per camera in the fallback (§4.1)

    static void describe(core::OptionBinder<SessionTowerOptions>& b) {
        b.text("session", &SessionTowerOptions::session,
               "Session folder (calibration/tower_calibration.json or calibration/tower/)");
        b.flag("use_saved", &SessionTowerOptions::useSaved,
               "Use the calibration the wizard saved; off: calibrate again from the session's "
               "tower frames");
        b.integer("max_frames", &SessionTowerOptions::maxFrames, "frames", 1, 600,
                  "Tower frames averaged per camera when calibrating from them (RGB-D document "
                  "§4.1: 60)");
        TowerCalibrationOptions::describe(b);
    }
};

/// The session's saved calibration (calibration/tower_calibration.json, as the wizard writes
/// it), or nullopt when the file is absent. Throws pedis::Error when it is unreadable.
std::optional<TowerCalibration> readSavedTowerCalibration(const QString& sessionDir);

/// Stage "calibration.session_tower": no input. The saved calibration when there is one (and
/// use_saved), else Steps 1-4 on the averaged calibration/tower capture; neither is an error
/// saying to run the calibration wizard.
class SessionTowerCalibrationStage
    : public core::TypedStage<SessionTowerCalibrationStage, SessionTowerOptions, TowerCalibration> {
  public:
    QString typeName() const override { return QStringLiteral("calibration.session_tower"); }
    QString title() const override;
    QString validate() const override;
    std::shared_ptr<const TowerCalibration> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::calibration
