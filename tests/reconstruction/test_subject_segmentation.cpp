// Floor and subject found in the data (issue 19 part 2), against the truth of synthetic camera
// clouds: the parametric phantom's two feet sampled into points, yawed (-25/+30 degrees, splayed,
// parallel, both turned), 20-150 mm apart, off-centre, with legs up to 400 mm, a box and a floating
// object in the background, stray points, and a floor that each view sees tilted by 3 degrees and
// lifted by 8 mm. Per view: the floor fitted within 0.2 degrees and 0.5 mm; both feet found with
// the right side (rig and anatomy mode), no clutter kept, the legs cut at the rule's height; the
// refusals (one foot, feet touching, no floor); the same clouds give the same split.
#include <QtTest>
#include <cmath>
#include <random>

#include "geometry/PointIndex.h"
#include "reconstruction/rgbd/FeetRegistration.h"
#include "simulation/FootPhantom.h"

using namespace pedis;
using namespace pedis::reconstruction;

namespace {

constexpr double kDeg = M_PI / 180;
constexpr double kTilt_deg = 3, kLift_mm = 8;

struct Sample {
    std::vector<Eigen::Vector3f> p, n;
};

Eigen::Matrix3f yaw(double deg) {  // +Z towards +X for deg > 0
    return Eigen::AngleAxisf(float(deg * kDeg), Eigen::Vector3f::UnitY()).toRotationMatrix();
}

/// The right-foot-local phantom (pternion at the origin, medial +X) sampled by area, about one
/// point per 3 mm², with a leg (the phantom's ankle ellipse) from 100 to 400 mm.
Sample rightFootWithLeg(const simulation::FootPhantomParams& params) {
    const geometry::TriangleMesh mesh = simulation::makeRightFootLocal(params);
    Sample s;
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u01(0, 1);
    for (const auto& t : mesh.triangles) {
        const Eigen::Vector3f a = mesh.vertices_mm[t[0]], b = mesh.vertices_mm[t[1]], c = mesh.vertices_mm[t[2]];
        const Eigen::Vector3f cr = (b - a).cross(c - a);
        const float area = 0.5f * cr.norm();
        if (area <= 0) continue;
        const float expected = area / 3.0f;
        int k = int(expected);
        if (u01(rng) < expected - float(k)) ++k;
        for (int i = 0; i < k; ++i) {
            float r1 = u01(rng), r2 = u01(rng);
            if (r1 + r2 > 1) r1 = 1 - r1, r2 = 1 - r2;
            s.p.push_back(a + r1 * (b - a) + r2 * (c - a));
            s.n.push_back(cr.normalized());
        }
    }
    const double sx = params.footWidth_mm / 100, L = params.footLength_mm;
    const double cx = 2 * sx, cz = 0.245 * L, rx = 31 * sx, rz = 0.14 * L;
    for (double y = 100; y <= 400; y += 2.5)
        for (int k = 0; k < 90; ++k) {
            const double a = 2 * M_PI * k / 90;
            s.p.emplace_back(float(cx + rx * std::cos(a)), float(y), float(cz + rz * std::sin(a)));
            s.n.push_back(Eigen::Vector3f(float(std::cos(a) / rx), 0, float(std::sin(a) / rz)).normalized());
        }
    return s;
}

Sample placed(const Sample& local, bool mirror, double yaw_deg, const Eigen::Vector3f& t) {
    Sample s;
    const Eigen::Matrix3f R = yaw(yaw_deg);
    for (std::size_t i = 0; i < local.p.size(); ++i) {
        Eigen::Vector3f p = local.p[i], n = local.n[i];
        if (mirror) p.x() = -p.x(), n.x() = -n.x();
        s.p.push_back(R * p + t);
        s.n.push_back(R * n);
    }
    return s;
}

/// Smallest horizontal distance between two feet (every 9th point below 120 mm of each, about
/// 5 mm apart; the legs stand inside the feet's outlines).
double gapOf(const Sample& a, const Sample& b) {
    std::vector<Eigen::Vector2f> pa, pb;
    for (std::size_t i = 0; i < a.p.size(); i += 9)
        if (a.p[i].y() < 120) pa.emplace_back(a.p[i].x(), a.p[i].z());
    for (std::size_t j = 0; j < b.p.size(); j += 9)
        if (b.p[j].y() < 120) pb.emplace_back(b.p[j].x(), b.p[j].z());
    double best = 1e9;
    for (const auto& p : pa)
        for (const auto& q : pb) best = std::min(best, double((p - q).norm()));
    return best;
}

struct Scene {
    Sample left, right, box, floating;
    std::vector<Eigen::Vector3f> stray;
    double footLength_mm = 0;
};

/// Two feet (pternions at z = -130, each foot yawed about its pternion) placed `gap_mm` apart
/// (closest approach; negative: pressed into each other), then the whole stance moved by `offset`.
Scene makeScene(const Sample& local, double footLength, double yawRight, double yawLeft, double gap_mm,
                const Eigen::Vector3f& offset, bool withLeft = true, bool withRight = true) {
    Scene s;
    s.footLength_mm = footLength;
    const auto at = [&](double dx) {
        return std::pair{placed(local, true, yawLeft, Eigen::Vector3f(float(dx), 0, -130) + offset),
                         placed(local, false, yawRight, Eigen::Vector3f(float(-dx), 0, -130) + offset)};
    };
    // Half separation of the pternions for the gap; a negative gap presses the feet that far
    // into each other from their first contact.
    double lo = 0, hi = 200;
    for (int i = 0; i < 16; ++i) {  // to 0.003 mm
        const double mid = 0.5 * (lo + hi);
        const auto [l, r] = at(mid);
        (gapOf(l, r) < std::max(gap_mm, 0.5) ? lo : hi) = mid;
    }
    auto [l, r] = at(gap_mm < 0 ? hi + gap_mm / 2 : hi);
    if (withLeft) s.left = l;
    if (withRight) s.right = r;
    // Background: a 100 mm box standing on the floor, a floating object, stray points.
    for (float a = -50; a <= 50; a += 3)
        for (float b = -50; b <= 50; b += 3) {
            const Eigen::Vector3f c(-260, 50, 280);
            s.box.p.push_back(c + Eigen::Vector3f(a, 50, b)), s.box.n.emplace_back(0, 1, 0);
            s.box.p.push_back(c + Eigen::Vector3f(-50, a, b)), s.box.n.emplace_back(-1, 0, 0);
            s.box.p.push_back(c + Eigen::Vector3f(50, a, b)), s.box.n.emplace_back(1, 0, 0);
            s.box.p.push_back(c + Eigen::Vector3f(a, b, -50)), s.box.n.emplace_back(0, 0, -1);
            s.box.p.push_back(c + Eigen::Vector3f(a, b, 50)), s.box.n.emplace_back(0, 0, 1);
            if (std::abs(a) <= 30 && std::abs(b) <= 30) {  // a 60 mm plate at y = 120 (not on the floor)
                s.floating.p.emplace_back(250 + a, 120, -280 + b), s.floating.n.emplace_back(0, 1, 0);
            }
        }
    // Stray points away from the feet and legs (20 mm or more: isolated, never a foot's).
    std::vector<Eigen::Vector3f> feet = s.left.p;
    feet.insert(feet.end(), s.right.p.begin(), s.right.p.end());
    const geometry::PointIndex near(feet);
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> ux(-380, 380), uy(5, 300);
    while (s.stray.size() < 150) {
        const Eigen::Vector3f p(ux(rng), uy(rng), ux(rng));
        if (near.nearest(p, 20.f) < 0) s.stray.push_back(p);
    }
    return s;
}

/// The view's pose error: tilted by 3 degrees about a horizontal axis that turns with the view,
/// lifted by 8 mm (T_nominal_true).
Eigen::Isometry3f viewError(int c) {
    const double a = (30 + 70 * c) * kDeg;
    Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
    T.linear() = Eigen::AngleAxisf(float(kTilt_deg * kDeg), Eigen::Vector3f(float(std::cos(a)), 0, float(std::sin(a))))
                     .toRotationMatrix();
    T.translation() = Eigen::Vector3f(0, float(kLift_mm), 0);
    return T;
}

/// Four cameras around the stance (radius 500 mm, 150 mm high); each sees the surface facing it,
/// the floor (7 mm grid, 0.3 mm noise) unless `floorless`, through its pose error.
geometry::CameraClouds camerasOf(const Scene& s, bool floorless = false, int viewWithoutFloor = -1) {
    geometry::CameraClouds cc;
    std::mt19937 rng(5);
    std::normal_distribution<float> noise(0, 0.3f);
    for (int c = 0; c < 4; ++c) {
        const double az = (45 + 90 * c) * kDeg;
        const Eigen::Vector3f cam(float(500 * std::sin(az)), 150, float(500 * std::cos(az)));
        const Eigen::Isometry3f T = viewError(c);
        geometry::PointCloud cloud;
        for (const Sample* part : {&s.left, &s.right, &s.box, &s.floating})
            for (std::size_t i = 0; i < part->p.size(); ++i)
                if (part->n[i].dot((cam - part->p[i]).normalized()) > 0.1f) cloud.points_mm.push_back(T * part->p[i]);
        for (const auto& p : s.stray) cloud.points_mm.push_back(T * p);
        if (!floorless && c != viewWithoutFloor)
            for (float x = -350; x <= 350; x += 7)
                for (float z = -350; z <= 350; z += 7) cloud.points_mm.push_back(T * Eigen::Vector3f(x, noise(rng), z));
        cc.clouds.push_back(std::move(cloud));
        cc.cameras.push_back(QStringLiteral("camera_%1").arg(c + 1));
    }
    return cc;
}

QString refusal(const geometry::CameraClouds& cc, const SplitFeetOptions& o) {
    try {
        splitFeet(cc, o);
    } catch (const Error& e) {
        qInfo("%s", qPrintable(e.message()));
        return e.message();
    }
    return {};
}

}  // namespace

