// Foot measurement (RGB-D document §4.6) against exact ground truth on analytic "feet" built
// in the world frame of the rig (mm, Y up, Z heel to toe, X = Y x Z towards the subject's left,
// sole on y = 0): foot axis angle, L and W (eq. 11-12), girths of known sections (Ramanujan,
// rectangles, convex hulls), the instep search against brute force, left/right mirror symmetry,
// clear errors, measurements.json and the pipeline stage.
#include <vtkCellArray.h>
#include <vtkCutter.h>
#include <vtkMath.h>
#include <vtkPlane.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStripper.h>
#include <QJsonDocument>
#include <QtTest>

#include "FootShapes.h"
#include "measurement/FootMeasurement.h"
#include "measurement/MeasureFootStage.h"
#include "measurement/MeshSection.h"
#include "render/VtkConvert.h"

using namespace pedis;
using namespace pedis::measurement;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

// A pointed right foot: pternion and toe tip are vertices on the F-axis x = 0, the medial
// border (+X) at 35 % of the width W from it, so that the second toe's line (35 % of W from
// the medial border, LandmarkOptions default) is the axis itself.
constexpr double kL = 260, kW = 100, kH = 60, kMedial = 0.35 * kW, kChamfer = 40;

std::vector<Vector2d> pointedFootprint() {
    return {{0, 0},  {kMedial, kChamfer},           {kMedial, kL - kChamfer},
            {0, kL}, {kMedial - kW, kL - kChamfer}, {kMedial - kW, kChamfer}};
}

Vector3d rotY(const Vector3d& p, double deg, const Vector3d& shift) {
    return Eigen::AngleAxisd(deg * M_PI / 180, Vector3d::UnitY()) * p + shift;
}

QString errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.message();
    }
    return {};
}

double maxAbsDiff(const FootMeasurements& a, const FootMeasurements& b) {
    const double d[] = {a.footLength_mm - b.footLength_mm,
                        a.footWidth_mm - b.footWidth_mm,
                        a.metatarsusHeight_mm - b.metatarsusHeight_mm,
                        a.tarsusHeight_mm - b.tarsusHeight_mm,
                        a.talusHeight_mm - b.talusHeight_mm,
                        a.ballGirth.convex_mm - b.ballGirth.convex_mm,
                        a.ballGirth.section_mm - b.ballGirth.section_mm,
                        a.instepGirth.convex_mm - b.instepGirth.convex_mm,
                        a.instepGirth.section_mm - b.instepGirth.section_mm,
                        a.shortHeelGirth.convex_mm - b.shortHeelGirth.convex_mm,
                        a.shortHeelGirth.section_mm - b.shortHeelGirth.section_mm};
    double m = 0;
    for (double v : d) m = std::max(m, std::abs(v));
    return m;
}

void print(const char* what, const FootMeasurements& m) {
    qInfo("%s: %s", what, qPrintable(m.summary()));
    for (const auto& w : m.warnings) qInfo("  warning: %s", qPrintable(w));
}

}  // namespace

