// Wound 3D measurement against the simulator's exact ground truth (issue 8 acceptance): marker
// scale error <= 0.5 %, area within 3 %, maximum depth within 0.5 mm, volume within 5 %, over
// several seeds (phantom shape, skin tone, camera poses). Photos of 1600x1200 px (43.6 degree
// field of view) keep each seed near 10 s on two cores. Built twice: test_wound_measurement (seeds
// 21-23) and, with PEDIS_WOUND_DARK_SKIN, test_wound_dark_skin (dark skin).
#include <QtTest>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>

#include "simulation/wound/WoundSession.h"
#include "calibration/chessboard/ChessboardCalibration.h"
#include "wound/DenseStereo.h"
#include "wound/MarkerScale.h"
#include "wound/TwoViewReconstruction.h"
#include "wound/WoundMeasurement.h"
#include "wound/WoundMesh.h"
#include "TestWound.h"

using namespace pedis;

namespace {

Eigen::Isometry3d pose(const QJsonValue& rows) {
    Eigen::Matrix4d m;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) m(i, j) = rows.toArray()[i].toArray()[j].toDouble();
    return Eigen::Isometry3d(m);
}

}  // namespace

class TestWoundMeasurement : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;

private slots:
    void againstGroundTruth_data() {
        QTest::addColumn<int>("seed");
        QTest::addColumn<QString>("skinTone");  // "seeded": the seed's own tone
#ifdef PEDIS_WOUND_DARK_SKIN
        // test_wound_dark_skin: the same checks on dark skin (seed 1 is dark; seed 21 is brown,
        // here made dark).
        QTest::newRow("seed 1 (dark)") << 1 << QStringLiteral("seeded");
        QTest::newRow("seed 21, dark") << 21 << QStringLiteral("dark");
#else
        QTest::newRow("seed 21") << 21 << QStringLiteral("seeded");
        QTest::newRow("seed 22") << 22 << QStringLiteral("seeded");
        QTest::newRow("seed 23") << 23 << QStringLiteral("seeded");
#endif
    }

    void againstGroundTruth() {
        QFETCH(int, seed);
        QFETCH(QString, skinTone);
        simulation::wound::WoundSimOptions so = test::smallWoundPhotos();
        so.skinTone = skinTone;
        const QString dir = tmp_.filePath(QString::number(seed) + skinTone);
        const auto sim = simulation::wound::writeWoundSession(dir, so, std::uint64_t(seed));
        QFile f(dir + "/ground_truth.json");
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject gt = QJsonDocument::fromJson(f.readAll()).object();
        const Eigen::Isometry3d T_world_c1 = pose(gt["cameras"].toArray()[0].toObject()["T_world_camera_mm"]);
        const Eigen::Isometry3d T_world_c2 = pose(gt["cameras"].toArray()[1].toObject()["T_world_camera_mm"]);
        const Eigen::Isometry3d T21_true = T_world_c2.inverse() * T_world_c1;

        const wound::WoundSessionFiles s = wound::readWoundSession(dir);
        calibration::ChessboardOptions co;
        const auto cal = calibration::calibrateChessboard(calibration::chessboardPhotos(s.calibrationFolder), co);
        const auto rel = wound::reconstructTwoView(cal.intrinsics, s.photos[0], s.photos[1], s.outline1, wound::TwoViewOptions{});
        QVERIFY(!rel.metric());
        QCOMPARE(rel.T_camera2_camera1.translation().norm(), 1.0);  // baseline units
        wound::MarkerScaleOptions mo;
        mo.session = dir;
        const auto mm = wound::applyMarkerScale(rel, mo);
        QVERIFY(mm.metric());
        const auto dense = wound::denseStereo(mm, wound::DenseStereoOptions{});
        const auto mesh = wound::meshWound(dense, wound::WoundMeshOptions{});
        const auto m = wound::measureWound(dense, mesh, wound::WoundMeasureOptions{});
        QVERIFY(m.metric);

        // Scale error: the distance from camera 1 to the marker's centre, model against truth.
        Eigen::Vector3d centreModel = Eigen::Vector3d::Zero();
        for (const auto& c : mm.markerCorners_camera1) centreModel += c / 4;
        const QJsonArray cw = gt["marker"].toObject()["centre_world_mm"].toArray();
        const Eigen::Vector3d centreTrue = T_world_c1.inverse() * Eigen::Vector3d(cw[0].toDouble(), cw[1].toDouble(), cw[2].toDouble());
        const double scaleErr = centreModel.norm() / centreTrue.norm() - 1;
        const double rotErrDeg = Eigen::AngleAxisd(mm.T_camera2_camera1.linear() * T21_true.linear().transpose()).angle() * 180 / M_PI;
        double side = 0;
        for (int i = 0; i < 4; ++i) side += (mm.markerCorners_camera1[(i + 1) % 4] - mm.markerCorners_camera1[i]).norm() / 4;
        const auto& t = sim.truth;
        qInfo(
            "seed %d (%s skin): scale %+.3f %% (rotation %.3f deg, baseline %+.2f %%, marker side "
            "%.3f mm); area %.3f/%.3f cm2 (%+.2f %%), depth "
            "%.2f/%.2f mm (%+.2f mm), volume %.3f/%.3f cm3 (%+.2f %%), perimeter %.1f/%.1f, length "
            "%.1f/%.1f, width "
            "%.1f/%.1f mm; %d stereo points",
            seed, qPrintable(gt["skin_tone"].toString()), 100 * scaleErr, rotErrDeg,
            100 * (mm.T_camera2_camera1.translation().norm() / T21_true.translation().norm() - 1),
            side, m.area_cm2, t.area_cm2, 100 * (m.area_cm2 / t.area_cm2 - 1), m.maxDepth_mm,
            t.max_depth_mm, m.maxDepth_mm - t.max_depth_mm, m.volume_cm3, t.volume_cm3,
            100 * (m.volume_cm3 / t.volume_cm3 - 1), m.perimeter_mm, t.perimeter_mm, m.length_mm,
            t.length_mm, m.width_mm, t.width_mm, dense.stereoPoints);
        QVERIFY2(std::abs(scaleErr) <= 0.005, "marker scale error above 0.5 %");
        const double sideTrue = gt["marker"].toObject()["side_mm"].toDouble();
        QVERIFY2(std::abs(side / sideTrue - 1) <= 0.005, "triangulated marker side off by more than 0.5 %");
        QVERIFY2(std::abs(m.area_cm2 / t.area_cm2 - 1) <= 0.03, "area not within 3 %");
        QVERIFY2(std::abs(m.maxDepth_mm - t.max_depth_mm) <= 0.5, "maximum depth not within 0.5 mm");
        QVERIFY2(std::abs(m.volume_cm3 / t.volume_cm3 - 1) <= 0.05, "volume not within 5 %");
        // Not acceptance figures, but they must be sensible.
        QVERIFY(std::abs(m.length_mm / t.length_mm - 1) <= 0.05);
        QVERIFY(std::abs(m.width_mm / t.width_mm - 1) <= 0.05);
        QVERIFY(std::abs(m.perimeter_mm / t.perimeter_mm - 1) <= 0.05);
        QCOMPARE(m.kundin_cm2, m.length_mm * m.width_mm / 100 * M_PI / 4);
    }
};

QTEST_GUILESS_MAIN(TestWoundMeasurement)
#include "test_wound_measurement.moc"
