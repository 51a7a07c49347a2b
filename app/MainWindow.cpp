#include "MainWindow.h"

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QItemSelectionModel>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPointer>
#include <QPrinter>
#include <QProgressBar>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QSignalBlocker>
#include <QStandardPaths>
#include <QStatusBar>
#include <QToolBar>
#include <QUndoCommand>
#include <QUndoStack>
#include <QVBoxLayout>
#include <algorithm>

#include "AcquisitionController.h"
#include "CameraPreviewGrid.h"
#include "ChessboardWizard.h"
#include "FootReviewController.h"
#include "ReportController.h"
#include "ImageConvert.h"
#include "MeasurementTable.h"
#include "OptionsForm.h"
#include "QualityBanner.h"
#include "SegmentationView.h"
#include "SessionController.h"
#include "StageListView.h"
#include "Translations.h"
#include "VtkView.h"
#include "WoundCaptureDialog.h"
#include "WoundImportDialog.h"
#include "WoundMeasurementsPanel.h"
#include "WoundReviewController.h"
#include "WoundReviewPanel.h"
#include "simulation/sources/SimulatedWoundCamera.h"
#include "reconstruction/colour/Fusion.h"
#include "segmentation/HsiSegmentation.h"
#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/Pipeline.h"
#include "core/PipelineModel.h"
#include "core/SessionAutosave.h"
#include "core/SessionFiles.h"
#include "core/Versions.h"
#include "geometry/Mesh.h"
#include "io/MeshIO.h"
#include "io/export/SessionRecord.h"
#include "measurement/FootReview.h"
#include "measurement/MeasureFootStage.h"
#include "reconstruction/rgbd/DepthClouds.h"
#include "reconstruction/rgbd/FeetRegistration.h"
#include "records/PreferencesDialog.h"
#include "records/RecordsPage.h"
#include "render/VtkConvert.h"
#include "report/Report.h"
#include "workflows/FootQualityChecks.h"
#include "workflows/Results.h"
#include "workflows/StageIds.h"
#include "workflows/Workflows.h"
#include "calibration/linegrid/LineGridCalibration.h"
#include "calibration/tower/TowerCalibration.h"
#include "wound/WoundData.h"
#include "wound/WoundImport.h"
#ifdef PEDIS_HAVE_QT_MULTIMEDIA
#include "devices/WebcamSource.h"
#endif

namespace pedis::app {

namespace {

/// A change of a stage's options (the form's "Apply and re-run"), undoable.
/// `content` in a frameless scroll area that it fills: the dock's minimum size no longer adds
/// the content's, so that the window fits a 1366x768 screen (issue 20, item 3).
QWidget* scrolled(QWidget* content, QWidget* parent) {
    auto* area = new QScrollArea(parent);
    area->setObjectName(content->objectName() + QStringLiteral("Scroll"));
    area->setFrameShape(QFrame::NoFrame);
    area->setWidgetResizable(true);
    area->setWidget(content);
    return area;
}

/// The docks and toolbars that only one workflow uses (issue 20, items 3 and 9), by object name.
const QStringList kFootOnly{"measurementsDock", "segmentationDock", "previewsDock", "viewItemsBar"};
const QStringList kWoundOnly{"woundPhotoDock", "woundMeasurementsDock"};
/// The Workflow menu's foot-rig entries (AcquisitionController), hidden in the wound workflow.
const QStringList kFootOnlyActions{"actionNewVisit", "actionPreviews", "actionCalibrate",
                                   "actionCapture"};

class OptionsCommand : public QUndoCommand {
  public:
    OptionsCommand(MainWindow* w, QString stage, QVariantMap before, QVariantMap after)
        : w_(w), stage_(std::move(stage)), before_(std::move(before)), after_(std::move(after)) {
        setText(MainWindow::tr("Change options of %1").arg(stage_));
    }
    void redo() override { w_->applyStageOptions(stage_, after_); }
    void undo() override { w_->applyStageOptions(stage_, before_); }

  private:
    MainWindow* w_;
    QString stage_;
    QVariantMap before_, after_;
};

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    setObjectName("MainWindow");
    setWindowTitle(tr("Pedis"));
    setWindowIcon(QIcon(":/icons/pedis.svg"));
    core::Pipeline::setWorkerNice(10);  // the event loop first (issue #6: latency < 50 ms)
    view_ = new widgets::VtkView(this);
    view_->setObjectName("view3d");
    setCentralWidget(view_);
    undo_ = new QUndoStack(this);
    buildDocks();
    buildMenus();
    presentResults();

    progress_ = new QProgressBar(this);
    progress_->setRange(0, 100);
    progress_->setMaximumWidth(220);
    cancelButton_ = new QPushButton(tr("Cancel"), this);
    cancelButton_->setObjectName("cancelPipeline");
    cancelButton_->setToolTip(tr("Stop the running stages (Esc); finished results are kept"));
    cancelButton_->setEnabled(false);
    statusLabel_ = new QLabel(this);
    // A long message is cut, not widening the window past the screen (issue 20, item 3).
    statusLabel_->setMinimumWidth(80);
    acquisition_->calibrationLabel()->setMinimumWidth(60);
    statusBar()->addWidget(statusLabel_, 1);
    statusBar()->addPermanentWidget(acquisition_->calibrationLabel());
    statusBar()->addPermanentWidget(progress_);
    statusBar()->addPermanentWidget(cancelButton_);
    connect(cancelButton_, &QPushButton::clicked, this, [this] { pipeline_->cancel(); });

    connect(sessions_, &SessionController::modifiedChanged, this, &QWidget::setWindowModified);
    connect(sessions_, &SessionController::openSessionChanged, this, [this] { updateTitle(); });
    updateTitle();