class TestFootMeasurement : public QObject {
    Q_OBJECT
  private slots:
    // Steps 2-4 and eq. 11-12 on a foot turned by a known angle, on either half of the platform.
    void axisLengthWidthAreExact_data() {
        QTest::addColumn<double>("angle_deg");
        QTest::addColumn<double>("shift_x_mm");
        QTest::newRow("0 deg") << 0.0 << -100.0;
        QTest::newRow("+8 deg") << 8.0 << -120.0;
        QTest::newRow("-12.5 deg") << -12.5 << 80.0;
        QTest::newRow("+30 deg") << 30.0 << 0.0;
    }
    void axisLengthWidthAreExact() {
        QFETCH(double, angle_deg);
        QFETCH(double, shift_x_mm);
        const Vector3d shift(shift_x_mm, 0, -30);
        const auto mesh = test::rotatedY(test::prism(pointedFootprint(), kH), angle_deg, shift);
        const FootLandmarks lm = detectLandmarks(mesh, FootSide::Right);
        QVERIFY2(std::abs(lm.axisAngle_deg - angle_deg) < 1e-4,
                 qPrintable(QString::number(lm.axisAngle_deg, 'f', 6)));
        // Pternion and second toe tip: the heel and toe edges, centred below the outline height.
        const double yMid = 0.5 * LandmarkOptions{}.outlineHeight_mm;
        QVERIFY((lm.P4 - rotY({0, yMid, 0}, angle_deg, shift)).norm() < 1e-3);
        QVERIFY((lm.P3 - rotY({0, yMid, kL}, angle_deg, shift)).norm() < 1e-3);
        const FootMeasurements m = measureFoot(mesh, lm);
        QVERIFY2(std::abs(m.footLength_mm - kL) < 1e-3,
                 qPrintable(QString::number(m.footLength_mm)));
        QVERIFY2(std::abs(m.footWidth_mm - kW) < 1e-3, qPrintable(QString::number(m.footWidth_mm)));
        QVERIFY(std::abs(m.maxBreadth_mm - kW) < 1e-3);
        // P1 and P2 on the straight medial and lateral borders, at the same station.
        QVERIFY(std::abs(lm.toFootFrame(lm.P1).x() - kMedial) < 1e-3);
        QVERIFY(std::abs(lm.toFootFrame(lm.P2).x() - (kMedial - kW)) < 1e-3);
        QVERIFY(std::abs(lm.toFootFrame(lm.P1).z() - lm.toFootFrame(lm.P2).z()) < 1e-3);
        // Flat top: every height is the prism's.
        QVERIFY(std::abs(m.metatarsusHeight_mm - kH) < 1e-3);
        QVERIFY(std::abs(m.tarsusHeight_mm - kH) < 1e-3);
        // Ball girth (Step 6): the plane P1 P2 P5 is the cross-section W x H.
        QVERIFY(m.ballGirth.valid);
        QVERIFY2(std::abs(m.ballGirth.convex_mm - 2 * (kW + kH)) < 1e-3,
                 qPrintable(QString::number(m.ballGirth.convex_mm, 'f', 6)));
        QVERIFY(std::abs(m.ballGirth.section_mm - 2 * (kW + kH)) < 1e-3);
        // Instep girth (Step 7): the shortest tilted section through P6 is the vertical one.
        QVERIFY2(std::abs(m.instepGirth.convex_mm - 2 * (kW + kH)) < 1e-3,
                 qPrintable(QString::number(m.instepGirth.convex_mm, 'f', 6)));
        // Short heel girth (Step 8): flat top, so P8 is the fallback station; the plane through
        // P4 and P8 containing x' cuts the footprint's rear part [0, z8], stretched along the
        // slope.
        const double z8 = LandmarkOptions{}.ankleFallbackFraction * kL;
        QVERIFY(std::abs(lm.toFootFrame(lm.P8).z() - z8) < 1e-3);
        QVERIFY(!lm.warnings.isEmpty());  // no ankle found; heights do not rise
        const double s = std::sqrt(1 + std::pow((kH - yMid) / z8, 2));
        const double heel = std::hypot(kMedial, kChamfer * s) +
                            std::hypot(kW - kMedial, kChamfer * s) + 2 * (z8 - kChamfer) * s + kW;
        QVERIFY2(std::abs(m.shortHeelGirth.convex_mm - heel) < 1e-3,
                 qPrintable(QString("%1 vs %2")
                                .arg(m.shortHeelGirth.convex_mm, 0, 'f', 6)
                                .arg(heel, 0, 'f', 6)));
        if (angle_deg == 8.0) print("pointed foot, 8 deg", m);
    }

    // A foot-like loft: turning and moving it turns the F-axis by the same angle and changes
    // no measurement.
    void rotationChangesOnlyTheAngle() {
        const auto foot = test::loftFoot(260, test::footLikeProfile());
        const FootLandmarks lm0 = detectLandmarks(foot, FootSide::Right);
        const FootMeasurements m0 = measureFoot(foot, lm0);
        print("loft foot", m0);
        qInfo("loft foot: F-axis %.4f deg, sections ball %.2f instep %.2f short heel %.2f mm",
              lm0.axisAngle_deg, m0.ballGirth.section_mm, m0.instepGirth.section_mm,
              m0.shortHeelGirth.section_mm);
        QVERIFY(m0.ballGirth.valid && m0.instepGirth.valid && m0.shortHeelGirth.valid);
        QVERIFY(m0.metatarsusHeight_mm < m0.tarsusHeight_mm);
        QVERIFY(m0.tarsusHeight_mm < m0.talusHeight_mm);
        for (double angle : {-9.0, 6.5, 21.0}) {
            const auto turned = test::rotatedY(foot, angle, {-95, 0, 40});
            const FootLandmarks lm = detectLandmarks(turned, FootSide::Right);
            QVERIFY2(std::abs(lm.axisAngle_deg - lm0.axisAngle_deg - angle) < 1e-3,
                     qPrintable(QString::number(lm.axisAngle_deg - lm0.axisAngle_deg, 'f', 6)));
            const double d = maxAbsDiff(measureFoot(turned, lm), m0);
            QVERIFY2(d < 0.01, qPrintable(QString::number(d)));
        }
    }

