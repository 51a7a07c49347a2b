// Three and four photos (issue 8 §2: "registered to the first pair and refined together"): the
// same simulated capture with 2, 3 and 4 photos (the first photos are identical, the extra ones
// tilted across the pair's axis), run through the wound workflow. With more photos the
// measurements are at least as accurate as with two, every photo is registered with a small
// reprojection residual, the bundle adjustment brings photos 3+ closer to their true poses, and
// wound.json reports the per-photo residuals, the adjustment and the photos of the surface (the
// further pairs fill the holes of the pair 1-2 matching: DenseStereo.h).
#include <QtTest>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>

#include "core/Error.h"
#include "core/Pipeline.h"
#include "simulation/wound/WoundSession.h"
#include "workflows/Workflows.h"
#include "calibration/chessboard/ChessboardCalibration.h"
#include "wound/TwoViewReconstruction.h"
#include "wound/WoundData.h"
#include "workflows/Results.h"
#include "TestFiles.h"
#include "TestWound.h"

using namespace pedis;

namespace {

using test::readJson;

Eigen::Isometry3d pose(const QJsonValue& rows) {
    Eigen::Matrix4d m;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) m(i, j) = rows.toArray()[i].toArray()[j].toDouble();
    return Eigen::Isometry3d(m);
}

using test::smallWoundPhotos;

/// Rotation (degrees) and camera-centre (mm) errors of a pose T_camera_camera1 against the truth.
std::pair<double, double> poseError(const Eigen::Isometry3d& model,
                                    const Eigen::Isometry3d& truth) {
    return {Eigen::AngleAxisd(model.linear() * truth.linear().transpose()).angle() * 180 / M_PI,
            (model.inverse().translation() - truth.inverse().translation()).norm()};
}

struct Errors {
    double area = 0, depth = 0, volume = 0;  ///< |relative|, |mm|, |relative|
    /// Each error over its acceptance tolerance (3 %, 0.5 mm, 5 %), summed.
    double score() const { return area / 0.03 + depth / 0.5 + volume / 0.05; }
};

}  // namespace

