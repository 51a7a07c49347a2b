#pragma once
// The calibration wizards' work (issue #6, foot workflow part 3), QtCore only: capture each
// camera of a live rig (SequentialCapture), detect and solve per camera on a worker, compare
// the residual with a pass/fail threshold, retry one camera, and save into the session folder
// as the pipeline reads it:
//   tower (RGB-D):  calibration/tower/<camera>/depth_<k>.png, ir_<k>.png (the stage "tower"
//                   averages them) and calibration/tower_calibration.json (toJson + date)
//   line grid:      calibration/linegrid_<camera>.png, calibration/linegrid_points.json and
//                   calibration/linegrid_calibration.json
// Whatever was there before is moved to <name>.previous-<timestamp>, never deleted.
#include <QDateTime>
#include <QJsonObject>
#include <QMap>
#include <QObject>
#include <QThreadPool>
#include <memory>
#include <optional>

#include "acquisition/SequentialCapture.h"
#include "calibration/tower/TowerCalibration.h"
#include "calibration/linegrid/LineGridCalibration.h"

namespace pedis::calibration {

enum class RigCalibrationMethod { Tower, LineGrid };

/// One camera's outcome as the wizard shows it.
struct CameraCheck {
    QString camera;
    bool solved = false;   ///< detection and solve succeeded
    QString error;         ///< why not (names the camera and what to do)
    double residual = 0;   ///< tower: mean mark residual (mm); line grid: reprojection RMS (px)
    double maxResidual = 0;
    QString unit;          ///< "mm" or "px"
    /// Detection overlay in image pixels: the marks in the document's order 1-5, or the
    /// matched line intersections (numbered by the pattern's point ids in `pointIds`).
    std::vector<Eigen::Vector2d> points_px;
    std::vector<int> pointIds;
    std::vector<Eigen::Vector3d> lines;  ///< line grid: a u + b v + c = 0 (px)
    io::RgbImage image;                  ///< what was detected on (averaged IR, or colour), RGB
    std::optional<calibration::CameraTowerCalibration> tower;
    std::optional<calibration::CameraCalibration> lineGrid;
    bool passes(double threshold) const { return solved && residual <= threshold; }
};

/// Tower block on one camera: averages the frames (§4.1), then Steps 1-4. Never throws: a
/// failure is in `error`.
CameraCheck checkTowerCamera(const geometry::Camera& camera, const std::vector<acquisition::FramePtr>& frames,
                             const calibration::TowerCalibrationOptions& options);
/// Line grid on one camera (the last frame; the pattern does not move).
CameraCheck checkLineGridCamera(const geometry::Camera& nominal, const std::vector<acquisition::FramePtr>& frames,
                                const calibration::LineGridPattern3d& pattern,
                                const calibration::LineGridStageOptions& options);

/// The last saved calibration of a session folder, for the status bar.
struct LastCalibration {
    QString method;  ///< "tower" or "linegrid"
    QString folder;  ///< the session folder holding it
    QString file;    ///< relative: calibration/<method>_calibration.json
    QDateTime date;
    QString unit;
    QList<QPair<QString, double>> residuals;  ///< per camera
    QMap<QString, QString> serials;           ///< camera -> serial at calibration time
    double overall = 0;
    QString copiedFrom;       ///< the session it was copied from ("" when calibrated here)
    QString summary() const;  ///< "tower calibration 2026-12-17 11:40: camera_1 0.04 mm, ..."
};
/// A calibration older than this is stale: the GUI says to calibrate again.
constexpr int kCalibrationMaxAgeDays = 7;
/// The method the rig is calibrated with: "tower" (RGB-D) or "linegrid" (colour).
QString calibrationMethodFor(bool depthRig);
/// The newer of the session's tower_calibration.json / linegrid_calibration.json (or only the
/// one of `method` when given), if any.
std::optional<LastCalibration> lastCalibration(const QString& sessionDir,
                                               const QString& method = {});
/// Why `last` should not be used for a capture with `cameras` at `now`, with what to do, or
/// "": older than kCalibrationMaxAgeDays, a camera missing or with another serial.
QString calibrationProblem(const LastCalibration& last, const QList<geometry::Camera>& cameras,
                           const QDateTime& now);
/// Makes `last` the calibration of the session `toDir`: its files are copied into
/// <toDir>/calibration/ (the JSON gets "copied_from"; what was there is kept as
/// .previous-<timestamp>). Nothing to do when it is already that session's. Throws pedis::Error.
void adoptCalibration(const LastCalibration& last, const QString& toDir);
/// Writes the session's calibration (method, date, file, residuals per camera) into its
/// session.json under "calibration". Throws pedis::Error when the session or calibration is
/// missing.
void recordCalibrationInSession(const QString& sessionDir, const QString& method);

/// A wizard's run on a live source: capture every camera, check each on a worker, retry one,
/// save. Lives on the GUI thread; the source is not owned.
class CalibrationRun : public QObject {
    Q_OBJECT
public:
    CalibrationRun(RigCalibrationMethod method, acquisition::FrameSource* source, int framesPerCamera,
                   QObject* parent = nullptr);
    ~CalibrationRun() override;  ///< waits for a check still running

    RigCalibrationMethod method() const { return method_; }
    QList<geometry::Camera> cameras() const { return capture_.cameras(); }
    /// Pass/fail threshold on each camera's residual: mm (tower) or px (line grid).
    double threshold() const { return threshold_; }
    void setThreshold(double t) { threshold_ = t; }
    QString unit() const { return method_ == RigCalibrationMethod::Tower ? "mm" : "px"; }
    void setTowerOptions(const calibration::TowerCalibrationOptions& o) { towerOptions_ = o; }
    void setLineGridOptions(const calibration::LineGridStageOptions& o) { lineOptions_ = o; }
    /// The pattern's linegrid_points.json object ({"pattern": ...}); line grid only.
    void setLineGridPattern(const QJsonObject& patternFile);

    /// Captures every camera (or one: retry) and checks each as soon as its frames are in.
    void captureAll();
    void retry(int cameraIndex);
    bool isBusy() const { return capture_.isRunning() || checksRunning_ > 0; }
    const std::vector<std::optional<CameraCheck>>& checks() const { return checks_; }
    bool allPass() const;
    /// Writes the calibration into `sessionDir` (see the file comment). Returns "" or the error.
    QString save(const QString& sessionDir);
    const acquisition::SequentialCapture& capture() const { return capture_; }

signals:
    void progress(int cameraIndex, const QString& camera, int done, int total);
    void cameraChecked(int cameraIndex);
    /// Every requested camera is captured and checked.
    void finished();
    void failed(const QString& message);

private:
    void startCheck(int cameraIndex);

    RigCalibrationMethod method_;
    acquisition::SequentialCapture capture_;
    double threshold_;
    calibration::TowerCalibrationOptions towerOptions_;
    calibration::LineGridStageOptions lineOptions_;
    QJsonObject patternFile_;
    std::shared_ptr<const calibration::LineGridPattern3d> pattern_;
    std::vector<std::optional<CameraCheck>> checks_;
    QThreadPool pool_;
    int checksRunning_ = 0;
    bool capturing_ = false;
};

}  // namespace pedis::calibration
