// The simulated RGB-D rig against its ground truth: geometry, noise model, averaging, the
// platform reflections and their IR signature, the tower marks, projector interference.
#include <vtkCellLocator.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <QtTest>
#include <opencv2/imgproc.hpp>

#include "render/VtkConvert.h"
#include "geometry/MeshBuilders.h"
#include "simulation/RgbdRig.h"

using namespace pedis;
using namespace pedis::simulation;
using namespace pedis::measurement;

class TestRgbdRig : public QObject {
    Q_OBJECT
    FootPair feet_;
    std::unique_ptr<RgbdSimulator> sim_;

private slots:
    void initTestCase() {
        feet_ = makeFootPair({});
        sim_ = std::make_unique<RgbdSimulator>(defaultRgbdRig(), RgbdScene::withFeet(feet_), RgbdNoiseModel{});
    }

    void layoutFollowsTheDocument() {
        const RgbdRig rig = defaultRgbdRig();
        QCOMPARE(int(rig.cameras.size()), 4);
        for (const auto& c : rig.cameras) {
            const Eigen::Vector3d p = c.T_world_camera.translation();
            QVERIFY(std::abs(std::abs(p.x()) - 300) < 1e-9 && std::abs(std::abs(p.z()) - 300) < 1e-9);
            QVERIFY(std::abs(c.T_world_camera.rotation().col(2).y()) < 1e-9);  // horizontal axis
            QCOMPARE(c.intrinsics.width, 640);
        }
        QCOMPARE(rig.cameras[0].T_world_camera.translation().y(), 100.0);
        QCOMPARE(rig.cameras[2].T_world_camera.translation().y(), 120.0);
    }

    void noiseFreeDepthBackProjectsOntoThePhantom() {
        vtkNew<vtkCellLocator> locator;
        geometry::TriangleMesh both = feet_.left;
        geometry::appendMesh(both, feet_.right);
        auto pd = render::meshToPolyData(both, false).poly;
        locator->SetDataSet(pd);
        locator->BuildLocator();
        for (int c = 0; c < 4; ++c) {
            const auto& cam = sim_->rig().cameras[std::size_t(c)];
            const auto& r = sim_->raster(c);
            int checked = 0;
            double worst = 0;
            for (int v = 0; v < r.height; v += 3)
                for (int u = 0; u < r.width; u += 3) {
                    const std::size_t i = r.index(u, v);
                    if (r.triangle[i] < 0 || sim_->idealDepth(c)[i] == 0) continue;
                    const Eigen::Vector3d pw = cam.T_world_camera * cam.backProject(u, v, r.depth_mm[i]);
                    if (pw.y() < 1 || std::abs(pw.x()) > 200 || std::abs(pw.z()) > 200) continue;  // feet only
                    double closest[3], d2;
                    vtkIdType cell;
                    int sub;
                    double p[3] = {pw.x(), pw.y(), pw.z()};
                    locator->FindClosestPoint(p, closest, cell, sub, d2);
                    worst = std::max(worst, std::sqrt(d2));
                    ++checked;
                }
            QVERIFY2(checked > 500, qPrintable(QString("camera %1 sees %2 foot samples").arg(c + 1).arg(checked)));
            QVERIFY2(worst < 0.1, qPrintable(QString("camera %1: %2 mm off the surface").arg(c + 1).arg(worst)));
        }
    }