    QSettings settings;
    // At first start the window fits the screen (1366x768 included; issue 20, item 3).
    QSize size(1200, 800);
    if (const QScreen* screen = QGuiApplication::primaryScreen())
        size = size.boundedTo(screen->availableGeometry().size() * 0.95);
    resize(size);
    restoreGeometry(settings.value("window/geometry").toByteArray());
    defaultState_ = saveState();  // every dock where buildDocks put it: each workflow's first start
    setWorkflow(settings.value("workflow", "foot").toString());  // its docks (showWorkflowLayout)
    refreshRecentMenu();
    statusLabel_->setText(tr("Open a mesh or a session to begin."));
}

void MainWindow::updateTitle() {
    // "<session> - Pedis*" while there are unsaved edits (issue 20, item 2; "[*]" is Qt's
    // placeholder for isWindowModified()).
    const QString folder = sessions_->folder();
    setWindowTitle(folder.isEmpty() ? tr("Pedis") + QStringLiteral("[*]")
                                    : tr("%1 - Pedis").arg(QFileInfo(folder).fileName()) +
                                          QStringLiteral("[*]"));
    setWindowModified(sessions_->isModified());
}

bool MainWindow::maybeSave(const QString& question) { return sessions_->maybeSave(question); }

void MainWindow::showWorkflowLayout(const QString& previous) {
    QSettings settings;
    if (!previous.isEmpty()) settings.setValue("window/state/" + previous, saveState());
    const bool wound = workflow_ == QLatin1String("wound");
    const QStringList& other = wound ? kFootOnly : kWoundOnly;
    const QStringList& own = wound ? kWoundOnly : kFootOnly;
    // The records (both workflows have them) on screen stay there.
    auto* records = findChild<QDockWidget*>("recordsDock");
    const bool recordsOnScreen = records && !records->visibleRegion().isEmpty();
    const QByteArray state = settings.value("window/state/" + workflow_).toByteArray();
    if (state.isEmpty() || !restoreState(state)) {
        // The workflow's first start: the docks where buildDocks put them, its own shown, the 3D
        // view the largest area.
        restoreState(defaultState_);
        for (const QString& name : own)  // (the live previews only when asked for)
            if (auto* w = findChild<QWidget*>(name, Qt::FindDirectChildrenOnly);
                w && name != QLatin1String("previewsDock"))
                w->show();
        if (isVisible()) applyDefaultDockSizes();
        else defaultDockSizesPending_ = true;  // once the window is laid out (showEvent)
        // The workflow's table in front.
        if (auto* table = findChild<QDockWidget*>(wound ? "woundMeasurementsDock" : "measurementsDock"))
            table->raise();
    }
    if (recordsOnScreen) records->raise();
    // The other workflow's docks, toolbars and menu entries do nothing here (item 9).
    for (const QString& name : other)
        if (auto* w = findChild<QWidget*>(name, Qt::FindDirectChildrenOnly)) w->hide();
    for (QDockWidget* dock : findChildren<QDockWidget*>(Qt::FindDirectChildrenOnly))
        dock->toggleViewAction()->setVisible(!other.contains(dock->objectName()));
    for (const QString& name : kFootOnlyActions)
        if (auto* a = findChild<QAction*>(name)) a->setVisible(!wound);
    if (auto* rigs = findChild<QMenu*>("rigMenu")) rigs->menuAction()->setVisible(!wound);
    if (auto* items = findChild<QMenu*>("items3dMenu")) items->menuAction()->setVisible(!wound);
}

void MainWindow::applyDefaultDockSizes() {
    const bool wound = workflow_ == QLatin1String("wound");
    auto* stages = findChild<QDockWidget*>("stagesDock");
    auto* log = findChild<QDockWidget*>("logDock");
    auto* right = findChild<QDockWidget*>(wound ? "woundPhotoDock" : "measurementsDock");
    if (stages && right) resizeDocks({stages, right}, {240, wound ? 420 : 330}, Qt::Horizontal);
    if (log) resizeDocks({log}, {110}, Qt::Vertical);
}

void MainWindow::showEvent(QShowEvent* event) {
    QMainWindow::showEvent(event);
    if (defaultDockSizesPending_) {
        defaultDockSizesPending_ = false;
        applyDefaultDockSizes();
    }
}

MainWindow::~MainWindow() {
    model_.reset();  // the model observes the pipeline
}

void MainWindow::buildDocks() {
    stageList_ = new widgets::StageListView(this);
    auto* stageDock = new QDockWidget(tr("Stages"), this);
    stageDock->setObjectName("stagesDock");
    stageDock->setWidget(stageList_);
    addDockWidget(Qt::LeftDockWidgetArea, stageDock);

    logPanel_ = new QPlainTextEdit(this);
    logPanel_->setReadOnly(true);
    logPanel_->setMaximumBlockCount(5000);
    auto* logDock = new QDockWidget(tr("Log"), this);
    logDock->setObjectName("logDock");
    logDock->setWidget(logPanel_);
    addDockWidget(Qt::BottomDockWidgetArea, logDock);

    optionsForm_ = new widgets::OptionsForm(this);
    auto* optionsDock = new QDockWidget(tr("Stage options"), this);
    optionsDock->setObjectName("optionsDock");
    optionsDock->setWidget(optionsForm_);
    addDockWidget(Qt::LeftDockWidgetArea, optionsDock);
    connect(optionsForm_, &widgets::OptionsForm::applyRequested, this,
            &MainWindow::changeStageOptions);

    table_ = new widgets::MeasurementTable(this);
    table_->setObjectName("measurementTable");
    auto* tableDock = new QDockWidget(tr("Measurements"), this);
    tableDock->setObjectName("measurementsDock");
    // The plausibility flags (issue 19 part 6) above the table.
    auto* qualityBanner = new widgets::QualityBanner(this);
    qualityBanner->setObjectName("qualityBanner");
    auto* tablePane = new QWidget(this);
    auto* tablePaneLayout = new QVBoxLayout(tablePane);
    tablePaneLayout->setContentsMargins(0, 0, 0, 0);
    tablePaneLayout->addWidget(qualityBanner);
    tablePaneLayout->addWidget(table_, 1);
    tableDock->setWidget(tablePane);
    addDockWidget(Qt::RightDockWidgetArea, tableDock);
    records_ = new RecordsPage(this);
    auto* recordsDock = new QDockWidget(tr("Records"), this);
    recordsDock->setObjectName("recordsDock");
    recordsDock->setWidget(scrolled(records_, recordsDock));
    addDockWidget(Qt::RightDockWidgetArea, recordsDock);
    tabifyDockWidget(tableDock, recordsDock);
    segmentation_ = new widgets::SegmentationView(this);
    auto* segmentationDock = new QDockWidget(tr("Segmentation"), this);
    segmentationDock->setObjectName("segmentationDock");
    segmentationDock->setWidget(scrolled(segmentation_, segmentationDock));
    addDockWidget(Qt::RightDockWidgetArea, segmentationDock);
    tabifyDockWidget(tableDock, segmentationDock);
    tableDock->raise();
    connect(recordsDock, &QDockWidget::visibilityChanged, records_, [this](bool shown) {
        if (shown) records_->ensureConnectedInBackground();
    });
    connect(records_, &RecordsPage::openSessionRequested, this, [this](const QString& f) {
        if (maybeSave(tr("Save the changes before opening another session?"))) openSession(f);
    });
    connect(records_, &RecordsPage::message, this, &MainWindow::log);
    review_ = new FootReviewController(view_, table_, undo_, this);
    connect(review_, &FootReviewController::message, this, [this](const QString& text) {
        statusLabel_->setText(text);
        log(text);
    });
    connect(review_, &FootReviewController::status, this,
            [this](const QString& text) { statusLabel_->setText(text); });
    // The flags follow the reviewed values, as the saved measurements.json and the report do.
    connect(review_, &FootReviewController::changed, qualityBanner, [this, qualityBanner] {
        const workflows::FootReviews feet = review_->feet();
        qualityBanner->setRows(pipeline_ ? qualityBannerRows(workflows::footQuality(*pipeline_, &feet), feet.keys())
                                         : QList<widgets::QualityBanner::Row>());
    });

    // Wound review: photo 1 with the outline tools, and the wound's measurements.
    auto* woundPanel = new widgets::WoundReviewPanel(this);
    auto* woundDock = new QDockWidget(tr("Wound photo"), this);
    woundDock->setObjectName("woundPhotoDock");
    woundDock->setWidget(scrolled(woundPanel, woundDock));
    addDockWidget(Qt::RightDockWidgetArea, woundDock);
    auto* woundTable = new widgets::WoundMeasurementsPanel(this);
    auto* woundTableDock = new QDockWidget(tr("Wound measurements"), this);
    woundTableDock->setObjectName("woundMeasurementsDock");
    woundTableDock->setWidget(scrolled(woundTable, woundTableDock));
    addDockWidget(Qt::RightDockWidgetArea, woundTableDock);
    // With the foot table and the records: one tab group, so that the window's minimum height
    // holds one dock's in the right area (issue 20, item 3); the photo has its own.
    tabifyDockWidget(tableDock, woundTableDock);
    tableDock->raise();
    wound_ = new WoundReviewController(woundPanel, woundTable, view_, undo_, this);

    // The open session (it keeps the exudate score in session.json and autosaves every edit).
    SessionController::Window host;
    host.dialogParent = this;
    host.footReview = review_;
    host.woundReview = wound_;
    host.pipeline = [this] { return pipeline_.get(); };
    host.pipelineId = [this] { return pipelineId_; };
    host.rebuildPipeline = [this] { rebuildPipeline(); };
    host.showSessionKind = [this](const QString& kind) { showSessionKind(kind); };
    host.runPipeline = [this] { runPipeline(); };
    const int autosaveSeconds = [] {
        QSettings s;
        return PreferencesDialog::autosaveSeconds(s);
    }();
    sessions_ = new SessionController(std::move(host), autosaveSeconds, this);
    connect(sessions_, &SessionController::message, this, &MainWindow::log);
    connect(sessions_, &SessionController::openSessionChanged, records_, &RecordsPage::setOpenSession);
    connect(sessions_, &SessionController::opened, this,
            [this](const QString& folder) { acquisition_->refreshCalibrationStatus(folder); });
    connect(sessions_, &SessionController::recentSessionsChanged, this, &MainWindow::refreshRecentMenu);
    // The records keep the saved files' values: unsaved edits are saved before an attach
    // (issue 20, item 1), said in the log.
    records_->setSaveBeforeAttach([this] {
        const QString folder = sessions_->folder();
        const bool measured = !review_->feet().isEmpty() || wound_->result();
        if (!sessions_->isModified() && !folder.isEmpty() &&
            (!measured || core::files::holdsResults(core::files::resultsFolderOf(folder))))
            return true;
        if (!sessions_->save()) return false;
        log(tr("The session was saved before attaching it: the records keep the values on screen."));
        return true;
    });
    reports_ = new ReportController(this, view_, sessions_, records_, this);
    connect(reports_, &ReportController::message, this, [this](const QString& text) {
        statusLabel_->setText(text);
        log(text);
    });
    reports_->setReviews(review_, wound_, [this] { return pipeline_.get(); },
                         [this] { return pipelineId_; });

    connect(wound_, &WoundReviewController::message, this, [this](const QString& text) {
        statusLabel_->setText(text);
        log(text);
    });
    // Every user edit (landmarks, overrides, outline, exudate score, options) goes through the
    // undo stack: each one, undo and redo included, is autosaved. A landmark's exact re-measure
    // lands later and is autosaved again (SessionController). A cleared stack (new pipeline) is
    // no edit.
    connect(undo_, &QUndoStack::indexChanged, this, [this] {
        if (undo_->count() > 0) sessions_->noteEdit();
    });
}

void MainWindow::buildMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->setObjectName("fileMenu");
    // What would drop unsaved edits asks first (issue 20, item 2).
    file->addAction(tr("&New session"), QKeySequence::New, this, [this] {
        if (!maybeSave(tr("Save the changes before starting a new session?"))) return;
        sessions_->closeSession();
        log(tr("New session"));
    });
    // (The file chosen first: a cancelled dialog keeps the edits as they are.)
    file->addAction(tr("&Open session..."), QKeySequence::Open, this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Open session folder"));
        if (!dir.isEmpty() && maybeSave(tr("Save the changes before opening another session?")))
            openSession(dir);
    });
    file->addAction(tr("Open &mesh..."), this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open mesh"), {},
                                                          tr("Meshes (*.stl *.ply *.obj)"));
        if (!path.isEmpty() && maybeSave(tr("Save the changes before opening a mesh?")))
            openMesh(path);
    })->setObjectName("actionOpenMesh");
    file->addAction(tr("&Import wound photos..."), QKeySequence(Qt::CTRL | Qt::Key_I), this,
                    [this] { importWoundPhotos(); });
    recentMenu_ = file->addMenu(tr("Recent sessions"));
    file->addSeparator();
    file->addAction(tr("&Save session"), QKeySequence::Save, sessions_, &SessionController::save);
    file->addAction(tr("Save session &as..."), QKeySequence::SaveAs, sessions_, &SessionController::saveAs);
    file->addSeparator();
    file->addSeparator();
    file->addAction(tr("&Report as PDF..."), reports_, &ReportController::reportAsPdf);
    file->addAction(tr("&Print report..."), QKeySequence::Print, reports_, &ReportController::printReport);
    QMenu* exportMenu = file->addMenu(tr("&Export"));
    exportMenu->addAction(tr("Foot &meshes..."), QKeySequence(Qt::CTRL | Qt::Key_E), this, [this] {
        QString filter;
        const QString path = QFileDialog::getSaveFileName(
            this, tr("Export foot meshes (the file name is the folder; one file per foot)"), {},
            tr("STL (*.stl);;PLY (*.ply);;OBJ (*.obj)"), &filter,
            QFileDialog::DontConfirmOverwrite);
        if (path.isEmpty()) return;
        const QString ext = filter.startsWith("PLY")   ? "ply"
                            : filter.startsWith("OBJ") ? "obj"
                                                       : "stl";
        exportMeshes(QFileInfo(path).absolutePath(), ext);
    });
    exportMenu->addAction(tr("Measurements (CSV, JSON)..."),
                          QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E), this, [this] {
                              const QString path =
                                  QFileDialog::getSaveFileName(this, tr("Export measurements"), {},
                                                               tr("CSV (*.csv);;JSON (*.json)"));
                              if (!path.isEmpty()) exportMeasurements(path);
                          });
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close)->setObjectName("actionQuit");

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->setObjectName("editMenu");
    QAction* undoAction = undo_->createUndoAction(this, tr("&Undo"));
    undoAction->setShortcut(QKeySequence::Undo);
    QAction* redoAction = undo_->createRedoAction(this, tr("&Redo"));
    redoAction->setShortcut(QKeySequence::Redo);
    edit->addAction(undoAction);
    edit->addAction(redoAction);
    edit->addSeparator();
    edit->addAction(table_->resetAction());

    QMenu* wf = menuBar()->addMenu(tr("&Workflow"));
    workflowGroup_ = new QActionGroup(this);
    for (const auto& w : workflows::workflows()) {
        QAction* a = wf->addAction(w.title);
        a->setCheckable(true);
        a->setData(w.id);
        a->setToolTip(w.description);
        workflowGroup_->addAction(a);
        connect(a, &QAction::triggered, this, [this, id = w.id] {
            if (id == workflow_ ||
                maybeSave(tr("Save the changes before switching to another workflow?"))) {
                setWorkflow(id);
                return;
            }
            for (QAction* other : workflowGroup_->actions())  // cancelled: the menu says so
                other->setChecked(other->data().toString() == workflow_);
        });
    }
    acquisition_ = new AcquisitionController(
        this, wf, [this] { return sessions_->folder(); }, [this](const QString& folder) {
            // A new capture (kept in its folder) replaces the open session: unsaved edits first.
            if (maybeSave(tr("Save the changes before opening the new capture?"))) openSession(folder);
        });
    // The Records page has nothing to do with the rig's calibration: not shown beside it while
    // it takes the window's place (docked and shown); floated, the workspace stays beside it.
    if (auto* recordsDock = findChild<QDockWidget*>("recordsDock")) {
        // (A tabbed dock behind another stays isVisible(): visibilityChanged tells.)
        auto onScreen = std::make_shared<bool>(false);
        const auto update = [this, recordsDock, onScreen] {
            acquisition_->setRecordsShown(*onScreen && !recordsDock->isFloating());
        };
        connect(recordsDock, &QDockWidget::visibilityChanged, acquisition_,
                [onScreen, update](bool visible) {
                    *onScreen = visible;
                    update();
                });
        connect(recordsDock, &QDockWidget::topLevelChanged, acquisition_, update);
    }

    QMenu* calibrate = menuBar()->addMenu(tr("&Calibrate"));
    calibrate->setObjectName("calibrateMenu");
    calibrate
        ->addAction(tr("&Wound camera (chessboard)..."),
                    QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_K), this,
                    [this] { calibrateWoundCamera(); })
        ->setObjectName("actionCalibrateWoundCamera");

    QMenu* run = menuBar()->addMenu(tr("&Pipeline"));
    run->addAction(tr("&Run"), QKeySequence(Qt::CTRL | Qt::Key_R), this, [this] { runPipeline(); });
    run->addAction(tr("&Cancel"), QKeySequence(Qt::Key_Escape), this, [this] { pipeline_->cancel(); });

    QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
    viewMenu->addAction(tr("&Reset camera"), QKeySequence(Qt::Key_Home), this,
                        [this] { view_->resetCamera(); });
    for (QDockWidget* dock : findChildren<QDockWidget*>()) viewMenu->addAction(dock->toggleViewAction());
    // The foot review's 3D items (issue #6, part 6), in the View menu and a toolbar: each camera's
    // cloud (one colour each), the fused clouds, the meshes, and either foot.
    QMenu* items3d = viewMenu->addMenu(tr("3D &items"));
    items3d->setObjectName("items3dMenu");
    QToolBar* itemsBar = addToolBar(tr("3D items"));
    itemsBar->setObjectName("viewItemsBar");
    const struct {
        const char* key;
        QString text, tip;
        QKeySequence shortcut;
    } toggles[] = {
        {"cameras", tr("Camera clouds"), tr("Each camera's cloud, one colour per camera"),
         QKeySequence(Qt::ALT | Qt::Key_1)},
        {"fused", tr("Fused clouds"), tr("Each foot's registered (fused) cloud"),
         QKeySequence(Qt::ALT | Qt::Key_2)},
        {"meshes", tr("Meshes"), tr("Each foot's mesh with its girths and landmarks"),
         QKeySequence(Qt::ALT | Qt::Key_3)},
        {"left", tr("Left foot"), tr("Everything of the left foot"),
         QKeySequence(Qt::ALT | Qt::Key_L)},
        {"right", tr("Right foot"), tr("Everything of the right foot"),
         QKeySequence(Qt::ALT | Qt::Key_R)},
    };
    for (const auto& t : toggles) {
        auto* a = new QAction(t.text, this);
        a->setObjectName(QStringLiteral("actionShow_%1").arg(QLatin1String(t.key)));
        a->setCheckable(true);
        a->setChecked(true);
        a->setShortcut(t.shortcut);
        a->setToolTip(
            QStringLiteral("%1 (%2)").arg(t.tip, t.shortcut.toString(QKeySequence::NativeText)));
        connect(a, &QAction::toggled, this, [this] { applyViewToggles(); });
        items3d->addAction(a);
        itemsBar->addAction(a);
        viewToggles_.insert(QLatin1String(t.key), a);
    }
    connect(view_, &widgets::VtkView::itemAdded, this,
            [this](const QString& name) { applyViewToggles(name); });

    QMenu* settingsMenu = menuBar()->addMenu(tr("&Settings"));
    settingsMenu->addAction(tr("&Preferences..."), QKeySequence::Preferences, this, [this] { showPreferences(); })
        ->setObjectName("preferencesAction");
    QMenu* language = settingsMenu->addMenu(tr("&Language"));
    auto* languageGroup = new QActionGroup(this);
    const QString current = QSettings().value("language").toString();
    for (const auto& [code, name] : availableLanguages()) {
        QAction* a = language->addAction(code.isEmpty() ? tr("System default") : name);
        a->setCheckable(true);
        a->setChecked(code == current);
        languageGroup->addAction(a);
        connect(a, &QAction::triggered, this, [this, code = code] { chooseLanguage(code); });
    }

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About Pedis"), this, [this] { showAbout(); });
}

