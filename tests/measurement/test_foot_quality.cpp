// The plausibility checks of issue 19 part 6 (measurement/FootQuality.h) on constructed values,
// registration fits and meshes: each flag is raised when it should be and not when it should
// not, with its figures (value, limit), code, foot and message.
#include <QJsonArray>
#include <QtTest>
#include <cmath>

#include "TestMeshes.h"
#include "measurement/FootQuality.h"
#include "measurement/FootReview.h"
#include "measurement/MeasureFootStage.h"
#include "simulation/FootPhantom.h"

using namespace pedis;
using namespace pedis::measurement;

namespace {

/// An adult foot inside every range: W/L 0.385, C1/L 0.95, C2/L 0.82, C3/L 1.12.
FootValues normalFoot() {
    FootValues v;
    v.length_mm = 260;
    v.width_mm = 100;
    v.ballGirth_mm = 247;
    v.instepGirth_mm = 213;
    v.shortHeelGirth_mm = 292;
    return v;
}

geometry::TriangleMesh moved(geometry::TriangleMesh m, const Eigen::Vector3f& by) {
    for (auto& v : m.vertices_mm) v += by;
    return m;
}

}  // namespace

class TestFootQuality : public QObject {
    Q_OBJECT
  private slots:
    void lengthAsymmetry() {
        const FootQualityOptions o;
        QVERIFY(!lengthAsymmetryFlag(260, 268, o));  // 8.0 mm is not more than 8 mm
        QVERIFY(!lengthAsymmetryFlag(268, 260, o));
        const auto f = lengthAsymmetryFlag(260, 273, o);  // a foot scaled by 1.05
        QVERIFY(f);
        QCOMPARE(f->code, QString("length_asymmetry"));
        QCOMPARE(f->severity, QString("warning"));
        QCOMPARE(f->foot, QString("both"));
        QCOMPARE(f->value, 13.0);
        QCOMPARE(f->limit, 8.0);
        QVERIFY2(f->message.contains("13.0 mm") && f->message.contains("8.0 mm"), qPrintable(f->message));
        QVERIFY(f->figures().contains("13.0") && f->figures().contains("8.0"));
        // The limit is an option; a missing foot (length 0) is no asymmetry.
        FootQualityOptions strict;
        strict.maxLengthAsymmetry_mm = 2;
        QVERIFY(lengthAsymmetryFlag(260, 263, strict));
        QVERIFY(!lengthAsymmetryFlag(0, 263, o));
    }

    void ratiosInsideTheAdultRanges() {
        QVERIFY(ratioFlags("left", normalFoot(), {}).isEmpty());
        // Just inside each widened bound: still no flag.
        const FootQualityOptions o;
        FootValues v = normalFoot();
        v.width_mm = 260 * o.widthRatioMin * (1 - o.ratioMargin) + 0.05;
        v.ballGirth_mm = 260 * o.ballRatioMax * (1 + o.ratioMargin) - 0.05;
        QVERIFY(ratioFlags("left", v, o).isEmpty());
        // A girth not found (0) is not a ratio; a foot without a length has no ratios.
        v = normalFoot();
        v.instepGirth_mm = 0;
        QVERIFY(ratioFlags("left", v, o).isEmpty());
        v.length_mm = 0;
        v.width_mm = 10;
        QVERIFY(ratioFlags("left", v, o).isEmpty());
    }