    void depthNoiseMatchesTheModelAndAveragingHelps() {
        const int frames = 60, cam = 0;
        const auto& ideal = sim_->idealDepth(cam);
        const auto& r = sim_->raster(cam);
        std::vector<double> sum(ideal.size(), 0), sumSq(ideal.size(), 0);
        std::vector<int> count(ideal.size(), 0);
        double singleSq = 0;
        int singleN = 0;
        for (int k = 0; k < frames; ++k) {
            const RgbdFrame f = sim_->frame(cam, 42, k);
            for (std::size_t i = 0; i < ideal.size(); ++i) {
                if (f.depth_mm[i] == 0) continue;
                sum[i] += f.depth_mm[i];
                sumSq[i] += double(f.depth_mm[i]) * f.depth_mm[i];
                ++count[i];
                if (k == 0 && ideal[i] > 0 && std::abs(f.depth_mm[i] - ideal[i]) < 10) {  // not flying
                    singleSq += std::pow(f.depth_mm[i] - ideal[i], 2);
                    ++singleN;
                }
            }
        }
        // Per-pixel spread against the model sigma(z)^2 + 1/12 mm^2 (whole-mm quantisation), on
        // foot pixels away from edges.
        double ratioSum = 0, avgSq = 0;
        int ratioN = 0, avgN = 0;
        for (std::size_t i = 0; i < ideal.size(); ++i) {
            if (ideal[i] == 0 || count[i] < frames - 2) continue;
            const double mean = sum[i] / count[i];
            const double var = sumSq[i] / count[i] - mean * mean;
            const double sigma = 1.0 * std::pow(ideal[i] / 500.0, 2);
            if (std::abs(mean - ideal[i]) > 3) continue;  // an edge pixel with flying depth
            ratioSum += var / (sigma * sigma + 1.0 / 12);
            ++ratioN;
            avgSq += std::pow(mean - ideal[i], 2);
            ++avgN;
        }
        const double ratio = ratioSum / ratioN;
        QVERIFY2(ratioN > 10000, "too few stable pixels");
        QVERIFY2(std::abs(ratio - 1) < 0.15, qPrintable(QString("variance / model = %1").arg(ratio)));
        const double single = std::sqrt(singleSq / singleN), averaged = std::sqrt(avgSq / avgN);
        qInfo("depth error: single frame %.3f mm, 60-frame average %.3f mm (x%.1f)", single,
              averaged, single / averaged);
        QVERIFY2(single / averaged >= 5, "averaging 60 frames must lower the noise 5x or more");
    }

    void reflectionsLieBelowThePlatformAndAreDarkInIr() {
        // Reflections (valid depth below the platform) and foot points, with their IR values;
        // separable = one Otsu threshold on their IR values splits them.
        std::vector<std::uint8_t> reflectionIr, footIr;
        for (int c = 0; c < 4; ++c) {
            const auto& cam = sim_->rig().cameras[std::size_t(c)];
            const RgbdFrame f = sim_->frame(c, 7, 0);
            for (int v = 0; v < f.height; ++v)
                for (int u = 0; u < f.width; ++u) {
                    const std::size_t i = std::size_t(v) * f.width + u;
                    if (f.depth_mm[i] == 0) continue;
                    const Eigen::Vector3d pw = cam.T_world_camera * cam.backProject(u, v, f.depth_mm[i]);
                    if (std::abs(pw.x()) > 250 || std::abs(pw.z()) > 250) continue;
                    if (pw.y() < -3) reflectionIr.push_back(f.ir[i]);
                    else if (pw.y() > 10) footIr.push_back(f.ir[i]);
                }
        }
        std::vector<std::uint8_t> all = reflectionIr;
        all.insert(all.end(), footIr.begin(), footIr.end());
        cv::Mat bw;
        const double t = cv::threshold(cv::Mat(1, int(all.size()), CV_8U, all.data()), bw, 0, 255,
                                       cv::THRESH_BINARY | cv::THRESH_OTSU);
        const int below = int(reflectionIr.size()), footAbove = int(footIr.size());
        const int separable = int(std::count_if(reflectionIr.begin(), reflectionIr.end(), [&](int x) { return x <= t; }));
        const int footBright = int(std::count_if(footIr.begin(), footIr.end(), [&](int x) { return x > t; }));
        qInfo("reflection points: %d (%.1f %% below the Otsu IR threshold); foot points %d (%.1f %% above)",
              below, 100.0 * separable / std::max(below, 1), footAbove, 100.0 * footBright / std::max(footAbove, 1));
        QVERIFY2(below > 500, "the platform must show the inverted image of the feet");
        QVERIFY(separable > 0.95 * below);
        QVERIFY(footBright > 0.95 * footAbove);
    }