void MainWindow::setWorkflow(const QString& id) {
    const auto all = workflows::workflows();
    const bool known = std::any_of(all.begin(), all.end(), [&](const auto& w) { return w.id == id; });
    const QString previous = workflow_;
    workflow_ = known ? id : QStringLiteral("foot");
    pipelineId_ = workflow_;  // foot: the RGB-D capture pipeline; wound: the wound pipeline
    for (QAction* a : workflowGroup_->actions()) a->setChecked(a->data().toString() == workflow_);
    QSettings().setValue("workflow", workflow_);
    if (previous != workflow_) showWorkflowLayout(previous);
    sessions_->closeSession();  // no session: the workflow's pipeline with its default options
}

void MainWindow::showSessionKind(const QString& kind) {
    const QString previous = workflow_;
    workflow_ = kind == "wound" ? QStringLiteral("wound") : QStringLiteral("foot");
    if (previous != workflow_) showWorkflowLayout(previous);
    pipelineId_ = workflows::pipelineForSessionKind(kind);
    for (QAction* a : workflowGroup_->actions()) a->setChecked(a->data().toString() == workflow_);
    rebuildPipeline();
}

void MainWindow::rebuildPipeline() {
    review_->clear();
    wound_->clear();
    segmentation_->clear();
    ++segmentationRequest_;  // overlays still being converted are dropped
    undo_->clear();
    optionsForm_->setOptions({}, tr("no stage"), {}, {});
    stageList_->setModel(nullptr);
    model_.reset();
    pipeline_ = std::make_unique<core::Pipeline>();
    workflows::buildWorkflow(pipelineId_, *pipeline_);
    if (const core::Session* session = sessions_->session())
        for (const QString& id : pipeline_->stageIds()) {
            const QString err = pipeline_->setOptions(id, session->stageOptions(id));
            if (!err.isEmpty()) log(tr("Session options not applied: %1").arg(err));
        }
    model_ = std::make_unique<core::PipelineModel>(pipeline_.get());
    stageList_->setModel(model_.get());
    connect(stageList_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex& current) {
                const QStringList ids = pipeline_->stageIds();
                if (current.isValid() && current.row() < ids.size())
                    showStageOptions(ids[current.row()]);
            });
    connect(pipeline_.get(), &core::Pipeline::logMessage, this, &MainWindow::log);
    connect(pipeline_.get(), &core::Pipeline::stageStateChanged, this, &MainWindow::updateProgress);
    connect(pipeline_.get(), &core::Pipeline::stageFinished, this,
            [this](const QString& id) { onStageFinished(id); });
    connect(pipeline_.get(), &core::Pipeline::finished, this, [this](bool ok) {
        cancelButton_->setEnabled(false);
        statusLabel_->setText(ok ? tr("Pipeline finished.") : tr("Pipeline stopped: see the stage list."));
    });
    view_->clear();
    cameraItems_.clear();
    for (QAction* a : viewToggles_) {
        const QSignalBlocker quiet(a);
        a->setChecked(true);
    }
    updateProgress();
    acquisition_->setShownPipeline(pipelineId_);
}

