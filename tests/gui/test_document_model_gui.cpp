// Issue 20 under Xvfb, on a simulated RGB-D capture of both feet (items 1-3 and 9):
// - what is on screen is what is reported, exported and attached: after a landmark drag on the
//   3D view and a value typed in the table, the PDF report shows both values marked "(edited)",
//   the CSV export and the records attach take them; a mesh never saved is reported too;
// - the document model: the title shows "*" after an edit and not after Save; quitting (Ctrl+Q)
//   and switching workflow ask "Save changes?" (Cancel keeps everything, Save saves);
// - the autosave: a second after an edit the autosave holds it (a kill -9 then loses nothing),
//   and a new window recovers it;
// - the layouts: at first start the foot workflow shows no wound dock and the wound workflow
//   no foot-only dock, toolbar or menu entry; the window's minimum size fits 1366x768; each
//   workflow keeps its own layout.
#include <QDirIterator>
#include <QDockWidget>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMenu>
#include <QMessageBox>
#include <QPainter>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>
#include <QWindow>
#include <QtTest>
#include <cmath>
#include <memory>

#include "FootReviewController.h"
#include "FootReviewTestHelpers.h"
#include "GuiTestMain.h"
#include "MainWindow.h"
#include "MeasurementTable.h"
#include "TestWound.h"
#include "ViewTestUtil.h"
#include "VtkView.h"
#include "WoundReviewController.h"
#include "core/AtomicFile.h"
#include "core/Pipeline.h"
#include "core/SessionAutosave.h"
#include "io/MeshIO.h"
#include "measurement/FootDefinitions.h"
#include "measurement/MeasurementDefinitions.h"
#include "records/Connection.h"
#include "records/FollowUp.h"
#include "records/RecordsDb.h"
#include "records/RecordsPage.h"
#include "simulation/FootPhantom.h"
#include "simulation/wound/WoundSession.h"

using namespace pedis;
using test::at;
using test::nearestVertex;

namespace {

QString gTemplate;  // the simulated capture, made once; each test works on its own copy

/// A copy of the simulated capture in `dir` (the tests save into it).
QString copyOfCapture(const QTemporaryDir& dir) {
    const QString to = dir.filePath("visit");
    QDirIterator it(gTemplate, QDir::Files | QDir::Hidden, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString from = it.next();
        const QString target = QDir(to).filePath(QDir(gTemplate).relativeFilePath(from));
        QDir().mkpath(QFileInfo(target).path());
        QFile::copy(from, target);
    }
    return to;
}

bool measured(app::MainWindow& w) {
    return w.pipeline()->waitForFinished(240000) && w.review()->feet().contains("left") &&
           w.review()->feet().contains("right") && w.review()->waitForRemeasure();
}

double value(const app::MainWindow& w, const QString& side, const QString& key) {
    return w.review()->feet().value(side).value(key);
}

/// The title as the window system shows it ("[*]" replaced by "*" or nothing).
QString shownTitle(const QWidget& w) {
    return w.windowHandle() ? w.windowHandle()->title() : QString();
}

/// Types `text` into the left foot's ball girth cell of the measurement table.
void typeLeftBallGirth(app::MainWindow& w, const QString& text) {
    widgets::MeasurementTable* table = w.measurementTable();
    table->item(table->rowOf("ball_girth"), widgets::MeasurementTable::LeftColumn)->setText(text);
}

/// Answers the next "Save changes?" box with `button`, as the user would: a timer finds the
/// modal box. The text it asked is returned ("" while none came; gives up after 30 s).
std::shared_ptr<QString> answerSaveChanges(QMessageBox::StandardButton button) {
    auto asked = std::make_shared<QString>();
    auto* timer = new QTimer(qApp);
    auto clock = std::make_shared<QElapsedTimer>();
    clock->start();
    timer->setInterval(50);
    QObject::connect(timer, &QTimer::timeout, qApp, [timer, button, asked, clock] {
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        if (box && box->objectName() == QLatin1String("saveChangesBox") && box->button(button)) {
            *asked = box->text();
            timer->stop();
            timer->deleteLater();
            box->button(button)->click();
        } else if (clock->elapsed() > 30000) {
            timer->stop();
            timer->deleteLater();
        }
    });
    timer->start();
    return asked;
}

QString pdfText(const QString& pdf) {
    QProcess text;
    text.start("pdftotext", {pdf, "-"});
    text.waitForFinished(60000);
    // NFKC: the PDF's ligatures (U+FB00 "ff", U+FB01 "fi") as plain letters.
    return QString::fromUtf8(text.readAllStandardOutput()).normalized(QString::NormalizationForm_KC).simplified();
}

/// The CSV export's row of `side`/`key`, split at commas (the names hold none).
QStringList csvRow(const QString& csv, const QString& side, const QString& key) {
    for (const QString& line : csv.split('\n'))
        if (line.startsWith(side + ',' + key + ',')) return line.split(',');
    return {};
}


/// The window fits a 1366x768 screen: minimum size, and the status bar with Cancel inside it.
QString fits1366x768(app::MainWindow& w) {
    const QSize min = w.minimumSizeHint();
    if (min.height() > 700 || min.width() > 1366)
        return QString("the minimum size is %1 x %2 px").arg(min.width()).arg(min.height());
    auto* cancel = w.findChild<QPushButton*>("cancelPipeline");
    if (!cancel || cancel->mapTo(&w, QPoint(0, cancel->height())).y() > w.height())
        return "Cancel is outside the window";
    return {};
}

/// Opens the wound session `folder`, runs its pipeline and waits for the review's measurement.
bool woundMeasured(app::MainWindow& w, const QString& folder) {
    QSignalSpy spy(w.woundReview(), &app::WoundReviewController::measured);
    if (!w.openSession(folder) || !w.pipeline()->waitForFinished(300000)) return false;
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < 120000 && (spy.isEmpty() || w.woundReview()->isMeasuring()))
        QTest::qWait(20);
    return w.woundReview()->result() && w.woundReview()->result()->seconds > 0;
}

}  // namespace