class TestSubjectSegmentation : public QObject {
    Q_OBJECT
    Sample local_;
    double L_ = 0;

private slots:
    void initTestCase() {
        simulation::FootPhantomParams p;
        p.voxel_mm = 2;
        L_ = p.footLength_mm;
        local_ = rightFootWithLeg(p);
        QVERIFY(local_.p.size() > 20000);
    }

    void floorSubjectAndSides_data() {
        QTest::addColumn<QString>("sideBy");
        QTest::addColumn<double>("yawRight");
        QTest::addColumn<double>("yawLeft");
        QTest::addColumn<double>("gap");
        QTest::addColumn<float>("offsetX");
        QTest::addColumn<float>("offsetZ");
        for (const double gap : {20.0, 60.0, 150.0}) {
            QTest::newRow(qPrintable(QStringLiteral("anatomy splayed %1 mm off-centre").arg(gap)))
                << QStringLiteral("anatomy") << -25.0 << 30.0 << gap << 70.f << -40.f;
            QTest::newRow(qPrintable(QStringLiteral("rig splayed %1 mm").arg(gap)))
                << QStringLiteral("rig") << -25.0 << 30.0 << gap << 0.f << 20.f;
        }
        QTest::newRow("anatomy parallel 60 mm") << QStringLiteral("anatomy") << 0.0 << 0.0 << 60.0 << -90.f << 30.f;
        QTest::newRow("anatomy both turned 40 mm") << QStringLiteral("anatomy") << 20.0 << 25.0 << 40.0 << 50.f << 60.f;
        QTest::newRow("anatomy toes in 60 mm") << QStringLiteral("anatomy") << 15.0 << -15.0 << 60.0 << 0.f << 0.f;
    }
    void floorSubjectAndSides() {
        QFETCH(QString, sideBy);
        QFETCH(double, yawRight);
        QFETCH(double, yawLeft);
        QFETCH(double, gap);
        QFETCH(float, offsetX);
        QFETCH(float, offsetZ);
        const Scene s = makeScene(local_, L_, yawRight, yawLeft, gap, Eigen::Vector3f(offsetX, 0, offsetZ));
        const double measuredGap = gapOf(s.left, s.right);
        QVERIFY2(std::abs(measuredGap - gap) < 1.5, qPrintable(QString::number(measuredGap)));
        SplitFeetOptions o;
        o.floorMode = QStringLiteral("fit");  // the scenes have a floor
        o.sideBy = sideBy;
        o.effectiveArea_mm = 640;  // rig mode: the splayed stance inside the area
        const SplitFeet split = splitFeet(camerasOf(s), o);

        // Floor per view: 3 degrees, 8 mm.
        QCOMPARE(int(split.subject.floors.size()), 4);
        for (const FloorPlane& f : split.subject.floors) {
            qInfo("floor: tilt %.3f deg, height %.3f mm, %zu inliers", f.tilt_deg, f.height_mm, f.inliers);
            QVERIFY(f.found);
            QVERIFY(std::abs(f.tilt_deg - kTilt_deg) < 0.2);
            QVERIFY(std::abs(f.height_mm - kLift_mm) < 0.5);
        }
        QVERIFY(split.subject.common.found);
        QVERIFY(std::abs(split.subject.common.height_mm - kLift_mm) < 0.5);

        // Sides: every kept point's nearest truth point is of its own foot; nothing else kept.
        std::vector<Eigen::Vector3f> truth = s.left.p;
        truth.insert(truth.end(), s.right.p.begin(), s.right.p.end());
        const geometry::PointIndex index(truth);
        std::size_t wrong = 0, far = 0, kept = 0;
        double top = 0;
        for (int side = 0; side < 2; ++side)
            for (const auto& view : side == 0 ? split.left : split.right)
                for (const auto& p : view.points_mm) {
                    ++kept;
                    top = std::max(top, double(p.y()));
                    float d2 = 0;
                    const int j = index.nearest(p, 3.f, &d2);
                    if (j < 0) { ++far; continue; }
                    const bool truthLeft = std::size_t(j) < s.left.p.size();
                    if (truthLeft != (side == 0)) ++wrong;
                }
        qInfo("%zu points kept, %zu on the wrong foot, %zu not on a foot; %zu clutter, %zu leg, %d clusters dropped",
              kept, wrong, far, split.subject.droppedClutter, split.subject.droppedLeg, split.subject.clustersDropped);
        QVERIFY(kept > 20000);
        QCOMPARE(wrong, std::size_t(0));
        QCOMPARE(far, std::size_t(0));  // no point of the box, the plate or the stray points
        QVERIFY(split.subject.droppedClutter >= s.stray.size());
        QVERIFY(split.subject.droppedLeg > 1000);

        // The legs cut at half the foot's own length (the sole outline's extent, a few mm short
        // of the phantom's length: its heel and toe tip rise above the floor).
        QCOMPARE(int(split.subject.feet.size()), 2);
        QCOMPARE(split.subject.feet[0].side, QStringLiteral("left"));
        QCOMPARE(split.subject.feet[1].side, QStringLiteral("right"));
        for (const FootSegment& f : split.subject.feet) {
            qInfo("%s foot: length %.1f mm, yaw %.1f deg, cut %.1f mm, side confidence %.2f (%s)", qPrintable(f.side),
                  f.length_mm, f.yaw_deg, f.ankleCut_mm, f.sideConfidence, qPrintable(f.sideReason));
            QVERIFY(std::abs(f.ankleCut_mm - o.ankleCutFraction * L_) < 4);
            QVERIFY(f.sideConfidence > 0.5);
            const double yawTruth = f.side == QLatin1String("left") ? yawLeft : yawRight;
            QVERIFY(std::abs(f.yaw_deg - yawTruth) < 8);  // heel to toe, not toe to heel
        }
        QVERIFY(top <= std::max(split.subject.feet[0].ankleCut_mm, split.subject.feet[1].ankleCut_mm) + 1e-3);
    }