    // Eq. 11-12 by brute force on the loft: the extent of the sole outline along the reported
    // axis, and the breadth of P1 and P2 across it.
    void lengthIsTheExtentAlongTheAxis() {
        const auto foot =
            test::rotatedY(test::loftFoot(250, test::footLikeProfile()), 4, {60, 0, 0});
        const FootLandmarks lm = detectLandmarks(foot, FootSide::Right);
        const FootMeasurements m = measureFoot(foot, lm);
        double lo = 1e9, hi = -1e9;
        for (const auto& v : foot.vertices_mm)
            if (v.y() <= LandmarkOptions{}.outlineHeight_mm) {
                const double z = lm.footAxis.dot(v.cast<double>());
                lo = std::min(lo, z), hi = std::max(hi, z);
            }
        QVERIFY2(std::abs(m.footLength_mm - (hi - lo)) < 1e-3,
                 qPrintable(QString("%1 vs %2").arg(m.footLength_mm).arg(hi - lo)));
        const Vector3d across = Vector3d::UnitY().cross(lm.footAxis);
        QVERIFY(std::abs(m.footWidth_mm - across.dot(lm.P1 - lm.P2)) < 1e-9);
    }

    // A horizontal section of an elliptic cylinder is the ellipse.
    void ellipseSectionMatchesRamanujan() {
        const double a = 45, b = 130;
        const auto cyl = test::ellipticCylinder(a, b, 60, 2000, 140);
        const GirthResult g = girthOfSection(cyl, {0, 30, 140}, {0, 1, 0}, {a, 30, 140});
        QVERIFY(g.valid);
        const double exact = test::ramanujanPerimeter(a, b);
        qInfo("ellipse %g x %g mm: section %.4f, convex %.4f, Ramanujan %.4f mm", a, b,
              g.section_mm, g.convex_mm, exact);
        QVERIFY(std::abs(g.section_mm / exact - 1) < 0.002);
        QVERIFY(std::abs(g.convex_mm / exact - 1) < 0.002);
        QCOMPARE(int(g.curve_mm.size()), 2 * 2000);  // a vertical and a diagonal edge per facet
        for (const auto& p : g.curve_mm) QVERIFY(std::abs(p.y() - 30) < 1e-4);
        // Oblique plane: an ellipse too, with semi-axes a and b / cos(tilt).
        const double tilt = 25 * M_PI / 180;
        const auto tilted =
            girthOfSection(cyl, {0, 30, 140}, {0, std::cos(tilt), std::sin(tilt)}, {a, 30, 140});
        const auto big = test::ellipticCylinder(a, b, 200, 2000, 140);
        const auto t2 =
            girthOfSection(big, {0, 100, 140}, {0, std::cos(tilt), std::sin(tilt)}, {a, 100, 140});
        QVERIFY(t2.valid);
        QVERIFY(std::abs(t2.section_mm / test::ramanujanPerimeter(a, b / std::cos(tilt)) - 1) <
                0.002);
        QVERIFY(tilted.valid);  // cut through the top: shorter than the full ellipse
        QVERIFY(tilted.section_mm < t2.section_mm);
    }

