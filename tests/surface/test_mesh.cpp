// Mesh checks (area, volume, watertightness) and mesh files (STL/PLY/OBJ round trips, errors).
#include <QTemporaryDir>
#include <QtTest>

#include "TestMeshes.h"
#include "core/AtomicFile.h"
#include "core/Pipeline.h"
#include "io/LoadMesh.h"
#include "io/MeshIO.h"
#include "surface/MeshStages.h"

using namespace pedis;

class TestMesh : public QObject {
    Q_OBJECT
private slots:
    void boxAreaVolumeWatertight() {
        const auto r = surface::checkMesh(test::box(10, 20, 30));
        QCOMPARE(r.triangleCount, std::size_t(12));
        QVERIFY(r.watertight());
        QVERIFY(qAbs(r.area_mm2 - 2200.0) < 1e-6);   // 2(ab + bc + ca)
        QVERIFY(qAbs(r.volume_mm3 - 6000.0) < 1e-6);  // abc
        QCOMPARE(r.bounds.size_mm(), Eigen::Vector3f(10, 20, 30));
    }
    void openMeshHasBoundary() {
        auto m = test::box(10, 10, 10);
        m.triangles.pop_back();
        const auto r = surface::checkMesh(m);
        QVERIFY(!r.watertight());
        QCOMPARE(r.boundaryEdges, std::size_t(3));
    }
    void sphereConvergesToAnalyticValues() {
        const auto r = surface::checkMesh(test::sphere(50, {0, 0, 0}, 90, 180));
        QVERIFY(r.watertight());
        QVERIFY(qAbs(r.area_mm2 / (4 * M_PI * 2500) - 1) < 0.005);
        QVERIFY(qAbs(r.volume_mm3 / (4.0 / 3 * M_PI * 125000) - 1) < 0.005);
    }
    void fileRoundTrips_data() {
        QTest::addColumn<QString>("ext");
        QTest::newRow("stl") << "stl";
        QTest::newRow("ply") << "ply";
        QTest::newRow("obj") << "obj";
    }
    void fileRoundTrips() {
        QFETCH(QString, ext);
        QTemporaryDir dir;
        const auto sphere = test::sphere(40, {5, 6, 7});
        const QString path = dir.filePath("s." + ext);
        io::writeMesh(sphere, path);
        const auto back = io::readMesh(path);
        QCOMPARE(back.triangles.size(), sphere.triangles.size());
        const auto a = surface::checkMesh(sphere), b = surface::checkMesh(back);
        QVERIFY(qAbs(a.area_mm2 - b.area_mm2) < 1e-3 * a.area_mm2);
        QVERIFY(qAbs(a.volume_mm3 - b.volume_mm3) < 1e-3 * a.volume_mm3);
        const auto scaled = io::readMesh(path, 2.0);
        QVERIFY(qAbs(surface::checkMesh(scaled).volume_mm3 - 8 * a.volume_mm3) < 1e-2 * a.volume_mm3);
    }
    void badFilesGiveClearErrors() {
        QTemporaryDir dir;
        try {
            io::readMesh(dir.filePath("none.stl"));
            QFAIL("missing file");
        } catch (const Error& e) {
            QVERIFY(e.message().contains("does not exist"));
        }
        writeFileAtomically(dir.filePath("x.xyz"), "1 2 3");
        try {
            io::readMesh(dir.filePath("x.xyz"));
            QFAIL("unknown extension");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains(".stl, .ply, .obj"), qPrintable(e.message()));
        }
        writeFileAtomically(dir.filePath("empty.stl"), "solid x\nendsolid x\n");
        QVERIFY_THROWS_EXCEPTION(Error, io::readMesh(dir.filePath("empty.stl")));
    }
    void loadAndCheckStagesInAPipeline() {
        QTemporaryDir dir;
        io::writeMesh(test::box(100, 50, 250), dir.filePath("box.stl"));
        core::Pipeline p;
        p.addStage("load", std::make_unique<io::LoadMeshStage>());
        p.addStage("check", std::make_unique<surface::MeshCheckStage>(), {{"mesh", "load"}});
        p.run();
        QVERIFY(p.waitForFinished(5000));
        QCOMPARE(p.state("load").status, core::StageStatus::Failed);  // no file chosen yet
        QVERIFY(p.state("load").message.contains("no mesh file chosen"));
        QVERIFY(p.setOptions("load", {{"path", dir.filePath("box.stl")}}).isEmpty());
        p.run();
        QVERIFY(p.waitForFinished(5000));
        auto r = std::dynamic_pointer_cast<const surface::MeshReport>(p.result("check"));
        QVERIFY(r);
        QVERIFY(qAbs(r->volume_mm3 - 1.25e6) < 1);
        QVERIFY2(p.state("check").message.contains("watertight"), qPrintable(p.state("check").message));
    }
};

QTEST_GUILESS_MAIN(TestMesh)
#include "test_mesh.moc"
