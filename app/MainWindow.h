#pragma once
// The Pedis main window: workflow choice, stage list (PipelineModel), 3D view, log panel,
// progress with Cancel, settings and the About box: the docks, menus and toolbars and their
// wiring. The open session (open, save, autosave, recovery, recents) is SessionController's, the
// visit report ReportController's; the methods below that name them forward to them.
#include <QMainWindow>
#include <QMap>
#include <QSet>
#include <memory>
#include <optional>

#include <Eigen/Core>
#include <QImage>
#include <QJsonObject>
#include <functional>
#include <vector>

#include "ResultPresenter.h"
#include "SessionController.h"
#include "core/Session.h"
#include "geometry/Mesh.h"

class QActionGroup;
class QLabel;
class QMenu;
class QPlainTextEdit;
class QPrinter;
class QProgressBar;
class QPushButton;
class QUndoStack;

namespace pedis::acquisition {
class FrameSource;
}
namespace pedis::core {
class SessionAutosave;
class Pipeline;
class PipelineModel;
}  // namespace pedis::core
namespace pedis::widgets {
class MeasurementTable;
class OptionsForm;
class SegmentationView;
class StageListView;
class VtkView;
}  // namespace pedis::widgets

namespace pedis::app {

class AcquisitionController;
class FootReviewController;
class RecordsPage;
class ReportController;
class WoundReviewController;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    QString workflow() const { return workflow_; }
    QString pipelineId() const { return pipelineId_; }  ///< "foot", "mesh" or "wound"
    void setWorkflow(const QString& id);
    core::Pipeline* pipeline() const { return pipeline_.get(); }
    widgets::VtkView* view() const { return view_; }
    /// Opens a mesh in the current workflow and runs it (also File > Open mesh).
    void openMesh(const QString& path);
    /// The open session: open, save, autosave, recovery, recent sessions.
    SessionController* sessions() const { return sessions_; }
    /// The visit report (File > Report as PDF, File > Print report).
    ReportController* reports() const { return reports_; }
    /// Opens a session folder; returns false and shows why when it cannot (sessions()->open).
    bool openSession(const QString& folder);
    /// Saves to `folder`; asks before replacing another session there. Returns success
    /// (sessions()->saveTo).
    bool saveSessionTo(const QString& folder);
    QStringList recentSessions() const;
    /// Writes the open session's visit report (File > Report as PDF); the 3D snapshots are taken
    /// in the 3D view. Returns "" or, when there is no session or no results, what to do
    /// (reports()->writeReport).
    QString writeReport(const QString& pdfPath, bool anonymise = false);

    /// Writes each measured foot's mesh as <folder>/<side>.<format> (stl, ply or obj; world
    /// frame, mm). Asks before replacing existing files when `ask`; returns success.
    bool exportMeshes(const QString& folder, const QString& format, bool ask = true);
    /// Writes the reviewed measurements to `path`: .csv or .json (measurements.json schema).
    bool exportMeasurements(const QString& path);
    /// Applies stage options through the undo stack and re-runs from that stage.
    void changeStageOptions(const QString& stageId, const QVariantMap& values);
    /// Applied by the undo command: sets the options and re-runs.
    void applyStageOptions(const QString& stageId, const QVariantMap& values);

    // Records, preferences (issue #7; app/records/), autosave and recovery (SessionController).
    RecordsPage* records() const { return records_; }
    core::SessionAutosave* autosave() const { return sessions_->autosave(); }
    using RecoveryChoice = SessionController::RecoveryChoice;
    /// Asks whether to recover an autosave (folder "" for a session never saved, time in UTC).
    /// Default: a message box; tests inject an answer.
    using RecoveryPrompt = SessionController::RecoveryPrompt;
    void setRecoveryPrompt(RecoveryPrompt prompt) { sessions_->setRecoveryPrompt(std::move(prompt)); }
    /// At start-up: offers the autosaves newer than their saved sessions (the recent sessions and
    /// sessions never saved); a recovered one becomes the open, unsaved session. Returns it.
    bool offerRecovery();
    /// Settings > Preferences... (records database, language, autosave interval).
    void showPreferences();
    /// Re-reads the preferences: reconnects the records, restarts the autosave timer.
    void applyPreferences(const QString& password = {});
    /// Prints the open session's report on `printer` (File > Print report after its dialog).
    QString printReportTo(QPrinter& printer);
    /// Replaces File > Print report's dialog (tests: a PDF printer, no dialog). Returns accepted.
    void setPrintSetup(std::function<bool(QPrinter&)> setup);