void MainWindow::runPipeline() {
    cancelButton_->setEnabled(true);
    statusLabel_->setText(tr("Running..."));
    pipeline_->run();
}

void MainWindow::openMesh(const QString& path) {
    // A mesh file in the foot workflow is stood on the platform and measured; in the wound
    // workflow it is reviewed.
    const QString wanted = workflow_ == "foot" ? QStringLiteral("foot-mesh") : QStringLiteral("wound");
    if (pipelineId_ != wanted) {
        pipelineId_ = wanted;
        rebuildPipeline();
    }
    const QString err = pipeline_->setOptions(workflows::ids::kLoad, {{"path", path}});
    if (!err.isEmpty()) {
        QMessageBox::warning(this, tr("Open mesh"), err);
        return;
    }
    log(tr("Opening %1").arg(QDir::toNativeSeparators(path)));
    runPipeline();
}

void MainWindow::presentResults() {
    namespace ids = workflows::ids;
    // Beside the 3D view: measured feet, silhouettes, IR masks, calibrations, the wound review.
    results_.on<measurement::FootMeasurementData>(
        [this](const QString& id, const auto&) { onFootMeasured(id); });
    results_.on<segmentation::SilhouetteSet>([this](const QString&, const auto& sil) {
        // Converted and reduced to the tiles' size on a worker: five full photos converted and
        // smoothly scaled here took 25-40 ms of the GUI thread (issue #6 latency).
        QPointer<MainWindow> self(this);
        const QString legend =
            tr("HSI silhouettes on the blue background (line-grid document §2.3): the foot as "
               "seen, background darkened, outline in yellow.");
        const quint64 request = ++segmentationRequest_;
        core::Pipeline::defaultPool()->start([self, sil, legend, request] {
            QList<QPair<QString, QImage>> views;
            for (const auto& v : sil->views)
                views.append(
                    {v.camera, widgets::toQImage(v.overlay).scaled(960, 960, Qt::KeepAspectRatio,
                                                                   Qt::SmoothTransformation)});
            QMetaObject::invokeMethod(
                qApp,
                [self, views, legend, request] {
                    if (self && request == self->segmentationRequest_)
                        self->segmentation_->setViews(views, legend);
                },
                Qt::QueuedConnection);
        });
    });
    // The IR masks need the reflection filter's masks and the clouds' band-pass.
    results_.on<reconstruction::ReflectionFilteredCapture>([this](const QString&, const auto&) { showIrMasks(); });
    results_.on<geometry::CameraClouds>([this](const QString&, const auto&) { showIrMasks(); });
    const auto calibrated = [this](const QString& id, const core::DataPtr&) {
        acquisition_->setPipelineCalibration(pipeline_->result(id));
    };
    results_.on<calibration::TowerCalibration>(calibrated);
    results_.on<calibration::ColourCalibration>(calibrated);
    results_.on<wound::CameraCalibration>(calibrated);
    results_.on<wound::WoundMeasurements>(
        [this](const QString& id, const auto&) { wound_->onStageFinished(*pipeline_, id); });

    // In the 3D view (the pipeline's display stages).
    view3d_.on<geometry::MeshData>([this](const QString& id, const auto& mesh) {
        const bool foot = std::any_of(ids::feet().begin(), ids::feet().end(),
                                      [&](const QString& side) { return id == ids::footMesh(side); });
        if (foot) {  // a foot mesh takes the clouds' place (the toggles show them again)
            viewToggles_.value("cameras")->setChecked(false);
            viewToggles_.value("fused")->setChecked(false);
        }
        // Converted for display on the view's scene thread, not on the GUI thread (issue #6).
        view_->showMesh(foot ? id : QStringLiteral("mesh"),
                        std::shared_ptr<const geometry::TriangleMesh>(mesh, &mesh->mesh));
    });
    view3d_.on<reconstruction::FeetClouds>([this](const QString&, const auto& feet) {
        // The registered clouds of both feet (RGB-D document §4.3), before hole filling.
        const QColor fused(235, 235, 240);
        view_->showCloud(ids::footFused("left"),
                         std::shared_ptr<const geometry::PointCloud>(feet, &feet->left), fused);
        view_->showCloud(ids::footFused("right"),
                         std::shared_ptr<const geometry::PointCloud>(feet, &feet->right), fused);
    });
    view3d_.on<reconstruction::FusionData>([this](const QString& id, const auto& fusion) {
        view_->showCloud(id, std::shared_ptr<const geometry::PointCloud>(fusion, &fusion->cloud),
                         QColor(235, 235, 240));
    });
    view3d_.on<geometry::CameraClouds>([this](const QString&, const auto& clouds) {
        for (std::size_t i = 0; i < clouds->clouds.size(); ++i) {
            cameraItems_.insert(clouds->cameras[i]);
            const double* c = render::categoryColor(int(i));
            view_->showCloud(
                clouds->cameras[i],
                std::shared_ptr<const geometry::PointCloud>(clouds, &clouds->clouds[i]),
                QColor::fromRgbF(c[0], c[1], c[2]));
        }
    });
}