    void ratiosOutsideTheAdultRanges_data() {
        QTest::addColumn<QString>("field");
        QTest::addColumn<double>("value_mm");
        QTest::addColumn<QString>("quantity");
        QTest::addColumn<bool>("below");
        QTest::newRow("narrow") << QString("width") << 80.0 << QString("width_length_ratio") << true;
        QTest::newRow("wide") << QString("width") << 120.0 << QString("width_length_ratio") << false;
        QTest::newRow("thin ball") << QString("ball") << 195.0 << QString("ball_girth_length_ratio") << true;
        QTest::newRow("thick ball") << QString("ball") << 300.0 << QString("ball_girth_length_ratio") << false;
        QTest::newRow("thin instep") << QString("instep") << 180.0 << QString("instep_girth_length_ratio") << true;
        QTest::newRow("thick instep") << QString("instep") << 320.0 << QString("instep_girth_length_ratio") << false;
        QTest::newRow("short heel") << QString("heel") << 240.0 << QString("short_heel_girth_length_ratio") << true;
        QTest::newRow("long heel") << QString("heel") << 417.0 << QString("short_heel_girth_length_ratio") << false;
    }
    void ratiosOutsideTheAdultRanges() {
        QFETCH(QString, field);
        QFETCH(double, value_mm);
        QFETCH(QString, quantity);
        QFETCH(bool, below);
        const FootQualityOptions o;
        FootValues v = normalFoot();
        double lo = 0, hi = 0;
        if (field == "width") v.width_mm = value_mm, lo = o.widthRatioMin, hi = o.widthRatioMax;
        if (field == "ball") v.ballGirth_mm = value_mm, lo = o.ballRatioMin, hi = o.ballRatioMax;
        if (field == "instep") v.instepGirth_mm = value_mm, lo = o.instepRatioMin, hi = o.instepRatioMax;
        if (field == "heel") v.shortHeelGirth_mm = value_mm, lo = o.heelRatioMin, hi = o.heelRatioMax;
        const QList<QualityFlag> flags = ratioFlags("right", v, o);
        QCOMPARE(flags.size(), 1);
        const QualityFlag& f = flags.first();
        QCOMPARE(f.code, QString("ratio_out_of_range"));
        QCOMPARE(f.foot, QString("right"));
        QCOMPARE(f.quantity, quantity);
        QVERIFY(std::abs(f.value - value_mm / 260) < 1e-12);
        const double limit = below ? lo * (1 - o.ratioMargin) : hi * (1 + o.ratioMargin);
        QVERIFY(std::abs(f.limit - limit) < 1e-12);
        QVERIFY(below ? f.value < f.limit : f.value > f.limit);
        QVERIFY2(f.message.contains(QString::number(f.value, 'f', 3)) &&
                     f.message.contains(QString::number(f.limit, 'f', 3)) && f.message.contains("right"),
                 qPrintable(f.message));
        // The margin is an option: wide enough, the same value passes.
        FootQualityOptions lenient = o;
        lenient.ratioMargin = 0.5;
        QVERIFY(ratioFlags("right", v, lenient).isEmpty());
    }

    void ratiosReadTheReviewedValues() {
        // A typed value is what the screen and the file show: the ratio is checked on it.
        FootMeasurements m;
        m.footLength_mm = 260;
        m.footWidth_mm = 100;
        for (GirthResult* g : {&m.ballGirth, &m.instepGirth, &m.shortHeelGirth}) g->valid = true;
        m.ballGirth.convex_mm = 247;
        m.instepGirth.convex_mm = 213;
        m.shortHeelGirth.convex_mm = 292;
        FootReview r = FootReview::fromAutomatic(m);
        QVERIFY(ratioFlags("left", footValues(r), {}).isEmpty());
        QCOMPARE(footValues(r).width_mm, footValues(m).width_mm);
        r.overrides_mm["foot_width"] = 70;
        const QList<QualityFlag> flags = ratioFlags("left", footValues(r), {});
        QCOMPARE(flags.size(), 1);
        QCOMPARE(flags.first().quantity, QString("width_length_ratio"));
        QVERIFY(std::abs(flags.first().value - 70.0 / 260) < 1e-12);
        // An invalid girth of the pipeline is no value.
        m.ballGirth.valid = false;
        QCOMPARE(footValues(m).ballGirth_mm, 0.0);
    }

