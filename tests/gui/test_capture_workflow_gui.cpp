// The foot workflow from the main window's acquisition actions (issue #6, parts 3-4; issue #4
// "saved in the session and reused"): the calibration wizard accepts and saves, the next
// capture into a new visit folder reuses that calibration (the pipeline's poses are the saved
// ones, nothing is recalibrated), the status bar shows its date and residuals, a stale or
// missing calibration says so; the captured visit is processed and reviewed end to end (a
// landmark dragged and undone, export, save and re-open); the same on the five-camera colour
// rig, whose capture then runs the colour pipeline on the workers.
#include <QAction>
#include <QApplication>
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <functional>

#include "AcquisitionController.h"
#include "CalibrationWizard.h"
#include "CaptureDialog.h"
#include "FootReviewController.h"
#include "FootReviewSteps.h"
#include "GuiTestMain.h"
#include "MainWindow.h"
#include "SegmentationView.h"
#include "TestFiles.h"
#include "acquisition/RgbdCapture.h"
#include "calibration/tower/TowerCalibration.h"
#include "calibration/linegrid/LineGridCalibration.h"
#include "core/AtomicFile.h"
#include "core/Pipeline.h"
#include "calibration/RigCalibration.h"

using namespace pedis;

namespace {

using test::readJson;

/// Steps the modal calibration wizard, once it is open, through capture and results to Finish.
void driveWizard(int timeoutMs, bool* done) {
    widgets::CalibrationWizard* w = nullptr;
    QTRY_VERIFY_WITH_TIMEOUT(
        (w = qobject_cast<widgets::CalibrationWizard*>(QApplication::activeModalWidget())), 20000);
    auto giveUp = qScopeGuard([w] { w->reject(); });
    QCOMPARE(w->currentId(), int(widgets::CalibrationWizard::PlacementPage));
    QTest::mouseClick(w->button(QWizard::NextButton), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(w->button(QWizard::NextButton)->isEnabled(), timeoutMs);
    QTest::mouseClick(w->button(QWizard::NextButton), Qt::LeftButton);
    QCOMPARE(w->currentId(), int(widgets::CalibrationWizard::ResultsPage));
    QTRY_VERIFY_WITH_TIMEOUT(w->button(QWizard::FinishButton)->isEnabled(), timeoutMs);
    giveUp.dismiss();
    QTest::mouseClick(w->button(QWizard::FinishButton), Qt::LeftButton);
    *done = true;
}

/// Waits for the capture dialog's "you may step off" and the written session, then closes it.
void driveCapture(app::AcquisitionController* a, int cameras, int frames, bool* stepOff,
                  bool* done) {
    QTRY_VERIFY_WITH_TIMEOUT(a->captureDialog() != nullptr, 20000);
    widgets::CaptureDialog* d = a->captureDialog();
    auto giveUp = qScopeGuard([d] { d->reject(); });
    QVERIFY(d->instruction().contains("stand still"));
    QTRY_VERIFY_WITH_TIMEOUT(d->framesTaken(), 120000);
    *stepOff = d->instruction().contains("You may step off");
    for (int i = 0; i < cameras; ++i) QCOMPARE(d->cameraProgress(i)->value(), frames);
    QVERIFY(!d->cameraProgress(cameras));
    QTRY_VERIFY_WITH_TIMEOUT(!d->isWriting() && d->statusText().startsWith("Saved in"), 120000);
    giveUp.dismiss();
    *done = true;
    d->accept();
}

Eigen::Matrix4d matrixFrom(const QJsonArray& rows) {
    Eigen::Matrix4d m;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m(r, c) = rows[r].toArray()[c].toDouble();
    return m;
}

}  // namespace

class TestCaptureWorkflowGui : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("pedis-test");
        QCoreApplication::setApplicationName("pedis-test-capture-workflow");
        QSettings().clear();
        QVERIFY(dir_.isValid());
    }
    void cleanupTestCase() { QSettings().clear(); }

    void missingCalibrationRefusesTheCapture() {
        app::MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QLabel* label = w.findChild<QLabel*>("lastCalibration");
        QVERIFY(label);
        QVERIFY2(label->text().contains("No calibration saved for this rig") &&
                     label->text().contains("Ctrl+Shift+K"),
                 qPrintable(label->text()));
        QString shown;
        QTimer::singleShot(0, this, [&] {
            QTRY_VERIFY_WITH_TIMEOUT(qobject_cast<QMessageBox*>(QApplication::activeModalWidget()),
                                     10000);
            auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
            shown = box->text();
            box->accept();
        });
        const QString visit = dir_.filePath("no-calibration");
        w.acquisition()->capture(visit);
        QVERIFY2(shown.contains("no saved calibration") && shown.contains("Ctrl+Shift+K"),
                 qPrintable(shown));
        QVERIFY(!QFileInfo::exists(visit + "/session.json"));
    }

    void towerCalibrationIsReusedByTheNextCapture() {
        app::MainWindow w;
        w.resize(1400, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        app::AcquisitionController* a = w.acquisition();
        a->chooseRig("sim-rgbd");
        a->setFramesPerCamera(5, 10, 3);

        // Calibrate in the rig's calibration folder; the wizard accepts and saves.
        const QString calDir = dir_.filePath("rgbd-calibration");
        bool finished = false;
        QTimer::singleShot(0, this, [&] { driveWizard(180000, &finished); });
        QElapsedTimer clock;
        clock.start();
        a->calibrate(calDir);
        QVERIFY(finished);
        qInfo("tower wizard (4 cameras x 5 frames): %.1f s", clock.elapsed() / 1000.0);
        const QJsonObject saved = readJson(calDir + "/calibration/tower_calibration.json");
        QCOMPARE(saved["cameras"].toArray().size(), 4);
        QCOMPARE(QSettings().value("acquisition/lastCalibration/tower").toString(),
                 QFileInfo(calDir).absoluteFilePath());
        const QDateTime date = QDateTime::fromString(saved["date"].toString(), Qt::ISODate);
        QVERIFY(date.isValid());

        // The status bar: the date and every camera's residual, with no session open.
        QLabel* label = w.findChild<QLabel*>("lastCalibration");
        a->refreshCalibrationStatus({});
        const QString when = date.toLocalTime().toString("yyyy-MM-dd hh:mm");
        QVERIFY2(label->text().contains(when), qPrintable(label->text()));
        for (const QJsonValue& v : saved["cameras"].toArray()) {
            const QJsonObject c = v.toObject();
            const QString r = QStringLiteral("%1 %2 mm")
                                  .arg(c["camera"].toString())
                                  .arg(c["mean_residual_mm"].toDouble(), 0, 'f', 2);
            QVERIFY2(label->text().contains(r), qPrintable(label->text() + " lacks " + r));
        }
        QVERIFY(!label->text().contains("again"));

        // Capture into a new visit: the calibration is copied in, recorded in session.json, and
        // the pipeline's poses are the saved ones (the visit has no tower frames to redo it).
        const QString visit = dir_.filePath("visit-rgbd");
        bool stepOff = false, written = false;
        QTimer::singleShot(0, this, [&] { driveCapture(a, 4, 10, &stepOff, &written); });
        clock.restart();
        QCOMPARE(a->newVisit("sim-rgbd", visit), QString());  // the new visit's rig, then capture
        QVERIFY(written && stepOff);
        qInfo("RGB-D capture (4 cameras x 10 frames) and session writing: %.1f s",
              clock.elapsed() / 1000.0);
        QVERIFY(!QFileInfo::exists(visit + "/calibration/tower"));
        const QJsonObject copied = readJson(visit + "/calibration/tower_calibration.json");
        QCOMPARE(copied["copied_from"].toString(), QFileInfo(calDir).absoluteFilePath());
        const QJsonObject session = readJson(visit + "/session.json");
        QCOMPARE(session["kind"].toString(), QString("foot-rgbd"));
        const QJsonObject rec = session["calibration"].toObject();
        QCOMPARE(rec["method"].toString(), QString("tower"));
        QCOMPARE(QDateTime::fromString(rec["date"].toString(), Qt::ISODate), date);
        QCOMPARE(rec["residuals"].toObject().size(), 4);
        QCOMPARE(rec["overall"].toDouble(), saved["mean_residual_mm"].toDouble());

        // The session opened and the pipeline runs on the workers, the GUI free meanwhile.
        QVERIFY(w.pipeline()->isRunning());
        clock.restart();
        QTRY_VERIFY_WITH_TIMEOUT(w.pipeline()->result("calibrated") != nullptr, 240000);
        qInfo("foot pipeline up to the calibrated capture: %.1f s", clock.elapsed() / 1000.0);
        const auto cal = std::dynamic_pointer_cast<const calibration::TowerCalibration>(
            w.pipeline()->result("calibration"));
        QVERIFY(cal);
        QCOMPARE(cal->source, QString("saved"));
        QCOMPARE(cal->date, saved["date"].toString());
        const auto applied = std::dynamic_pointer_cast<const acquisition::AveragedCapture>(
            w.pipeline()->result("calibrated"));
        QVERIFY(applied && applied->views.size() == 4);
        for (const QJsonValue& v : saved["cameras"].toArray()) {
            const QJsonObject c = v.toObject();
            const Eigen::Matrix4d expected = matrixFrom(c["T_world_camera_mm"].toArray());
            const auto* got = cal->find(c["camera"].toString());
            QVERIFY(got);
            QVERIFY2((got->T_world_camera.matrix() - expected).cwiseAbs().maxCoeff() == 0.0,
                     qPrintable(got->camera));
            bool seen = false;
            for (const auto& view : applied->views)
                if (view.camera.name == got->camera) {
                    seen = true;
                    QVERIFY(
                        (view.camera.T_world_camera.matrix() - expected).cwiseAbs().maxCoeff() ==
                        0.0);
                }
            QVERIFY(seen);
        }
        QVERIFY2(label->text().contains(when) && label->text().contains("tower block"),
                 qPrintable(label->text()));
        QVERIFY2(label->toolTip().contains("copied from"), qPrintable(label->toolTip()));

        // Processed to both feet measured, then reviewed on this captured visit: P6 dragged on
        // the 3D view changes the instep girth and undo restores it; export; save and re-open.
        QVERIFY(w.pipeline()->waitForFinished(240000));
        QTRY_VERIFY_WITH_TIMEOUT(
            w.review()->feet().contains("left") && w.review()->feet().contains("right"), 30000);
        qInfo("foot pipeline of the captured visit: %.1f s", clock.elapsed() / 1000.0);
        const QString review =
            test::reviewDragUndoExportReopen(w, visit, dir_.filePath("export-rgbd"));
        QVERIFY2(review.isEmpty(), qPrintable(review));

        // With the visit open, Capture asks before capturing it again (cancelled here: nothing
        // is written); a new visit refuses a folder that already holds one, and unknown rigs.
        const QDateTime written0 = QFileInfo(visit + "/session.json").lastModified();
        QString asked;
        QTimer::singleShot(0, this, [&] {
            std::function<void()> answer = [&] {
                auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
                if (!box) return void(QTimer::singleShot(20, this, answer));
                asked = box->text();
                box->button(QMessageBox::Cancel)->click();
            };
            answer();
        });
        w.findChild<QAction*>("actionCapture")->trigger();
        QVERIFY2(asked.contains("again") && asked.contains("visit-rgbd"), qPrintable(asked));
        QCOMPARE(QFileInfo(visit + "/session.json").lastModified(), written0);
        QVERIFY(a->newVisit("sim-rgbd", visit).contains("already holds a visit"));
        QVERIFY(a->newVisit("no-such-rig", dir_.filePath("other")).contains("Unknown rig"));
        QCOMPARE(a->rig(), QString("sim-rgbd"));
        QVERIFY(w.findChild<QAction*>("actionNewVisit"));

        // Stale: the same calibration dated 30 days back says to calibrate again.
        const QString staleDir = dir_.filePath("stale");
        QVERIFY(QDir().mkpath(staleDir + "/calibration"));
        QJsonObject old = saved;
        old["date"] = QDateTime::currentDateTimeUtc().addDays(-30).toString(Qt::ISODate);
        writeFileAtomically(staleDir + "/calibration/tower_calibration.json",
                            QJsonDocument(old).toJson());
        a->refreshCalibrationStatus(staleDir);
        QVERIFY2(label->text().contains("30 days old") &&
                     label->text().contains("calibrate the rig again"),
                 qPrintable(label->text()));
        // A replaced camera (another serial) too.
        auto last = calibration::lastCalibration(calDir, "tower");
        QVERIFY(last);
        QList<geometry::Camera> cams;
        for (const auto& [name, serial] : last->serials.asKeyValueRange())
            cams.append({name, serial + "-new"});
        QVERIFY(calibration::calibrationProblem(*last, cams, QDateTime::currentDateTimeUtc())
                    .contains("was replaced"));
        cams.clear();
        for (const auto& [name, serial] : last->serials.asKeyValueRange())
            cams.append({name, serial});
        QVERIFY(
            calibration::calibrationProblem(*last, cams, QDateTime::currentDateTimeUtc()).isEmpty());
    }

    void colourRigCapturesAndRunsTheColourPipeline() {
        app::MainWindow w;
        w.resize(1400, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        app::AcquisitionController* a = w.acquisition();
        a->chooseRig("sim-colour");
        a->setFramesPerCamera(5, 10, 3);
        QLabel* label = w.findChild<QLabel*>("lastCalibration");
        QVERIFY2(label->text().contains("No calibration saved for this rig"),
                 qPrintable(label->text()));

        const QString calDir = dir_.filePath("colour-calibration");
        bool finished = false;
        QTimer::singleShot(0, this, [&] { driveWizard(240000, &finished); });
        QElapsedTimer clock;
        clock.start();
        a->calibrate(calDir);
        QVERIFY(finished);
        qInfo("line-grid wizard (5 cameras): %.1f s", clock.elapsed() / 1000.0);
        const QJsonObject saved = readJson(calDir + "/calibration/linegrid_calibration.json");
        QCOMPARE(saved["cameras"].toArray().size(), 5);
        QVERIFY2(label->text().contains("line grid") && label->text().contains("px"),
                 qPrintable(label->text()));

        // Sequential capture of the five cameras, "you may step off", a colour session.
        const QString visit = dir_.filePath("visit-colour");
        bool stepOff = false, written = false;
        QTimer::singleShot(0, this, [&] { driveCapture(a, 5, 3, &stepOff, &written); });
        clock.restart();
        QCOMPARE(a->newVisit("sim-colour", visit), QString());
        QVERIFY(written && stepOff);
        qInfo("colour capture (5 cameras x 3 frames) and session writing: %.1f s",
              clock.elapsed() / 1000.0);
        const QJsonObject session = readJson(visit + "/session.json");
        QCOMPARE(session["kind"].toString(), QString("foot-color"));
        QCOMPARE(session["rig"].toObject()["cameras"].toArray().size(), 5);
        QCOMPARE(session["calibration"].toObject()["method"].toString(), QString("linegrid"));
        for (int i = 1; i <= 5; ++i) {
            QVERIFY(QFileInfo::exists(visit + QStringLiteral("/frames/colour_%1.png").arg(i)));
            QVERIFY(QFileInfo::exists(
                visit + QStringLiteral("/calibration/linegrid_colour_%1.png").arg(i)));
        }

        // The colour pipeline runs on the workers with the saved projection matrices.
        QVERIFY(w.pipeline()->isRunning());
        QVERIFY(w.pipeline()->hasStage("hull") && w.pipeline()->hasStage("silhouettes"));
        clock.restart();
        QVERIFY(w.pipeline()->waitForFinished(600000));
        qInfo("colour pipeline after the capture: %.1f s", clock.elapsed() / 1000.0);
        const auto cal = std::dynamic_pointer_cast<const calibration::ColourCalibration>(
            w.pipeline()->result("calibration"));
        QVERIFY(cal);
        QCOMPARE(cal->source, QString("saved"));
        const QJsonArray savedCams = saved["cameras"].toArray();
        QCOMPARE(int(cal->cameras.size()), int(savedCams.size()));
        for (int i = 0; i < savedCams.size(); ++i) {
            const QJsonArray rows = savedCams[i].toObject()["M_m34_1"].toArray();
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 4; ++c)
                    QCOMPARE(cal->cameras[std::size_t(i)].M(r, c), rows[r].toArray()[c].toDouble());
        }
        for (const char* stage : {"silhouettes", "hull", "left_measure", "right_measure"})
            QVERIFY2(w.pipeline()->result(stage) != nullptr, stage);
        // The HSI silhouettes overlaid on each camera's image, in the Segmentation dock
        // (converted on a worker).
        QTRY_COMPARE(w.segmentation()->cameras(),
                     QStringList({"colour_1", "colour_2", "colour_3", "colour_4", "colour_5"}));
        QVERIFY(!w.segmentation()->image("colour_5").isNull());
        QTRY_VERIFY_WITH_TIMEOUT(
            w.review()->feet().contains("left") && w.review()->feet().contains("right"), 30000);
        const double length = w.review()->feet()["right"].value("foot_length");
        qInfo("colour rig, right foot length %.1f mm", length);
        QVERIFY2(length > 200 && length < 300, qPrintable(QString::number(length)));
        // And reviewed end to end as the RGB-D visit.
        const QString review =
            test::reviewDragUndoExportReopen(w, visit, dir_.filePath("export-colour"));
        QVERIFY2(review.isEmpty(), qPrintable(review));
    }

  private:
    QTemporaryDir dir_;
};

PEDIS_VTK_GUI_TEST_MAIN(TestCaptureWorkflowGui)

#include "test_capture_workflow_gui.moc"