void MainWindow::onStageFinished(const QString& id) {
    const core::DataPtr result = pipeline_->result(id);
    results_.present(id, result);
    if (workflows::displayStages(pipelineId_).contains(id) && view3d_.present(id, result))
        view_->resetCamera();
}

void MainWindow::applyViewToggles(const QString& name) {
    if (workflow_ != QLatin1String("foot") || viewToggles_.isEmpty()) return;
    const auto on = [&](const char* key) {
        return viewToggles_.value(QLatin1String(key))->isChecked();
    };
    bool visible = true;
    if (cameraItems_.contains(name))
        visible = on("cameras");
    else if (name.endsWith(QLatin1String("_fused")))
        visible = on("fused");
    else if (name.endsWith(QLatin1String("_mesh")) || name == QLatin1String("mesh") ||
             name.contains(QLatin1String("_girth_")) || name.contains(QLatin1String("_plane_")))
        visible = on("meshes");  // a foot's girth curves and planes go with its mesh
    if (name.startsWith(QLatin1String("left"))) visible = visible && on("left");
    if (name.startsWith(QLatin1String("right"))) visible = visible && on("right");
    view_->setItemVisible(name, visible);
}

void MainWindow::applyViewToggles() {
    if (workflow_ != QLatin1String("foot") || viewToggles_.isEmpty()) return;
    for (const QString& item : view_->items()) applyViewToggles(item);
    // The landmark handles go with their foot's mesh.
    const bool meshes = viewToggles_.value("meshes")->isChecked();
    for (const QString& side : {QStringLiteral("left"), QStringLiteral("right")})
        view_->setHandlesVisible(side, meshes && viewToggles_.value(side)->isChecked());
}