    // A tape bridges a concavity: the convex hull girth is the analytic hull, shorter than the
    // raw section.
    void convexHullBridgesAConcavity() {
        // 100 x 260 footprint with a V notch 20 mm deep and 60 mm long in its medial side.
        const std::vector<Vector2d> fp = {{-50, 0},  {50, 0},   {50, 100}, {30, 130},
                                          {50, 160}, {50, 260}, {-50, 260}};
        const auto mesh = test::prism(fp, 40);
        const GirthResult g = girthOfSection(mesh, {0, 20, 130}, {0, 1, 0}, {0, 20, 0});
        QVERIFY(g.valid);
        const double raw = 2 * 100 + 2 * 260 - 60 + 2 * std::hypot(20.0, 30.0);
        const double hull = 2 * (100 + 260);
        qInfo("notched section: raw %.4f (exact %.4f), convex %.4f (exact %.4f) mm", g.section_mm,
              raw, g.convex_mm, hull);
        QVERIFY(std::abs(g.section_mm - raw) < 1e-3);
        QVERIFY(std::abs(g.convex_mm - hull) < 1e-3);
        QVERIFY(g.convex_mm < g.section_mm);
        QCOMPARE(int(g.hull_mm.size()), 4);
        // A plane that misses the mesh gives no girth.
        QVERIFY(!girthOfSection(mesh, {0, 80, 0}, {0, 1, 0}, {0, 80, 0}).valid);
        QVERIFY(!girthOfSection(mesh, {0, 20, 0}, {0, 0, 0}, {0, 20, 0}).valid);
    }

    // Step 7: the refined search finds the minimum that brute force over Px finds.
    void instepSearchFindsTheMinimum_data() {
        QTest::addColumn<QString>("rule");
        QTest::newRow("transverse") << "transverse";
        QTest::newRow("p6_p7") << "p6_p7";
    }
    void instepSearchFindsTheMinimum() {
        QFETCH(QString, rule);
        const auto foot =
            test::rotatedY(test::loftFoot(260, test::footLikeProfile()), 7, {-80, 0, 0});
        const FootLandmarks lm = detectLandmarks(foot, FootSide::Right);
        MeasureOptions o;
        o.instepRule = rule;
        const FootMeasurements m = measureFoot(foot, lm, o);
        QVERIFY(m.instepGirth.valid);
        // Brute force: Px every 0.1 mm along the sole outline (convex hull of F_XZ on y = 0).
        const auto& hull = lm.soleOutline_xz;
        const Vector3d across = Vector3d::UnitY().cross(lm.footAxis);
        double best = 1e9;
        int n = 0;
        for (std::size_t i = 0; i < hull.size(); ++i) {
            const Vector2d a = hull[i], b = hull[(i + 1) % hull.size()];
            const int steps = std::max(1, int(std::ceil((b - a).norm() / 0.1)));
            for (int k = 0; k < steps; ++k, ++n) {
                const Vector2d q = a + (b - a) * (double(k) / steps);
                const Vector3d px(q.x(), 0, q.y());
                const Vector3d normal = rule == "p6_p7"
                                            ? Vector3d((lm.P7 - lm.P6).cross(px - lm.P6))
                                            : Vector3d(across.cross(px - lm.P6));
                const GirthResult g = girthOfSection(foot, lm.P6, normal, lm.P6);
                if (g.valid) best = std::min(best, g.convex_mm);
            }
        }
        qInfo("instep (%s): search %.4f mm, brute force over %d positions of Px %.4f mm",
              qPrintable(rule), m.instepGirth.convex_mm, n, best);
        QVERIFY(m.instepGirth.convex_mm <= best + 1e-3);
        QVERIFY(m.instepGirth.convex_mm >= best - 0.05);
        // The search's plane goes through P6 (and P7).
        QVERIFY(std::abs(m.instepGirth.planeNormal.dot(lm.P6 - m.instepGirth.planePoint_mm)) <
                1e-9);
        if (rule == "p6_p7")
            QVERIFY(std::abs(m.instepGirth.planeNormal.dot(lm.P7 - lm.P6)) < 1e-6);
        else
            QVERIFY(std::abs(m.instepGirth.planeNormal.dot(across)) < 1e-9);
    }

