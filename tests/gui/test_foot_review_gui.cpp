// The orthotist's review under Xvfb, end to end on a simulated RGB-D capture of both feet: the
// pipeline runs in the main window, the landmarks appear as handles, P6 is dragged with QTest
// mouse events on the 3D view (the instep girth follows while dragging), undo/redo, an override
// and its reset in the measurement table, a stage option changed in the generated form and
// undone, export of meshes and measurements, save and re-open of the session.
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QMenuBar>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>
#include <cmath>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "FootReviewController.h"
#include "GuiTestMain.h"
#include "MainWindow.h"
#include "MeasurementTable.h"
#include "OptionsForm.h"
#include "StageListView.h"
#include "ViewTestUtil.h"
#include "VtkView.h"
#include "core/AtomicFile.h"
#include "core/Pipeline.h"
#include "io/MeshIO.h"

using namespace pedis;
using test::dragWithMoves;
using test::lookDownOn;

namespace {

QString gSession;  // simulated capture, made once

double instep(const app::MainWindow& w, const QString& side = "right") {
    return w.review()->feet().value(side).value("instep_girth");
}

bool runAndWait(app::MainWindow& w) {
    return w.pipeline()->waitForFinished(240000) && w.review()->feet().contains("left") &&
           w.review()->feet().contains("right");
}

}  // namespace

