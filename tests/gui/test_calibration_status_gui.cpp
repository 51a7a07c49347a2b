// The status bar's calibration follows the workflow on screen (issue #6): the RGB-D rig shows
// its tower calibration, the colour rig its line-grid one (not the tower's), a mesh review
// nothing, the wound workflow the wound camera's chessboard calibration (camera file: camera
// name, date, RMS; or the one the pipeline computed from the session's chessboard photos).
#include <QDateTime>
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>

#include "AcquisitionController.h"
#include "GuiTestMain.h"
#include "MainWindow.h"
#include "TestWound.h"
#include "core/AtomicFile.h"
#include "core/Pipeline.h"
#include "io/MeshIO.h"
#include "simulation/FootPhantom.h"
#include "simulation/wound/WoundSession.h"
#include "wound/WoundData.h"

using namespace pedis;

class TestCalibrationStatusGui : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("pedis-test");
        QCoreApplication::setApplicationName("pedis-test-calibration-status");
        QSettings().clear();
        QVERIFY(dir_.isValid());
        // A tower calibration as the wizard saves it, remembered for the RGB-D rig.
        const QString tower = dir_.filePath("tower");
        QVERIFY(QDir().mkpath(tower + "/calibration"));
        const QJsonObject cal{{"date", QDateTime::currentDateTimeUtc().toString(Qt::ISODate)},
                              {"mean_residual_mm", 0.05},
                              {"cameras", QJsonArray{QJsonObject{{"camera", "camera_1"},
                                                                 {"mean_residual_mm", 0.05},
                                                                 {"serial", "sim-rgbd-1"}}}}};
        writeFileAtomically(tower + "/calibration/tower_calibration.json",
                            QJsonDocument(cal).toJson());
        QSettings().setValue("acquisition/lastCalibration/tower", tower);
    }
    void cleanupTestCase() { QSettings().clear(); }

    void rigsAndMeshReview() {
        app::MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto* label = w.findChild<QLabel*>("lastCalibration");
        QVERIFY(label);
        w.setWorkflow("foot");
        w.acquisition()->chooseRig("sim-rgbd");
        QVERIFY2(label->isVisible() && label->text().contains("tower block") &&
                     label->text().contains("camera_1 0.05 mm"),
                 qPrintable(label->text()));
        // The colour rig is calibrated with the line grid: the tower calibration is not its own.
        w.acquisition()->chooseRig("sim-colour");
        QVERIFY2(label->text().contains("No calibration saved for this rig") &&
                     !label->text().contains("tower"),
                 qPrintable(label->text()));
        w.acquisition()->chooseRig("sim-rgbd");
        // A mesh review involves no calibration: nothing shown.
        simulation::FootPhantomParams foot;
        const QString mesh = dir_.filePath("foot.stl");
        io::writeMesh(simulation::makeRightFootLocal(foot), mesh);
        w.openMesh(mesh);
        QCOMPARE(w.pipelineId(), QStringLiteral("foot-mesh"));
        QVERIFY(!label->isVisible());
        QVERIFY2(label->text().isEmpty(), qPrintable(label->text()));
        QVERIFY(w.pipeline()->waitForFinished(120000));
        // Back to the RGB-D workflow: the tower calibration again.
        w.setWorkflow("foot");
        QVERIFY(label->isVisible() && label->text().contains("tower block"));
    }

    void woundCameraFile() {
        app::MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto* label = w.findChild<QLabel*>("lastCalibration");
        QSettings().remove("woundCameraFile");
        w.setWorkflow("wound");
        QVERIFY2(label->isVisible() && label->text().contains("No wound camera calibration") &&
                     !label->text().contains("rig"),
                 qPrintable(label->text()));
        // The wizard's camera file (Calibrate > Wound camera): its camera, date and RMS.
        wound::CameraCalibration c;
        c.intrinsics.width = 1600;
        c.intrinsics.height = 1200;
        c.intrinsics.fx = c.intrinsics.fy = 2000;
        c.rms_px = 0.42;
        c.camera = QStringLiteral("webcam_1");
        c.images = QStringList{"a.png", "b.png", "c.png"};
        const QDateTime when(QDate(2026, 12, 1), QTime(10, 30), Qt::UTC);
        c.calibratedUtc = when.toString(Qt::ISODate);
        const QString file = dir_.filePath("camera.json");
        wound::writeCameraFile(c, file);
        QCOMPARE(wound::readCameraFile(file).camera, QStringLiteral("webcam_1"));
        QSettings().setValue("woundCameraFile", file);
        w.setWorkflow("wound");
        const QString text = label->text();
        QVERIFY2(text.contains("webcam_1") && text.contains("0.42 px") &&
                     text.contains(when.toLocalTime().toString("yyyy-MM-dd hh:mm")) &&
                     text.contains("3 photos"),
                 qPrintable(text));
        QVERIFY(!text.contains("rig"));
    }

    void woundSessionCalibratedByThePipeline() {
        const QString session = dir_.filePath("wound");
        simulation::wound::writeWoundSession(session, test::smallWoundPhotos(), 31);
        app::MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto* label = w.findChild<QLabel*>("lastCalibration");
        QVERIFY(w.openSession(session));
        QCOMPARE(w.pipelineId(), QStringLiteral("wound"));
        QVERIFY2(label->text().contains("this session's chessboard photos"),
                 qPrintable(label->text()));
        core::Pipeline* p = w.pipeline();
        QTRY_VERIFY_WITH_TIMEOUT(
            p->state("calibration").status == core::StageStatus::Done || !p->isRunning(), 240000);
        const auto cal =
            std::dynamic_pointer_cast<const wound::CameraCalibration>(p->result("calibration"));
        QVERIFY(cal);
        p->cancel();
        QTRY_VERIFY_WITH_TIMEOUT(!p->isRunning(), 60000);
        const QString rms = QString::number(cal->rms_px, 'f', 2) + " px";
        QVERIFY2(label->text().contains(rms) && label->text().contains(cal->camera) &&
                     !label->text().contains("No calibration saved for this rig"),
                 qPrintable(label->text()));
        qInfo("wound status: %s", qPrintable(label->text()));
    }

  private:
    QTemporaryDir dir_;
};

PEDIS_VTK_GUI_TEST_MAIN(TestCalibrationStatusGui)
#include "test_calibration_status_gui.moc"
