// The parametric foot phantom: watertight, on the platform, realistic and following its
// parameters; any foot mesh is placed on the platform by itself.
#include <Eigen/Geometry>
#include <QTemporaryDir>
#include <QtTest>

#include "core/AtomicFile.h"
#include "io/MeshIO.h"
#include "measurement/FootMeasurement.h"
#include "simulation/FootPhantom.h"
#include "surface/MeshStages.h"

using namespace pedis;
using namespace pedis::simulation;
using namespace pedis::measurement;

class TestFootPhantom : public QObject {
    Q_OBJECT
private slots:
    void watertightOnThePlatform() {
        const FootPair feet = makeFootPair({});
        for (const auto* m : {&feet.left, &feet.right}) {
            const auto r = surface::checkMesh(*m);
            QVERIFY2(r.watertight(), qPrintable(r.summary()));
            QVERIFY(r.volume_mm3 > 5e5 && r.volume_mm3 < 2e6);  // adult foot below the ankle
            QVERIFY(std::abs(r.bounds.min_mm.y()) < 1e-3);      // sole on y = 0
            QVERIFY(r.bounds.max_mm.y() <= 110.01f);
        }
        const auto l = geometry::boundsOf(feet.left.vertices_mm), r = geometry::boundsOf(feet.right.vertices_mm);
        QVERIFY(l.min_mm.x() > 49 && r.max_mm.x() < -49);  // left on +X, right on -X, 100 mm gap
        QVERIFY(std::abs(l.min_mm.x() - 50) < 0.01f);
    }
    void footLengthFollowsItsParameter_data() {
        QTest::addColumn<double>("length");
        QTest::newRow("220") << 220.0;
        QTest::newRow("255") << 255.0;
        QTest::newRow("300") << 300.0;
    }
    void footLengthFollowsItsParameter() {
        QFETCH(double, length);
        FootPhantomParams p;
        p.footLength_mm = length;
        p.footWidth_mm = 0.385 * length;  // average adult proportion
        p.ballGirth_mm = 0.94 * length;
        const auto m = makeRightFootLocal(p);
        const auto lm = measurement::detectLandmarks(m, measurement::FootSide::Right);
        const auto r = measurement::measureFoot(m, lm);
        QVERIFY2(std::abs(r.footLength_mm - length) < 0.5, qPrintable(r.summary()));
        QVERIFY2(std::abs(r.footWidth_mm - p.footWidth_mm) < 0.5, qPrintable(r.summary()));
        // Adult ranges (Table 1 of the RGB-D document and domain.md), and the girth target.
        QVERIFY2(std::abs(r.ballGirth.convex_mm - p.ballGirth_mm) < 0.05 * p.ballGirth_mm, qPrintable(r.summary()));
        QVERIFY(std::abs(r.tarsusHeight_mm - p.instepHeight_mm) < 0.05 * p.instepHeight_mm);
        QVERIFY(r.metatarsusHeight_mm > 25 && r.metatarsusHeight_mm < 50);
        QVERIFY(r.instepGirth.convex_mm > 0.7 * length && r.instepGirth.convex_mm < 1.2 * length);
        QVERIFY(r.shortHeelGirth.convex_mm > 1.0 * length && r.shortHeelGirth.convex_mm < 1.6 * length);
        qInfo("%s", qPrintable(r.summary()));
    }
    void findsPoseAndSideOfAnyMesh() {
        // A right foot turned and moved arbitrarily is put back on the platform as a right foot.
        FootPhantomParams p;
        p.voxel_mm = 2;
        const auto local = makeRightFootLocal(p);
        geometry::TriangleMesh moved = local;
        const Eigen::Matrix3d R =
            (Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, 1, -0.2).normalized())).toRotationMatrix();
        for (auto& v : moved.vertices_mm) v = (R * v.cast<double>() + Eigen::Vector3d(40, -500, 7)).cast<float>();
        Placement pl;
        try {
            pl = findFootPlacement(moved);
        } catch (const Error& e) {
            QFAIL(qPrintable(e.message()));
        }
        QCOMPARE(pl.side, Foot::Right);
        const Eigen::Matrix3d back = pl.R * R;  // the identity up to a small yaw about Y
        QVERIFY2((back * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitY()).norm() < 0.01,
                 "the sole was not found");
        // The yaw comes from the footprint's minimum-area rectangle, which leans a few degrees
        // from the construction axis; the measurement stage finds the exact F-axis itself.
        QVERIFY2((back * Eigen::Vector3d::UnitZ()).z() > std::cos(7 * M_PI / 180),
                 "heel-to-toe direction off by more than 7 degrees");
        QCOMPARE(findFootPlacement(mirrorX(local)).side, Foot::Left);
    }
    void explicitPoseIsUsedAsGiven() {
        QTemporaryDir dir;
        FootPhantomParams p;
        p.voxel_mm = 2;
        const auto local = makeRightFootLocal(p);  // file frame: heel at the origin
        writeFileAtomically(dir.filePath("pose.txt"), "1 0 0 -150\n0 1 0 0\n0 0 1 -130\n0 0 0 1\n");
        const Eigen::Matrix4d T = io::readPose4x4(dir.filePath("pose.txt"));
        const FootPair pair = placeFootMesh(local, "phantom", T);
        const auto b = geometry::boundsOf(pair.right.vertices_mm);
        QVERIFY(std::abs(b.min_mm.z() + 130) < 1e-3);  // exactly where the pose puts it
        QVERIFY(std::abs(geometry::boundsOf(pair.left.vertices_mm).max_mm.x() - (-geometry::boundsOf(local.vertices_mm).min_mm.x() + 150)) < 1e-3);
        writeFileAtomically(dir.filePath("bad.txt"), "1 2 3");
        QVERIFY_THROWS_EXCEPTION(Error, io::readPose4x4(dir.filePath("bad.txt")));
        writeFileAtomically(dir.filePath("cross.txt"), "1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n");
        QVERIFY_THROWS_EXCEPTION(Error, placeFootMesh(local, "phantom", io::readPose4x4(dir.filePath("cross.txt"))));
    }
    void refusesWhatIsNotAFoot() {
        geometry::TriangleMesh tiny = makeRightFootLocal({});
        for (auto& v : tiny.vertices_mm) v *= 0.001f;  // metres read as mm
        try {
            findFootPlacement(tiny);
            QFAIL("a foot in metres must be refused");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("not one adult foot"), qPrintable(e.message()));
        }
    }
    void placesTheSharedAverageFoot() {
        const QString path = PEDIS_SHARED_DATA "/feet/average_foot_size10.5_mean_minus_1sd.stl";
        if (!QFile::exists(path)) QSKIP("../shared/data/feet is absent");
        FootPair pair;
        try {
            pair = placeFootMesh(io::readMesh(path), path);
        } catch (const Error& e) {
            QFAIL(qPrintable(e.message()));
        }
        const auto b = geometry::boundsOf(pair.right.vertices_mm);
        // File frame: x across, y heel to toe (0..268.5), z up: our Z must be its y. The sole
        // plane is found from its lowest faces, within about a degree of the file's floor.
        QVERIFY2(std::abs(b.size_mm().z() - 268.5f) < 3.0f, qPrintable(QString::number(b.size_mm().z())));
        QVERIFY2(std::abs(b.size_mm().y() - 102.0f) < 2.5f, qPrintable(QString::number(b.size_mm().y())));
        QVERIFY(std::abs(b.min_mm.y()) < 1e-3);
        QCOMPARE(pair.description.value("given_foot").toString(), QString("right"));
    }
};

QTEST_GUILESS_MAIN(TestFootPhantom)
#include "test_foot_phantom.moc"
