// Live previews, calibration wizards and capture under Xvfb on the simulated rigs (issue #6,
// foot workflow parts 2-4): every camera previewed with a frame rate, a disconnect shown; the
// tower and line-grid wizards stepped through with QTest (residuals shown, one camera retried,
// the calibration saved where the pipeline reads it); the capture's per-camera progress and
// "you may step off".
#include <QDoubleSpinBox>
#include <QLabel>
#include <QJsonDocument>
#include <QProcess>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "AcquisitionController.h"
#include "CalibrationWizard.h"
#include "FootReviewController.h"
#include "MainWindow.h"
#include "VtkView.h"
#include "CameraPreviewGrid.h"
#include "CaptureDialog.h"
#include "acquisition/RgbdCapture.h"
#include "simulation/sources/SimulatedCalibrationSources.h"
#include "core/AtomicFile.h"
#include "core/Pipeline.h"
#include "core/Session.h"
#include "workflows/Workflows.h"
#include "TestFiles.h"
#include "GuiTestMain.h"

using namespace pedis;

namespace {

using test::readJson;

/// Steps the wizard to its results page and waits for every camera's check.
void toResults(widgets::CalibrationWizard& w, int timeoutMs) {
    QCOMPARE(w.currentId(), int(widgets::CalibrationWizard::PlacementPage));
    QTest::mouseClick(w.button(QWizard::NextButton), Qt::LeftButton);
    QCOMPARE(w.currentId(), int(widgets::CalibrationWizard::CapturePage));
    QTRY_VERIFY_WITH_TIMEOUT(w.button(QWizard::NextButton)->isEnabled(), timeoutMs);
    QTest::mouseClick(w.button(QWizard::NextButton), Qt::LeftButton);
    QCOMPARE(w.currentId(), int(widgets::CalibrationWizard::ResultsPage));
}

}  // namespace