    // The instep tape goes round the sole: on a humped instep, planes through its top that
    // slope down to the floor far away cut a small cap off the dorsum, which is no girth and
    // must not win the search.
    void instepIgnoresCapsOffTheDorsum() {
        const auto humped = test::loftFoot(260, test::humpedProfile(25), 160, 64, 16);
        const FootLandmarks lm = detectLandmarks(humped, FootSide::Right);
        const FootMeasurements m = measureFoot(humped, lm);
        QVERIFY(m.instepGirth.valid);
        auto lowest = [](const GirthResult& g) {
            double y = 1e9;
            for (const auto& p : g.curve_mm) y = std::min(y, p.y());
            return y;
        };
        QVERIFY(lowest(m.instepGirth) <= MeasureOptions{}.instepSoleReach_mm);
        // Brute force over the tilt, with and without the rule.
        const Vector3d across = Vector3d::UnitY().cross(lm.footAxis);
        double round = 1e9, any = 1e9;
        for (double s = -20; s <= 280; s += 0.25) {
            const Vector3d px = lm.P4 - Vector3d(0, lm.P4.y(), 0) + s * lm.footAxis;
            const GirthResult g = girthOfSection(humped, lm.P6, across.cross(px - lm.P6), lm.P6);
            if (!g.valid) continue;
            any = std::min(any, g.convex_mm);
            if (lowest(g) <= MeasureOptions{}.instepSoleReach_mm)
                round = std::min(round, g.convex_mm);
        }
        qInfo("humped instep: instep %.3f mm; brute force round the sole %.3f mm, any loop %.3f mm",
              m.instepGirth.convex_mm, round, any);
        QVERIFY(any < 0.8 * round);                        // the caps exist...
        QVERIFY(m.instepGirth.convex_mm <= round + 1e-2);  // ...and the search skips them
        QVERIFY(m.instepGirth.convex_mm >= round - 0.05);
    }

    // A left foot is the mirror image of a right foot: same measurements, mirrored landmarks.
    void mirroredFeetMeasureAlike() {
        const auto right =
            test::rotatedY(test::loftFoot(255, test::footLikeProfile()), 5, {-90, 0, 10});
        const auto left = test::mirrorX(right);
        const FootLandmarks lr = detectLandmarks(right, FootSide::Right);
        const FootLandmarks ll = detectLandmarks(left, FootSide::Left);
        const FootMeasurements mr = measureFoot(right, lr), ml = measureFoot(left, ll);
        print("right", mr);
        print("left ", ml);
        const double d = maxAbsDiff(mr, ml);
        QVERIFY2(d < 1e-3, qPrintable(QString::number(d)));
        QVERIFY(std::abs(lr.axisAngle_deg + ll.axisAngle_deg) < 1e-4);
        const Vector3d flip(-1, 1, 1);
        for (auto [a, b] : {std::pair{&lr.P1, &ll.P1},
                            {&lr.P2, &ll.P2},
                            {&lr.P3, &ll.P3},
                            {&lr.P4, &ll.P4},
                            {&lr.P5, &ll.P5},
                            {&lr.P6, &ll.P6},
                            {&lr.P7, &ll.P7},
                            {&lr.P8, &ll.P8}})
            QVERIFY2((a->cwiseProduct(flip) - *b).norm() < 1e-3,
                     qPrintable(QString::number((a->cwiseProduct(flip) - *b).norm())));
        // Anatomy: the big toe side. The right foot's P1 (medial) is towards +X of P2.
        QVERIFY(lr.P1.x() > lr.P2.x());
        QVERIFY(ll.P1.x() < ll.P2.x());
        // Telling the wrong side swaps P1 and P2 (and changes the second toe).
        const FootLandmarks wrong = detectLandmarks(right, FootSide::Left);
        QVERIFY(wrong.P1.x() < wrong.P2.x());
    }

    void sideIsDecidedByPlatformHalfOrByToes() {
        const auto right = test::loftFoot(260, test::footLikeProfile());
        const auto left = test::mirrorX(right);
        QString why;
        // The left foot stands on the +X half (X points to the subject's left).
        QCOMPARE(decideFootSide(test::rotatedY(left, 0, {110, 0, 0}), 15, {}, &why),
                 FootSide::Left);
        QVERIFY2(why.contains("+X"), qPrintable(why));
        QCOMPARE(decideFootSide(test::rotatedY(right, 0, {-110, 0, 0}), 15), FootSide::Right);
        // Across the centre line: by the longest toe, on the medial side.
        QCOMPARE(decideFootSide(right, 200, {}, &why), FootSide::Right);
        QVERIFY2(why.contains("longest toe"), qPrintable(why));
        QCOMPARE(decideFootSide(left, 200), FootSide::Left);
    }

