// The simulated wound capture as a consumer sees it on disk: the session folder, the ArUco
// marker found by cv::aruco where the ground-truth camera projects it, the chessboard found by
// cv::findChessboardCorners and calibrateCamera recovering the phone, outline masks against the
// projected wound edge, the photos' angle, reproducibility by seed, refusal to overwrite.
// Small photos (1000x750) keep the suite fast; one test renders a photo at the default size.
#include <QtTest>

#include <QCryptographicHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/Session.h"
#include "geometry/Camera.h"
#include "simulation/wound/WoundPhotos.h"
#include "simulation/wound/WoundSession.h"
#include "TestFiles.h"

using namespace pedis;
using namespace pedis::simulation::wound;

namespace {

constexpr std::uint64_t kSeed = 17;

WoundSimOptions smallOptions() {
    WoundSimOptions o;
    o.imageWidthPx = 1000;
    o.imageHeightPx = 750;
    o.focalPx = 750;
    return o;
}

using test::readJson;

Eigen::Vector3d vec3(const QJsonValue& v) {
    const QJsonArray a = v.toArray();
    return {a[0].toDouble(), a[1].toDouble(), a[2].toDouble()};
}

cv::Mat toMat(const io::Image<std::uint8_t>& img) {
    cv::Mat m(img.height, img.width, img.channels == 3 ? CV_8UC3 : CV_8UC1,
              const_cast<std::uint8_t*>(img.pixels.data()));
    cv::Mat out;
    if (img.channels == 3) cv::cvtColor(m, out, cv::COLOR_RGB2GRAY);
    else out = m.clone();
    return out;
}

// Largest distance (px) between the detected marker corners and the projected true ones.
double markerCornerError(const cv::Mat& gray, const geometry::Camera& cam, const std::array<Eigen::Vector3d, 4>& corners,
                         int id, double* meanError = nullptr) {
    auto params = cv::aruco::DetectorParameters::create();
    params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
    std::vector<std::vector<cv::Point2f>> found;
    std::vector<int> ids;
    cv::aruco::detectMarkers(gray, cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50), found, ids, params);
    for (std::size_t k = 0; k < ids.size(); ++k) {
        if (ids[k] != id) continue;
        double worst = 0, sum = 0;
        for (int c = 0; c < 4; ++c) {
            const Eigen::Vector2d p = *cam.projectWorld(corners[std::size_t(c)]);
            const double e = std::hypot(found[k][std::size_t(c)].x - p.x(), found[k][std::size_t(c)].y - p.y());
            worst = std::max(worst, e);
            sum += e;
        }
        if (meanError) *meanError = sum / 4;
        return worst;
    }
    return -1;  // not found
}

struct MaskComparison {
    double iou = 0, worstMismatchPx = 0;
    int mismatches = 0, maskPixels = 0;
};

// The mask against the wound edge projected through the camera (with distortion): pixels whose
// centre is inside the projected polygon should be in the mask; where they disagree the pixel
// must be next to the edge.
MaskComparison compareMask(const cv::Mat& mask, const geometry::Camera& cam, const std::vector<Eigen::Vector3d>& outline) {
    std::vector<cv::Point2f> poly;
    for (const auto& p : outline) {
        const Eigen::Vector2d px = *cam.projectWorld(p);
        poly.emplace_back(float(px.x()), float(px.y()));
    }
    const cv::Rect box = cv::boundingRect(poly) + cv::Size(8, 8) - cv::Point(4, 4);
    MaskComparison r;
    int both = 0, either = 0;
    for (int v = 0; v < mask.rows; ++v)
        for (int u = 0; u < mask.cols; ++u) {
            const bool inMask = mask.at<std::uint8_t>(v, u) > 0;
            r.maskPixels += inMask ? 1 : 0;
            if (!box.contains(cv::Point(u, v))) {
                if (inMask) r.worstMismatchPx = 1e9;
                continue;
            }
            const double d = cv::pointPolygonTest(poly, cv::Point2f(float(u), float(v)), true);
            const bool inPoly = d > 0;
            both += inMask && inPoly;
            either += inMask || inPoly;
            if (inMask != inPoly) {
                ++r.mismatches;
                r.worstMismatchPx = std::max(r.worstMismatchPx, std::abs(d));
            }
        }
    r.iou = double(both) / std::max(1, either);
    return r;
}