class TestFootReviewGui : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("pedis-test");
        QCoreApplication::setApplicationName("pedis-test-review");
        static QTemporaryDir dir;
        QVERIFY(dir.isValid());
        gSession = dir.filePath("visit");
        QProcess sim;
        sim.start(PEDIS_CLI, {"simulate", "foot-rgbd", "--out", gSession, "--frames", "5", "--set",
                              "voxel_mm=2"});
        QVERIFY(sim.waitForFinished(240000));
        QVERIFY2(sim.exitCode() == 0, sim.readAllStandardError().constData());
    }

    void cancelStopsThePipeline() {
        // Cancel in the status bar (and Esc, Pipeline > Cancel) stops the running stages; the
        // stage list says so, the finished results stay, the window is usable and runs again.
        app::MainWindow w;
        w.resize(1200, 800);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto* cancel = w.findChild<QPushButton*>("cancelPipeline");
        QVERIFY(cancel && !cancel->isEnabled());
        QVERIFY(w.openSession(gSession));
        QTRY_VERIFY_WITH_TIMEOUT(w.pipeline()->result("clouds") != nullptr, 120000);
        QVERIFY(w.pipeline()->isRunning() && cancel->isEnabled());
        QTest::mouseClick(cancel, Qt::LeftButton);
        QVERIFY(w.pipeline()->waitForFinished(60000));
        QTRY_VERIFY(!cancel->isEnabled());
        QVERIFY(w.pipeline()->result("clouds") != nullptr);  // kept
        int cancelled = 0;
        for (const QString& id : w.pipeline()->stageIds())
            cancelled += w.pipeline()->state(id).status == core::StageStatus::Cancelled;
        QVERIFY2(cancelled > 0, "no stage is marked cancelled");
        QVERIFY(!w.review()->feet().contains("left") || !w.review()->feet().contains("right"));
        bool said = false;
        for (const QLabel* l : w.statusBar()->findChildren<QLabel*>())
            said = said || l->text().contains("Pipeline stopped");
        QVERIFY2(said, "the status bar does not say that the pipeline stopped");
        // Run again: both feet measured.
        w.pipeline()->run();
        QVERIFY(runAndWait(w));
    }

    void guiAndCliWriteTheSameResults() {
        // One owner of measurements.json (workflows/Results): the GUI's Save and `pedis-cli run
        // --out` write the same bytes for the same session, timings aside.
        app::MainWindow w;
        w.resize(1200, 800);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.openSession(gSession));
        QVERIFY2(runAndWait(w), "the foot pipeline did not measure both feet");
        QVERIFY(w.saveSessionTo(gSession));
        QTemporaryDir out;
        QProcess cli;
        cli.start(PEDIS_CLI, {"run", gSession, "--out", out.filePath("cli")});
        QVERIFY(cli.waitForFinished(240000));
        QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
        QJsonObject guiJson = QJsonDocument::fromJson(readWholeFile(gSession + "/measurements.json")).object();
        QJsonObject cliJson =
            QJsonDocument::fromJson(readWholeFile(out.filePath("cli/measurements.json"))).object();
        for (QJsonObject* o : {&guiJson, &cliJson}) {
            QVERIFY(o->contains("timings_ms") && o->contains("timeline_ms"));
            o->remove("timings_ms");
            o->remove("timeline_ms");
        }
        const QByteArray gui = QJsonDocument(guiJson).toJson(QJsonDocument::Indented);
        const QByteArray cmd = QJsonDocument(cliJson).toJson(QJsonDocument::Indented);
        QVERIFY(QJsonDocument::fromJson(gui).object().value("left").isObject());
        QVERIFY(QJsonDocument::fromJson(gui).object().value("ir_masks").isArray());
        QCOMPARE(gui, cmd);
        for (const char* f : {"left.ply", "left.stl", "right.ply", "right.stl"})
            QCOMPARE(readWholeFile(gSession + "/" + f), readWholeFile(out.filePath("cli/") + f));
    }

    void reviewEndToEnd() {
        QElapsedTimer clock;
        clock.start();
        QTemporaryDir out;
        app::MainWindow w;
        w.resize(1500, 950);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.openSession(gSession));
        QVERIFY2(runAndWait(w), "the foot pipeline did not measure both feet");
        qInfo("pipeline: %.1f s", clock.elapsed() / 1000.0);
        widgets::VtkView* view = w.view();
        QVERIFY(view->handleGroups().contains("left") && view->handleGroups().contains("right"));
        for (const char* item :
             {"right_girth_ball_girth", "right_plane_instep_girth", "left_girth_short_heel_girth"})
            QVERIFY2(view->items().contains(item), item);
        // The 3D items (part 6): each camera's cloud and both fused clouds are kept, hidden once
        // the meshes are in; the toggles show and hide them, and either foot with its girths
        // and landmarks.
        QStringList cameras;
        for (const QString& item : view->items())
            if (item.startsWith("camera_")) cameras << item;
        QCOMPARE(cameras.size(), 4);
        for (const QString& item : cameras + QStringList{"left_fused", "right_fused"}) {
            QVERIFY2(view->items().contains(item), qPrintable(item));
            QVERIFY2(!view->isItemVisible(item), qPrintable(item));
        }
        QVERIFY(view->isItemVisible("left_mesh") && view->isItemVisible("right_mesh"));
        const auto toggle = [&](const char* key) {
            QAction* a = w.findChild<QAction*>(QStringLiteral("actionShow_%1").arg(key));
            if (a) a->trigger();
            return a != nullptr;
        };
        QVERIFY(toggle("cameras"));
        for (const QString& item : cameras) QVERIFY(view->isItemVisible(item));
        QVERIFY(!view->isItemVisible("right_fused"));
        QVERIFY(toggle("right"));
        for (const char* item :
             {"right_mesh", "right_girth_ball_girth", "right_plane_instep_girth"})
            QVERIFY2(!view->isItemVisible(item), item);
        QVERIFY(!view->areHandlesVisible("right") && view->areHandlesVisible("left"));
        QVERIFY(view->isItemVisible("left_mesh") &&
                view->isItemVisible("left_girth_short_heel_girth"));
        for (const QString& item : cameras) QVERIFY(view->isItemVisible(item));  // no side
        QVERIFY(toggle("meshes"));
        QVERIFY(!view->isItemVisible("left_mesh") && !view->areHandlesVisible("left"));
        QVERIFY(toggle("meshes") && toggle("right") && toggle("cameras"));
        QVERIFY(view->isItemVisible("right_mesh") && view->areHandlesVisible("right"));
        QVERIFY(view->isItemVisible("right_girth_ball_girth") && !view->isItemVisible(cameras[0]));

        widgets::MeasurementTable* table = w.measurementTable();
        QCOMPARE(table->cellSource("right", "instep_girth"), QString("automatic"));
        QVERIFY(table->item(table->rowOf("ball_girth"), 0)->toolTip().contains("metatarsale"));

        // Drag P6 of the right foot 25 px up the screen (towards the toes) on the 3D view.
        const double before = instep(w);
        const Eigen::Vector3d p6 = *view->handlePosition("right", "P6");
        lookDownOn(view, p6);
        QTest::qWait(50);
        const QPoint from = *view->handleScreenPosition("right", "P6");
        const QString shownBefore = table->cellText("right", "instep_girth");
        QStringList shownWhileDragging;
        test::dragWithMoves(view, from, from + QPoint(0, -25), 10, [&](int) {
            QTest::qWait(20);  // a hand's pace: the move's pick lands (scene thread)
            shownWhileDragging << table->cellText("right", "instep_girth");
        });
        QVERIFY2(shownWhileDragging.last() != shownBefore,
                 qPrintable("the table did not follow the drag: " + shownWhileDragging.join(" ")));
        QVERIFY(w.review()->lastDragRemeasureMs() >= 0);
        qInfo("recomputation while dragging: %.1f ms", w.review()->lastDragRemeasureMs());
        QTRY_COMPARE(w.undoStack()->count(), 1);  // released after the drag's last pick
        QVERIFY(w.review()->waitForRemeasure());  // the exact re-measure runs on a worker
        const Eigen::Vector3d moved = *view->handlePosition("right", "P6");
        QVERIFY2((moved - p6).norm() > 3 && moved.z() > p6.z(),
                 qPrintable(QString("P6 moved by %1 mm").arg((moved - p6).norm())));
        const double after = instep(w);
        QVERIFY2(std::abs(after - before) > 0.1,
                 qPrintable(QString("instep girth %1 -> %2 mm").arg(before).arg(after)));
        QCOMPARE(table->cellSource("right", "instep_girth"), QString("recomputed"));
        QCOMPARE(w.review()->feet()["left"].value("instep_girth"),
                 w.review()->feet()["left"].automatic.instepGirth.convex_mm);  // other foot

        // Undo (Edit menu, Ctrl+Z) restores the value; redo moves it again.
        QAction* undoAction = nullptr;
        for (QAction* a : w.menuBar()->findChild<QMenu*>("editMenu")->actions())
            if (a->shortcut() == QKeySequence(QKeySequence::Undo)) undoAction = a;
        QVERIFY(undoAction && undoAction->isEnabled());
        undoAction->trigger();
        QVERIFY(w.review()->waitForRemeasure());
        QCOMPARE(instep(w), before);
        QVERIFY((*view->handlePosition("right", "P6") - p6).norm() < 1e-9);
        QCOMPARE(table->cellSource("right", "instep_girth"), QString("automatic"));
        w.undoStack()->redo();
        QVERIFY(w.review()->waitForRemeasure());
        QCOMPARE(instep(w), after);

        // Override by typing in the table, reset to automatic, undo the reset.
        const int ballRow = table->rowOf("ball_girth");
        table->item(ballRow, widgets::MeasurementTable::LeftColumn)->setText("231.5");
        QCOMPARE(w.review()->feet()["left"].value("ball_girth"), 231.5);
        QCOMPARE(table->cellSource("left", "ball_girth"), QString("edited"));
        QVERIFY(table->item(ballRow, widgets::MeasurementTable::LeftColumn)->font().bold());
        table->setCurrentCell(ballRow, widgets::MeasurementTable::LeftColumn);
        table->resetAction()->trigger();
        QCOMPARE(table->cellSource("left", "ball_girth"), QString("automatic"));
        QCOMPARE(w.review()->feet()["left"].value("ball_girth"),
                 w.review()->feet()["left"].automatic.ballGirth.convex_mm);
        w.undoStack()->undo();
        QCOMPARE(w.review()->feet()["left"].value("ball_girth"), 231.5);
        table->item(ballRow, widgets::MeasurementTable::LeftColumn)->setText("abc");  // refused
        QCOMPARE(w.review()->feet()["left"].value("ball_girth"), 231.5);

        // A stage option from the generated form, re-run from there, undone.
        const int row = int(w.pipeline()->stageIds().indexOf("right_measure"));
        w.stageList()->setCurrentIndex(w.stageList()->model()->index(row, 0));
        widgets::OptionsForm* form = w.optionsForm();
        QCOMPARE(form->stageId(), QString("right_measure"));
        auto* step = qobject_cast<QDoubleSpinBox*>(form->editor("instep_step_mm"));
        QVERIFY(step && step->suffix() == " mm" && step->toolTip().contains("Range"));
        step->setValue(2.0);
        QTest::mouseClick(form->applyButton(), Qt::LeftButton);
        QVERIFY(w.pipeline()->waitForFinished(120000));
        QCOMPARE(w.pipeline()->stage("right_measure").options().value("instep_step_mm").toDouble(),
                 2.0);
        QTRY_VERIFY(w.review()->feet().contains("right"));
        // The moved P6 survived the re-run.
        QVERIFY((*view->handlePosition("right", "P6") - moved).norm() < 1e-9);
        w.undoStack()->undo();
        QVERIFY(w.pipeline()->waitForFinished(120000));
        QCOMPARE(w.pipeline()->stage("right_measure").options().value("instep_step_mm").toDouble(),
                 1.0);
        QTRY_COMPARE(instep(w), after);

        // Export.
        QVERIFY(w.exportMeshes(out.filePath("meshes"), "obj", false));
        for (const char* side : {"left", "right"}) {
            const auto m = io::readMesh(out.filePath(QString("meshes/%1.obj").arg(side)));
            QCOMPARE(m.triangles.size(), w.review()->mesh(side)->mesh.triangles.size());
        }
        QVERIFY(!w.exportMeshes(out.filePath("meshes"), "obj", false));  // never replaced unasked
        QVERIFY(w.exportMeasurements(out.filePath("m.csv")));
        QVERIFY(w.exportMeasurements(out.filePath("m.json")));
        QFile csv(out.filePath("m.csv"));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(csv.readAll());
        QVERIFY(text.contains("left,ball_girth,C1,Ball girth,231.50,"));
        QVERIFY(
            text.contains(QString("right,instep_girth,C2,Instep girth,%1,").arg(after, 0, 'f', 2)));

        // Save the session, re-open it in a new window: landmarks and overrides come back.
        QVERIFY(w.saveSessionTo(gSession));
        QVERIFY(QFile::exists(gSession + "/landmarks.json"));
        // The same review reproduced on the command line from the exported mesh.
        QVERIFY(w.exportMeshes(out.filePath("ply"), "ply", false));
        QProcess cli;
        cli.start(PEDIS_CLI, {"measure", out.filePath("ply/right.ply"), "--place", "none", "--foot",
                              "right", "--review", gSession, "--json"});
        QVERIFY(cli.waitForFinished(120000));
        QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
        const QJsonObject reviewed = QJsonDocument::fromJson(cli.readAllStandardOutput()).object();
        const double cliInstep = reviewed["right"]["reported"]["instep_girth"].toDouble();
        QVERIFY2(std::abs(cliInstep - after) < 1e-3,
                 qPrintable(QString("pedis-cli %1 mm, GUI %2 mm").arg(cliInstep).arg(after)));
        QCOMPARE(reviewed["right"]["edited_landmarks"].toArray(), QJsonArray({"P6"}));
        app::MainWindow w2;
        w2.resize(1200, 800);
        w2.show();
        // The re-open's re-measure with the saved P6 runs on the worker: the foot arrives with
        // it pending, and the event loop turns (10 ms probe) until it lands.
        bool sawPending = false;
        connect(w2.review(), &app::FootReviewController::changed, this, [&] {
            if (w2.review()->feet().contains("right") && w2.review()->isRemeasuring())
                sawPending = true;
        });
        int ticks = 0;
        qint64 maxGapMs = 0;
        QElapsedTimer sinceTick;
        QTimer probe;
        probe.setInterval(10);
        connect(&probe, &QTimer::timeout, this, [&] {
            if (w2.review()->isRemeasuring()) {
                if (sinceTick.isValid()) maxGapMs = std::max(maxGapMs, sinceTick.elapsed());
                ++ticks;
                sinceTick.start();
            } else {
                sinceTick.invalidate();
            }
        });
        probe.start();
        QVERIFY(w2.openSession(gSession));
        QVERIFY(runAndWait(w2));
        QVERIFY(w2.review()->waitForRemeasure());
        probe.stop();
        qInfo(
            "re-open: the saved landmarks' re-measure on the worker, %d event-loop ticks "
            "meanwhile, longest gap %lld ms",
            ticks, maxGapMs);
        QVERIFY(sawPending);
        // At least one tick while the re-measure was pending (it takes 0.2-0.6 s since the pencil
        // slicer; CI saw 2 ticks of the probe): the event loop turned; the gap bound is below.
        QVERIFY2(ticks >= 1, qPrintable(QString::number(ticks)));
        QVERIFY2(maxGapMs < 2000, qPrintable(QString::number(maxGapMs)));
        // Undo/redo stay exact: the re-open made no undo entry; a move and its undo return to the
        // saved landmarks' exact values.
        QCOMPARE(w2.undoStack()->count(), 0);
        const double reopened = instep(w2);
        w2.review()->moveLandmark("right", "P6", moved + Eigen::Vector3d(0, 0, 4));
        QVERIFY(w2.review()->waitForRemeasure());
        QVERIFY(std::abs(instep(w2) - reopened) > 1e-6);
        w2.undoStack()->undo();
        QVERIFY(w2.review()->waitForRemeasure());
        QCOMPARE(instep(w2), reopened);
        w2.undoStack()->redo();
        QVERIFY(w2.review()->waitForRemeasure());
        w2.undoStack()->undo();
        QVERIFY(w2.review()->waitForRemeasure());
        QVERIFY((*w2.view()->handlePosition("right", "P6") - moved).norm() < 1e-6);
        QVERIFY(std::abs(instep(w2) - after) < 1e-6);
        QCOMPARE(w2.review()->feet()["left"].value("ball_girth"), 231.5);
        QCOMPARE(w2.measurementTable()->cellSource("left", "ball_girth"), QString("edited"));
        QCOMPARE(w2.measurementTable()->cellSource("right", "instep_girth"), QString("recomputed"));
        qInfo("whole review: %.1f s", clock.elapsed() / 1000.0);
    }
};

PEDIS_VTK_GUI_TEST_MAIN(TestFootReviewGui)
#include "test_foot_review_gui.moc"
