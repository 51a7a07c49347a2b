#pragma once
// Wiring of the foot workflow's acquisition (issue #6, parts 1-4): the rig choice, the live
// previews dock, the calibration wizard of the rig (tower block or line grid), the capture,
// and the last calibration's date and residuals in the status bar. Sources, captures and
// calibrations are pipeline/acquisition and pipeline/workflows; the widgets are widgets/.
#include <QHash>
#include <QJsonObject>
#include <QObject>
#include <functional>
#include <memory>

#include "acquisition/FrameSource.h"
#include "calibration/RigCalibration.h"
#include "wound/WoundData.h"

class QDockWidget;
class QLabel;
class QActionGroup;
class QMainWindow;
class QMenu;

namespace pedis::widgets {
class CameraPreviewGrid;
class CaptureDialog;
}

namespace pedis::app {

class AcquisitionController : public QObject {
    Q_OBJECT
  public:
    /// Adds its actions to `menu`. `sessionFolder` gives the open session's folder ("" when
    /// none); `openSession` opens and processes a captured session.
    AcquisitionController(QMainWindow* window, QMenu* menu, std::function<QString()> sessionFolder,
                          std::function<void(const QString&)> openSession);
    ~AcquisitionController() override;

    /// "sim-rgbd" (four RGB-D cameras, tower block), "sim-colour" (five colour cameras, line
    /// grid), "openni2" or "webcams" (when built in).
    void chooseRig(const QString& rig);
    QString rig() const { return rig_; }
    void showPreviews();
    void calibrate();
    /// Captures the feet: with a visit open, asks whether to capture it again (its frames are
    /// kept aside) or to start a new visit; without one, a new visit.
    void capture();
    /// A new visit: asks for the rig (the current one first) and the visit's folder, then
    /// captures into it.
    void newVisit();
    /// The same without dialogs: rig `rig` (see chooseRig) into `folder`, which must not hold
    /// a visit yet. Returns what is wrong ("" when the capture started).
    QString newVisit(const QString& rig, const QString& folder);
    /// The same into the visit folder `folder` (no folder dialog).
    void calibrate(const QString& folder);
    void capture(const QString& folder);
    /// Frames per camera: tower calibration and RGB-D capture (RGB-D document §4.1: 60), colour
    /// capture (3, averaged per pixel). Tests use fewer.
    void setFramesPerCamera(int tower, int depthCapture, int colourCapture) {
        towerFrames_ = tower, depthFrames_ = depthCapture, colourFrames_ = colourCapture;
    }
    /// Shows the calibration of the workflow on screen (setShownPipeline) in the status bar.
    /// Rig pipelines: the one saved in `folder`, else the last one the wizard accepted for the
    /// rig (remembered in the settings); its date and residuals, or that it is missing or
    /// stale and what to do. Wound: the wound camera's chessboard calibration. Mesh and cloud
    /// reviews, and while the Records page is on screen (setRecordsShown): nothing.
    void refreshCalibrationStatus(const QString& folder);
    /// The Records page is on screen (its dock visible): the status bar's calibration, which is
    /// about capturing with the rig, is hidden there (a capture still checks it). Refreshes.
    void setRecordsShown(bool shown);
    /// The pipeline on screen (MainWindow::pipelineId()): "foot" is the RGB-D rig (the tower
    /// block; with no session open, the chosen rig's pattern), "foot-color" the line grid,
    /// "wound" the wound camera; the others have no calibration. Refreshes the status.
    void setShownPipeline(const QString& pipelineId);
    /// The result of the pipeline's "calibration" stage once it has run (nullptr: none yet):
    /// shown when nothing is saved (a rig session calibrated from its own frames) and for the
    /// wound camera.
    void setPipelineCalibration(core::DataPtr calibration);
    /// The calibration a capture into `folder` would use (see refreshCalibrationStatus).
    std::optional<calibration::LastCalibration> currentCalibration(const QString& folder) const;
    /// "tower" or "linegrid" for the chosen rig.
    QString calibrationMethod() const;
    /// The capture dialog while it is open (tests), else nullptr.
    widgets::CaptureDialog* captureDialog() const { return dialog_; }
    QLabel* calibrationLabel() const { return calibrationLabel_; }
    widgets::CameraPreviewGrid* previews() const { return grid_; }
    acquisition::FrameSource* previewSource() const { return previewSource_.get(); }

  private:
    QString folderForWriting(const QString& what);
    /// The rig's live source: for previews and the capture (`calibration` false), or looking at
    /// its calibration object (true; simulated rigs only). Throws pedis::Error.
    std::unique_ptr<acquisition::FrameSource> makeSource(bool calibration, QJsonObject* pattern = nullptr) const;
    bool isDepthRig() const;
    std::optional<calibration::LastCalibration> savedCalibration(const QString& folder,
                                                               const QString& method) const;
    void showWoundCalibration(const QString& folder);

    QMainWindow* window_;
    std::function<QString()> sessionFolder_;
    std::function<void(const QString&)> openSession_;
    QString rig_ = QStringLiteral("sim-rgbd");
    QList<std::pair<QString, QString>> rigs_;  ///< (id, title) of the rigs offered
    QActionGroup* rigGroup_ = nullptr;
    std::unique_ptr<acquisition::FrameSource> previewSource_;
    widgets::CameraPreviewGrid* grid_ = nullptr;
    QDockWidget* dock_ = nullptr;
    QLabel* calibrationLabel_ = nullptr;
    QString shownPipeline_ = QStringLiteral("foot");
    bool recordsShown_ = false;
    core::DataPtr pipelineCalibration_;
    widgets::CaptureDialog* dialog_ = nullptr;
    QHash<QString, QList<geometry::Camera>> rigCameras_;
    int towerFrames_ = 60, depthFrames_ = 60, colourFrames_ = 3;  ///< per rig, for the serial check
};

}  // namespace pedis::app
