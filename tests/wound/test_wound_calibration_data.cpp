// Chessboard calibration on OpenCV's sample stereo chessboard (left camera, 9x6 inner corners,
// 25 mm squares): its left_intrinsics.yml publishes rms 0.393 px and fx = fy = 535.9 px (all five
// coefficients, fixed aspect ratio), from samples/cpp/calibration.cpp with its settings. Skipped when ../shared/data is absent.
#include <QtTest>

#include <QDir>

#include "calibration/chessboard/ChessboardCalibration.h"

using namespace pedis;

class TestWoundCalibrationData : public QObject {
    Q_OBJECT
private slots:
    void matchesOpenCvsPublishedCalibration() {
        const QDir dir(QStringLiteral(PEDIS_SHARED_DATA "/calib/opencv_stereo_chessboard"));
        if (!dir.exists()) QSKIP("../shared/data/calib/opencv_stereo_chessboard is absent");
        QStringList left;
        for (const QString& f : dir.entryList({"left*.jpg"}, QDir::Files, QDir::Name)) left << dir.absoluteFilePath(f);
        QVERIFY(left.size() >= 10);
        calibration::ChessboardOptions o;
        o.square_mm = 25;
        o.k3 = true;
        o.fixAspectRatio = true;
        o.subpixWindow_px = 11;  // OpenCV's samples/cpp/calibration.cpp default (a 23 x 23 px search window)
        const wound::CameraCalibration c = calibration::calibrateChessboard(left, o);
        qInfo("rms %.4f px, fx %.2f fy %.2f cx %.2f cy %.2f from %d of %d photos", c.rms_px, c.intrinsics.fx,
              c.intrinsics.fy, c.intrinsics.cx, c.intrinsics.cy, int(c.images.size()), int(left.size()));
        // Issue 8: rms within 0.05 px of OpenCV's published 0.39-0.41.
        QVERIFY2(c.rms_px > 0.34 && c.rms_px < 0.46, qPrintable(QString::number(c.rms_px)));
        QVERIFY(std::abs(c.intrinsics.fx / 535.9 - 1) < 0.01);
        QCOMPARE(c.intrinsics.fx, c.intrinsics.fy);
        QVERIFY(std::abs(c.intrinsics.cx - 342.3) < 5);
        QVERIFY(std::abs(c.intrinsics.cy - 235.6) < 5);
    }
};

QTEST_GUILESS_MAIN(TestWoundCalibrationData)
#include "test_wound_calibration_data.moc"
