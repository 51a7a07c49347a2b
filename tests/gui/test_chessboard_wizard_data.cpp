// The chessboard wizard on OpenCV's sample stereo chessboard (left camera, 9x6 inner corners,
// 25 mm squares, ../shared/data/calib/opencv_stereo_chessboard; skipped when absent): photos
// added from files, every board found and numbered, the wizard's calibration identical to
// calibration::calibrateChessboard (pedis-cli calibrate chessboard) on the same photos and near
// OpenCV's published fx = fy = 535.9 px, dropping the worst photo lowers the RMS, the camera
// file saved with its date.
#include <QCheckBox>
#include <QDir>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "CalibrationWizard.h"
#include "ChessboardWizard.h"
#include "calibration/chessboard/ChessboardCalibration.h"

using namespace pedis;

class TestChessboardWizardData : public QObject {
    Q_OBJECT
  private slots:
    void opencvSampleChessboard() {
        const QDir data(QStringLiteral(PEDIS_SHARED_DATA "/calib/opencv_stereo_chessboard"));
        if (!data.exists()) QSKIP("../shared/data/calib/opencv_stereo_chessboard is absent");
        QStringList left;
        for (const QString& f : data.entryList({"left*.jpg"}, QDir::Files, QDir::Name))
            left << data.absoluteFilePath(f);
        QVERIFY(left.size() >= 10);
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QElapsedTimer clock;
        clock.start();
        widgets::ChessboardWizard w(nullptr, dir.filePath("captures"), dir.filePath("camera.json"));
        w.setPattern(9, 6, 25);
        w.findChild<QCheckBox*>("k3")->setChecked(true);
        w.findChild<QCheckBox*>("fixAspectRatio")->setChecked(true);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(!w.captureButton()->isEnabled());  // no camera: files only
        QTest::mouseClick(w.button(QWizard::NextButton), Qt::LeftButton);
        w.setFileChooser([&] { return left; });
        QTest::mouseClick(w.findChild<QPushButton*>("addPhotos"), Qt::LeftButton);
        QCOMPARE(w.photoCount(), int(left.size()));
        QTRY_VERIFY_WITH_TIMEOUT(!w.isBusy(), 60000);
        int found = 0;
        for (int i = 0; i < w.photoCount(); ++i) found += w.detection(i)->found;
        qInfo("board found in %d of %d photos (%.1f s)", found, w.photoCount(),
              clock.elapsed() / 1000.0);
        QCOMPARE(found, int(left.size()));
        w.selectPhoto(0);
        QCOMPARE(w.overlay()->pointCount(), 54);

        QTest::mouseClick(w.button(QWizard::NextButton), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!w.isBusy() && w.calibration(), 60000);
        const wound::CameraCalibration c = *w.calibration();
        const wound::CameraCalibration cli = calibration::calibrateChessboard(left, w.options());
        qInfo("wizard rms %.4f px, fx %.2f fy %.2f; pipeline rms %.4f px", c.rms_px,
              c.intrinsics.fx, c.intrinsics.fy, cli.rms_px);
        QVERIFY(std::abs(c.rms_px - cli.rms_px) < 1e-9);
        QVERIFY(std::abs(c.intrinsics.fx - cli.intrinsics.fx) < 1e-6);
        QVERIFY(c.rms_px < calibration::kChessboardPassRms_px);
        QVERIFY(w.passes());
        QVERIFY(std::abs(c.intrinsics.fx / 535.9 - 1) < 0.01);
        QCOMPARE(c.intrinsics.fx, c.intrinsics.fy);

        // Drop the photo with the largest error: the RMS goes down.
        int worst = 0;
        for (int i = 0; i < w.photoCount(); ++i)
            if (w.viewError(i) > w.viewError(worst)) worst = i;
        const double worstError = w.viewError(worst);
        w.resultsTable()->setCurrentCell(worst, 0);
        QTest::mouseClick(w.findChild<QPushButton*>("dropResult"), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!w.isBusy() && w.calibration(), 60000);
        qInfo("dropped the worst photo (%.3f px): rms %.4f -> %.4f px", worstError, c.rms_px,
              w.calibration()->rms_px);
        QVERIFY(w.calibration()->rms_px < c.rms_px);
        QCOMPARE(int(w.calibration()->images.size()), int(left.size()) - 1);

        QTest::mouseClick(w.button(QWizard::FinishButton), Qt::LeftButton);
        QVERIFY(!w.isVisible());
        const wound::CameraCalibration file = wound::readCameraFile(dir.filePath("camera.json"));
        QCOMPARE(file.rms_px, w.calibration()->rms_px);
        QCOMPARE(file.square_mm, 25.0);
        QVERIFY(QDateTime::fromString(file.calibratedUtc, Qt::ISODate).isValid());
    }
};

QTEST_MAIN(TestChessboardWizardData)
#include "test_chessboard_wizard_data.moc"