    void badInputGivesClearErrors() {
        const auto foot = test::loftFoot(260, test::footLikeProfile());
        QVERIFY(errorOf([] { detectLandmarks({}, FootSide::Right); }).contains("empty"));
        auto nan = foot;
        nan.vertices_mm[100].y() = std::numeric_limits<float>::quiet_NaN();
        QVERIFY(errorOf([&] { detectLandmarks(nan, FootSide::Right); }).contains("non-finite"));
        const QString up = errorOf([&] {
            detectLandmarks(test::rotatedY(foot, 0, {0, 12, 0}), FootSide::Right);
        });
        QVERIFY2(up.contains("does not stand on the platform") && up.contains("12.0"),
                 qPrintable(up));
        auto scaled = [&](double f) {
            auto m = test::prism(pointedFootprint(), kH);
            for (auto& v : m.vertices_mm) v *= float(f);
            return m;
        };
        const QString small = errorOf([&] { detectLandmarks(scaled(0.4), FootSide::Right); });
        QVERIFY2(small.contains("104.0 mm long") && small.contains("150.0-350.0"),
                 qPrintable(small));
        QVERIFY(errorOf([&] {
                    detectLandmarks(scaled(1.5), FootSide::Right);
                }).contains("390.0 mm long"));
        QVERIFY(
            errorOf([&] { detectLandmarks(scaled(0.001), FootSide::Right); }).contains("metres"));
        auto camera = foot;
        camera.frame = "camera_1";
        QVERIFY(errorOf([&] {
                    detectLandmarks(camera, FootSide::Right);
                }).contains("'camera_1' frame"));
        auto broken = foot;
        broken.triangles[5][1] = int(foot.vertices_mm.size()) + 3;
        QVERIFY(errorOf([&] { detectLandmarks(broken, FootSide::Right); }).contains("corrupt"));
        const QString sideways =
            errorOf([&] { detectLandmarks(test::rotatedY(foot, 80), FootSide::Right); });
        QVERIFY2(sideways.contains("degrees from the platform"), qPrintable(sideways));
        const QString reversed = errorOf([&] {
            detectLandmarks(test::rotatedY(foot, 180, {0, 0, 260}), FootSide::Right);
        });
        QVERIFY2(reversed.contains("heel seems to point towards +Z"), qPrintable(reversed));
        // measureFoot checks its inputs too.
        FootLandmarks lm = detectLandmarks(foot, FootSide::Right);
        lm.P6.x() = std::numeric_limits<double>::infinity();
        QVERIFY(errorOf([&] { measureFoot(foot, lm); }).contains("non-finite"));
        QVERIFY(errorOf([&] { measureFoot({}, lm); }).contains("empty"));
        MeasureOptions o;
        o.instepRule = "nonsense";
        QVERIFY(errorOf([&] {
                    measureFoot(foot, detectLandmarks(foot, FootSide::Right), o);
                }).contains("instep_rule"));
        QVERIFY(errorOf([] { parseFootSide("middle"); }).contains("'left' or 'right'"));
    }