void MainWindow::showIrMasks() {
    const auto masks = workflows::irMaskOverlays(*pipeline_);
    if (masks.empty()) return;
    QList<QPair<QString, QImage>> views;
    QStringList notes;
    for (const auto& m : masks) {
        views.append({m.camera, widgets::toQImage(m.overlay)});
        notes << tr("%1 % removed, %2 % outside the band-pass")
                     .arg(100 * m.removedFraction, 0, 'f', 2)
                     .arg(100 * m.bandRejectedFraction, 0, 'f', 2);
    }
    const auto swatch = [](const std::uint8_t* c) {
        return QStringLiteral("<span style=\"color:%1\">&#9632;</span>")
            .arg(QColor(c[0], c[1], c[2]).name());
    };
    segmentation_->setViews(
        views,
        tr("IR masks (RGB-D document §4.2: Otsu threshold of the IR image, opening; the mask "
           "selects the depth pixels). %1 removed by the mask (reflections), %2 kept but outside "
           "the band-pass; grey: the IR image.")
            .arg(swatch(reconstruction::kIrRemovedRgb), swatch(reconstruction::kIrBandRejectedRgb)),
        notes);
}

void MainWindow::updateProgress() {
    double sum = 0;
    const QStringList ids = pipeline_->stageIds();
    for (const QString& id : ids) sum += pipeline_->state(id).progress;
    progress_->setValue(ids.isEmpty() ? 0 : int(std::lround(100.0 * sum / ids.size())));
    cancelButton_->setEnabled(pipeline_->isRunning());
}

bool MainWindow::openSession(const QString& folder) { return sessions_->open(folder); }

bool MainWindow::saveSessionTo(const QString& folder) { return sessions_->saveTo(folder); }

bool MainWindow::offerRecovery() { return sessions_->offerRecovery(); }

QString MainWindow::writeReport(const QString& pdfPath, bool anonymise) {
    return reports_->writeReport(pdfPath, anonymise);
}

QString MainWindow::printReportTo(QPrinter& printer) { return reports_->printReportTo(printer); }

void MainWindow::setPrintSetup(std::function<bool(QPrinter&)> setup) {
    reports_->setPrintSetup(std::move(setup));
}