    void heelsTogetherAreSplitByTheLegs() {
        // Heels 1 mm apart, toes out: one cluster; the legs split it.
        const Scene s = makeScene(local_, L_, -25, 30, 1, Eigen::Vector3f(30, 0, 0));
        SplitFeetOptions o;
        o.floorMode = QStringLiteral("fit");  // the scenes have a floor
        o.sideBy = QStringLiteral("anatomy");
        const SplitFeet split = splitFeet(camerasOf(s), o);
        QCOMPARE(int(split.subject.feet.size()), 2);
        QVERIFY(split.subject.notes.join(' ').contains("split by their legs"));
        std::vector<Eigen::Vector3f> truth = s.left.p;
        truth.insert(truth.end(), s.right.p.begin(), s.right.p.end());
        const geometry::PointIndex index(truth);
        std::size_t wrong = 0, kept = 0;
        for (int side = 0; side < 2; ++side)
            for (const auto& view : side == 0 ? split.left : split.right)
                for (const auto& p : view.points_mm) {
                    ++kept;
                    const int j = index.nearest(p, 3.f);
                    if (j >= 0 && (std::size_t(j) < s.left.p.size()) != (side == 0)) ++wrong;
                }
        qInfo("heels together: %zu points kept, %zu on the wrong foot", kept, wrong);
        QVERIFY(kept > 20000);
        // Only in the contact zone (the heels touch over their lower 50 mm; 0.6 % of the seeds
        // in a prototype of this scene).
        QVERIFY(double(wrong) < 0.012 * double(kept));
        QCOMPARE(split.subject.feet[0].side, QStringLiteral("left"));
        for (const FootSegment& f : split.subject.feet) QVERIFY(std::abs(f.ankleCut_mm - 0.5 * L_) < 4);
    }

