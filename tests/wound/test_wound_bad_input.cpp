// Bad input to the wound reconstruction (issue 8 acceptance), each refused with a message that
// says what is wrong and what to do: a blurred photo, too few tracked points or inliers, photos
// of different sizes, photos from another camera than the calibration, a partly hidden marker,
// a wound touching the photo border. The simulated 1600 x 1200 capture is spoilt one way at a time.
#include <QtTest>

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <opencv2/aruco.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/Error.h"
#include "core/Pipeline.h"
#include "simulation/wound/WoundSession.h"
#include "workflows/Workflows.h"
#include "calibration/chessboard/ChessboardCalibration.h"
#include "wound/MarkerScale.h"
#include "wound/TwoViewReconstruction.h"
#include "wound/WoundData.h"
#include "TestWound.h"

using namespace pedis;

#define EXPECT_ERROR(call, ...)                                                \
    do {                                                                       \
        try {                                                                  \
            call;                                                              \
            QFAIL("accepted: " #call);                                         \
        } catch (const Error& e) {                                             \
            qInfo("%s", qPrintable(e.message()));                              \
            for (const char* part : {__VA_ARGS__})                             \
                QVERIFY2(e.message().contains(part), qPrintable(e.message())); \
        }                                                                      \
    } while (0)

class TestWoundBadInput : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    QString session_;
    wound::WoundSessionFiles files_;
    wound::CameraCalibration cal_;

    QString write(const QString& name, const cv::Mat& img) {
        const QString path = tmp_.filePath(name);
        [&] { QVERIFY(cv::imwrite(path.toStdString(), img)); }();
        return path;
    }

  private slots:
    void initTestCase() {
        simulation::wound::WoundSimOptions o = test::smallWoundPhotos();
        session_ = tmp_.filePath("s");
        simulation::wound::writeWoundSession(session_, o, 51);
        files_ = wound::readWoundSession(session_);
        cal_ = calibration::calibrateChessboard(calibration::chessboardPhotos(files_.calibrationFolder),
                                          calibration::ChessboardOptions{});
        // The unspoilt pair is accepted (so each refusal below is due to its one change).
        const auto r =
            wound::reconstructTwoView(cal_.intrinsics, files_.photos[0], files_.photos[1],
                                      files_.outline1, wound::TwoViewOptions{});
        QVERIFY(r.densePoints > 1000);
    }

    void blurredPhoto() {
        cv::Mat img = cv::imread(files_.photos[1].toStdString()), blurred;
        cv::GaussianBlur(img, blurred, cv::Size(), 6);
        const QString path = write("blurred.jpg", blurred);
        EXPECT_ERROR(wound::reconstructTwoView(cal_.intrinsics, files_.photos[0], path,
                                               files_.outline1, wound::TwoViewOptions{}),
                     "blurred", "variance of the Laplacian", "in focus");
    }

    void tooFewTrackedPointsOrInliers() {
        // Photo 2 of something else (a calibration photo): nothing tracks, or nothing agrees.
        const QString other = calibration::chessboardPhotos(files_.calibrationFolder).first();
        try {
            wound::reconstructTwoView(cal_.intrinsics, files_.photos[0], other, files_.outline1,
                                      wound::TwoViewOptions{});
            QFAIL("a pair of unrelated photos was accepted");
        } catch (const Error& e) {
            qInfo("%s", qPrintable(e.message()));
            QVERIFY2(e.message().contains("too few tracked points") ||
                         e.message().contains("too few inliers"),
                     qPrintable(e.message()));
        }
        // Too few inliers on the real pair when far more are demanded than it has.
        wound::TwoViewOptions o;
        o.minInliers = 100000;
        o.maxCorners = 500;
        EXPECT_ERROR(wound::reconstructTwoView(cal_.intrinsics, files_.photos[0], files_.photos[1],
                                               files_.outline1, o),
                     "too few tracked points", "needed");
    }

    void photosOfDifferentSizes() {
        cv::Mat img = cv::imread(files_.photos[1].toStdString()), small;
        cv::resize(img, small, cv::Size(1200, 900), 0, 0, cv::INTER_AREA);
        const QString path = write("small.jpg", small);
        EXPECT_ERROR(wound::reconstructTwoView(cal_.intrinsics, files_.photos[0], path,
                                               files_.outline1, wound::TwoViewOptions{}),
                     "1200x900", "calibrated at 1600x1200", "same resolution");
    }

    void anotherCameraThanTheCalibration() {
        // A camera file of another phone with the same resolution (fx 30 % longer): the session's
        // rig records the camera that took the photos, and the two disagree.
        QCOMPARE(wound::differentCamera(cal_.intrinsics, files_), QString());
        wound::CameraCalibration other = cal_;
        other.intrinsics.fx *= 1.3;
        other.intrinsics.fy *= 1.3;
        const QString camera = tmp_.filePath("other-phone.json");
        wound::writeCameraFile(other, camera);
        core::Pipeline p;
        workflows::buildWorkflow("wound", p);
        for (const auto& [stage, key] : workflows::inputOptions("wound"))
            QVERIFY(p.setOptions(stage, {{key, session_}}).isEmpty());
        QVERIFY(p.setOptions("calibration", {{"camera_file", camera}}).isEmpty());
        p.run();
        QVERIFY(p.waitForFinished(120000));
        QCOMPARE(p.state("two_view").status, core::StageStatus::Failed);
        const QString m = p.state("two_view").message;
        qInfo("%s", qPrintable(m));
        QVERIFY2(
            m.contains("another camera") && m.contains("calibrate the camera that took the photos"),
            qPrintable(m));
    }

    void markerPartlyHidden() {
        // A finger over one corner of the marker in photo 2: seen in photo 1 only.
        cv::Mat img = cv::imread(files_.photos[1].toStdString());
        std::vector<std::vector<cv::Point2f>> corners;
        std::vector<int> ids;
        cv::aruco::detectMarkers(img, cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50),
                                 corners, ids);
        QCOMPARE(int(ids.size()), 1);
        const cv::Point2f c = corners[0][0], centre = (corners[0][0] + corners[0][2]) * 0.5f;
        const double side = cv::norm(corners[0][1] - corners[0][0]);
        cv::circle(img, c + 0.2f * (centre - c), int(0.3 * side), cv::Scalar(120, 150, 200),
                   cv::FILLED, cv::LINE_AA);
        const QString path = write("hidden.jpg", img);
        auto r = wound::reconstructTwoView(cal_.intrinsics, files_.photos[0], path, files_.outline1,
                                           wound::TwoViewOptions{});
        wound::MarkerScaleOptions mo;
        mo.session = session_;
        EXPECT_ERROR(wound::applyMarkerScale(r, mo), "seen in photo 1 only", "partly hidden",
                     "whole marker visible");
    }

    void woundTouchingTheBorder() {
        // The outline runs off the left edge of photo 1 (part of the wound is outside it).
        cv::Mat mask = cv::imread(files_.outline1.toStdString(), cv::IMREAD_GRAYSCALE);
        const cv::Rect box = cv::boundingRect(mask);
        cv::rectangle(mask,
                      cv::Rect(0, box.y + box.height / 3, box.x + box.width / 2, box.height / 3),
                      cv::Scalar(255), cv::FILLED);
        const QString path = write("touching.png", mask);
        EXPECT_ERROR(wound::reconstructTwoView(cal_.intrinsics, files_.photos[0], files_.photos[1],
                                               path, wound::TwoViewOptions{}),
                     "touches the photo border", "whole wound");
    }
};

QTEST_GUILESS_MAIN(TestWoundBadInput)
#include "test_wound_bad_input.moc"
