#pragma once
// The Pedis main window: workflow choice, stage list (PipelineModel), 3D view, log panel,
// progress with Cancel, sessions (open/save/recent), settings and the About box.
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
    /// Opens a session folder; returns false and shows why when it cannot.
    bool openSession(const QString& folder);
    /// Saves to `folder`; asks before replacing another session there. Returns success.
    bool saveSessionTo(const QString& folder);
    QStringList recentSessions() const;
    /// Writes the open session's visit report (File > Report as PDF); the 3D snapshots are taken
    /// in the 3D view. Returns "" or, when there is no session or no results, what to do.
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

    // Records, preferences, autosave and recovery (issue #7; app/records/).
    RecordsPage* records() const { return records_; }
    core::SessionAutosave* autosave() const { return autosave_; }
    enum class RecoveryChoice { Recover, Discard, Later };
    /// Asks whether to recover an autosave (folder "" for a session never saved, time in UTC).
    /// Default: a message box; tests inject an answer.
    using RecoveryPrompt = std::function<RecoveryChoice(const QString& folder, const QString& autosavedUtc)>;
    void setRecoveryPrompt(RecoveryPrompt prompt) { recoveryPrompt_ = std::move(prompt); }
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
    void setPrintSetup(std::function<bool(QPrinter&)> setup) { printSetup_ = std::move(setup); }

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

  protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void buildMenus();
    void buildDocks();
    void rebuildPipeline();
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
    void addRecent(const QString& folder);
    void refreshRecentMenu();
    void log(const QString& text);
    void showStageOptions(const QString& stageId);
    void onFootMeasured(const QString& id);
    void saveReview(const QString& folder);
    void loadReview(const QString& folder);
    void showAbout();
    void chooseLanguage(const QString& code);
    void printReport();
    void noteSessionEdit();
    void sessionOpened();
    /// The meshes alone in the 3D view, seen along `direction` with `up` up (the report's
    void createAutosave(int seconds);
    /// The open session's edits beside session.json, as the autosave keeps them: "foot"
    /// {"landmarks", "measurements"} (the objects Save writes), "wound" {"exudate_score",
    /// "outline_edited", "outline_png" (base64 PNG, photo 1 px)}.
    QJsonObject sessionEdits();
    /// Gives recovered edits (sessionEdits()) to the reviews, applied when the pipeline delivers.
    void applyRecoveredEdits(const QJsonObject& edits);
    /// The 3D view's rendering of `meshes` (world mm) alone from `direction`, `up` up (report
    /// snapshots); the view never shows it, its items and camera stay as they were.
    QImage viewSnapshot(const std::vector<geometry::TriangleMesh>& meshes, const Eigen::Vector3d& direction,
                        const Eigen::Vector3d& up);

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
    std::optional<core::Session> session_;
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
    core::SessionAutosave* autosave_ = nullptr;
    const core::Session* autosaving_ = nullptr;
    RecoveryPrompt recoveryPrompt_;
    std::function<bool(QPrinter&)> printSetup_;
    QString recordsPassword_;  ///< typed in the preferences; memory only
    int autosaveSeconds_ = 30;
    bool recoverOnOpen_ = false;  ///< offerRecovery() chose to recover the session being opened
    bool editedSinceSave_ = false;  ///< an edit of the open session since it was opened or saved
    AcquisitionController* acquisition_ = nullptr;
    WoundReviewController* wound_ = nullptr;
};

}  // namespace pedis::app