class TestWoundMultiView : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    std::map<int, Errors> errors_;

    QString session(int count) {
        const QString dir = tmp_.filePath(QStringLiteral("photos%1").arg(count));
        if (!QFile::exists(dir + "/session.json"))
            simulation::wound::writeWoundSession(dir, smallWoundPhotos(count), 41);
        return dir;
    }

  private slots:
    void simulatorKeepsTheFirstPair() {
        // The extra photos do not change the first two (so the comparison below is fair).
        const QString two = session(2), four = session(4);
        for (const char* photo : {"/photos/photo_1.jpg", "/photos/photo_2.jpg"}) {
            QFile a(two + photo), b(four + photo);
            QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
            QVERIFY2(a.readAll() == b.readAll(), photo);
        }
        QVERIFY(QFile::exists(four + "/photos/photo_4.jpg"));
        QCOMPARE(readJson(four + "/ground_truth.json")["cameras"].toArray().size(), 4);
    }

    void moreViewsAtLeastAsAccurate_data() {
        QTest::addColumn<int>("count");
        QTest::newRow("2 photos") << 2;
        QTest::newRow("3 photos") << 3;
        QTest::newRow("4 photos") << 4;
    }

    void moreViewsAtLeastAsAccurate() {
        QFETCH(int, count);
        const QString dir = session(count);
        core::Pipeline p;
        workflows::buildWorkflow("wound", p);
        for (const auto& [stage, key] : workflows::inputOptions("wound"))
            QVERIFY(p.setOptions(stage, {{key, dir}}).isEmpty());
        p.run();
        QVERIFY(p.waitForFinished(300000));
        for (const QString& id : p.stageIds())
            QVERIFY2(p.state(id).status == core::StageStatus::Done,
                     qPrintable(id + ": " + p.state(id).message));
        const QString out = tmp_.filePath(QStringLiteral("out%1").arg(count));
        workflows::writeWoundResults(p, out);
        const QJsonObject j = readJson(out + "/wound.json"),
                          gt = readJson(dir + "/ground_truth.json");
        QCOMPARE(j["scale_source"].toString(), QStringLiteral("marker"));

        // Per-photo residuals in wound.json, and the registered poses against the truth.
        const QJsonObject rec = j["reconstruction"].toObject();
        QCOMPARE(rec["photos"].toInt(), count);
        const QJsonArray views = rec["views"].toArray();
        QCOMPARE(views.size(), count);
        const QJsonArray cams = gt["cameras"].toArray();
        const Eigen::Isometry3d T_w1 = pose(cams[0].toObject()["T_world_camera_mm"]);
        for (int k = 0; k < count; ++k) {
            const QJsonObject v = views[k].toObject();
            QCOMPARE(v["photo"].toInt(), k + 1);
            QVERIFY2(
                v["points"].toInt() >= 60,
                qPrintable(
                    QStringLiteral("photo %1: %2 points").arg(k + 1).arg(v["points"].toInt())));
            QVERIFY2(
                v["rms_px"].toDouble() > 0 && v["rms_px"].toDouble() < 1.0,
                qPrintable(
                    QStringLiteral("photo %1: rms %2 px").arg(k + 1).arg(v["rms_px"].toDouble())));
            if (k == 0) continue;
            const Eigen::Isometry3d truth =
                pose(cams[k].toObject()["T_world_camera_mm"]).inverse() * T_w1;
            const auto [rotDeg, posMm] = poseError(pose(v["T_camera_camera1"]), truth);
            qInfo("photo %d: %d points, rms %.3f px, pose error %.3f deg, %.2f mm", k + 1,
                  v["points"].toInt(), v["rms_px"].toDouble(), rotDeg, posMm);
            if (k >= 2) {
                // The bundle adjustment brings photos 3+ closer to their true poses than their
                // registration to the marker pair ("scale" stage) left them.
                auto before = std::dynamic_pointer_cast<const wound::TwoViewReconstruction>(
                    p.result("scale"));
                QVERIFY(before);
                const auto [rotBefore, posBefore] = poseError(before->pose(k), truth);
                qInfo("photo %d before the bundle adjustment: %.3f deg, %.2f mm", k + 1, rotBefore,
                      posBefore);
                QVERIFY2(rotDeg < rotBefore && posMm < posBefore,
                         qPrintable(QStringLiteral("photo %1: %2 deg, %3 mm after the adjustment, "
                                                   "%4 deg, %5 mm before")
                                        .arg(k + 1)
                                        .arg(rotDeg)
                                        .arg(posMm)
                                        .arg(rotBefore)
                                        .arg(posBefore)));
            }
            QVERIFY2(rotDeg < 0.5 && posMm < 2.0,
                     qPrintable(QStringLiteral("photo %1: pose off by %2 deg, %3 mm")
                                    .arg(k + 1)
                                    .arg(rotDeg)
                                    .arg(posMm)));
        }

        // What the bundle adjustment did (wound.json), and which photos made the surface.
        const QJsonObject ba = rec["bundle_adjustment"].toObject();
        qInfo(
            "bundle adjustment: run %d, rms %.3f -> %.3f px, %d iterations, %d observations, "
            "surface photos %s",
            ba["run"].toBool(), ba["initial_rms_px"].toDouble(), ba["final_rms_px"].toDouble(),
            ba["iterations"].toInt(), ba["observations"].toInt(),
            QJsonDocument(rec["surface_photos"].toArray())
                .toJson(QJsonDocument::Compact)
                .constData());
        QCOMPARE(ba["run"].toBool(), count >= 3);
        if (count >= 3) {
            QVERIFY(ba["iterations"].toInt() >= 1);
            QVERIFY2(ba["final_rms_px"].toDouble() < ba["initial_rms_px"].toDouble(),
                     qPrintable(QJsonDocument(ba).toJson(QJsonDocument::Compact)));
        }
        QCOMPARE(rec["surface_photos"].toArray().size(), 2);  // dense.all_pairs off by default

        Errors e;
        e.area = std::abs(j["area_cm2"].toDouble() / gt["area_cm2"].toDouble() - 1);
        e.depth = std::abs(j["max_depth_mm"].toDouble() - gt["max_depth_mm"].toDouble());
        e.volume = std::abs(j["volume_cm3"].toDouble() / gt["volume_cm3"].toDouble() - 1);
        qInfo(
            "%d photos: area %.3f/%.3f cm2 (%.2f %%), depth %.2f/%.2f mm, volume %.3f/%.3f cm3 "
            "(%.2f %%), "
            "%d dense points; score %.3f",
            count, j["area_cm2"].toDouble(), gt["area_cm2"].toDouble(), 100 * e.area,
            j["max_depth_mm"].toDouble(), gt["max_depth_mm"].toDouble(), j["volume_cm3"].toDouble(),
            gt["volume_cm3"].toDouble(), 100 * e.volume, rec["dense_points"].toInt(), e.score());
        QVERIFY2(e.area <= 0.03, "area not within 3 %");
        QVERIFY2(e.depth <= 0.5, "maximum depth not within 0.5 mm");
        QVERIFY2(e.volume <= 0.05, "volume not within 5 %");
        errors_[count] = e;
        if (count > 2) {
            QVERIFY(errors_.count(2));
            // At least as accurate as the first pair alone: the errors over their tolerances,
            // summed, no larger (2 % of slack for rounding).
            QVERIFY2(e.score() <= errors_[2].score() * 1.02 + 1e-6,
                     qPrintable(QStringLiteral("%1 photos: score %2 > %3 with 2")
                                    .arg(count)
                                    .arg(e.score())
                                    .arg(errors_[2].score())));
        }
    }

    void refusesAnExtraPhotoOfAnotherWound() {
        // Photo 3 replaced by an unrelated picture (the chessboard): too few tracked points or
        // inliers for it, and the message names the photo.
        const QString dir = session(3);
        const auto s = wound::readWoundSession(dir);
        const auto cal = calibration::calibrateChessboard(calibration::chessboardPhotos(s.calibrationFolder),
                                                    calibration::ChessboardOptions{});
        const QString board = calibration::chessboardPhotos(s.calibrationFolder).first();
        try {
            wound::reconstructViews(cal.intrinsics, {s.photos[0], s.photos[1], board}, s.outline1,
                                    wound::TwoViewOptions{});
            QFAIL("an unrelated third photo was registered");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("photo 3") &&
                         (e.message().contains("too few tracked points") ||
                          e.message().contains("too few inliers")),
                     qPrintable(e.message()));
        }
    }
};

QTEST_GUILESS_MAIN(TestWoundMultiView)
#include "test_wound_multiview.moc"
