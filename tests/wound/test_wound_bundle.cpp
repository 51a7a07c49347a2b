// Bundle adjustment of the wound photos (BundleAdjustment.h) on a synthetic scene with exact
// ground truth: a shallow bowl of points 200 mm in front of photo 1, four photos round it, the
// observations with 0.3 px of noise and a few gross mismatches in photos 3-4. Photos 3+ start
// 0.5 degrees and 2 mm off, the points 0.5 mm off; the adjustment must bring them back, keep
// photos 1-2 (and so the marker's scale), drop the mismatches and give the same result twice.
// (With the bowl only 50 mm wide at 200 mm, a narrow cone, a resection trades rotation against
// translation: photo 3 then stayed 0.43 degrees off, so the bowl here is 100 mm wide.)
#include <QtTest>

#include <random>

#include "core/Error.h"
#include "wound/BundleAdjustment.h"
#include "wound/WoundData.h"

using namespace pedis;

namespace {

Eigen::Isometry3d lookingAtBowl(double yawDeg, double pitchDeg) {
    // A camera on a sphere of radius 200 mm round the bowl's centre (0, 0, 200), looking at it.
    const Eigen::Vector3d centre(0, 0, 200);
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(yawDeg * M_PI / 180, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(pitchDeg * M_PI / 180, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    Eigen::Isometry3d T_1_k = Eigen::Isometry3d::Identity();  // camera k in the camera-1 frame
    T_1_k.linear() = R;
    T_1_k.translation() = centre - R * Eigen::Vector3d(0, 0, 200);
    return T_1_k.inverse();
}

struct Scene {
    wound::TwoViewReconstruction truth, start;
    int mismatches = 0;
};

Scene makeScene(int photos) {
    Scene s;
    wound::TwoViewReconstruction& r = s.truth;
    r.intrinsics.width = 1600;
    r.intrinsics.height = 1200;
    r.intrinsics.fx = r.intrinsics.fy = 2000;
    r.intrinsics.cx = 799.5;
    r.intrinsics.cy = 599.5;
    r.scaleSource = QStringLiteral("marker");
    r.unitsToMm = 1;
    r.T_camera2_camera1 = lookingAtBowl(8, 0);
    const double extra[][2] = {{0, 8}, {-6, -6}};
    for (int k = 2; k < photos; ++k) {
        wound::ExtraView e;
        e.T_camera_camera1 = lookingAtBowl(extra[k - 2][0], extra[k - 2][1]);
        r.extraViews.push_back(e);
    }
    r.pixelsExtra.assign(r.extraViews.size(), {});
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> xy(-50, 50);
    std::normal_distribution<double> noise(0, 0.3);
    const Eigen::Matrix3d K = r.intrinsics.K();
    for (int i = 0; i < 600; ++i) {
        const double x = xy(rng), y = xy(rng);
        const Eigen::Vector3d p(x, y, 200 + 0.002 * (x * x + y * y));  // a bowl 10 mm deep
        r.points_camera1.push_back(p);
        for (int k = 0; k < r.viewCount(); ++k) {
            Eigen::Vector2d px =
                (K * (r.pose(k) * p)).hnormalized() + Eigen::Vector2d(noise(rng), noise(rng));
            if (k >= 2 && i % 50 == 7) {  // a mismatch of the tracker
                px += Eigen::Vector2d(25, -15);
                ++s.mismatches;
            }
            if (k == 0)
                r.pixels1.push_back(px);
            else if (k == 1)
                r.pixels2.push_back(px);
            else
                r.pixelsExtra[std::size_t(k - 2)].push_back(px);
        }
    }
    s.start = r;
    std::normal_distribution<double> offset(0, 0.5);
    for (auto& p : s.start.points_camera1)
        p += Eigen::Vector3d(offset(rng), offset(rng), offset(rng));
    for (auto& e : s.start.extraViews) {
        Eigen::Isometry3d d = Eigen::Isometry3d::Identity();
        d.linear() = Eigen::AngleAxisd(0.5 * M_PI / 180, Eigen::Vector3d(1, 2, 0).normalized())
                         .toRotationMatrix();
        d.translation() = Eigen::Vector3d(2, -1, 0.5).normalized() * 2;
        e.T_camera_camera1 = d * e.T_camera_camera1;
    }
    return s;
}

double rotationDeg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    return Eigen::AngleAxisd(a.linear() * b.linear().transpose()).angle() * 180 / M_PI;
}

double centreMm(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    return (a.inverse().translation() - b.inverse().translation()).norm();
}

}  // namespace

class TestWoundBundle : public QObject {
    Q_OBJECT
  private slots:
    void bringsFurtherPhotosBack() {
        const Scene s = makeScene(4);
        const wound::TwoViewReconstruction out =
            wound::bundleAdjust(s.start, wound::BundleAdjustmentOptions{});
        const wound::BundleReport& b = out.bundle;
        QVERIFY(b.run);
        QCOMPARE(b.photos, 4);
        QVERIFY2(
            b.finalRms_px < 0.5 && b.finalRms_px < b.initialRms_px,
            qPrintable(QStringLiteral("rms %1 -> %2 px").arg(b.initialRms_px).arg(b.finalRms_px)));
        qInfo("rms %.3f -> %.3f px, %d iterations (%s), %d dropped", b.initialRms_px, b.finalRms_px,
              b.iterations, qPrintable(b.note), b.droppedObservations);
        QVERIFY(b.iterations >= 1);
        // Photo 1 and the marker-posed photo 2 held.
        QVERIFY(out.T_camera2_camera1.isApprox(s.start.T_camera2_camera1, 1e-12));
        for (int k = 2; k < 4; ++k) {
            const double before = rotationDeg(s.start.pose(k), s.truth.pose(k)),
                         after = rotationDeg(out.pose(k), s.truth.pose(k));
            const double beforeMm = centreMm(s.start.pose(k), s.truth.pose(k)),
                         afterMm = centreMm(out.pose(k), s.truth.pose(k));
            qInfo("photo %d: %.3f deg %.2f mm -> %.4f deg %.3f mm", k + 1, before, beforeMm, after,
                  afterMm);
            QVERIFY2(
                after < 0.1 && afterMm < 0.5 && after < before / 4 && afterMm < beforeMm / 4,
                qPrintable(
                    QStringLiteral("photo %1: %2 deg, %3 mm").arg(k + 1).arg(after).arg(afterMm)));
        }
        // The mismatched points go (their photo-1/2 residuals grow), the good ones stay.
        QVERIFY2(
            b.removedPoints + b.droppedObservations >= s.mismatches / 2 &&
                b.removedPoints <= s.mismatches / 2 + 5,
            qPrintable(QStringLiteral("%1 points removed, %2 observations dropped, %3 mismatches")
                           .arg(b.removedPoints)
                           .arg(b.droppedObservations)
                           .arg(s.mismatches)));
        QCOMPARE(int(out.points_camera1.size()), b.points - b.removedPoints);
        double err = 0;
        for (std::size_t i = 0; i < out.points_camera1.size(); ++i)
            for (std::size_t j = 0; j < s.start.pixels1.size(); ++j)
                if (out.pixels1[i] == s.start.pixels1[j])
                    err += (out.points_camera1[i] - s.truth.points_camera1[j]).norm() /
                           double(out.points_camera1.size());
        QVERIFY2(err < 0.3, qPrintable(QStringLiteral("points %1 mm off on average").arg(err)));
        // The same twice (one solver thread).
        const wound::TwoViewReconstruction again =
            wound::bundleAdjust(s.start, wound::BundleAdjustmentOptions{});
        QVERIFY(again.extraViews[0].T_camera_camera1.matrix() ==
                out.extraViews[0].T_camera_camera1.matrix());
        QVERIFY(again.points_camera1 == out.points_camera1);
    }

    void baselineModeKeepsTheScale() {
        const Scene s = makeScene(3);
        wound::BundleAdjustmentOptions o;
        o.pair = QStringLiteral("baseline");
        const wound::TwoViewReconstruction out = wound::bundleAdjust(s.start, o);
        QVERIFY(out.bundle.run);
        QVERIFY(qAbs(out.T_camera2_camera1.translation().norm() -
                     s.start.T_camera2_camera1.translation().norm()) < 1e-9);
    }

    void twoPhotosPassThrough() {
        const Scene s = makeScene(2);
        const wound::TwoViewReconstruction out =
            wound::bundleAdjust(s.start, wound::BundleAdjustmentOptions{});
        QVERIFY(!out.bundle.run);
        QVERIFY(out.bundle.note.contains("2 photos"));
        QVERIFY(out.points_camera1 == s.start.points_camera1);
    }
};

QTEST_GUILESS_MAIN(TestWoundBundle)
#include "test_wound_bundle.moc"