    void levellingPutsTheFloorOnYZero() {
        // A floor tilted by 3 degrees and lifted by 8 mm (viewError), with 0.3 mm noise.
        std::mt19937 rng(3);
        std::normal_distribution<float> noise(0, 0.3f);
        const Eigen::Isometry3f T = viewError(1);
        std::vector<Eigen::Vector3f> pts;
        for (float x = -300; x <= 300; x += 6)
            for (float z = -300; z <= 300; z += 6) pts.push_back(T * Eigen::Vector3f(x, noise(rng), z));
        const FloorPlane f = fitFloor(pts, SubjectOptions{});
        QVERIFY(f.found);
        QVERIFY(std::abs(f.tilt_deg - kTilt_deg) < 0.05 && std::abs(f.height_mm - kLift_mm) < 0.1);
        const Eigen::Isometry3f L = levelling(f);
        for (const Eigen::Vector3f& q : {Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(250, 0, -250), Eigen::Vector3f(-250, 0, 100)})
            QVERIFY(std::abs((L * (T * q)).y()) < 0.2);  // the true floor lands on y = 0
        // Out of the tolerance (a floor tilted 12 degrees with 2 allowed, or 80 mm up): not found,
        // with a reason. (A floor only a little steeper than allowed still holds a strip of
        // inliers at the allowed tilt, wide enough to count as floor.)
        SubjectOptions narrow;
        narrow.floorMaxTilt_deg = 2;
        std::vector<Eigen::Vector3f> steep;
        const Eigen::AngleAxisf tilt12(12 * float(M_PI) / 180, Eigen::Vector3f::UnitX());
        for (const auto& p : pts) steep.push_back(tilt12 * p);
        QVERIFY(!fitFloor(steep, narrow).found && !fitFloor(steep, narrow).note.isEmpty());
        std::vector<Eigen::Vector3f> high;
        for (const auto& p : pts) high.push_back(p + Eigen::Vector3f(0, 80, 0));
        QVERIFY(!fitFloor(high, SubjectOptions{}).found);
    }

