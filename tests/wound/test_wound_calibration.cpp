// Chessboard calibration (ulcer document §2.2, §3.1) on the wound simulator's chessboard photos:
// the phone's true intrinsics are known exactly.
#include <QtTest>

#include <QTemporaryDir>

#include "core/Error.h"
#include "simulation/wound/WoundSession.h"
#include "calibration/chessboard/ChessboardCalibration.h"

using namespace pedis;

class TestWoundCalibration : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    QString session_;
    geometry::Intrinsics truth_;

private slots:
    void initTestCase() {
        simulation::wound::WoundSimOptions o;
        o.imageWidthPx = 1000;
        o.imageHeightPx = 750;
        o.focalPx = 750;
        session_ = tmp_.filePath("s");
        const auto r = simulation::wound::writeWoundSession(session_, o, 5);
        QVERIFY(r.files.size() > 10);
        truth_.fx = truth_.fy = 750;
        truth_.k1 = o.k1;
        truth_.k2 = o.k2;
        truth_.cx = 0.5 * (o.imageWidthPx - 1) + 0.0015 * o.imageWidthPx;  // WoundOptions.h: +0.15 % of the width
        truth_.cy = 0.5 * (o.imageHeightPx - 1) - 0.001 * o.imageHeightPx;
    }

    void recoversThePhone() {
        calibration::ChessboardOptions o;
        const wound::CameraCalibration c = calibration::calibrateChessboard(calibration::chessboardPhotos(session_ + "/calibration"), o);
        qInfo("fx %.2f fy %.2f cx %.2f cy %.2f k1 %.4f k2 %.4f rms %.3f px, %d photos", c.intrinsics.fx, c.intrinsics.fy,
              c.intrinsics.cx, c.intrinsics.cy, c.intrinsics.k1, c.intrinsics.k2, c.rms_px, int(c.images.size()));
        QCOMPARE(c.intrinsics.width, 1000);
        QVERIFY(std::abs(c.intrinsics.fx / truth_.fx - 1) < 0.01);
        QVERIFY(std::abs(c.intrinsics.fy / truth_.fy - 1) < 0.01);
        QVERIFY(std::abs(c.intrinsics.cx - truth_.cx) < 5);
        QVERIFY(std::abs(c.intrinsics.cy - truth_.cy) < 5);
        QVERIFY(std::abs(c.intrinsics.k1 - truth_.k1) < 0.02);
        QCOMPARE(c.intrinsics.k3, 0.0);  // k3 fixed unless asked for
        QVERIFY(c.rms_px > 0 && c.rms_px < 0.3);
        QCOMPARE(int(c.perViewRms_px.size()), int(c.images.size()));

        // The camera file round trip.
        const QString file = tmp_.filePath("camera.json");
        wound::writeCameraFile(c, file);
        const wound::CameraCalibration back = wound::readCameraFile(file);
        QCOMPARE(back.intrinsics.fx, c.intrinsics.fx);
        QCOMPARE(back.intrinsics.k2, c.intrinsics.k2);
        QCOMPARE(back.rms_px, c.rms_px);
        QCOMPARE(back.images, c.images);
    }

    void refusesPhotosWithoutBoard() {
        // The wound photos show no chessboard.
        calibration::ChessboardOptions o;
        try {
            calibration::calibrateChessboard(calibration::chessboardPhotos(session_ + "/photos"), o);
            QFAIL("photos without a chessboard were accepted");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("found in 0 of 2"), qPrintable(e.message()));
        }
        QVERIFY_THROWS_EXCEPTION(Error, calibration::chessboardPhotos(tmp_.filePath("missing")));
    }
};

QTEST_GUILESS_MAIN(TestWoundCalibration)
#include "test_wound_calibration.moc"