class TestDocumentModelGui : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName("pedis-test");
        QCoreApplication::setApplicationName("pedis-test-document-model");
        QSettings().clear();
        static QTemporaryDir dir;
        QVERIFY(dir.isValid());
        gTemplate = dir.filePath("capture");
        QProcess sim;
        sim.start(PEDIS_CLI, {"simulate", "foot-rgbd", "--out", gTemplate, "--frames", "5",
                              "--set", "voxel_mm=2"});
        QVERIFY(sim.waitForFinished(240000));
        QVERIFY2(sim.exitCode() == 0, sim.readAllStandardError().constData());
    }

    void cleanupTestCase() { QSettings().clear(); }

    // (d) Items 3 and 9: the foot workflow at first start.
    void firstStartFootWorkflowFitsTheScreen() {
        QSettings().clear();
        app::MainWindow w;
        w.resize(1366, 700);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QCOMPARE(w.workflow(), QString("foot"));
        for (const char* name : {"woundPhotoDock", "woundMeasurementsDock"}) {
            auto* dock = w.findChild<QDockWidget*>(name);
            QVERIFY2(dock && !dock->isVisible() && !dock->toggleViewAction()->isVisible(), name);
        }
        QVERIFY(w.findChild<QDockWidget*>("measurementsDock")->isVisible());
        QVERIFY(w.findChild<QToolBar*>("viewItemsBar")->isVisible());
        QVERIFY(w.findChild<QAction*>("actionCapture")->isVisible());
        const QString fit = fits1366x768(w);
        QVERIFY2(fit.isEmpty(), qPrintable(fit));
        // The 3D view gets the largest area: wider than every side dock, 40 % of the window.
        for (QDockWidget* dock : w.findChildren<QDockWidget*>()) {
            const Qt::DockWidgetArea area = w.dockWidgetArea(dock);
            if (dock->isVisible() && (area == Qt::LeftDockWidgetArea || area == Qt::RightDockWidgetArea))
                QVERIFY2(w.view()->width() > dock->width(), qPrintable(dock->objectName()));
        }
        QVERIFY2(w.view()->width() >= 0.4 * w.width(),
                 qPrintable(QString("the 3D view is %1 px wide").arg(w.view()->width())));
    }

    // (d) The wound workflow: only its controls; each workflow keeps its own layout.
    void woundWorkflowShowsOnlyItsControls() {
        QSettings().clear();
        QSettings().setValue("workflow", "wound");
        app::MainWindow w;
        w.resize(1366, 700);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QCOMPARE(w.workflow(), QString("wound"));
        for (const char* name : {"measurementsDock", "segmentationDock"}) {
            auto* dock = w.findChild<QDockWidget*>(name);
            QVERIFY2(dock && !dock->isVisible() && !dock->toggleViewAction()->isVisible(), name);
        }
        QVERIFY(!w.findChild<QToolBar*>("viewItemsBar")->isVisible());
        for (const char* name : {"actionNewVisit", "actionPreviews", "actionCalibrate", "actionCapture"})
            QVERIFY2(!w.findChild<QAction*>(name)->isVisible(), name);
        QVERIFY(!w.findChild<QMenu*>("rigMenu")->menuAction()->isVisible());
        QVERIFY(w.findChild<QDockWidget*>("woundPhotoDock")->isVisible());
        QVERIFY(w.findChild<QDockWidget*>("woundMeasurementsDock")->isVisible());
        QString fit = fits1366x768(w);
        QVERIFY2(fit.isEmpty(), qPrintable(fit));

        // The log moved to the left in the wound workflow: the foot workflow has its own layout
        // (the log at the bottom), and the wound workflow's comes back.
        auto* log = w.findChild<QDockWidget*>("logDock");
        QCOMPARE(w.dockWidgetArea(log), Qt::BottomDockWidgetArea);
        w.addDockWidget(Qt::LeftDockWidgetArea, log);
        w.setWorkflow("foot");
        QCOMPARE(w.dockWidgetArea(log), Qt::BottomDockWidgetArea);
        QVERIFY(!w.findChild<QDockWidget*>("woundPhotoDock")->isVisible());
        QVERIFY(w.findChild<QDockWidget*>("measurementsDock")->isVisible());
        QVERIFY(w.findChild<QToolBar*>("viewItemsBar")->isVisible());
        QVERIFY(w.findChild<QAction*>("actionCapture")->isVisible());
        fit = fits1366x768(w);
        QVERIFY2(fit.isEmpty(), qPrintable(fit));
        w.setWorkflow("wound");
        QCOMPARE(w.dockWidgetArea(log), Qt::LeftDockWidgetArea);
        QVERIFY(!w.findChild<QDockWidget*>("measurementsDock")->isVisible());
        QSettings().clear();
    }

    // (a) Item 1: the report, the CSV export and the records attach take the review on screen.
    void reportExportsAndRecordsTakeTheEditsOnScreen() {
        QSettings().clear();
        QTemporaryDir tmp;
        const QString session = copyOfCapture(tmp);
        app::MainWindow w;
        w.resize(1500, 950);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.openSession(session));
        QVERIFY2(measured(w), "the foot pipeline did not measure both feet");
        QVERIFY(w.saveSessionTo(session));  // the saved values are the pipeline's
        const double before = value(w, "right", "instep_girth");

        // P6 of the right foot dragged 25 px towards the toes on the 3D view.
        widgets::VtkView* view = w.view();
        const std::optional<Eigen::Vector3d> p6 = view->handlePosition("right", "P6");
        QVERIFY(p6);
        test::lookDownOn(view, *p6);
        QTest::qWait(50);
        const QPoint from = *view->handleScreenPosition("right", "P6");
        test::dragWithMoves(view, from, from + QPoint(0, -25), 10, [](int) { QTest::qWait(20); });
        QTRY_COMPARE_WITH_TIMEOUT(w.undoStack()->count(), 1, 10000);
        QVERIFY(w.review()->waitForRemeasure());
        const double after = value(w, "right", "instep_girth");
        QVERIFY2(std::abs(after - before) > 0.1,
                 qPrintable(QString("instep girth %1 -> %2 mm").arg(before).arg(after)));
        // A value typed in the table.
        typeLeftBallGirth(w, "231.5");
        QCOMPARE(value(w, "left", "ball_girth"), 231.5);
        QVERIFY(w.isWindowModified());

        // The PDF report: the values on screen, marked edited (the session is not saved).
        const QByteArray savedMeasurements = readWholeFile(session + "/measurements.json");
        const QString pdf = tmp.filePath("report.pdf");
        const QString error = w.writeReport(pdf);
        QVERIFY2(error.isEmpty(), qPrintable(error));
        const QString text = pdfText(pdf);
        const auto instepDef = measurement::footMeasurementDefinition("instep_girth");
        const QString shownAfter = measurement::formatMeasurementValue(after, instepDef);
        QVERIFY2(text.contains(shownAfter + " (edited)"),
                 qPrintable(QString("no '%1 (edited)' in: %2").arg(shownAfter, text)));
        QVERIFY2(text.contains("231.5 (edited)"), qPrintable(text));
        QVERIFY2(text.contains("differs from the pipeline"), qPrintable(text));
        QCOMPARE(readWholeFile(session + "/measurements.json"), savedMeasurements);
        QVERIFY(w.isWindowModified());

        // The CSV export: the same values, with their source.
        const QString csvPath = tmp.filePath("measurements.csv");
        QVERIFY(w.exportMeasurements(csvPath));
        const QString csv = QString::fromUtf8(readWholeFile(csvPath));
        const QStringList instepRow = csvRow(csv, "right", "instep_girth");
        QVERIFY2(instepRow.size() == 7 && instepRow[4] == QString::number(after, 'f', 2) &&
                     instepRow[6] == "recomputed",
                 qPrintable(instepRow.join(',')));
        const QStringList ballRow = csvRow(csv, "left", "ball_girth");
        QVERIFY2(ballRow.size() == 7 && ballRow[4] == "231.50" && ballRow[6] == "edited",
                 qPrintable(ballRow.join(',')));

        // Records > Attach open session: the session is saved first, the records keep the values
        // on screen; the failure said before (no visit chosen) does not stay.
        app::RecordsPage* page = w.records();
        QCOMPARE(page->connectTo(records::ConnectionSettings::sqlite(tmp.filePath("records.sqlite"))),
                 QString());
        QCOMPARE(page->addPatient({"MRN-20", "Doe", "Jane", "", ""}), QString());
        QVERIFY(page->selectPatient("MRN-20"));
        QVERIFY(!page->attachOpenSession().isEmpty());  // no visit yet
        QVERIFY(page->statusText().contains("visit"));
        QCOMPARE(page->addVisit(QDate(2026, 12, 1)), QString());
        QCOMPARE(page->attachOpenSession(), QString());
        QVERIFY2(page->statusText().contains("attached") && !page->statusText().contains("visit the"),
                 qPrintable(page->statusText()));
        QVERIFY(!page->statusText().contains("pedis-cli"));
        QVERIFY(!w.isWindowModified());  // saved before the attach
        const auto patient = page->db()->findPatient("MRN-20");
        QVERIFY(patient);
        const records::Series instep = records::series(*page->db(), patient->id, "instep_girth_mm", "right");
        QCOMPARE(instep.points.size(), 1);
        QVERIFY2(std::abs(instep.points[0].value - after) < 1e-6,
                 qPrintable(QString("recorded %1 mm, on screen %2").arg(instep.points[0].value).arg(after)));
        const records::Series ball = records::series(*page->db(), patient->id, "ball_girth_mm", "left");
        QCOMPARE(ball.points.size(), 1);
        QCOMPARE(ball.points[0].value, 231.5);

        // A foot mesh opened and never saved as a session is reported from memory.
        simulation::FootPhantomParams phantom;
        phantom.voxel_mm = 3;
        io::writeMesh(simulation::makeRightFootLocal(phantom), tmp.filePath("foot.stl"));
        app::MainWindow m;
        m.resize(1400, 900);
        m.show();
        QVERIFY(QTest::qWaitForWindowExposed(&m));
        m.openMesh(tmp.filePath("foot.stl"));
        QVERIFY(m.pipeline()->waitForFinished(240000));
        QTRY_VERIFY_WITH_TIMEOUT(!m.review()->feet().isEmpty(), 10000);
        QVERIFY(m.sessions()->session() == nullptr);
        const QString meshPdf = tmp.filePath("mesh.pdf");
        const QString meshError = m.writeReport(meshPdf);
        QVERIFY2(meshError.isEmpty(), qPrintable(meshError));
        const QString meshText = pdfText(meshPdf);
        const double length = m.review()->feet().first().value("foot_length");
        const QString shownLength = measurement::formatMeasurementValue(
            length, measurement::footMeasurementDefinition("foot_length"));
        QVERIFY2(meshText.contains("Foot length") && meshText.contains(shownLength),
                 qPrintable(meshText));
    }

    // (b) Item 2: the modified flag in the title; "Save changes?" on switching workflow and
    // on quitting; Cancel keeps everything, Save saves.
    void unsavedEditsAskBeforeSwitchingAndQuitting() {
        QSettings().clear();
        QTemporaryDir tmp;
        const QString session = copyOfCapture(tmp);
        auto* w = new app::MainWindow;
        w->resize(1400, 900);
        w->show();
        QVERIFY(QTest::qWaitForWindowExposed(w));
        QVERIFY(w->openSession(session));
        QVERIFY2(measured(*w), "the foot pipeline did not measure both feet");
        QVERIFY(!w->isWindowModified());
        QVERIFY2(shownTitle(*w).contains(QFileInfo(session).fileName()) &&
                     !shownTitle(*w).endsWith('*'),
                 qPrintable(shownTitle(*w)));
        typeLeftBallGirth(*w, "231.5");
        QVERIFY(w->isWindowModified());
        QTRY_VERIFY2(shownTitle(*w).endsWith("Pedis*"), qPrintable(shownTitle(*w)));

        // Another workflow from the menu: asked; Cancel keeps the foot review and its edit.
        QAction* woundAction = nullptr;
        for (QAction* a : w->findChildren<QAction*>())
            if (a->isCheckable() && a->data().toString() == "wound") woundAction = a;
        QVERIFY(woundAction);
        auto asked = answerSaveChanges(QMessageBox::Cancel);
        woundAction->trigger();
        QVERIFY2(!asked->isEmpty(), "switching workflow did not ask");
        QCOMPARE(w->workflow(), QString("foot"));
        QVERIFY(!woundAction->isChecked());
        QCOMPARE(value(*w, "left", "ball_girth"), 231.5);

        // File > Quit (Ctrl+Q): asked; Cancel keeps the window open with its edit.
        QAction* quit = w->findChild<QAction*>("actionQuit");
        QVERIFY(quit && quit->shortcut() == QKeySequence(QKeySequence::Quit));
        asked = answerSaveChanges(QMessageBox::Cancel);
        quit->trigger();
        QVERIFY2(!asked->isEmpty(), "quitting did not ask");
        QVERIFY(w->isVisible());
        QVERIFY(w->isWindowModified());
        QCOMPARE(value(*w, "left", "ball_girth"), 231.5);

        // Saved: no "*".
        QVERIFY(w->sessions()->save());
        QVERIFY(!w->isWindowModified());
        QTRY_VERIFY2(!shownTitle(*w).endsWith('*'), qPrintable(shownTitle(*w)));

        // Another edit, quit, Save: the edit is saved and the window closes.
        typeLeftBallGirth(*w, "233.5");
        QVERIFY(w->isWindowModified());
        asked = answerSaveChanges(QMessageBox::Save);
        quit->trigger();
        QVERIFY2(!asked->isEmpty(), "quitting did not ask");
        QTRY_VERIFY(!w->isVisible());
        const QJsonObject m =
            QJsonDocument::fromJson(readWholeFile(session + "/measurements.json")).object();
        QCOMPARE(at(m, {"left", "overrides", "ball_girth"}).toDouble(), 233.5);
        QVERIFY(!QFileInfo::exists(QDir(session).filePath(core::SessionAutosave::kFileName)));
        delete w;
    }

    // (c) Item 2: with the default preferences, the autosave holds an edit a second after it
    // (what a kill -9 then leaves on disk), and a new window recovers it.
    void autosaveWithinASecondIsRecovered() {
        QSettings().clear();  // the default autosave
        QTemporaryDir tmp;
        const QString session = copyOfCapture(tmp);
        const QString autosave = QDir(session).filePath(core::SessionAutosave::kFileName);
        Eigen::Vector3d moved;
        double instep = 0;
        QByteArray atKill;
        {
            auto* w = new app::MainWindow;
            w->resize(1400, 900);
            w->show();
            QVERIFY(QTest::qWaitForWindowExposed(w));
            QVERIFY(w->openSession(session));
            QVERIFY2(measured(*w), "the foot pipeline did not measure both feet");
            QVERIFY(w->saveSessionTo(session));
            QVERIFY(!QFileInfo::exists(autosave));
            QSignalSpy autosaved(w->autosave(), &core::SessionAutosave::autosaved);
            // A value typed in the table, then P6 moved 12 mm towards the toes (its exact
            // re-measure may still be running a second later).
            const Eigen::Vector3d p6 = *w->view()->handlePosition("right", "P6");
            moved = nearestVertex(*w, "right", p6 + Eigen::Vector3d(0, 0, 12));
            QVERIFY((moved - p6).norm() > 5);
            typeLeftBallGirth(*w, "229.5");
            w->review()->moveLandmark("right", "P6", moved);
            QTest::qWait(1000);  // a kill -9 now leaves what is on disk now
            QVERIFY2(!autosaved.isEmpty(), "no autosave a second after the edit");
            QVERIFY(QFileInfo::exists(autosave));
            atKill = readWholeFile(autosave);
            const QJsonObject edits = QJsonDocument::fromJson(atKill).object().value("edits").toObject();
            QCOMPARE(at(edits, {"foot", "measurements", "left", "overrides", "ball_girth"}).toDouble(), 229.5);
            QVERIFY(at(edits, {"foot", "landmarks", "right", "edited"}).toArray().contains(QJsonValue("P6")));
            QVERIFY(w->review()->waitForRemeasure());
            instep = value(*w, "right", "instep_girth");
            delete w;  // the crash: no save, no close
        }
        writeFileAtomically(autosave, atKill);  // exactly what the kill left

        app::MainWindow w;
        QStringList asked;
        w.setRecoveryPrompt([&asked](const QString& folder, const QString&) {
            asked << folder;
            return app::MainWindow::RecoveryChoice::Recover;
        });
        w.resize(1400, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.openSession(session));
        QCOMPARE(asked.size(), 1);
        QVERIFY2(measured(w), "the recovered session was not measured");
        const measurement::FootReview left = w.review()->feet().value("left");
        const measurement::FootReview right = w.review()->feet().value("right");
        QVERIFY(left.isOverridden("ball_girth"));
        QCOMPARE(left.value("ball_girth"), 229.5);
        QVERIFY(right.isLandmarkEdited("P6"));
        QVERIFY((measurement::landmarkPosition(right.measurements.landmarks, "P6") - moved).norm() < 1e-3);
        QVERIFY2(std::abs(right.value("instep_girth") - instep) < 1e-6,
                 qPrintable(QString("instep %1, before the crash %2").arg(right.value("instep_girth")).arg(instep)));
        QVERIFY(w.isWindowModified());  // recovered, still to be saved
    }

    // Items 1 and 2 in the wound workflow: an outline edit is reported (marked edited) before
    // it is saved; Ctrl+Q asks (Cancel keeps it); Discard quits and no recovery is offered then.
    void woundOutlineEditReportedAndAskedOnQuit() {
        QSettings().clear();
        QTemporaryDir tmp;
        const QString session = tmp.filePath("wound");
        simulation::wound::writeWoundSession(session, test::smallWoundPhotos(), 31);
        const QString autosave = QDir(session).filePath(core::SessionAutosave::kFileName);
        auto* w = new app::MainWindow;
        w->resize(1400, 900);
        w->show();
        QVERIFY(QTest::qWaitForWindowExposed(w));
        QVERIFY2(woundMeasured(*w, session), "the wound pipeline did not measure the wound");
        QCOMPARE(w->workflow(), QString("wound"));
        QVERIFY(!w->isWindowModified());
        app::WoundReviewController* c = w->woundReview();
        const double area0 = c->result()->measurements.area_cm2;
        // The outline grown by a 60 x 40 px rectangle at its right edge (as the brush does).
        QSignalSpy spy(c, &app::WoundReviewController::measured);
        const QImage before = c->mask();
        QImage edited = before.copy();
        int right = 0, top = edited.height(), bottom = 0;
        for (int y = 0; y < edited.height(); ++y)
            for (int x = 0; x < edited.width(); ++x)
                if (edited.constScanLine(y)[x]) {
                    right = std::max(right, x);
                    top = std::min(top, y);
                    bottom = std::max(bottom, y);
                }
        {
            QPainter p(&edited);
            p.fillRect(QRect(right - 20, (top + bottom) / 2 - 20, 60, 40), Qt::white);
        }
        c->editMask(before, edited, "test");
        QTRY_VERIFY_WITH_TIMEOUT(!spy.isEmpty() && !c->isMeasuring(), 60000);
        QVERIFY(c->result()->measurements.area_cm2 > area0 + 0.05);
        const QImage shownMask = c->mask();
        QVERIFY(w->isWindowModified());
        QTRY_VERIFY2(shownTitle(*w).endsWith("Pedis*"), qPrintable(shownTitle(*w)));

        // The report: the edited outline's values, marked edited; nothing saved.
        const QString pdf = tmp.filePath("wound.pdf");
        const QString error = w->writeReport(pdf);
        QVERIFY2(error.isEmpty(), qPrintable(error));
        const QString text = pdfText(pdf);
        const auto areaDef = *measurement::findMeasurementDefinition("area_cm2");
        const QString shownArea =
            measurement::formatMeasurementValue(c->result()->measurements.area_cm2, areaDef);
        QVERIFY2(text.contains(shownArea + " (edited)"),
                 qPrintable(QString("no '%1 (edited)' in: %2").arg(shownArea, text)));
        QVERIFY(!QFileInfo::exists(session + "/masks/photo_1_outline_edited.png"));

        // Ctrl+Q: asked; Cancel keeps the window and the outline.
        QAction* quit = w->findChild<QAction*>("actionQuit");
        auto asked = answerSaveChanges(QMessageBox::Cancel);
        quit->trigger();
        QVERIFY2(!asked->isEmpty(), "quitting did not ask");
        QVERIFY(w->isVisible());
        QCOMPARE(c->mask(), shownMask);
        QVERIFY(c->isEdited());
        // Discard: the window closes, the autosave goes, no recovery is offered at the next open.
        QTRY_VERIFY_WITH_TIMEOUT(QFileInfo::exists(autosave), 5000);
        asked = answerSaveChanges(QMessageBox::Discard);
        quit->trigger();
        QVERIFY2(!asked->isEmpty(), "quitting did not ask");
        QTRY_VERIFY(!w->isVisible());
        QVERIFY(!QFileInfo::exists(autosave));
        delete w;
        app::MainWindow again;
        bool offered = false;
        again.setRecoveryPrompt([&offered](const QString&, const QString&) {
            offered = true;
            return app::MainWindow::RecoveryChoice::Recover;
        });
        again.resize(1400, 900);
        again.show();
        QVERIFY(QTest::qWaitForWindowExposed(&again));
        QVERIFY(again.openSession(session));
        QVERIFY(!offered);
        QVERIFY(again.pipeline()->waitForFinished(300000));
    }
};

PEDIS_VTK_GUI_TEST_MAIN(TestDocumentModelGui)
#include "test_document_model_gui.moc"
