// The CPU rasterizer against analytic ground truth: a plane and a sphere seen by a pinhole
// camera; back-projected depth lands on the surface.
#include <QtTest>

#include "TestMeshes.h"
#include "render/Rasterizer.h"

using namespace pedis;

class TestRasterizer : public QObject {
    Q_OBJECT
private slots:
    void sphereDepthBackProjectsOntoSurface() {
        const float r = 50;
        const auto mesh = test::sphere(r, {0, 0, 0}, 180, 360);
        geometry::Camera cam;
        cam.intrinsics = geometry::Intrinsics::fromFov(320, 240, 60, 47);
        cam.T_world_camera = geometry::lookAt({0, 30, 400}, {0, 0, 0});
        const auto f = render::rasterize(mesh, cam);
        int hits = 0;
        double worst = 0;
        for (int v = 0; v < f.height; ++v)
            for (int u = 0; u < f.width; ++u) {
                const float z = f.depthAt(u, v);
                if (z == 0) continue;
                ++hits;
                const Eigen::Vector3d pw = cam.T_world_camera * cam.backProject(u, v, z);
                // Facets of the tessellated sphere are inside the true sphere by at most
                // r (1 - cos(pi/180)) = 0.008 mm.
                worst = std::max(worst, std::abs(pw.norm() - r));
                const Eigen::Vector3f interp = f.worldPointAt(mesh, u, v);
                QVERIFY((interp.cast<double>() - pw).norm() < 0.05);
            }
        QVERIFY(hits > 2000);
        QVERIFY2(worst < 0.05, qPrintable(QString::number(worst)));
        // The nearest point is straight ahead, at the distance minus the radius.
        const Eigen::Vector2d centre = *cam.projectWorld(Eigen::Vector3d(0, 0, 0));
        QVERIFY(std::abs(f.depthAt(int(std::lround(centre.x())), int(std::lround(centre.y()))) -
                         (std::sqrt(400.0 * 400 + 30 * 30) - r)) < 0.5);
    }
    void lookAtKeepsWorldUpAtTheTopOfTheImage() {
        geometry::Camera cam;
        cam.intrinsics = geometry::Intrinsics::fromFov(640, 480, 60, 45);
        cam.T_world_camera = geometry::lookAt({0, 100, 500}, {0, 0, 0});
        const Eigen::Vector2d above = *cam.projectWorld({0, 50, 0});
        const Eigen::Vector2d right = *cam.projectWorld({50, 0, 0});  // looking along -Z, +X is right
        QVERIFY(above.y() < cam.intrinsics.cy);  // up is up
        QVERIFY(right.x() > cam.intrinsics.cx);
        QVERIFY(std::abs(cam.T_world_camera.linear().determinant() - 1) < 1e-12);
    }
    void projectionMatrixAgreesWithProject() {
        geometry::Camera cam;
        cam.intrinsics = geometry::Intrinsics::fromFov(640, 480, 71.5, 55);
        cam.T_world_camera = geometry::lookAt({300, 100, -300}, {0, 40, 0});
        const Eigen::Vector3d p(20, 50, 30);
        const Eigen::Vector3d h = cam.projectionMatrix() * p.homogeneous();
        QVERIFY((h.hnormalized() - *cam.projectWorld(p)).norm() < 1e-9);
        const auto back = geometry::cameraFromJson(geometry::toJson(cam));
        QVERIFY(back.T_world_camera.isApprox(cam.T_world_camera, 1e-12));
        QCOMPARE(back.intrinsics.fx, cam.intrinsics.fx);
    }
};

QTEST_GUILESS_MAIN(TestRasterizer)
#include "test_rasterizer.moc"