std::vector<Eigen::Vector3d> outlineOf(const QJsonObject& gt) {
    std::vector<Eigen::Vector3d> out;
    for (const auto& p : gt["outline_world_mm"].toArray()) out.push_back(vec3(p));
    return out;
}

std::array<Eigen::Vector3d, 4> markerCornersOf(const QJsonObject& gt) {
    const QJsonArray c = gt["marker"].toObject()["corners_world_mm"].toArray();
    return {vec3(c[0]), vec3(c[1]), vec3(c[2]), vec3(c[3])};
}

}  // namespace

class TestWoundPhotos : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    QString dir_;
    WoundSessionResult result_;
    QJsonObject truth_;
    std::array<geometry::Camera, 2> cams_;

private slots:
    void initTestCase() {
        QVERIFY(tmp_.isValid());
        if (qEnvironmentVariableIsSet("PEDIS_KEEP_WOUND_SESSION")) tmp_.setAutoRemove(false);
        dir_ = tmp_.filePath("session-1");
        result_ = writeWoundSession(dir_, smallOptions(), kSeed);
        qInfo("session of %lld files written in %.2f s (%s)", qlonglong(result_.files.size()), result_.seconds,
              qPrintable(dir_));
        truth_ = readJson(QDir(dir_).filePath("ground_truth.json"));
        for (int i = 0; i < 2; ++i) cams_[std::size_t(i)] = geometry::cameraFromJson(truth_["cameras"].toArray()[i].toObject());
    }

    void sessionFolderHasTheLayout() {
        const core::Session s = core::Session::load(dir_);
        QCOMPARE(s.kind(), QString("wound"));
        const geometry::Camera phone = geometry::cameraFromJson(s.json()["rig"].toObject()["cameras"].toArray()[0].toObject());
        QCOMPARE(phone.intrinsics.width, 1000);
        QCOMPARE(phone.intrinsics.fx, 750.0);
        QCOMPARE(phone.intrinsics.k1, -0.10);
        QCOMPARE(phone.intrinsics.k2, 0.05);
        const QJsonObject capture = s.json()["capture"].toObject();
        QCOMPARE(capture["calibration"].toObject()["inner_corners"].toArray(), QJsonArray({9, 6}));
        QCOMPARE(capture["calibration"].toObject()["square_mm"].toDouble(), 10.0);
        QCOMPARE(capture["photos"].toArray().size(), 2);
        QCOMPARE(s.json()["ground_truth"].toObject()["file"].toString(), QString("ground_truth.json"));
        QCOMPARE(s.stageOptions("simulate_wound").value("seed").toString(), QString::number(kSeed));
        QCOMPARE(result_.files.last(), QString("session.json"));
        QStringList expected{"photos/photo_1.jpg", "photos/photo_2.jpg", "masks/photo_1_outline.png",
                             "masks/photo_2_outline.png", "masks/photo_1_tissue.png", "ground_truth.json"};
        for (int i = 1; i <= 12; ++i) expected << QString("calibration/chessboard_%1.jpg").arg(i, 2, 10, QLatin1Char('0'));
        for (const auto& f : expected) {
            QVERIFY2(result_.files.contains(f), qPrintable(f));
            QVERIFY2(QFileInfo(QDir(dir_).filePath(f)).size() > 0, qPrintable(f));
        }
        const cv::Mat photo = cv::imread(QDir(dir_).filePath("photos/photo_1.jpg").toStdString());
        QCOMPARE(photo.cols, 1000);
        QCOMPARE(photo.rows, 750);

        // ground_truth.json: the schema of wound.json.
        QCOMPARE(truth_["scale_source"].toString(), QString("marker"));
        for (const char* k : {"area_cm2", "perimeter_mm", "length_mm", "width_mm", "max_depth_mm", "volume_cm3",
                              "kundin_area_cm2"})
            QVERIFY2(truth_[k].toDouble() > 0, k);
        QCOMPARE(truth_["area_cm2"].toDouble(), result_.truth.area_cm2);
        QCOMPARE(truth_["max_depth_mm"].toDouble(), 5.0);
        const QJsonObject tissue = truth_["tissue"].toObject();
        double sum = 0;
        for (const char* k : {"granulation", "slough", "necrosis", "other"}) sum += tissue[k].toDouble(-1);
        QVERIFY(std::abs(sum - 1) < 1e-9);
        QVERIFY(QStringList({"A", "B", "C", "D"}).contains(truth_["wbp_tissue"].toString()));
        const QJsonObject marker = truth_["marker"].toObject();
        QCOMPARE(marker["dictionary"].toString(), QString("DICT_4X4_50"));
        QCOMPARE(marker["id"].toInt(-1), 0);
        QCOMPARE(marker["side_mm"].toDouble(), 20.0);
        QCOMPARE(truth_["cameras"].toArray().size(), 2);
        QCOMPARE(truth_["calibration"].toObject()["cameras"].toArray().size(), 12);
        QCOMPARE(cams_[0].intrinsics.k1, -0.10);
        QVERIFY(truth_["outline_world_mm"].toArray().size() > 100);
    }

    void markerIsFoundWhereTheTrueCameraProjectsIt() {
        for (int i = 0; i < 2; ++i) {
            const cv::Mat gray =
                cv::imread(QDir(dir_).filePath(QString("photos/photo_%1.jpg").arg(i + 1)).toStdString(), cv::IMREAD_GRAYSCALE);
            double mean = 0;
            const double worst = markerCornerError(gray, cams_[std::size_t(i)], markerCornersOf(truth_), 0, &mean);
            qInfo("photo %d: marker corners within %.3f px (mean %.3f px) of the projection", i + 1, worst, mean);
            QVERIFY2(worst >= 0, "marker 0 not detected");
            QVERIFY2(worst < 1.0, qPrintable(QString::number(worst)));
        }
    }

    void chessboardCalibrationRecoversThePhone() {
        std::vector<std::vector<cv::Point3f>> object;
        std::vector<std::vector<cv::Point2f>> image;
        std::vector<cv::Point3f> grid;
        for (int r = 0; r < 6; ++r)
            for (int c = 0; c < 9; ++c) grid.emplace_back(10.f * c, 10.f * r, 0.f);
        const QJsonArray boardCams = truth_["calibration"].toObject()["cameras"].toArray();
        const ChessboardTarget target;
        double worstCorner = 0;
        for (int i = 0; i < boardCams.size(); ++i) {
            const QString file = boardCams[i].toObject()["photo"].toString();
            const cv::Mat gray = cv::imread(QDir(dir_).filePath(file).toStdString(), cv::IMREAD_GRAYSCALE);
            QCOMPARE(gray.cols, 1000);
            std::vector<cv::Point2f> corners;
            const bool found = cv::findChessboardCorners(gray, cv::Size(9, 6), corners,
                                                         cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE);
            QVERIFY2(found && corners.size() == 54, qPrintable(file));
            cv::cornerSubPix(gray, corners, cv::Size(5, 5), cv::Size(-1, -1),
                             cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-4));
            // Each detected corner is next to a projected true corner.
            const geometry::Camera cam = geometry::cameraFromJson(boardCams[i].toObject());
            for (const auto& p : corners) {
                double nearest = 1e9;
                for (int r = 0; r < 6; ++r)
                    for (int c = 0; c < 9; ++c) {
                        const Eigen::Vector2d q = *cam.projectWorld(target.corner(c, r));
                        nearest = std::min(nearest, std::hypot(p.x - q.x(), p.y - q.y()));
                    }
                worstCorner = std::max(worstCorner, nearest);
            }
            object.push_back(grid);
            image.push_back(corners);
        }
        cv::Mat K, D;
        std::vector<cv::Mat> rvecs, tvecs;
        const double rms = cv::calibrateCamera(object, image, cv::Size(1000, 750), K, D, rvecs, tvecs, cv::CALIB_FIX_K3);
        const double fx = K.at<double>(0, 0), fy = K.at<double>(1, 1);
        const double k1 = D.at<double>(0), k2 = D.at<double>(1);
        qInfo("calibration of %d photos: rms %.3f px, fx %.2f fy %.2f (true 750), cx %.2f cy %.2f (true %.2f %.2f), "
              "k1 %.4f k2 %.4f (true -0.10, 0.05); detected corners within %.3f px of the truth",
              int(image.size()), rms, fx, fy, K.at<double>(0, 2), K.at<double>(1, 2), cams_[0].intrinsics.cx,
              cams_[0].intrinsics.cy, k1, k2, worstCorner);
        QVERIFY(image.size() >= 10);
        QVERIFY2(worstCorner < 1.0, qPrintable(QString::number(worstCorner)));
        QVERIFY(rms < 0.5);
        QVERIFY2(std::abs(fx / 750 - 1) < 0.01, qPrintable(QString::number(fx)));
        QVERIFY2(std::abs(fy / 750 - 1) < 0.01, qPrintable(QString::number(fy)));
        QVERIFY2(k1 < 0 && std::abs(k1 + 0.10) < 0.05, qPrintable(QString::number(k1)));
    }

    void outlineMasksMatchTheProjectedEdge() {
        const auto outline = outlineOf(truth_);
        for (int i = 0; i < 2; ++i) {
            const cv::Mat mask = cv::imread(
                QDir(dir_).filePath(QString("masks/photo_%1_outline.png").arg(i + 1)).toStdString(), cv::IMREAD_UNCHANGED);
            QCOMPARE(mask.type(), CV_8UC1);
            const MaskComparison c = compareMask(mask, cams_[std::size_t(i)], outline);
            qInfo("photo %d: outline mask %d px, IoU %.4f with the projected edge, %d pixels differ, all within "
                  "%.3f px of the edge",
                  i + 1, c.maskPixels, c.iou, c.mismatches, c.worstMismatchPx);
            QVERIFY(c.maskPixels > 5000);
            QVERIFY2(c.worstMismatchPx <= 1.0, qPrintable(QString::number(c.worstMismatchPx)));
            QVERIFY(c.iou > 0.97);
            // The tissue mask labels exactly the outline mask's pixels.
            const cv::Mat tissue = cv::imread(
                QDir(dir_).filePath(QString("masks/photo_%1_tissue.png").arg(i + 1)).toStdString(), cv::IMREAD_UNCHANGED);
            QCOMPARE(cv::countNonZero((tissue > 0) != (mask > 0)), 0);
            double lo, hi;
            cv::minMaxLoc(tissue, &lo, &hi);
            QVERIFY(hi <= 4);
        }
    }

    void photosAreTenToTwentyDegreesApart() {
        const double axis = opticalAxisAngleDeg(cams_[0], cams_[1]);
        const double rotation = relativeRotationDeg(cams_[0], cams_[1]);
        qInfo("optical axes %.3f degrees apart, relative rotation %.3f degrees, distances %.1f and %.1f mm", axis,
              rotation, truth_["cameras"].toArray()[0].toObject()["distance_to_wound_mm"].toDouble(),
              truth_["cameras"].toArray()[1].toObject()["distance_to_wound_mm"].toDouble());
        QVERIFY(std::abs(axis - 15) < 1e-6);
        QVERIFY(axis >= 10 && axis <= 20);
        QVERIFY(rotation >= 10 && rotation <= 20);
        QCOMPARE(truth_["photo_axis_angle_deg"].toDouble(), axis);
        for (const auto& c : truth_["cameras"].toArray()) {
            const double d = c.toObject()["distance_to_wound_mm"].toDouble();
            QVERIFY(d >= 150 && d <= 300);
        }
    }

    void sameSeedGivesIdenticalFiles() {
        const QString again = tmp_.filePath("session-2");
        const WoundSessionResult r = writeWoundSession(again, smallOptions(), kSeed);
        QCOMPARE(r.files, result_.files);
        for (const auto& f : r.files) {
            const QByteArray a = readWholeFile(QDir(dir_).filePath(f)), b = readWholeFile(QDir(again).filePath(f));
            QVERIFY2(a == b, qPrintable(f));  // session.json included: no ids or times that vary
        }
    }

    void differentSeedGivesDifferentPhotos() {
        const WoundSimOptions o = smallOptions();
        const WoundPhantom other(o, kSeed + 1);
        const auto cams = woundPhotoCameras(other, kSeed + 1);
        const WoundPhoto photo = renderWoundPhoto(other, cams[0], 1);
        const QByteArray ours = readWholeFile(QDir(dir_).filePath("photos/photo_1.jpg"));
        QVERIFY(io::encodeJpeg(photo.rgb, o.jpegQuality) != ours);
        QVERIFY(other.groundTruth().area_cm2 != result_.truth.area_cm2);
        QVERIFY(!(cams[0].T_world_camera.isApprox(cams_[0].T_world_camera)));
        // Only the noise seed differs: the same scene, slightly different pixels.
        const WoundPhoto again = renderWoundPhoto(other, cams[0], 2);
        QVERIFY(again.rgb.pixels != photo.rgb.pixels);
        QVERIFY(again.outlineMask.pixels == photo.outlineMask.pixels);
        double diff = 0;
        for (std::size_t i = 0; i < photo.rgb.pixels.size(); ++i)
            diff += std::abs(int(photo.rgb.pixels[i]) - int(again.rgb.pixels[i]));
        diff /= double(photo.rgb.pixels.size());
        qInfo("two noise seeds: mean absolute difference %.2f DN", diff);
        QVERIFY(diff > 0.3 && diff < 4);
    }

    void refusesToWriteIntoASession() {
        const QByteArray before = readWholeFile(QDir(dir_).filePath("photos/photo_1.jpg"));
        try {
            writeWoundSession(dir_, smallOptions(), kSeed + 5);
            QFAIL("wrote into a folder that holds a session");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("already holds a session"), qPrintable(e.message()));
        }
        QCOMPARE(readWholeFile(QDir(dir_).filePath("photos/photo_1.jpg")), before);
        // Invalid options are refused before anything is written.
        WoundSimOptions bad = smallOptions();
        bad.woundWidthMm = 55;
        const QString fresh = tmp_.filePath("session-bad");
        try {
            writeWoundSession(fresh, bad, 1);
            QFAIL("invalid options accepted");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("wound_width_mm"), qPrintable(e.message()));
        }
        QVERIFY(!QFileInfo::exists(fresh));
    }

    void defaultSizePhoto() {
        // 4000 x 3000, f = 3000 px: one photo rendered, the marker detected and checked.
        const WoundSimOptions o;
        const WoundPhantom phantom(o, kSeed);
        const auto cams = woundPhotoCameras(phantom, kSeed);
        const WoundPhoto photo = renderWoundPhoto(phantom, cams[1], 3);
        QCOMPARE(photo.rgb.width, 4000);
        QCOMPARE(photo.rgb.height, 3000);
        QElapsedTimer t;
        t.start();
        const QByteArray jpeg = io::encodeJpeg(photo.rgb, o.jpegQuality);
        const double encodeSeconds = t.elapsed() / 1000.0;
        double mean = 0;
        const double worst = markerCornerError(toMat(photo.rgb), cams[1], phantom.marker().corners_mm, 0, &mean);
        const cv::Mat mask(3000, 4000, CV_8UC1, const_cast<std::uint8_t*>(photo.outlineMask.pixels.data()));
        const MaskComparison c = compareMask(mask, cams[1], phantom.outlineWorld());
        qInfo("4000x3000 photo rendered in %.2f s (JPEG %.1f MB in %.2f s); marker corners within %.3f px (mean "
              "%.3f); outline mask IoU %.4f, mismatches within %.3f px",
              photo.seconds, jpeg.size() / 1e6, encodeSeconds, worst, mean, c.iou, c.worstMismatchPx);
        QVERIFY2(worst >= 0 && worst < 1.0, qPrintable(QString::number(worst)));
        QVERIFY(c.worstMismatchPx <= 1.0);
        QVERIFY(c.iou > 0.99);
    }
};

QTEST_GUILESS_MAIN(TestWoundPhotos)
#include "test_wound_photos.moc"