    FootReviewController* review() const { return review_; }
    AcquisitionController* acquisition() const { return acquisition_; }
    WoundReviewController* woundReview() const { return wound_; }
    /// File > Import wound photos: a new wound session from photos (dialog), opened and run.
    void importWoundPhotos();
    /// Calibrate > Wound camera: the chessboard wizard (window-modal); the saved camera file is
    /// remembered for the next import.
    void calibrateWoundCamera();
    /// The wound camera: the first webcam when one is connected, else the simulated one (at a
    /// chessboard for the calibration wizard when `chessboard`).
    static std::unique_ptr<acquisition::FrameSource> woundCamera(bool chessboard);
    widgets::MeasurementTable* measurementTable() const { return table_; }
    widgets::OptionsForm* optionsForm() const { return optionsForm_; }
    QUndoStack* undoStack() const { return undo_; }
    widgets::StageListView* stageList() const { return stageList_; }
    /// The segmentation overlays dock (colour rig: HSI silhouettes; RGB-D rig: IR masks).
    widgets::SegmentationView* segmentation() const { return segmentation_; }

    /// "Save changes?" (Save, Discard, Cancel) when there are unsaved edits: before quitting,
    /// opening another session or a mesh, switching workflow (SessionController::maybeSave).
    /// Returns whether to go on.
    bool maybeSave(const QString& question);

  protected:
    /// Asks to save unsaved edits (Cancel keeps the window open); saves the window's layout
    /// for the current workflow.
    void closeEvent(QCloseEvent* event) override;
    /// The first start's dock sizes, once the window is laid out.
    void showEvent(QShowEvent* event) override;

private:
    /// "<session> - Pedis" with the modified flag (issue 20, item 2).
    void updateTitle();
    /// The current workflow's docks, toolbars and menu entries (the other's hidden), in the
    /// layout saved for it (QSettings "window/state/<workflow>"), after saving `previous`'s
    /// ("" at start). Issue 20, items 3 and 9.
    void showWorkflowLayout(const QString& previous);
    /// The first start's dock sizes: the 3D view gets the largest area (item 3).
    void applyDefaultDockSizes();
    bool defaultDockSizesPending_ = false;
    QByteArray defaultState_;  ///< the layout of buildDocks (saveState), before any restore
    void buildMenus();
    void buildDocks();
    void rebuildPipeline();
    /// The workflow of a session of `kind` (menu checked), its pipeline rebuilt with the open
    /// session's options (SessionController, on open and recovery).
    void showSessionKind(const QString& kind);
    void runPipeline();
    void onStageFinished(const QString& id);
    /// Registers what each result type shows (results_, view3d_); called once.
    void presentResults();
    /// The foot review's 3D toggles (camera clouds, fused clouds, meshes, left, right foot):
    /// what they say of item `name` (items of other workflows are left alone).
    void applyViewToggles(const QString& name);
    void applyViewToggles();
    void updateProgress();
    /// The RGB-D rig's IR masks in the segmentation dock (after the reflection filter).
    void showIrMasks();
    void refreshRecentMenu();
    void log(const QString& text);
    void showStageOptions(const QString& stageId);
    void onFootMeasured(const QString& id);
    void showAbout();
    void chooseLanguage(const QString& code);

    QString workflow_;
    /// The 3D toggles (View > 3D items and the "3D items" toolbar), by key: "cameras", "fused",
    /// "meshes", "left", "right".
    QMap<QString, QAction*> viewToggles_;
    QSet<QString> cameraItems_;  ///< the 3D view's per-camera clouds
    ResultPresenter results_;  ///< results shown beside the 3D view, by data type
    ResultPresenter view3d_;   ///< display stages' results in the 3D view, by data type
    quint64 segmentationRequest_ = 0;  ///< the newest silhouette overlays being converted
    QString pipelineId_;
    std::unique_ptr<core::Pipeline> pipeline_;
    std::unique_ptr<core::PipelineModel> model_;
    widgets::VtkView* view_ = nullptr;
    widgets::StageListView* stageList_ = nullptr;
    QPlainTextEdit* logPanel_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QPushButton* cancelButton_ = nullptr;
    QLabel* statusLabel_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QActionGroup* workflowGroup_ = nullptr;
    QUndoStack* undo_ = nullptr;
    widgets::MeasurementTable* table_ = nullptr;
    widgets::OptionsForm* optionsForm_ = nullptr;
    widgets::SegmentationView* segmentation_ = nullptr;
    FootReviewController* review_ = nullptr;
    RecordsPage* records_ = nullptr;
    SessionController* sessions_ = nullptr;
    ReportController* reports_ = nullptr;
    QString recordsPassword_;  ///< typed in the preferences; memory only
    AcquisitionController* acquisition_ = nullptr;
    WoundReviewController* wound_ = nullptr;
};

}  // namespace pedis::app