    void jsonRoundTripsAndNamesMissingKeys() {
        const auto foot = test::loftFoot(260, test::footLikeProfile());
        const FootMeasurements m = measureFoot(foot, detectLandmarks(foot, FootSide::Right));
        const QJsonObject json = toJson(m);
        for (const char* key :
             {"foot_length", "foot_width", "ball_girth", "instep_girth", "short_heel_girth",
              "metatarsus_height", "tarsus_height", "talus_height", "ball_girth_section_length",
              "instep_girth_section_length", "short_heel_girth_section_length", "landmarks"})
            QVERIFY2(json.contains(key), key);
        QCOMPARE(json["ball_girth"].toDouble(), m.ballGirth.convex_mm);  // girth = tape
        QCOMPARE(json["ball_girth_section_length"].toDouble(), m.ballGirth.section_mm);
        const QJsonObject lmj = json["landmarks"].toObject();
        for (const char* key :
             {"P1", "P2", "P3", "P4", "P5", "P6", "P7", "P8", "pternion", "longest_toe_tip",
              "metatarsale_tibiale", "metatarsale_fibulare", "instep_point"})
            QVERIFY2(lmj[key].toArray().size() == 3, key);
        QCOMPARE(lmj["pternion"], lmj["P4"]);
        QCOMPARE(lmj["instep_point"], lmj["P6"]);
        const QJsonObject reread = QJsonDocument::fromJson(QJsonDocument(json).toJson()).object();
        const FootMeasurements back = fromJson(reread);
        QVERIFY(maxAbsDiff(back, m) < 1e-9);
        QVERIFY((back.landmarks.P8 - m.landmarks.P8).norm() < 1e-9);
        QVERIFY((back.landmarks.longestToeTip - m.landmarks.longestToeTip).norm() < 1e-9);
        QCOMPARE(back.landmarks.side, FootSide::Right);
        QVERIFY(std::abs(back.landmarks.axisAngle_deg - m.landmarks.axisAngle_deg) < 1e-9);
        // Landmarks read back measure the same (the sole outline is rebuilt from the mesh).
        QVERIFY(maxAbsDiff(measureFoot(foot, back.landmarks), m) < 1e-6);

        QJsonObject noGirth = json;
        noGirth.remove("instep_girth");
        QVERIFY(errorOf([&] { fromJson(noGirth); }).contains("'instep_girth'"));
        QJsonObject badLandmark = json;
        QJsonObject l = lmj;
        l["P7"] = QJsonArray{1, 2};
        badLandmark["landmarks"] = l;
        QVERIFY(errorOf([&] { fromJson(badLandmark); }).contains("'landmarks.P7'"));
        QJsonObject noLandmarks = json;
        noLandmarks.remove("landmarks");
        QVERIFY(errorOf([&] { fromJson(noLandmarks); }).contains("'landmarks'"));
    }

    // A pencil of planes (the instep search's) gives exactly sliceMesh's curves, plane by
    // plane, the axis passing through the surface as P6 does; other planes fall back to it.
    void pencilSlicerGivesSliceMeshCurves() {
        const auto foot = test::rotatedY(test::loftFoot(260, test::footLikeProfile()), 3);
        const auto top = sliceMesh(foot, Vector3d(0, 0, 150), Vector3d::UnitZ());
        QVERIFY(!top.empty());
        Vector3d p6 = top.front().points_mm.front();  // a point on the surface
        for (const auto& c : top)
            for (const auto& p : c.points_mm)
                if (p.y() > p6.y()) p6 = p;
        const Vector3d axis = Vector3d(1, 0.05, 0.1).normalized();
        const PencilSlicer pencil(foot, p6, axis);
        int planes = 0, cut = 0;
        for (double deg = 0; deg < 360; deg += 0.7) {
            const double a = deg * 3.14159265358979323846 / 180;
            const Vector3d u = Eigen::AngleAxisd(a, axis) * axis.unitOrthogonal();
            const Vector3d n = axis.cross(u);
            const auto want = sliceMesh(foot, p6, n), got = pencil.slice(n);
            QCOMPARE(got.size(), want.size());
            for (std::size_t i = 0; i < want.size(); ++i) {
                QCOMPARE(got[i].closed, want[i].closed);
                QVERIFY(got[i].points_mm == want[i].points_mm);
            }
            ++planes, cut += want.empty() ? 0 : 1;
        }
        QVERIFY(cut == planes);  // every plane through a surface point cuts the foot
        const Vector3d tilted = Vector3d(0.2, 1, 0.3).normalized();  // not in the pencil
        const auto want = sliceMesh(foot, p6, tilted), got = pencil.slice(tilted);
        QCOMPARE(got.size(), want.size());
        for (std::size_t i = 0; i < want.size(); ++i)
            QVERIFY(got[i].points_mm == want[i].points_mm);
    }

