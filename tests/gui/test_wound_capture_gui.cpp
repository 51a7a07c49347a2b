// The wound workflow's capture and calibration under Xvfb (issue #6, wound workflow part 1): the
// chessboard wizard stepped through on boards captured from the simulated wound camera (corners
// found and numbered, a photo without a board "not found" with its reason, per-photo errors, the
// RMS against the threshold, drop and retry, an existing camera file kept unless the user says
// so, the saved file dated); the import dialog making a calibration and showing its date and
// RMS; the capture dialog with the framing guide taking photo 1 and photo 2 to the import, and
// its blurred-frame indicator; the Calibrate menu.
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QJsonDocument>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include "CalibrationWizard.h"
#include "ChessboardWizard.h"
#include "GuiTestMain.h"
#include "MainWindow.h"
#include "WoundCaptureDialog.h"
#include "WoundImportDialog.h"
#include "simulation/sources/SimulatedWoundCamera.h"
#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/Pipeline.h"
#include "core/Session.h"
#include "io/Images.h"
#include "simulation/wound/WoundPhotos.h"
#include "wound/TwoViewReconstruction.h"
#include "wound/WoundData.h"
#include "wound/WoundImport.h"

using namespace pedis;
using simulation::SimulatedWoundCamera;

namespace {

/// Waits until `n` more frames of `cam` were emitted and delivered (the first may still show the
/// pose before a setPose()).
bool waitFrames(acquisition::FrameSource& cam, int n, int timeoutMs = 60000) {
    QSignalSpy spy(&cam, &acquisition::FrameSource::frameReady);
    QElapsedTimer t;
    t.start();
    while (spy.count() < n && t.elapsed() < timeoutMs) QTest::qWait(20);
    QTest::qWait(50);  // the queued deliveries to the widgets
    return spy.count() >= n;
}

/// Captures the boards of poses `first`.. `first + n - 1` with the wizard's Capture button.
bool captureBoards(widgets::ChessboardWizard& w, SimulatedWoundCamera& cam, int first, int n) {
    for (int k = first; k < first + n; ++k) {
        cam.setPose(k);
        if (!waitFrames(cam, 3)) {
            qWarning("no frames from the camera (running: %d)", int(cam.isRunning()));
            return false;
        }
        const int before = w.photoCount();
        QTest::mouseClick(w.captureButton(), Qt::LeftButton);
        if (w.photoCount() != before + 1) {
            qWarning("capture %d not added", k);
            return false;
        }
    }
    return true;
}

/// The import dialog's camera: the simulated wound camera at a chessboard or at the wound;
/// `*made` is the last one made.
std::unique_ptr<acquisition::FrameSource> makeCamera(bool chessboard, std::uint64_t seed,
                                                     SimulatedWoundCamera** made) {
    auto c = std::make_unique<SimulatedWoundCamera>(
        chessboard ? SimulatedWoundCamera::Scene::Chessboard : SimulatedWoundCamera::Scene::Wound,
        seed);
    *made = c.get();
    return c;
}

int foundCount(const widgets::ChessboardWizard& w) {
    int n = 0;
    for (int i = 0; i < w.photoCount(); ++i) n += w.detection(i) && w.detection(i)->found;
    return n;
}

}  // namespace