    void registrationViews() {
        const FootQualityOptions o;
        const std::vector<ViewFit> good = {
            {"camera_1", true, 1.0, 0.0}, {"camera_2", true, 0.6, 0.8},
            {"camera_3", true, 0.5, 1.1}, {"camera_4", true, 0.4, 0.9}};
        QVERIFY(registrationFlags("left", good, 0.1, o).isEmpty());
        // Exactly min_views kept views: no flag.
        std::vector<ViewFit> three = good;
        three[3].converged = false;
        QVERIFY(registrationFlags("left", three, 0.1, o).isEmpty());
        // One not converged and one below min_overlap: two views cover the foot.
        std::vector<ViewFit> two = three;
        two[2].overlap = 0.05;
        QList<QualityFlag> flags = registrationFlags("left", two, 0.1, o);
        QCOMPARE(flags.size(), 1);
        QCOMPARE(flags.first().code, QString("few_views"));
        QCOMPARE(flags.first().foot, QString("left"));
        QCOMPARE(flags.first().value, 2.0);
        QCOMPARE(flags.first().limit, 3.0);
        QVERIFY2(flags.first().message.contains("2 of 4"), qPrintable(flags.first().message));
        // min_overlap decides: the same fits with a threshold of 0.02 count three views.
        QVERIFY(registrationFlags("left", two, 0.02, o).isEmpty());
        // A kept view with a high residual: one flag naming the worst view.
        std::vector<ViewFit> loose = good;
        loose[1].rms_mm = 2.4;
        loose[2].rms_mm = 2.9;
        flags = registrationFlags("right", loose, 0.1, o);
        QCOMPARE(flags.size(), 1);
        QCOMPARE(flags.first().code, QString("high_residual"));
        QCOMPARE(flags.first().value, 2.9);
        QCOMPARE(flags.first().limit, 2.0);
        QCOMPARE(flags.first().detail, QString("camera_3"));
        QVERIFY2(flags.first().message.contains("camera_3") && flags.first().message.contains("2.90"),
                 qPrintable(flags.first().message));
        // The residual of a view that was not kept does not count (its fit was refused).
        std::vector<ViewFit> refused = good;
        refused[0] = {"camera_0", true, 1.0, 0.0};
        refused.push_back({"camera_5", false, 0.3, 2.8});
        QVERIFY(registrationFlags("right", refused, 0.1, o).isEmpty());
        // A refused view does not cover the foot, whatever its overlap (its fit left the bounds).
        std::vector<ViewFit> outOfBounds = three;
        outOfBounds[0].refused = true;
        flags = registrationFlags("left", outOfBounds, 0.1, o);
        QCOMPARE(flags.size(), 1);
        QCOMPARE(flags.first().value, 2.0);
        // Eight views of a turntable with four refused: enough views, but only half of them.
        std::vector<ViewFit> eight;
        for (int i = 1; i <= 8; ++i) eight.push_back({QStringLiteral("view_%1").arg(i), true, 0.6, 1.0, i > 5});
        QVERIFY(registrationFlags("right", eight, 0.1, o).isEmpty());  // 5 of 8
        eight[4].refused = true;
        flags = registrationFlags("right", eight, 0.1, o);
        QCOMPARE(flags.size(), 1);
        QCOMPARE(flags.first().code, QString("few_views"));
        QCOMPARE(flags.first().value, 4.0);
        QCOMPARE(flags.first().limit, 5.0);
        QVERIFY2(flags.first().message.contains("4 of its 8") && flags.first().message.contains("one side"),
                 qPrintable(flags.first().message));
        // The limit is an option.
        FootQualityOptions strict;
        strict.maxViewRms_mm = 1.0;
        QCOMPARE(registrationFlags("right", good, 0.1, strict).size(), 1);
    }

    void soleCoverageIsTheFloorFootprint() {
        // A box 200 x 60 x 80 mm on the floor: its bottom covers 200 x 80 mm², whatever the
        // winding, and its top (60 mm up) and sides count nothing.
        const geometry::TriangleMesh b = test::box(200, 60, 80);
        QCOMPARE(soleCoverage_mm2(b, 5, 2), 16000.0);
        geometry::TriangleMesh flipped = b;
        for (auto& t : flipped.triangles) std::swap(t[1], t[2]);
        QCOMPARE(soleCoverage_mm2(flipped, 5, 2), 16000.0);
        // A doubled surface counts once.
        geometry::TriangleMesh doubled = b;
        for (const auto& t : b.triangles) doubled.triangles.push_back(t);
        QCOMPARE(soleCoverage_mm2(doubled, 5, 2), 16000.0);
        // Off the grid: within the cells along the border.
        const double off = soleCoverage_mm2(moved(b, {0.7f, 0.f, -1.3f}), 5, 2);
        QVERIFY2(std::abs(off - 16000) < 0.03 * 16000, qPrintable(QString::number(off)));
        // Raised above the band: no sole.
        QCOMPARE(soleCoverage_mm2(moved(b, {0, 6, 0}), 5, 2), 0.0);
    }