    // The section is chained through shared edges; it agrees with VTK's cutter and stripper.
    void sectionAgreesWithVtkCutter() {
        const auto foot = test::rotatedY(test::loftFoot(260, test::footLikeProfile()), 3);
        const Vector3d point(5, 40, 150), normal = Vector3d(0.2, 0.3, 1).normalized();
        const auto curves = sliceMesh(foot, point, normal);
        double ours = 0;
        for (const auto& c : curves) ours += polylineLength(c);

        const auto poly = render::meshToPolyData(foot, false).poly;
        auto plane = vtkSmartPointer<vtkPlane>::New();
        plane->SetOrigin(point.data());
        plane->SetNormal(normal.data());
        auto cutter = vtkSmartPointer<vtkCutter>::New();
        cutter->SetInputData(poly);
        cutter->SetCutFunction(plane);
        auto stripper = vtkSmartPointer<vtkStripper>::New();
        stripper->SetInputConnection(cutter->GetOutputPort());
        stripper->JoinContiguousSegmentsOn();
        stripper->Update();
        vtkPolyData* out = stripper->GetOutput();
        double theirs = 0;
        auto lines = out->GetLines();
        lines->InitTraversal();
        vtkIdType n = 0;
        const vtkIdType* ids = nullptr;
        int loops = 0;
        while (lines->GetNextCell(n, ids)) {
            ++loops;
            for (vtkIdType i = 1; i < n; ++i) {
                double a[3], b[3];
                out->GetPoint(ids[i - 1], a);
                out->GetPoint(ids[i], b);
                theirs += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
            }
        }
        qInfo("section length: ours %.6f mm in %d curve(s), vtkCutter+vtkStripper %.6f mm in %d",
              ours, int(curves.size()), theirs, loops);
        QCOMPARE(int(curves.size()), 1);
        QVERIFY(curves[0].closed);
        QVERIFY(std::abs(ours - theirs) < 1e-3);
    }

    void stageMeasuresAndDecidesTheSide() {
        MeasureFootStage stage;
        QCOMPARE(stage.typeName(), QString("measurement.foot"));
        QStringList keys;
        for (const auto& spec : stage.optionSchema()) {
            QVERIFY2(!keys.contains(spec.key), qPrintable(spec.key));
            QVERIFY2(!spec.doc.isEmpty(), qPrintable(spec.key));
            keys << spec.key;
        }
        for (const char* key :
             {"side", "outline_height_mm", "second_toe_fraction", "instep_fraction", "instep_rule",
              "instep_step_mm", "ankle_slope_deg"})
            QVERIFY2(keys.contains(key), key);
        QCOMPARE(stage.options().value("side").toString(), QString("auto"));
        QVERIFY(!stage.setOptions({{"side", "middle"}}).isEmpty());
        QVERIFY(stage.setOptions({{"ball_from_fraction", 0.9}}).isEmpty());
        QVERIFY(stage.validate().contains("ball_from_fraction"));
        QVERIFY(stage.setOptions({{"ball_from_fraction", 0.55}}).isEmpty());
        QVERIFY(stage.validate().isEmpty());

        auto run = [&](const geometry::TriangleMesh& mesh, bool cancel = false) {
            auto data = std::make_shared<geometry::MeshData>();
            data->mesh = mesh;
            core::StageContext ctx("measure", {{"mesh", data}},
                                   std::make_shared<std::atomic_bool>(cancel),
                                   [](double, const QString&) {});
            return std::dynamic_pointer_cast<const FootMeasurementData>(stage.run(ctx));
        };
        const auto right = test::loftFoot(260, test::footLikeProfile());
        const auto onLeftHalf = test::rotatedY(test::mirrorX(right), 0, {100, 0, 0});
        auto out = run(onLeftHalf);
        QVERIFY(out);
        QCOMPARE(out->measurements.landmarks.side, FootSide::Left);
        QVERIFY2(out->summary().startsWith("left foot: L "), qPrintable(out->summary()));
        qInfo("stage: %s; %s", qPrintable(out->sideReason), qPrintable(out->summary()));
        const FootMeasurements direct = measureFoot(right, detectLandmarks(right, FootSide::Right));
        QVERIFY(maxAbsDiff(out->measurements, direct) < 1e-3);

        QVERIFY(stage.setOptions({{"side", "right"}}).isEmpty());
        QCOMPARE(run(right)->measurements.landmarks.side, FootSide::Right);
        QVERIFY_THROWS_EXCEPTION(CancelledError, run(right, true));
    }
};

QTEST_GUILESS_MAIN(TestFootMeasurement)
#include "test_foot_measurement.moc"