class TestAcquisitionGui : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("pedis-test");
        QCoreApplication::setApplicationName("pedis-test-acquisition");
        QVERIFY(dir_.isValid());
        session_ = dir_.filePath("visit");
        QProcess sim;
        sim.start(PEDIS_CLI, {"simulate", "foot-rgbd", "--out", session_, "--frames", "5", "--set", "voxel_mm=2"});
        QVERIFY(sim.waitForFinished(240000));
        QVERIFY2(sim.exitCode() == 0, sim.readAllStandardError().constData());
    }

    void previewGridShowsEveryCameraAndADisconnect() {
        simulation::SimulatedRgbdSource source(3);
        widgets::CameraPreviewGrid grid;
        grid.resize(1000, 700);
        grid.setSource(&source);
        grid.show();
        QVERIFY(QTest::qWaitForWindowExposed(&grid));
        source.start();
        const QStringList cams = grid.cameras();
        QCOMPARE(cams.size(), 4);
        for (const QString& c : cams) {
            QTRY_VERIFY_WITH_TIMEOUT(grid.frameRate(c) > 0 && !grid.image(c, "depth").isNull(), 15000);
            QVERIFY(!grid.image(c, "ir").isNull());
            QVERIFY(grid.image(c, "colour").isNull());
            QVERIFY(grid.tile(c)->isVisible());
        }
        QTRY_VERIFY_WITH_TIMEOUT(grid.statusText(cams[0]).contains("fps"), 5000);
        for (const QString& c : cams) qInfo("%s: %.1f fps (%s)", qPrintable(c), grid.frameRate(c), qPrintable(grid.statusText(c)));
        // The depth colour map: far pixels blue, near red; no return black.
        QCOMPARE(widgets::depthColour(240, 240, 750).red(), 255);
        QCOMPARE(widgets::depthColour(750, 240, 750).blue(), 255);
        // Each depth tile draws the map's range legend: near (240 mm, red) at the top, far
        // (750 mm, blue) at the bottom.
        widgets::CameraPreviewTile* tile = grid.tile(cams[0]);
        QCOMPARE(tile->legendMin_mm(), 240.0);
        QCOMPARE(tile->legendMax_mm(), 750.0);
        const QRect bar = tile->legendBar();
        QVERIFY(bar.height() > 20);
        const QImage shot = tile->grab().toImage();
        const auto near = shot.pixelColor(bar.center().x(), bar.top()),
                   far = shot.pixelColor(bar.center().x(), bar.bottom());
        QCOMPARE(near.rgb(), widgets::depthColour(240, 240, 750).rgb());
        QCOMPARE(far.rgb(), widgets::depthColour(750, 240, 750).rgb());

        // camera_2's cable is pulled: its tile says so, the others go on, the app keeps running.
        source.simulateDisconnect(1, 0);
        QTRY_VERIFY_WITH_TIMEOUT(grid.statusText(cams[1]).startsWith("disconnected"), 5000);
        QCOMPARE(grid.state(cams[1]), acquisition::CameraState::Disconnected);
        QVERIFY(grid.tile(cams[1])->isBad());
        QTest::qWait(2500);  // longer than the silence limit
        QVERIFY(grid.frameRate(cams[1]) == 0);
        for (int i : {0, 2, 3}) {
            QVERIFY2(grid.frameRate(cams[i]) > 0, qPrintable(cams[i]));
            QVERIFY(!grid.tile(cams[i])->isBad());
        }
        source.stop();
    }

    void previewGridShowsTheColourRig() {
        simulation::SimulatedColourSource source(2);
        widgets::CameraPreviewGrid grid;
        grid.setSource(&source);
        grid.show();
        source.start();
        QCOMPARE(grid.cameras().size(), 5);
        for (const QString& c : grid.cameras())
            QTRY_VERIFY_WITH_TIMEOUT(grid.frameRate(c) > 0 && !grid.image(c, "colour").isNull(), 60000);
        QVERIFY(grid.image(grid.cameras()[0], "depth").isNull());
        source.stop();
    }

    void towerWizardCalibratesRetriesAndSaves() {
        const auto source = simulation::makeSimulatedTowerSource(5);
        widgets::CalibrationWizard w(calibration::RigCalibrationMethod::Tower, source.get(), session_, 5);
        w.resize(1100, 700);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QCOMPARE(w.thresholdBox()->suffix(), QString(" mm"));
        w.thresholdBox()->setValue(0.5);
        QElapsedTimer clock;
        clock.start();
        toResults(w, 120000);
        qInfo("tower capture and checks (4 cameras x 5 frames): %.1f s", clock.elapsed() / 1000.0);
        QTableWidget* t = w.resultsTable();
        QCOMPARE(t->rowCount(), 4);
        for (int r = 0; r < 4; ++r) {
            QCOMPARE(t->item(r, 1)->text(), QString("5"));
            QVERIFY2(t->item(r, 2)->text().endsWith(" mm"), qPrintable(t->item(r, 2)->text()));
            QCOMPARE(t->item(r, 4)->text(), QString("pass"));
            qInfo("%s: mean residual %s, max %s", qPrintable(t->item(r, 0)->text()), qPrintable(t->item(r, 2)->text()),
                  qPrintable(t->item(r, 3)->text()));
        }
        w.selectCamera(2);
        QCOMPARE(w.overlay()->pointCount(), 5);
        QVERIFY(!w.overlay()->image().isNull());
        QVERIFY(w.button(QWizard::FinishButton)->isEnabled());

        // A threshold below camera_3's residual (typed on the placement page) fails it at once:
        // the table says so and Finish is refused; the default threshold passes it again.
        const double residual = w.run()->checks()[2]->residual;
        QVERIFY2(residual > 0.02, qPrintable(QString::number(residual)));  // the box has 2 decimals
        w.thresholdBox()->setValue(residual / 2);
        QVERIFY(!w.run()->allPass());
        QCOMPARE(t->item(2, 4)->text(), QString("above the threshold"));
        QVERIFY(!w.button(QWizard::FinishButton)->isEnabled());
        w.thresholdBox()->setValue(0.5);
        QCOMPARE(t->item(2, 4)->text(), QString("pass"));
        QVERIFY(w.button(QWizard::FinishButton)->isEnabled());

        // Retry camera_3 alone: the others keep their result.
        const auto before0 = w.run()->checks()[0]->residual;
        QTest::mouseClick(w.retryButton(), Qt::LeftButton);
        QVERIFY(w.run()->isBusy());
        QVERIFY(!w.run()->checks()[2]);
        QCOMPARE(w.run()->checks()[0]->residual, before0);
        QTRY_VERIFY_WITH_TIMEOUT(!w.run()->isBusy() && w.run()->checks()[2].has_value(), 60000);
        QCOMPARE(t->item(2, 4)->text(), QString("pass"));
        QTRY_VERIFY(w.button(QWizard::FinishButton)->isEnabled());

        // Finish: saved where the pipeline reads it; the old tower capture kept aside.
        QTest::mouseClick(w.button(QWizard::FinishButton), Qt::LeftButton);
        QCOMPARE(w.result(), int(QDialog::Accepted));
        QVERIFY(w.savedSummary().contains("camera_4"));
        qInfo("%s", qPrintable(w.savedSummary()));
        QVERIFY(QFile::exists(session_ + "/calibration/tower/camera_1/depth_004.png"));
        QVERIFY(QFile::exists(session_ + "/calibration/tower/camera_4/ir_000.png"));
        QVERIFY(!QDir(session_ + "/calibration").entryList({"tower.previous-*"}, QDir::Dirs).isEmpty());
        const QJsonObject saved = readJson(session_ + "/calibration/tower_calibration.json");
        QCOMPARE(saved["cameras"].toArray().size(), 4);
        QVERIFY(!saved["date"].toString().isEmpty());
        const auto last = calibration::lastCalibration(session_);
        QVERIFY(last && last->method == "tower" && last->residuals.size() == 4);

        // Recalibrating from the saved tower frames (use_saved off) gives the same residuals.
        core::Pipeline p;
        workflows::buildWorkflow("foot", p);
        p.setOptions("calibration", {{"session", session_}, {"use_saved", false}});
        p.run({"calibration"});
        QVERIFY(p.waitForFinished(120000));
        const auto cal = std::dynamic_pointer_cast<const calibration::TowerCalibration>(p.result("calibration"));
        QVERIFY(cal);
        QVERIFY2(std::abs(cal->meanResidual_mm - saved["mean_residual_mm"].toDouble()) < 1e-9,
                 qPrintable(QString("pipeline %1 mm, wizard %2 mm").arg(cal->meanResidual_mm).arg(saved["mean_residual_mm"].toDouble())));
    }

    void lineGridWizardCalibratesAndSaves() {
        simulation::SimulatedLineGridSource source(7);
        QTemporaryDir out;
        widgets::CalibrationWizard w(calibration::RigCalibrationMethod::LineGrid, &source, out.path(), 1);
        w.run()->setLineGridPattern(source.patternFile());
        w.resize(1100, 700);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QCOMPARE(w.thresholdBox()->suffix(), QString(" px"));
        QElapsedTimer clock;
        clock.start();
        toResults(w, 180000);
        qInfo("line-grid capture and checks (5 cameras): %.1f s", clock.elapsed() / 1000.0);
        QTableWidget* t = w.resultsTable();
        QCOMPARE(t->rowCount(), 5);
        for (int r = 0; r < 5; ++r) {
            QVERIFY2(t->item(r, 4)->text() == "pass", qPrintable(t->item(r, 4)->text()));
            QVERIFY(t->item(r, 1)->text().toInt() >= 12);
            qInfo("%s: %s intersections, RMS %s", qPrintable(t->item(r, 0)->text()), qPrintable(t->item(r, 1)->text()),
                  qPrintable(t->item(r, 2)->text()));
        }
        w.selectCamera(1);
        QVERIFY(w.overlay()->pointCount() >= 12);
        QTest::mouseClick(w.button(QWizard::FinishButton), Qt::LeftButton);
        QCOMPARE(w.result(), int(QDialog::Accepted));
        for (const auto& c : source.cameras())
            QVERIFY(QFile::exists(out.filePath("calibration/linegrid_" + c.name + ".png")));
        QVERIFY(QFile::exists(out.filePath("calibration/linegrid_points.json")));
        const auto last = calibration::lastCalibration(out.path());
        QVERIFY(last && last->method == "linegrid" && last->residuals.size() == 5 && last->unit == "px");
    }

    void captureShowsProgressPerCameraAndStepOff() {
        simulation::SimulatedRgbdSource source(9);
        QTemporaryDir out;
        widgets::CaptureDialog d(&source, out.filePath("visit"), 6);
        d.show();
        QVERIFY(QTest::qWaitForWindowExposed(&d));
        QList<QPair<int, int>> seen;  // (camera, frames) in arrival order
        for (int i = 0; i < 4; ++i)
            connect(d.cameraProgress(i), &QProgressBar::valueChanged, this, [&seen, i](int v) { seen.append({i, v}); });
        bool stepOff = false, written = false;
        connect(&d, &widgets::CaptureDialog::stepOff, this, [&] { stepOff = true; });
        connect(&d, &widgets::CaptureDialog::sessionWritten, this, [&] { written = true; });
        QVERIFY(d.instruction().contains("stand still"));
        d.start();
        QTRY_VERIFY_WITH_TIMEOUT(stepOff, 60000);
        QVERIFY(d.instruction().contains("You may step off"));
        for (int i = 0; i < 4; ++i) QCOMPARE(d.cameraProgress(i)->value(), 6);
        // Sequential: each camera's frames come after the previous camera's last.
        int last = -1;
        for (const auto& [cam, v] : seen) {
            if (v == 0) continue;
            QVERIFY2(cam >= last, "cameras were captured out of order");
            last = cam;
        }
        QTRY_VERIFY_WITH_TIMEOUT(written, 60000);
        acquisition::AverageOptions o;
        o.session = out.filePath("visit");
        const acquisition::AveragedCapture avg = acquisition::averageCapture(o);
        QCOMPARE(int(avg.views.size()), 4);
        QCOMPARE(avg.views[0].frames, 6);
        source.stop();
    }

    void mainWindowShowsTheLastCalibrationAndMeasuresWithIt() {
        // After towerWizardCalibratesRetriesAndSaves: the session holds the wizard's calibration.
        app::MainWindow w;
        w.resize(1400, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QStringList actions;
        for (QAction* a : w.findChildren<QAction*>()) actions << a->objectName();
        for (const char* name : {"actionPreviews", "actionCalibrate", "actionCapture"}) QVERIFY2(actions.contains(name), name);
        QLabel* label = w.findChild<QLabel*>("lastCalibration");
        QVERIFY(label && label->text().contains("No calibration"));
        QVERIFY(w.openSession(session_));
        QVERIFY2(label->text().contains("tower block") && label->text().contains("camera_4"), qPrintable(label->text()));
        QVERIFY(w.pipeline()->waitForFinished(240000));
        QVERIFY(w.review()->feet().contains("left") && w.review()->feet().contains("right"));
        const auto cal = std::dynamic_pointer_cast<const calibration::TowerCalibration>(w.pipeline()->result("calibration"));
        QVERIFY(cal && cal->meanResidual_mm < 0.5);
        qInfo("foot pipeline on the wizard's calibration: mean residual %.3f mm, right foot length %.1f mm",
              cal->meanResidual_mm, w.review()->feet()["right"].value("foot_length"));
        // The live previews dock from the menu.
        w.acquisition()->showPreviews();
        QTRY_VERIFY_WITH_TIMEOUT(w.acquisition()->previews()->frameRate("camera_1") > 0, 15000);
    }

  private:
    QTemporaryDir dir_;
    QString session_;
};

PEDIS_VTK_GUI_TEST_MAIN(TestAcquisitionGui)

#include "test_acquisition_gui.moc"
