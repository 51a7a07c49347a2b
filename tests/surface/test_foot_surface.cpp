// Hole filling and Poisson meshing against the phantom: a foot cloud seen only from the sides
// (no top, no sole) is closed and meshed into a surface close to the phantom.
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include <QtTest>
#include <algorithm>

#include "SurfaceDistance.h"
#include "simulation/FootPhantom.h"
#include "surface/HoleFilling.h"
#include "surface/MeshStages.h"
#include "surface/PoissonMesh.h"
#include "surface/PoissonWorker.h"

#include <future>

using namespace pedis;

class TestFootSurface : public QObject {
    Q_OBJECT
    geometry::TriangleMesh phantom_;
    geometry::PointCloud sides_;

private slots:
    void initTestCase() {
        simulation::FootPhantomParams p;
        p.voxel_mm = 1.5;
        phantom_ = simulation::makeRightFootLocal(p);
        // What the side cameras see: the surface without the ankle cut and without the sole.
        for (std::size_t i = 0; i < phantom_.vertices_mm.size(); ++i) {
            const auto& v = phantom_.vertices_mm[i];
            const auto& n = phantom_.normals[i];
            if (v.y() > 108 || (n.y() < -0.7f && v.y() < 4)) continue;
            sides_.points_mm.push_back(v);
            sides_.normals.push_back(n);
        }
    }
    void fillsTheTopAndTheSole() {
        surface::HoleFillReport r;
        const auto filled = surface::fillHoles(sides_, {}, &r);
        qInfo("inserted %zu top points, %zu sole points in %zu sections", r.topPoints, r.bottomPoints, r.sections);
        QVERIFY(r.topPoints > 1000);   // the ankle cut is ~60 x 70 mm at 1 mm spacing
        QVERIFY(r.bottomPoints > 2000);
        QVERIFY(r.sections > 200);     // every mm along the sole
        QCOMPARE(filled.size(), sides_.size() + r.topPoints + r.bottomPoints);
        QVERIFY_THROWS_EXCEPTION(Error, surface::fillHoles(geometry::PointCloud{}, {}));
    }
    // 95th percentiles of the mesh-to-phantom distance: over the whole mesh, and above 12 mm.
    std::pair<double, double> distanceToPhantom(const geometry::TriangleMesh& mesh) const {
        return test::p95Distance(mesh, phantom_, 12.f);
    }
    void meshesWatertightAndCloseToThePhantom() {
        // The side points carry the phantom's own normals (as views oriented towards their
        // cameras would); the inserted top and sole points get theirs from the filling.
        surface::PoissonOptions o;
        QVERIFY(!o.reorientNormals);  // the cloud's normals are kept by default
        surface::HoleFillOptions parabola;
        parabola.soleModel = QStringLiteral("parabola");
        // Only the side points are measured: the inserted ones do not pull in the refinement.
        const auto mesh = surface::poissonMesh(surface::fillHoles(sides_, {}), o, sides_.size());
        const auto meshParabola =
            surface::poissonMesh(surface::fillHoles(sides_, parabola), o, sides_.size());
        const auto report = surface::checkMesh(mesh);
        QVERIFY2(report.watertight(), qPrintable(report.summary()));
        QVERIFY(surface::checkMesh(meshParabola).watertight());
        const auto [p95, p95Above] = distanceToPhantom(mesh);
        const auto [p95Parabola, p95AboveParabola] = distanceToPhantom(meshParabola);
        qInfo("Poisson mesh: %zu triangles; 95th percentile distance to the phantom: sole on the "
              "platform %.2f mm overall, %.2f mm above 12 mm; the document's parabola sole %.2f mm "
              "overall, %.2f mm above 12 mm",
              mesh.triangles.size(), double(p95), double(p95Above), double(p95Parabola),
              double(p95AboveParabola));
        QVERIFY2(p95Above <= 1.5, "surface distance above 1.5 mm");
        QVERIFY2(p95 <= 1.5, "surface distance, sole included, above 1.5 mm");
        QVERIFY2(p95 < p95Parabola, "the platform sole should follow a standing foot better than the parabola");
        for (const auto& v : mesh.vertices_mm) QVERIFY(v.y() >= 0);  // nothing below the platform
        QVERIFY_THROWS_EXCEPTION(Error, surface::poissonMesh(geometry::PointCloud{}, {}));
    }
    void twoReconstructionsAtOnceGiveTheSameMesh() {
        // PCL's Poisson must take turns in one process: a second reconstruction at the same time
        // runs in a worker process. Both, and the in-process one, give the same mesh.
        const auto filled = surface::fillHoles(sides_, {});
        surface::PoissonInput in;
        for (std::size_t i = 0; i < filled.size(); i += 2)
            in.points.push_back({filled.points_mm[i].x(), filled.points_mm[i].y(), filled.points_mm[i].z(),
                                 filled.normals[i].x(), filled.normals[i].y(), filled.normals[i].z()});
        in.depth = 7;
        auto a = std::async(std::launch::async, [&] { return surface::poissonAnywhere(in); });
        auto b = std::async(std::launch::async, [&] { return surface::poissonAnywhere(in); });
        const surface::PoissonOutput ra = a.get(), rb = b.get(), rc = surface::poissonInProcess(in);
        QVERIFY(ra.triangles.size() > 1000);
        QVERIFY(ra.vertices == rb.vertices && ra.triangles == rb.triangles);
        QVERIFY(ra.vertices == rc.vertices && ra.triangles == rc.triangles);
    }
};

QTEST_GUILESS_MAIN(TestFootSurface)
#include "test_foot_surface.moc"