    void soleMissing() {
        simulation::FootPhantomParams p;
        p.voxel_mm = 3;
        const geometry::TriangleMesh foot = simulation::makeRightFootLocal(p);
        FootValues v = normalFoot();
        v.length_mm = p.footLength_mm;
        v.width_mm = p.footWidth_mm;
        const FootQualityOptions o;
        const double fraction = soleCoverage_mm2(foot, o.soleBand_mm, o.soleCell_mm) / (v.length_mm * v.width_mm);
        qInfo("phantom: sole covers %.3f of L x W", fraction);
        QVERIFY2(!soleFlag("right", foot, v, o), qPrintable(QString::number(fraction)));
        // The same foot open underneath (what a capture without the sole gives before the hole
        // filling): the flag, with the coverage found.
        geometry::TriangleMesh open = foot;
        open.triangles.clear();
        for (const auto& t : foot.triangles) {
            float y = 0;
            for (int k = 0; k < 3; ++k) y += foot.vertices_mm[std::size_t(t[k])].y() / 3;
            if (y > 8) open.triangles.push_back(t);
        }
        const auto f = soleFlag("right", open, v, o);
        QVERIFY(f);
        QCOMPARE(f->code, QString("sole_missing"));
        QCOMPARE(f->foot, QString("right"));
        QCOMPARE(f->quantity, QString("sole_fraction"));
        QVERIFY(f->value < o.minSoleFraction && f->value >= 0);
        QCOMPARE(f->limit, o.minSoleFraction);
        QVERIFY2(f->message.contains("sole"), qPrintable(f->message));
        // A foot with no length or width is not judged.
        QVERIFY(!soleFlag("right", open, FootValues{}, o));
    }

    void jsonAndOptions() {
        QualityReport r;
        QCOMPARE(toJson(r)["ok"].toBool(), true);
        QCOMPARE(toJson(r)["flags"].toArray().size(), 0);
        r.flags << *lengthAsymmetryFlag(260, 273, {});
        r.flags << ratioFlags("left", FootValues{260, 80, 247, 213, 292}, {});
        QVERIFY(!r.ok());
        QCOMPARE(r.flagsOf("both").size(), 1);
        QCOMPARE(r.flagsOf("left").size(), 1);
        QCOMPARE(r.flagsOf("right").size(), 0);
        const QJsonObject j = toJson(r);
        QCOMPARE(j["ok"].toBool(), false);
        const QJsonArray flags = j["flags"].toArray();
        QCOMPARE(flags.size(), 2);
        const QJsonObject first = flags[0].toObject();
        for (const char* key : {"code", "severity", "foot", "quantity", "value", "limit", "message"})
            QVERIFY2(first.contains(key), key);
        QCOMPARE(first["code"].toString(), QString("length_asymmetry"));
        QCOMPARE(first["value"].toDouble(), 13.0);
        QCOMPARE(first["limit"].toDouble(), 8.0);
        // Every threshold is an option of the measure stage (pedis-cli --set stage.key=value).
        MeasureFootOptions m;
        QVERIFY(core::applyVariantMap(m, {{"quality_min_views", 4}, {"quality_max_view_rms_mm", 1.5},
                                          {"quality_width_ratio_min", 0.3}})
                    .isEmpty());
        QCOMPARE(m.minViews, 4);
        QCOMPARE(m.maxViewRms_mm, 1.5);
        QCOMPARE(m.widthRatioMin, 0.3);
        QVERIFY(!core::applyVariantMap(m, {{"quality_min_views", 0}}).isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestFootQuality)
#include "test_foot_quality.moc"
