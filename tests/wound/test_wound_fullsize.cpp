// The wound workflow on full-size simulated phone photos (4000 x 3000 px, fx 3000 px), as
// `pedis-cli run SESSION --pipeline wound` runs it: the two-view, dense and measuring stages work
// on reduced levels of the photos (two_view.work_max_side_px, dense.match_max_side_px,
// measure.work_max_side_px) and must still meet the issue-8 tolerances: marker scale within
// 0.5 %, area within 3 %, maximum depth within 0.5 mm, volume within 5 %.
#include <QtTest>

#include <QElapsedTimer>
#include <QJsonArray>
#include <QTemporaryDir>

#include "TestFiles.h"
#include "core/Pipeline.h"
#include "simulation/wound/WoundSession.h"
#include "workflows/Workflows.h"
#include "wound/WoundData.h"
#include "workflows/Results.h"

using namespace pedis;

class TestWoundFullSize : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;

  private slots:
    void fullSizePhotosMeetTheTolerances() {
        const int seed = 21;
        const QString session = tmp_.filePath("session");
        simulation::wound::WoundSimOptions so;  // defaults: 4000 x 3000 px, fx 3000 px
        QCOMPARE(so.imageWidthPx, 4000);
        QCOMPARE(so.imageHeightPx, 3000);
        simulation::wound::writeWoundSession(session, so, std::uint64_t(seed));

        core::Pipeline p;
        workflows::buildWorkflow("wound", p);
        for (const auto& [stage, key] : workflows::inputOptions("wound"))
            QVERIFY(p.setOptions(stage, {{key, session}}).isEmpty());
        QElapsedTimer t;
        t.start();
        p.run();
        QVERIFY(p.waitForFinished(300000));
        for (const QString& id : p.stageIds())
            QVERIFY2(p.state(id).status == core::StageStatus::Done,
                     qPrintable(id + ": " + p.state(id).message));
        const QString out = tmp_.filePath("out");
        QVERIFY(workflows::writeWoundResults(p, out).contains(out + "/wound.json"));
        const double seconds = t.elapsed() / 1000.0;

        const QJsonObject j = test::readJson(out + "/wound.json");
        const QJsonObject gt = test::readJson(session + "/ground_truth.json");
        QCOMPARE(j["scale_source"].toString(), QStringLiteral("marker"));
        auto r = std::dynamic_pointer_cast<const wound::TwoViewReconstruction>(p.result("dense"));
        QVERIFY(r && r->markerCorners_camera1.size() == 4);
        // Scale error: the distance from camera 1 to the marker's centre, model against truth
        // (the side itself is the scale's input).
        Eigen::Matrix4d m;
        const QJsonArray rows =
            gt["cameras"].toArray()[0].toObject()["T_world_camera_mm"].toArray();
        for (int i = 0; i < 4; ++i)
            for (int k = 0; k < 4; ++k) m(i, k) = rows[i].toArray()[k].toDouble();
        const QJsonArray cw = gt["marker"].toObject()["centre_world_mm"].toArray();
        const Eigen::Vector3d centreTrue =
            Eigen::Isometry3d(m).inverse() *
            Eigen::Vector3d(cw[0].toDouble(), cw[1].toDouble(), cw[2].toDouble());
        Eigen::Vector3d centre = Eigen::Vector3d::Zero();
        for (const auto& c : r->markerCorners_camera1) centre += c / 4;
        const double scaleErr = centre.norm() / centreTrue.norm() - 1;
        const double area = j["area_cm2"].toDouble(), areaTrue = gt["area_cm2"].toDouble();
        const double depth = j["max_depth_mm"].toDouble(),
                     depthTrue = gt["max_depth_mm"].toDouble();
        const double volume = j["volume_cm3"].toDouble(), volumeTrue = gt["volume_cm3"].toDouble();
        qInfo(
            "4000 x 3000, seed %d, %.1f s (calibration included): scale %+.3f %%, area %.3f/%.3f "
            "cm2 "
            "(%+.2f %%), depth %.2f/%.2f mm, volume %.3f/%.3f cm3 (%+.2f %%), %d dense points",
            seed, seconds, 100 * scaleErr, area, areaTrue, 100 * (area / areaTrue - 1), depth,
            depthTrue, volume, volumeTrue, 100 * (volume / volumeTrue - 1), r->densePoints);
        QVERIFY2(std::abs(scaleErr) <= 0.005, "marker scale error above 0.5 %");
        QVERIFY2(std::abs(area / areaTrue - 1) <= 0.03, "area not within 3 %");
        QVERIFY2(std::abs(depth - depthTrue) <= 0.5, "maximum depth not within 0.5 mm");
        QVERIFY2(std::abs(volume / volumeTrue - 1) <= 0.05, "volume not within 5 %");
    }
};

QTEST_GUILESS_MAIN(TestWoundFullSize)
#include "test_wound_fullsize.moc"
