// splitFeet on crafted clouds: the clear errors (one foot only, feet touching, a foot outside the
// effective area, empty and NaN clouds) and the sides (left foot on +X). The crafted clouds have
// no floor: floor=nominal (y = 0 as given), as our rig's "foot" workflow sets it.
#include <QtTest>
#include <limits>

#include "reconstruction/rgbd/FeetRegistration.h"

using namespace pedis;
using namespace pedis::reconstruction;

namespace {
// A box of points (a crude foot): x0..x1, y 2..60, z0..z1, 4 mm grid.
void addBox(geometry::PointCloud& c, float x0, float x1, float z0, float z1) {
    for (float x = x0; x <= x1; x += 4)
        for (float y = 2; y <= 60; y += 4)
            for (float z = z0; z <= z1; z += 4) c.points_mm.emplace_back(x, y, z);
}
geometry::CameraClouds make(const std::function<void(geometry::PointCloud&)>& fill) {
    geometry::CameraClouds cc;
    for (int i = 0; i < 4; ++i) {
        geometry::PointCloud c;
        fill(c);
        cc.clouds.push_back(c);
        cc.cameras.push_back(QStringLiteral("camera_%1").arg(i + 1));
    }
    return cc;
}
SplitFeetOptions nominal() {
    SplitFeetOptions o;
    o.floorMode = QStringLiteral("nominal");
    return o;
}
bool throwsContaining(const geometry::CameraClouds& cc, const QString& word) {
    try {
        splitFeet(cc, nominal());
    } catch (const Error& e) {
        qInfo("%s", qPrintable(e.message()));
        return e.message().contains(word);
    }
    return false;
}
}  // namespace

class TestSplitFeet : public QObject {
    Q_OBJECT
private slots:
    void twoFeetSplitByTheMidPlane() {
        const auto cc = make([](auto& c) {
            addBox(c, 50, 150, -130, 130);
            addBox(c, -150, -50, -130, 130);
            c.points_mm.emplace_back(100, -10, 0);   // reflection: dropped
            c.points_mm.emplace_back(400, 30, 0);    // background: dropped
        });
        const SplitFeet s = splitFeet(cc, nominal());
        QCOMPARE(int(s.left.size()), 4);
        for (int i = 0; i < 4; ++i) {
            QVERIFY(s.left[i].size() > 1000 && s.left[i].size() == s.right[i].size());
            for (const auto& p : s.left[i].points_mm) QVERIFY(p.x() > 0);
            for (const auto& p : s.right[i].points_mm) QVERIFY(p.x() < 0);
        }
        QCOMPARE(int(s.droppedBelow), 4);
        QCOMPARE(int(s.droppedOutside), 4);
    }
    void oneFootOnly() {
        QVERIFY(throwsContaining(make([](auto& c) { addBox(c, 50, 150, -130, 130); }), "only one foot"));
        QVERIFY(throwsContaining(make([](auto& c) { addBox(c, -150, -50, -130, 130); }), "left foot"));
    }
    void feetTouching() {
        QVERIFY(throwsContaining(make([](auto& c) {
                                     addBox(c, 2, 150, -130, 130);
                                     addBox(c, -150, -2, -130, 130);
                                 }),
                                 "touch"));
    }
    void footOutsideTheArea() {
        QVERIFY(throwsContaining(make([](auto& c) {
                                     addBox(c, 50, 150, -100, 205);  // toes beyond z = 180
                                     addBox(c, -150, -50, -130, 130);
                                 }),
                                 "effective area"));
    }
    void emptyAndNaN() {
        QVERIFY(throwsContaining(geometry::CameraClouds{}, "no camera clouds"));
        QVERIFY(throwsContaining(make([](auto&) {}), "empty"));
        QVERIFY(throwsContaining(make([](auto& c) { c.points_mm.emplace_back(0, -5, 0); }), "no foot"));
        QVERIFY(throwsContaining(make([](auto& c) {
                                     addBox(c, 50, 150, -130, 130);
                                     addBox(c, -150, -50, -130, 130);
                                     c.points_mm.emplace_back(std::numeric_limits<float>::quiet_NaN(), 1, 1);
                                 }),
                                 "not a number"));
    }
    void stageDeclaresItsPortsAndDefaults() {
        RegisterFeetStage st;
        QCOMPARE(st.typeName(), QStringLiteral("reconstruction.register_feet"));
        QCOMPARE(st.inputs().first().name, QStringLiteral("clouds"));
        QCOMPARE(st.options().value("effective_area_mm").toDouble(), 360.0);
        QVERIFY(st.validate().isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestSplitFeet)
#include "test_split_feet.moc"
