// Reflection removal (RGB-D document §4.2) and the fine registration of the feet (§4.3) against
// the simulated rig's ground truth: averaged captures with exact poses, then camera poses
// perturbed like a calibration error.
#include <vtkCellLocator.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <QtTest>
#include <algorithm>

#include "reconstruction/rgbd/FeetRegistration.h"
#include "reconstruction/rgbd/ReflectionFilter.h"
#include "render/VtkConvert.h"
#include "SimulatedCapture.h"
#include "simulation/RgbdRig.h"

using namespace pedis;
using namespace pedis::simulation;
using namespace pedis::measurement;
using namespace pedis::reconstruction;

namespace {

constexpr int kFrames = 10;

/// Our rig's options: its clouds have no platform left (the IR mask removes it) and the tower
/// calibration puts it at y = 0, as the "foot" workflow sets it (issue 19).
RegisterFeetOptions rigOptions() {
    RegisterFeetOptions o;
    o.floorMode = QStringLiteral("nominal");
    return o;
}


/// The calibration error applied to camera index c (world -> world).
Eigen::Isometry3d perturbation(std::size_t c) {
    const Eigen::Vector3d axes[4] = {{0, 1, 0}, {1, 1, 0}, {0, 1, 1}, {1, 0, -1}};
    const Eigen::Vector3d shifts[4] = {{0, 0, 0}, {2, -1, 2}, {-2, 1, 2}, {1.5, 1, -2.5}};
    Eigen::Isometry3d d = Eigen::Isometry3d::Identity();
    if (c == 0) return d;
    d.linear() = Eigen::AngleAxisd(1.0 * M_PI / 180, axes[c].normalized()).toRotationMatrix();
    d.translation() = shifts[c];
    return d;
}

/// Calibration error: camera i (not the reference camera_1) moved by a world rotation of 1°
/// about an axis through the platform centre and a shift of 2-3 mm.
acquisition::AveragedCapture perturbed(acquisition::AveragedCapture cap) {
    for (std::size_t c = 1; c < cap.views.size(); ++c)
        cap.views[c].camera.T_world_camera = perturbation(c) * cap.views[c].camera.T_world_camera;
    return cap;
}

struct SurfaceDistance {
    vtkNew<vtkCellLocator> locator;
    vtkSmartPointer<vtkPolyData> poly;
    explicit SurfaceDistance(const geometry::TriangleMesh& mesh) {
        poly = render::meshToPolyData(mesh, false).poly;
        locator->SetDataSet(poly);
        locator->BuildLocator();
    }
    /// 95th percentile of the distances (mm) of `points` to the surface.
    double p95(const std::vector<Eigen::Vector3f>& points) {
        std::vector<double> d;
        d.reserve(points.size());
        for (const auto& q : points) {
            double p[3] = {q.x(), q.y(), q.z()}, closest[3], d2;
            vtkIdType cell;
            int sub;
            locator->FindClosestPoint(p, closest, cell, sub, d2);
            d.push_back(std::sqrt(d2));
        }
        if (d.empty()) return 1e9;
        const std::size_t k = std::size_t(0.95 * double(d.size() - 1));
        std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(k), d.end());
        return d[k];
    }
};

}  // namespace

class TestFeetRegistration : public QObject {
    Q_OBJECT
    FootPair feet_;
    std::unique_ptr<RgbdSimulator> sim_;
    acquisition::AveragedCapture exact_, perturbed_;
    geometry::CameraClouds clouds_;  // perturbed, reflection-filtered

private slots:
    void initTestCase() {
        FootPhantomParams p;
        p.voxel_mm = 2;
        feet_ = makeFootPair(p);
        sim_ = std::make_unique<RgbdSimulator>(defaultRgbdRig(), RgbdScene::withFeet(feet_), RgbdNoiseModel{});
        exact_ = pedis::test::averagedCapture(*sim_, 11, kFrames);
        perturbed_ = perturbed(exact_);
        clouds_ = depthToClouds(filterReflections(perturbed_, {}), {});
        // The anatomy: the left foot stands on +X.
        double lx = 0;
        for (const auto& v : feet_.left.vertices_mm) lx += v.x();
        QVERIFY(lx > 0);
    }