void MainWindow::onFootMeasured(const QString& id) {
    auto m =
        std::dynamic_pointer_cast<const measurement::FootMeasurementData>(pipeline_->result(id));
    if (!m) return;
    // The measured mesh: "<side>_mesh" in the capture pipelines, "place" for a mesh file.
    const QString meshStage = workflows::ids::meshOfMeasure(id);
    auto mesh = std::dynamic_pointer_cast<const geometry::MeshData>(pipeline_->result(meshStage));
    if (!mesh) return;
    if (!view_->items().contains(meshStage == "place" ? QStringLiteral("mesh") : meshStage))
        onStageFinished(meshStage);  // the mesh is drawn before its handles
    measurement::MeasureFootOptions all;
    core::applyVariantMap(all, pipeline_->stage(id).options());
    const QString side = measurement::footSideName(m->measurements.landmarks.side);
    review_->setFoot(side, mesh, meshStage == "place" ? QStringLiteral("mesh") : meshStage,
                     m->measurements, all);
}

void MainWindow::showStageOptions(const QString& stageId) {
    const core::Stage& st = pipeline_->stage(stageId);
    optionsForm_->setOptions(stageId, st.title(), st.optionSchema(), st.options());
}

void MainWindow::changeStageOptions(const QString& stageId, const QVariantMap& values) {
    const QVariantMap all = pipeline_->stage(stageId).options();
    QVariantMap before;
    for (auto it = values.begin(); it != values.end(); ++it)
        before.insert(it.key(), all.value(it.key()));
    // Checked first so that a refused value leaves no undo entry.
    QString error;
    for (const auto& spec : pipeline_->stage(stageId).optionSchema())
        if (values.contains(spec.key)) {
            core::coerceOption(spec, values.value(spec.key), &error);
            if (!error.isEmpty()) break;
        }
    if (!error.isEmpty()) {
        QMessageBox::warning(this, tr("Stage options"), error);
        return;
    }
    undo_->push(new OptionsCommand(this, stageId, before, values));
}

void MainWindow::applyStageOptions(const QString& stageId, const QVariantMap& values) {
    const QString err = pipeline_->setOptions(stageId, values);
    if (!err.isEmpty()) {
        QMessageBox::warning(this, tr("Stage options"), err);
        return;
    }
    if (optionsForm_->stageId() == stageId) showStageOptions(stageId);
    sessions_->noteEdit();
    log(tr("Options of %1 changed; re-running from there.").arg(stageId));
    runPipeline();
}

bool MainWindow::exportMeshes(const QString& folder, const QString& format, bool ask) {
    const QString ext = format.toLower();
    if (!io::meshExtensions().contains(ext)) {
        QMessageBox::warning(this, tr("Export meshes"),
                             tr("'%1' is not a mesh format; choose stl, ply or obj.").arg(format));
        return false;
    }
    QStringList files;
    for (const QString& side : review_->feet().keys())
        if (review_->mesh(side)) files << QDir(folder).filePath(side + "." + ext);
    if (files.isEmpty()) {
        QMessageBox::information(this, tr("Export meshes"),
                                 tr("No foot has been measured yet: run the pipeline first."));
        return false;
    }
    QStringList existing;
    for (const QString& f : files)
        if (QFileInfo::exists(f)) existing << QDir::toNativeSeparators(f);
    if (!existing.isEmpty()) {
        if (!ask) return false;
        if (QMessageBox::question(
                this, tr("Replace files?"),
                tr("These files exist:\n%1\n\nReplace them?").arg(existing.join('\n')),
                QMessageBox::Yes | QMessageBox::Cancel, QMessageBox::Cancel) != QMessageBox::Yes)
            return false;
    }
    try {
        if (!QDir().mkpath(folder))
            throw Error(tr("cannot create the folder %1; check the path and your rights")
                            .arg(QDir::toNativeSeparators(folder)));
        for (const QString& side : review_->feet().keys())
            io::writeMesh(review_->mesh(side)->mesh, QDir(folder).filePath(side + "." + ext));
    } catch (const Error& e) {
        QMessageBox::warning(this, tr("Export meshes"), e.message());
        return false;
    }
    log(tr("Exported %1").arg(files.join(", ")));
    return true;
}

bool MainWindow::exportMeasurements(const QString& path) {
    review_->waitForRemeasure();  // the values of the last landmark edit
    if (review_->feet().isEmpty()) {
        QMessageBox::information(this, tr("Export measurements"),
                                 tr("No foot has been measured yet: run the pipeline first."));
        return false;
    }
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix != "csv" && suffix != "json") {
        QMessageBox::warning(this, tr("Export measurements"),
                             tr("Choose a file ending in .csv or .json."));
        return false;
    }
    try {
        const workflows::FootReviews feet = review_->feet();
        // JSON: the session's measurements.json as Save writes it.
        writeFileAtomically(path, suffix == "csv"
                                      ? measurement::measurementsCsv(feet)
                                      : QJsonDocument(workflows::footMeasurementsJson(*pipeline_, &feet))
                                            .toJson(QJsonDocument::Indented));
    } catch (const Error& e) {
        QMessageBox::warning(this, tr("Export measurements"), e.message());
        return false;
    }
    const QString exported = tr("Exported %1").arg(QDir::toNativeSeparators(path));
    // The values on screen (issue 20, item 1), said when the saved session differs.
    statusLabel_->setText(sessions_->isModified()
                              ? exported + QStringLiteral(" ") +
                                    tr("(the values on screen, with their unsaved changes)")
                              : exported);
    log(statusLabel_->text());
    return true;
}

std::unique_ptr<acquisition::FrameSource> MainWindow::woundCamera(bool chessboard) {
#ifdef PEDIS_HAVE_QT_MULTIMEDIA
    if (WebcamSource::available() > 0) return std::make_unique<WebcamSource>();
#endif
    // No camera connected: the simulated one, which "moves" to its next viewpoint after each
    // photo as the clinician would.
    auto sim = std::make_unique<simulation::SimulatedWoundCamera>(
        chessboard ? simulation::SimulatedWoundCamera::Scene::Chessboard
                   : simulation::SimulatedWoundCamera::Scene::Wound,
        1);
    return sim;
}