    void viewWithoutFloorKeepsItsPose() {
        const Scene s = makeScene(local_, L_, -25, 30, 60, Eigen::Vector3f(0, 0, 0));
        SplitFeetOptions o;
        o.floorMode = QStringLiteral("fit");  // the scenes have a floor
        o.sideBy = QStringLiteral("anatomy");
        const SplitFeet split = splitFeet(camerasOf(s, false, 2), o);
        QVERIFY(!split.subject.floors[2].found);
        QVERIFY(split.subject.floors[0].found && split.subject.floors[1].found && split.subject.floors[3].found);
        QVERIFY(split.subject.notes.join(' ').contains("camera_3"));
        QCOMPARE(split.subject.feet[0].side, QStringLiteral("left"));
    }

    void refusals() {
        SplitFeetOptions o;
        o.floorMode = QStringLiteral("fit");  // the scenes have a floor
        o.sideBy = QStringLiteral("anatomy");
        // One foot.
        QString m = refusal(camerasOf(makeScene(local_, L_, -25, 30, 60, Eigen::Vector3f::Zero(), false, true)), o);
        QVERIFY2(m.contains("only one foot") && m.contains("left foot"), qPrintable(m));
        // The same clouds as one foot's: kept.
        o.feet = QStringLiteral("right");
        const SplitFeet one = splitFeet(camerasOf(makeScene(local_, L_, -25, 30, 60, Eigen::Vector3f::Zero(), false, true)), o);
        QVERIFY(!one.right.empty() && !one.right[0].points_mm.empty());
        o.feet = QStringLiteral("both");
        // Feet touching side by side (pressed 6 mm together): refused, in rig mode too.
        const geometry::CameraClouds touching = camerasOf(makeScene(local_, L_, 0, 0, -6, Eigen::Vector3f::Zero()));
        m = refusal(touching, o);
        QVERIFY2(m.contains("touch"), qPrintable(m));
        SplitFeetOptions rig;
        rig.floorMode = QStringLiteral("fit");
        m = refusal(touching, rig);
        QVERIFY2(m.contains("touch"), qPrintable(m));
        // No floor in fit mode: the message names the option.
        m = refusal(camerasOf(makeScene(local_, L_, -25, 30, 60, Eigen::Vector3f::Zero()), true), o);
        QVERIFY2(m.contains("register.floor=nominal"), qPrintable(m));
    }

    void deterministic() {
        const geometry::CameraClouds cc = camerasOf(makeScene(local_, L_, -25, 30, 60, Eigen::Vector3f(40, 0, 0)));
        SplitFeetOptions o;
        o.floorMode = QStringLiteral("fit");  // the scenes have a floor
        o.sideBy = QStringLiteral("anatomy");
        const SplitFeet a = splitFeet(cc, o), b = splitFeet(cc, o);
        for (std::size_t v = 0; v < a.left.size(); ++v) {
            QVERIFY(a.left[v].points_mm == b.left[v].points_mm);
            QVERIFY(a.right[v].points_mm == b.right[v].points_mm);
        }
        for (std::size_t v = 0; v < a.subject.floors.size(); ++v)
            QVERIFY(a.subject.floors[v].normal == b.subject.floors[v].normal && a.subject.floors[v].d_mm == b.subject.floors[v].d_mm);
        QCOMPARE(a.subject.feet[0].sideConfidence, b.subject.feet[0].sideConfidence);
    }
};

QTEST_GUILESS_MAIN(TestSubjectSegmentation)
#include "test_subject_segmentation.moc"