    void reflectionFilterRemovesTheInvertedImage() {
        const ReflectionFilteredCapture r = filterReflections(exact_, {});
        qInfo("%s", qPrintable(r.report()));
        std::size_t below = 0, belowRemoved = 0, foot = 0, footKept = 0;
        for (std::size_t c = 0; c < exact_.views.size(); ++c) {
            const auto& v = exact_.views[c];
            for (int y = 0; y < v.height; ++y)
                for (int x = 0; x < v.width; ++x) {
                    const std::size_t i = std::size_t(y) * v.width + x;
                    const float z = v.depth_mm[i];
                    if (z < 240 || z > 750) continue;  // what depth_to_clouds keeps
                    const Eigen::Vector3d pw = v.camera.T_world_camera * v.camera.backProject(x, y, z);
                    if (std::abs(pw.x()) > 200 || std::abs(pw.z()) > 200) continue;
                    const bool kept = r.views[c].depth_mm[i] > 0;
                    if (pw.y() < -2) ++below, belowRemoved += !kept;
                    else if (pw.y() > 2) ++foot, footKept += kept;
                }
        }
        const double removed = double(belowRemoved) / double(std::max<std::size_t>(below, 1));
        const double kept = double(footKept) / double(std::max<std::size_t>(foot, 1));
        qInfo("below y = -2 mm: %zu points, %.2f %% removed; foot points: %zu, %.2f %% kept", below,
              100 * removed, foot, 100 * kept);
        QVERIFY2(below > 500, "the simulation must show the reflection");
        QVERIFY(removed >= 0.95);
        QVERIFY(kept >= 0.95);
    }

    void registrationBringsTheFeetOntoThePhantom() {
        QElapsedTimer timer;
        timer.start();
        const FeetClouds feet = registerFeet(clouds_, rigOptions());
        qInfo("registration took %lld ms; %s", timer.elapsed(), qPrintable(feet.summary()));
        for (const auto& d : feet.diagnostics) {
            const Eigen::Affine3d T(d.correction);
            const double angle = Eigen::AngleAxisd(T.rotation()).angle() * 180 / M_PI;
            qInfo("  %s %s -> %s: %zu points, rms %.3f mm, overlap %.2f, correction %.2f mm / %.3f deg%s",
                  qPrintable(d.foot), qPrintable(d.camera), qPrintable(d.registeredTo), d.points,
                  d.rms_mm, d.overlap, T.translation().norm(), angle, d.converged ? "" : " (NOT converged)");
            // The correction undoes the calibration error where the foot stands.
            const std::size_t c = std::size_t(d.camera.mid(7).toInt() - 1);
            const Eigen::Affine3d residual = T * perturbation(c);
            double worst = 0;
            for (double z : {-120.0, 0.0, 120.0})
                for (double y : {5.0, 60.0}) {
                    const Eigen::Vector3d p(d.foot == "left" ? 100 : -100, y, z);
                    worst = std::max(worst, (residual * p - p).norm());
                }
            qInfo("    residual calibration error at the foot: %.3f mm", worst);
            QVERIFY(d.converged);
            QVERIFY(worst < 1.0);
        }
        const SplitFeet split = splitFeet(clouds_, rigOptions());
        const RegisterFeetOptions o = rigOptions();
        for (int side = 0; side < 2; ++side) {
            const auto& mesh = side == 0 ? feet_.left : feet_.right;
            const auto& views = side == 0 ? split.left : split.right;
            const auto& after = side == 0 ? feet.left : feet.right;
            std::vector<Eigen::Vector3f> before;
            for (const auto& v : views)
                for (const auto& p : v.points_mm)
                    if (p.y() >= o.minHeight_mm) before.push_back(p);
            SurfaceDistance dist(mesh);
            const double p95Before = dist.p95(before), p95After = dist.p95(after.points_mm);
            qInfo("%s foot: p95 distance to the phantom %.3f mm before ICP (%zu points), %.3f mm after "
                  "ICP + MLS (%zu points)",
                  side == 0 ? "left" : "right", p95Before, before.size(), p95After, after.size());
            QVERIFY(after.size() > 5000);
            QCOMPARE(after.normals.size(), after.size());
            QVERIFY(p95After <= 1.0);
            QVERIFY(p95After < p95Before);
        }
    }

    void deterministic() {
        const auto a = filterReflections(perturbed_, {}), b = filterReflections(perturbed_, {});
        for (std::size_t c = 0; c < a.views.size(); ++c)
            QVERIFY(a.views[c].depth_mm == b.views[c].depth_mm);
        const FeetClouds x = registerFeet(clouds_, rigOptions()), y = registerFeet(clouds_, rigOptions());
        QVERIFY(x.left.points_mm == y.left.points_mm && x.right.points_mm == y.right.points_mm);
        QVERIFY(x.left.normals == y.left.normals && x.right.normals == y.right.normals);
        QCOMPARE(x.diagnostics.size(), y.diagnostics.size());
        for (std::size_t i = 0; i < x.diagnostics.size(); ++i)
            QVERIFY(x.diagnostics[i].correction == y.diagnostics[i].correction);
    }
};

QTEST_GUILESS_MAIN(TestFeetRegistration)
#include "test_feet_registration.moc"