class TestWoundCaptureGui : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("pedis-test");
        QCoreApplication::setApplicationName("pedis-test-wound-capture");
    }

    void chessboardWizardOnSimulatedBoards() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QElapsedTimer clock;
        clock.start();
        SimulatedWoundCamera cam(SimulatedWoundCamera::Scene::Chessboard, 7);
        const QString out = dir.filePath("camera.json");
        widgets::ChessboardWizard w(&cam, dir.filePath("captures"), out);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QCOMPARE(w.currentId(), int(widgets::ChessboardWizard::InstructionsPage));
        QCOMPARE(w.options().cols, 9);
        QCOMPARE(w.options().rows, 6);
        QTest::mouseClick(w.button(QWizard::NextButton), Qt::LeftButton);
        QCOMPARE(w.currentId(), int(widgets::ChessboardWizard::PhotosPage));
        QVERIFY(cam.isRunning());
        QVERIFY(!w.button(QWizard::NextButton)->isEnabled());  // no photos yet

        // Eight boards from the camera, each detected on a worker: 54 corners, numbered.
        QVERIFY(captureBoards(w, cam, 0, 8));
        QTRY_VERIFY_WITH_TIMEOUT(!w.isBusy(), 60000);
        QCOMPARE(foundCount(w), 8);
        for (int i = 0; i < 8; ++i) QVERIFY(QFileInfo::exists(w.photo(i)));
        w.selectPhoto(2);
        QCOMPARE(w.overlay()->pointCount(), 54);
        QVERIFY(!w.overlay()->image().isNull());
        QVERIFY2(w.detectionLabel()->text().contains("54"), qPrintable(w.detectionLabel()->text()));
        QCOMPARE(w.photoTable()->rowCount(), 8);
        QCOMPARE(w.photoTable()->item(2, 1)->text(), QString("found"));

        // A photo without a board: "not found" with the reason, nothing drawn.
        io::RgbImage blank;
        blank.width = 800;
        blank.height = 600;
        blank.channels = 3;
        blank.pixels.assign(std::size_t(800 * 600 * 3), 128);
        for (std::size_t i = 0; i < blank.pixels.size(); i += 7)
            blank.pixels[i] = 200;  // some texture
        const QString blankPath = dir.filePath("no_board.png");
        io::writePng(blankPath, blank);
        w.addPhotos({blankPath});
        QTRY_VERIFY_WITH_TIMEOUT(!w.isBusy(), 30000);
        QCOMPARE(w.photoCount(), 9);
        QVERIFY(w.detection(8) && !w.detection(8)->found && !w.detection(8)->reason.isEmpty());
        w.selectPhoto(8);
        QCOMPARE(w.overlay()->pointCount(), 0);
        QVERIFY2(w.detectionLabel()->text().contains("not found"),
                 qPrintable(w.detectionLabel()->text()));
        QCOMPARE(w.photoTable()->item(8, 1)->text(), QString("not found"));

        // Results: per-photo errors, the RMS against the threshold, the model near the truth.
        QVERIFY(w.button(QWizard::NextButton)->isEnabled());
        QTest::mouseClick(w.button(QWizard::NextButton), Qt::LeftButton);
        QCOMPARE(w.currentId(), int(widgets::ChessboardWizard::ResultsPage));
        QTRY_VERIFY_WITH_TIMEOUT(!w.isBusy() && w.calibration(), 60000);
        const wound::CameraCalibration c = *w.calibration();
        const auto truth = cam.options();
        qInfo(
            "8 simulated boards: rms %.3f px, fx %.2f fy %.2f (true %.0f), k1 %.4f (true %.2f), k2 "
            "%.4f (true %.2f)",
            c.rms_px, c.intrinsics.fx, c.intrinsics.fy, truth.focalPx, c.intrinsics.k1, truth.k1,
            c.intrinsics.k2, truth.k2);
        QCOMPARE(int(c.images.size()), 8);
        QCOMPARE(int(c.rejected.size()), 1);
        QVERIFY(c.rms_px > 0 && c.rms_px < calibration::kChessboardPassRms_px);
        QVERIFY(std::abs(c.intrinsics.fx / truth.focalPx - 1) < 0.01);
        QVERIFY(std::abs(c.intrinsics.fy / truth.focalPx - 1) < 0.01);
        QVERIFY(std::abs(c.intrinsics.k1 - truth.k1) < 0.03);
        QVERIFY(w.passes());
        QCOMPARE(w.resultsTable()->rowCount(), 9);
        double sq = 0;
        for (int i = 0; i < 8; ++i) {
            QVERIFY(w.viewError(i) > 0);
            sq += w.viewError(i) * w.viewError(i);
        }
        QVERIFY(std::abs(std::sqrt(sq / 8) - c.rms_px) < 1e-6);  // equal corner counts per view
        QVERIFY(w.viewError(8) < 0);
        QVERIFY(w.resultsTable()->item(0, 1)->text().endsWith("px"));
        QVERIFY2(w.verdictLabel()->text().contains("pass"), qPrintable(w.verdictLabel()->text()));
        QVERIFY(w.button(QWizard::FinishButton)->isEnabled());

        // A threshold below the RMS fails the calibration: Finish is disabled.
        const double threshold = w.thresholdBox()->value();
        w.thresholdBox()->setValue(c.rms_px / 2);
        QVERIFY(!w.passes());
        QVERIFY(!w.button(QWizard::FinishButton)->isEnabled());
        QVERIFY(w.verdictLabel()->text().contains("above the threshold"));
        w.thresholdBox()->setValue(threshold);
        QVERIFY(w.button(QWizard::FinishButton)->isEnabled());

        // Drop the photo without a board, then one board: calibrated again from 7.
        w.resultsTable()->setCurrentCell(8, 0);
        QTest::mouseClick(w.findChild<QPushButton*>("dropResult"), Qt::LeftButton);
        QCOMPARE(w.photoCount(), 8);
        QTRY_VERIFY_WITH_TIMEOUT(!w.isBusy() && w.calibration(), 60000);
        QCOMPARE(w.calibration()->rms_px, c.rms_px);  // the same boards
        w.resultsTable()->setCurrentCell(3, 0);
        QTest::mouseClick(w.findChild<QPushButton*>("dropResult"), Qt::LeftButton);
        QCOMPARE(w.photoCount(), 7);
        QTRY_VERIFY_WITH_TIMEOUT(!w.isBusy() && w.calibration(), 60000);
        QCOMPARE(int(w.calibration()->images.size()), 7);

        // Retry photo 1: a new capture from another viewpoint replaces it.
        cam.setPose(9);
        QVERIFY(waitFrames(cam, 3));
        const QString before = w.photo(0);
        w.resultsTable()->setCurrentCell(0, 0);
        QTest::mouseClick(w.findChild<QPushButton*>("retryResult"), Qt::LeftButton);
        QCOMPARE(w.photoCount(), 7);
        QVERIFY(w.photo(0) != before);
        QVERIFY(QFileInfo::exists(before));  // the earlier capture is kept on disk
        QTRY_VERIFY_WITH_TIMEOUT(!w.isBusy() && w.calibration(), 60000);
        QVERIFY(w.detection(0)->found);
        QCOMPARE(int(w.calibration()->images.size()), 7);
        QVERIFY(w.calibration()->images.contains(w.photo(0)));
        QVERIFY(w.passes());

        // An existing camera file is kept unless the user says so.
        writeFileAtomically(out, QByteArray("{\"kept\": true}"));
        int asked = 0;
        w.setOverwritePrompt([&](const QString& path) {
            ++asked;
            return path != out;
        });
        QTest::mouseClick(w.button(QWizard::FinishButton), Qt::LeftButton);
        QCOMPARE(asked, 1);
        QVERIFY(w.isVisible());
        QCOMPARE(readWholeFile(out), QByteArray("{\"kept\": true}"));
        QVERIFY(w.verdictLabel()->text().contains("Not saved"));
        w.setOverwritePrompt([&](const QString&) { return ++asked > 0; });
        QSignalSpy saved(&w, &widgets::ChessboardWizard::saved);
        const QDateTime t0 = QDateTime::currentDateTimeUtc().addSecs(-1);
        QTest::mouseClick(w.button(QWizard::FinishButton), Qt::LeftButton);
        QCOMPARE(saved.count(), 1);
        QVERIFY(!w.isVisible());
        QVERIFY(!cam.isRunning());  // stopped with the wizard
        const wound::CameraCalibration file = wound::readCameraFile(out);
        QCOMPARE(file.rms_px, w.calibration()->rms_px);
        QCOMPARE(file.intrinsics.fx, w.calibration()->intrinsics.fx);
        QCOMPARE(int(file.perViewRms_px.size()), 7);
        const QDateTime when = QDateTime::fromString(file.calibratedUtc, Qt::ISODate);
        QVERIFY2(when.isValid() && when >= t0.addSecs(-1) &&
                     when <= QDateTime::currentDateTimeUtc().addSecs(1),
                 qPrintable(file.calibratedUtc));
        qInfo("wizard on simulated boards: %.1f s", clock.elapsed() / 1000.0);
    }

    void importDialogMakesAndShowsTheCalibration() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        widgets::WoundImportDialog importer;
        SimulatedWoundCamera* board = nullptr;
        importer.setCameraFactory(
            [&](bool chessboard) { return makeCamera(chessboard, 7, &board); });
        importer.setCaptureFolder(dir.path());
        importer.show();
        QVERIFY(QTest::qWaitForWindowExposed(&importer));
        QVERIFY(importer.calibrationInfo()->text().isEmpty());
        QTest::mouseClick(importer.makeCalibrationButton(), Qt::LeftButton);
        auto* w = importer.findChild<widgets::ChessboardWizard*>();
        QVERIFY(w && board);
        QVERIFY(QTest::qWaitForWindowExposed(w));
        QTest::mouseClick(w->button(QWizard::NextButton), Qt::LeftButton);
        QVERIFY(captureBoards(*w, *board, 0, 6));
        QTRY_VERIFY_WITH_TIMEOUT(!w->isBusy(), 60000);
        QTest::mouseClick(w->button(QWizard::NextButton), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!w->isBusy() && w->passes(), 60000);
        const double rms = w->calibration()->rms_px;
        const QString out = w->outputEdit()->text();
        QVERIFY(out.startsWith(dir.path()));
        QTest::mouseClick(w->button(QWizard::FinishButton), Qt::LeftButton);
        QVERIFY(QFileInfo::exists(out));
        // The import dialog picked it and shows its date and RMS.
        QCOMPARE(importer.cameraFile(), out);
        const QString info = importer.calibrationInfo()->text();
        QVERIFY2(info.contains(QString::number(rms, 'f', 3)) && info.contains("pass") &&
                     info.contains(QDateTime::currentDateTimeUtc().toString("yyyy-MM-dd")),
                 qPrintable(info));
        // A camera file without a date (pedis-cli calibrate chessboard) says so.
        wound::CameraCalibration c = wound::readCameraFile(out);
        c.calibratedUtc.clear();
        wound::writeCameraFile(c, dir.filePath("cli.json"));
        importer.setCameraFile(dir.filePath("cli.json"));
        QVERIFY(importer.calibrationInfo()->text().contains("date not recorded"));
        importer.setCameraFile(dir.filePath("missing.json"));
        QVERIFY(importer.calibrationInfo()->text().contains("cannot be read"));
    }

    void captureDialogHandsTwoPhotosToTheImport() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QElapsedTimer clock;
        clock.start();
        widgets::WoundImportDialog importer;
        SimulatedWoundCamera* cam = nullptr;
        importer.setCameraFactory(
            [&](bool chessboard) { return makeCamera(chessboard, 31, &cam); });
        importer.setCaptureFolder(dir.path());
        importer.show();
        QVERIFY(QTest::qWaitForWindowExposed(&importer));
        QVERIFY(importer.captureButton()->isEnabled());
        QTest::mouseClick(importer.captureButton(), Qt::LeftButton);
        auto* d = importer.findChild<widgets::WoundCaptureDialog*>();
        QVERIFY(d && cam);
        QVERIFY(QTest::qWaitForWindowExposed(d));
        QVERIFY(!d->takeButton()->isEnabled());  // no frame yet
        QTRY_VERIFY_WITH_TIMEOUT(d->hasFrame(), 120000);
        QCOMPARE(d->threshold(),
                 wound::TwoViewOptions{}.minSharpness);  // the pipeline's "blurred photo"
        qInfo(
            "sharp frame: variance of the Laplacian %.1f (threshold %.1f); first frame after %.1f "
            "s",
            d->sharpness(), d->threshold(), clock.elapsed() / 1000.0);
        QVERIFY(!d->isBlurred());
        QVERIFY(d->takeButton()->isEnabled());
        QVERIFY(d->sharpnessLabel()->text().contains("sharp"));
        QCOMPARE(d->guide()->frame().size(), QSize(800, 600));

        // Out of focus: the indicator turns to blurred and no photo can be taken.
        cam->setDefocus(4);
        QVERIFY(waitFrames(*cam, 3));
        QTRY_VERIFY_WITH_TIMEOUT(d->isBlurred(), 10000);
        qInfo("defocused frame (sigma 4 px): variance of the Laplacian %.2f", d->sharpness());
        QVERIFY(!d->takeButton()->isEnabled());
        QVERIFY(d->sharpnessLabel()->text().contains("blurred"));
        QVERIFY(!d->takePhoto());
        QVERIFY(d->photos().isEmpty());
        QVERIFY(d->hintLabel()->text().contains("blurred"));
        cam->setDefocus(0);
        QVERIFY(waitFrames(*cam, 3));
        QTRY_VERIFY_WITH_TIMEOUT(!d->isBlurred(), 10000);

        // Photo 1, the hint to move sideways, photo 2 from the second viewpoint.
        QTest::mouseClick(d->takeButton(), Qt::LeftButton);
        QCOMPARE(d->photos().size(), 1);
        QVERIFY(d->hintLabel()->text().contains("sideways"));
        QVERIFY(!d->okButton()->isEnabled());
        cam->setPose(1);
        QVERIFY(waitFrames(*cam, 3));
        QTRY_VERIFY_WITH_TIMEOUT(d->takeButton()->isEnabled(), 10000);
        QTest::mouseClick(d->takeButton(), Qt::LeftButton);
        const QStringList taken = d->photos();
        QCOMPARE(taken.size(), 2);
        QVERIFY(!d->takeButton()->isEnabled());
        QVERIFY(d->okButton()->isEnabled());
        const QImage a(taken[0]), b(taken[1]);
        QCOMPARE(a.size(), QSize(800, 600));
        QCOMPARE(b.size(), QSize(800, 600));
        QVERIFY(a != b);  // two viewpoints
        QTest::mouseClick(d->okButton(), Qt::LeftButton);
        QCOMPARE(importer.photos(), taken);
        // The import makes a wound session of them (photo 1 segmented) with the camera's file.
        wound::CameraCalibration camera;
        camera.intrinsics =
            simulation::wound::phoneCamera(SimulatedWoundCamera::previewOptions()).intrinsics;
        camera.rms_px = 0.1;
        wound::writeCameraFile(camera, dir.filePath("camera.json"));
        wound::WoundImportOptions o;
        o.photos = importer.photos();
        o.cameraFile = dir.filePath("camera.json");
        o.markerSide_mm = 20;
        o.twoViewOptions = {{"min_sharpness", 5.0}};  // the threshold the capture applied
        QString session;
        try {
            session = wound::createWoundSession(dir.filePath("session"), o);
        } catch (const Error& e) {
            QFAIL(qPrintable(e.message()));
        }
        const wound::WoundSessionFiles files = wound::readWoundSession(session);
        QCOMPARE(int(files.photos.size()), 2);
        QCOMPARE(
            core::Session::load(session).stageOptions("two_view").value("min_sharpness").toDouble(),
            5.0);
        QVERIFY(QFileInfo::exists(files.outline1));
        qInfo("capture dialog: %.1f s", clock.elapsed() / 1000.0);
    }

    void captureUsesThePipelinesSharpnessThreshold() {
        // The wound pipeline's two_view.min_sharpness, changed from its default, is what the
        // capture dialog opened from File > Import wound photos checks frames against.
        app::MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.setWorkflow("wound");
        const double threshold = 900;
        QVERIFY(threshold != wound::TwoViewOptions{}.minSharpness);
        QCOMPARE(w.pipeline()->setOptions("two_view", {{"min_sharpness", threshold}}), QString());
        double fromImporter = -1, shown = -1, sharpness = -1;
        bool blurred = false;
        QString label;
        QTimer::singleShot(0, this, [&] {
            auto* importer =
                qobject_cast<widgets::WoundImportDialog*>(QApplication::activeModalWidget());
            if (!importer) return;
            fromImporter = importer->minSharpness();
            widgets::WoundCaptureDialog* d = importer->openCapture();
            if (d) {
                QElapsedTimer t;
                t.start();
                while (!d->hasFrame() && t.elapsed() < 120000) QTest::qWait(20);
                QTest::qWait(100);
                shown = d->threshold();
                sharpness = d->sharpness();
                blurred = d->isBlurred();
                label = d->sharpnessLabel()->text();
                d->reject();
            }
            importer->reject();
        });
        w.importWoundPhotos();
        qInfo("capture dialog: threshold %.1f, frame sharpness %.1f, label '%s'", shown, sharpness,
              qPrintable(label));
        QCOMPARE(fromImporter, threshold);
        QCOMPARE(shown, threshold);
        QVERIFY(sharpness > 0);
        QCOMPARE(blurred, sharpness < threshold);
        QVERIFY2(label.contains("900"), qPrintable(label));
    }

    void calibrateMenuOpensTheWizard() {
        app::MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto* menu = w.menuBar()->findChild<QMenu*>("calibrateMenu");
        QVERIFY(menu);
        QAction* action = w.findChild<QAction*>("actionCalibrateWoundCamera");
        QVERIFY(action && menu->actions().contains(action));
        action->trigger();
        auto* wizard = w.findChild<widgets::ChessboardWizard*>();
        QVERIFY(wizard && wizard->isVisible());
        QVERIFY(wizard->captureButton()->isEnabled());  // the simulated camera without a webcam
        wizard->reject();
    }
};

PEDIS_VTK_GUI_TEST_MAIN(TestWoundCaptureGui)
#include "test_wound_capture_gui.moc"