namespace {
/// The simulated camera among `dialog`'s children moves to pose `next()` when `signal` fires.
template <class D, class S>
void moveSimulatedCamera(D* dialog, S signal, std::function<int()> next) {
    if (!dialog) return;
    if (auto* sim = dialog->template findChild<simulation::SimulatedWoundCamera*>())
        QObject::connect(dialog, signal, sim,
                         [sim, next] { sim->setPose(next() % sim->poseCount()); });
}
}  // namespace

void MainWindow::calibrateWoundCamera() {
    const QString base = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    const QString folder = QDir(base).filePath(
        "calibration/chessboard-" + QDateTime::currentDateTimeUtc().toString("yyyyMMdd-HHmmss"));
    std::unique_ptr<acquisition::FrameSource> camera = woundCamera(true);
    auto* wizard = new widgets::ChessboardWizard(camera.get(), folder,
                                                 QDir(folder).filePath("camera.json"), this);
    camera.release()->setParent(wizard);
    wizard->setAttribute(Qt::WA_DeleteOnClose);
    moveSimulatedCamera(wizard, &widgets::ChessboardWizard::photosChanged,
                        [wizard] { return wizard->photoCount(); });
    connect(wizard, &widgets::ChessboardWizard::saved, this, [this](const QString& path) {
        QSettings().setValue("woundCameraFile", path);
        acquisition_->refreshCalibrationStatus(sessions_->folder());
        log(tr("Wound camera calibrated: %1 (File > Import wound photos uses it)")
                .arg(QDir::toNativeSeparators(path)));
    });
    wizard->open();
}

void MainWindow::importWoundPhotos() {
    widgets::WoundImportDialog dialog(this);
    dialog.setCameraFactory([this](bool chessboard) { return woundCamera(chessboard); });
    const QString lastCamera = QSettings().value("woundCameraFile").toString();
    if (!lastCamera.isEmpty() && QFileInfo::exists(lastCamera)) dialog.setCameraFile(lastCamera);
    // The blurred-photo threshold the pipeline applies: the open wound pipeline's value (carried
    // into the new session below), else the stage's default.
    const QVariant minSharpness =
        pipelineId_ == QLatin1String("wound")
            ? pipeline_->stage(workflows::ids::kTwoView).options().value("min_sharpness")
            : QVariant();
    if (minSharpness.isValid()) dialog.setMinSharpness(minSharpness.toDouble());
    connect(dialog.captureButton(), &QPushButton::clicked, &dialog, [&dialog] {
        // openCapture() ran first (connected earlier): its dialog is the newest child.
        const auto all = dialog.findChildren<widgets::WoundCaptureDialog*>();
        if (!all.isEmpty())
            moveSimulatedCamera(all.last(), &widgets::WoundCaptureDialog::photoTaken,
                                [d = all.last()] { return int(d->photos().size()); });
    });
    connect(dialog.makeCalibrationButton(), &QPushButton::clicked, &dialog, [this, &dialog] {
        const auto all = dialog.findChildren<widgets::ChessboardWizard*>();
        if (all.isEmpty()) return;
        auto* w = all.last();
        moveSimulatedCamera(w, &widgets::ChessboardWizard::photosChanged,
                            [w] { return w->photoCount(); });
        connect(w, &widgets::ChessboardWizard::saved, this,
                [](const QString& path) { QSettings().setValue("woundCameraFile", path); });
    });
    if (dialog.exec() != QDialog::Accepted) return;
    wound::WoundImportOptions o;
    o.photos = dialog.photos();
    o.cameraFile = dialog.cameraFile();
    o.chessboardFolder = dialog.chessboardFolder();
    o.cols = dialog.cols();
    o.rows = dialog.rows();
    o.square_mm = dialog.squareMm();
    o.markerSide_mm = dialog.markerSideMm();
    if (minSharpness.isValid()) o.twoViewOptions = {{"min_sharpness", minSharpness}};
    QString folder;
    try {
        QApplication::setOverrideCursor(Qt::WaitCursor);
        folder = wound::createWoundSession(dialog.sessionFolder(), o);
        QApplication::restoreOverrideCursor();
    } catch (const Error& e) {
        QApplication::restoreOverrideCursor();
        QMessageBox::warning(this, tr("Import wound photos"), e.message());
        return;
    }
    log(tr("Wound session created in %1").arg(QDir::toNativeSeparators(folder)));
    if (maybeSave(tr("Save the changes before opening the new wound session?"))) openSession(folder);
}

QStringList MainWindow::recentSessions() const { return sessions_->recentSessions(); }

void MainWindow::refreshRecentMenu() {
    recentMenu_->clear();
    const QStringList list = recentSessions();
    for (const QString& folder : list)
        recentMenu_->addAction(QDir::toNativeSeparators(folder), this, [this, folder] {
            if (maybeSave(tr("Save the changes before opening another session?")))
                openSession(folder);
        });
    recentMenu_->setEnabled(!list.isEmpty());
}

void MainWindow::log(const QString& text) {
    logPanel_->appendPlainText(
        QStringLiteral("%1  %2").arg(QDateTime::currentDateTime().toString("HH:mm:ss"), text));
}

void MainWindow::showAbout() {
    const LibraryVersions v = libraryVersions();
    QMessageBox::about(
        this, tr("About Pedis"),
        tr("<h3>Pedis %1</h3><p>Foot scanning and skin-ulcer review workstation.</p>"
           "<p>Built with Qt %2, VTK %3, PCL %4, OpenCV %5 and Eigen %6.</p>"
           "<p>The default wound segmentation is learned from the Foot Ulcer Segmentation "
           "Challenge data (Wang et al., FUSeg, MICCAI 2021), licensed CC BY-NC 4.0: "
           "non-commercial use.</p>")
            .arg(v.pedis, v.qt, v.vtk, v.pcl, v.opencv, v.eigen));
}

void MainWindow::chooseLanguage(const QString& code) {
    QSettings().setValue("language", code);
    QMessageBox::information(this, tr("Language"),
                             tr("The language will change the next time Pedis starts."));
}

void MainWindow::closeEvent(QCloseEvent* event) {
    // Unsaved edits (a run going on or not): Save, Discard or Cancel (issue 20, item 2).
    if (!maybeSave(pipeline_->isRunning()
                       ? tr("A pipeline is running. Save the changes before quitting? The run is "
                            "stopped.")
                       : tr("Save the changes before quitting?"))) {
        event->ignore();
        return;
    }
    QSettings settings;
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state/" + workflow_, saveState());  // per workflow
    pipeline_->cancel();
    event->accept();
}

}  // namespace pedis::app