    void everyTowerMarkIsVisibleToItsCamera() {
        const RgbdScene scene = RgbdScene::withTower();
        const RgbdSimulator tower(defaultRgbdRig(), scene, RgbdNoiseModel{});
        for (int c = 0; c < 4; ++c) {
            const auto& cam = tower.rig().cameras[std::size_t(c)];
            // The side that faces this camera.
            int side = 0;
            double best = -2;
            Eigen::Vector3d toCam = cam.T_world_camera.translation();
            toCam.y() = 0;
            toCam.normalize();
            for (int k = 0; k < 4; ++k)
                if (scene.tower.sideNormal(k).dot(toCam) > best) best = scene.tower.sideNormal(k).dot(toCam), side = k;
            QVERIFY(best > 0.99);
            const RgbdFrame f = tower.frame(c, 1, 0);
            for (int m = 1; m <= 5; ++m) {
                const Eigen::Vector3d centre = scene.tower.markCentre(side, m);
                const auto uv = cam.projectWorld(centre);
                QVERIFY(uv && uv->x() > 20 && uv->y() > 20 && uv->x() < 620 && uv->y() < 460);
                const auto& r = tower.raster(c);
                const std::size_t i = r.index(int(std::lround(uv->x())), int(std::lround(uv->y())));
                const double z = (cam.T_world_camera.inverse() * centre).z();
                QVERIFY2(std::abs(r.depth_mm[i] - z) < 1.0, "the mark centre is hidden");
                // The ring is black in IR, its inside white.
                const Eigen::Vector3d ring = centre + 10.5 * Eigen::Vector3d::UnitY();
                const auto uvRing = cam.projectWorld(ring);
                const std::size_t j = r.index(int(std::lround(uvRing->x())), int(std::lround(uvRing->y())));
                QVERIFY2(f.ir[j] + 60 < f.ir[i], qPrintable(QString("camera %1 mark %2: ring %3, centre %4")
                                                                .arg(c + 1).arg(m).arg(f.ir[j]).arg(f.ir[i])));
                // Ring radius in pixels within the document's Hough range 12-30 px.
                const double radiusPx = 13.0 * cam.intrinsics.fx / z;
                QVERIFY(radiusPx >= 12 && radiusPx <= 30);
            }
        }
    }

    void simultaneousProjectionInterferes() {
        RgbdNoiseModel noisy;
        noisy.simultaneousProjection = true;
        const RgbdSimulator both(defaultRgbdRig(), RgbdScene::withFeet(feet_), noisy);
        auto rmsError = [](const RgbdSimulator& s) {
            const RgbdFrame f = s.frame(0, 3, 0);
            double sq = 0;
            int n = 0, holes = 0;
            for (std::size_t i = 0; i < f.depth_mm.size(); ++i) {
                if (s.idealDepth(0)[i] == 0) continue;
                if (f.depth_mm[i] == 0) { ++holes; continue; }
                const double e = f.depth_mm[i] - s.idealDepth(0)[i];
                if (std::abs(e) > 20) continue;  // flying pixels at edges
                sq += e * e;
                ++n;
            }
            return std::make_pair(std::sqrt(sq / n), holes);
        };
        const auto sequential = rmsError(*sim_), simultaneous = rmsError(both);
        QVERIFY(simultaneous.first > 1.5 * sequential.first);
        QVERIFY(simultaneous.second > 2 * sequential.second);
    }

    void framesAreIndependentAndReproducible() {
        const RgbdFrame a = sim_->frame(1, 5, 0), b = sim_->frame(1, 5, 1), a2 = sim_->frame(1, 5, 0);
        QVERIFY(a.depth_mm == a2.depth_mm && a.ir == a2.ir);
        QVERIFY(a.depth_mm != b.depth_mm);
    }
};

QTEST_GUILESS_MAIN(TestRgbdRig)
#include "test_rgbd_rig.moc"
