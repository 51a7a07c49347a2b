// The simulator with a real sensor's and a real rig's faults (issue 19 part 5), each fault
// against the simulator's own truth: D435 depth noise growing with depth squared, disparity
// quantisation, clustered speckle holes, multipath near the floor only, rough nominal poses,
// yawed feet apart as the truth says, sway, legs, and the 8-station turntable.
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <QtTest>
#include <cmath>
#include <map>
#include <memory>
#include <numeric>
#include <set>

#include "core/Error.h"
#include "simulation/NominalPose.h"
#include "simulation/RgbdRealism.h"

using namespace pedis;
using namespace pedis::simulation;

namespace {

constexpr int kW = 212, kH = 120;  // a quarter of the D435's 848 x 480, for speed

// A sensor without noise: each test switches on only the fault it checks.
RgbdNoiseModel quietNoise() {
    RgbdNoiseModel n;
    n.axialSigmaAt500_mm = 0;
    n.flyingPixelProbability = 0;
    n.dropoutProbability = 0;
    n.irNoiseSigma = 0;
    n.maxRange_mm = 3000;
    n.reflectionHeight_mm = 0;
    return n;
}

double angle_deg(const Eigen::Matrix3d& R) { return Eigen::AngleAxisd(R).angle() * 180 / M_PI; }

// Long axis (degrees about +Y, atan2(x, z)) of a mesh's vertices seen from above (PCA).
double longAxis_deg(const geometry::TriangleMesh& m) {
    Eigen::Vector2d mean(0, 0);
    for (const auto& v : m.vertices_mm) mean += Eigen::Vector2d(v.x(), v.z());
    mean /= double(m.vertices_mm.size());
    Eigen::Matrix2d C = Eigen::Matrix2d::Zero();
    for (const auto& v : m.vertices_mm) {
        const Eigen::Vector2d d = Eigen::Vector2d(v.x(), v.z()) - mean;
        C += d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(C);
    Eigen::Vector2d axis = es.eigenvectors().col(1);
    if (axis.y() < 0) axis = -axis;  // heel to toe is +Z
    return std::atan2(axis.x(), axis.y()) * 180 / M_PI;
}

// Sizes of the 8-connected components of `mask` (w x h).
std::vector<int> components(std::vector<std::uint8_t> mask, int w, int h) {
    std::vector<int> sizes;
    std::vector<int> stack;
    for (int start = 0; start < w * h; ++start) {
        if (!mask[std::size_t(start)]) continue;
        int size = 0;
        stack.assign(1, start);
        mask[std::size_t(start)] = 0;
        while (!stack.empty()) {
            const int i = stack.back();
            stack.pop_back();
            ++size;
            const int x = i % w, y = i / w;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= w || ny >= h || !mask[std::size_t(ny * w + nx)]) continue;
                    mask[std::size_t(ny * w + nx)] = 0;
                    stack.push_back(ny * w + nx);
                }
        }
        sizes.push_back(size);
    }
    return sizes;
}

}  // namespace

class TestRgbdRealism : public QObject {
    Q_OBJECT
    measurement::FootPair canonical_;
    RgbdRealism d435_;  // the preset, with small images
    RgbdNoiseModel d435Noise_;
    RgbdRig rig_;
    RealisticScene scene_;  // seed 3

    std::unique_ptr<RgbdSimulator> simulator(const RgbdNoiseModel& noise, const RgbdSensorFaults& faults,
                                             bool background = true) const {
        RealisticScene s = scene_;
        if (!background) s.background = {};
        return std::make_unique<RgbdSimulator>(rig_, realisticScenes(s, rig_, d435_), noise, faults);
    }

private slots:
    void initTestCase() {
        FootPhantomParams p;
        p.voxel_mm = 2;  // quicker; the faults do not depend on it
        canonical_ = makeFootPair(p);
        applyRealismPreset("d435", d435_, d435Noise_);
        d435_.turntableWidth_px = kW;
        d435_.turntableHeight_px = kH;
        rig_ = realismRig(d435_);
        scene_ = makeRealisticScene(canonical_, d435_, 8, 3);
    }

    void presetsTurnEverythingOnOrOff() {
        RgbdRealism r;
        RgbdNoiseModel n;
        QVERIFY(!r.any());
        applyRealismPreset("d435", r, n);
        QVERIFY(r.any() && r.turntable() && r.sensor.any());
        QCOMPARE(r.poseErrorMin_mm, 10.0);
        QCOMPARE(r.poseErrorMax_mm, 30.0);
        QCOMPARE(r.poseErrorMin_deg, 3.0);
        QCOMPARE(r.poseErrorMax_deg, 10.0);
        QCOMPARE(r.footYawMax_deg, 25.0);
        QCOMPARE(r.swayMax_mm, 5.0);
        QVERIFY(r.legHeight_mm >= 400 && r.backgroundObjects > 0 && r.backdrop);
        QVERIFY(r.sensor.depthSigmaAt1m_mm > 0 && r.sensor.disparitySubpixel_px > 0 &&
                r.sensor.speckleHolesPer100kPixels > 0 && r.sensor.multipath_mm > 0);
        applyRealismPreset("none", r, n);
        QVERIFY(!r.any());
        QCOMPARE(core::toVariantMap(n), core::toVariantMap(RgbdNoiseModel{}));
        QVERIFY_THROWS_EXCEPTION(Error, applyRealismPreset("kinect", r, n));
    }

    void turntableHasEightCamerasOnA490mmCircleAimedAtTheFeet() {
        const RgbdRig rig = turntableRig();
        QCOMPARE(int(rig.cameras.size()), 8);
        Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9f), hi = -lo;
        for (const auto* m : {&canonical_.left, &canonical_.right})
            for (const auto& v : m->vertices_mm) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
        for (int k = 0; k < 8; ++k) {
            const auto& c = rig.cameras[std::size_t(k)];
            QCOMPARE(c.name, QStringLiteral("camera_%1").arg(k + 1));
            const Eigen::Vector3d p = c.T_world_camera.translation();
            QVERIFY(std::abs(std::hypot(p.x(), p.z()) - 490) < 1e-9);
            QVERIFY(p.y() >= 350 && p.y() <= 450);
            // Stations every 45° (station 1 behind the heels).
            const double azimuth = std::atan2(p.x(), -p.z()) * 180 / M_PI;
            QVERIFY2(std::abs(std::remainder(azimuth - 45.0 * k, 360.0)) < 1e-6, qPrintable(QString::number(azimuth)));
            // Looking down at the feet: the optical axis through (0, 40, 0), every corner of the
            // feet's bounding box inside the image.
            const Eigen::Vector3d axis = c.T_world_camera.rotation().col(2);
            QVERIFY(axis.dot((Eigen::Vector3d(0, 40, 0) - p).normalized()) > 1 - 1e-9);
            QVERIFY(axis.y() < -0.5);
            for (int corner = 0; corner < 8; ++corner) {
                const Eigen::Vector3d q((corner & 1) ? hi.x() : lo.x(), (corner & 2) ? hi.y() : lo.y(),
                                        (corner & 4) ? hi.z() : lo.z());
                const auto uv = c.projectWorld(q);
                QVERIFY(uv && uv->x() >= 0 && uv->y() >= 0 && uv->x() < c.intrinsics.width &&
                        uv->y() < c.intrinsics.height);
            }
            QCOMPARE(c.intrinsics.width, 848);
            QCOMPARE(c.intrinsics.height, 480);
            QVERIFY(std::abs(2 * std::atan(424 / c.intrinsics.fx) * 180 / M_PI - 87) < 1e-9);
            QVERIFY(std::abs(2 * std::atan(240 / c.intrinsics.fy) * 180 / M_PI - 58) < 1e-9);
        }
    }

    void depthErrorGrowsWithDepthSquared() {
        RgbdSensorFaults f;
        f.depthSigmaAt1m_mm = 10;
        const auto sim = simulator(quietNoise(), f);
        // Residuals against the ideal depth in 100 mm depth bins, 3 frames of every camera.
        std::map<int, std::pair<double, double>> bins;  // bin -> (sum r², count)
        std::map<int, double> depthSum;
        for (int c = 0; c < 8; ++c)
            for (int k = 0; k < 3; ++k) {
                const RgbdFrame fr = sim->frame(c, 5, k);
                const auto& ideal = sim->idealDepth(c);
                for (std::size_t i = 0; i < ideal.size(); ++i) {
                    if (ideal[i] == 0 || fr.depth_mm[i] == 0) continue;
                    const int b = int(ideal[i] / 100);
                    const double r = fr.depth_mm[i] - ideal[i];
                    bins[b].first += r * r;
                    bins[b].second += 1;
                    depthSum[b] += ideal[i];
                }
            }
        // Fit log σ = log a + p log z over the bins with enough samples.
        std::vector<double> lx, ly;
        for (const auto& [b, s] : bins) {
            if (s.second < 300) continue;
            const double var = s.first / s.second - 1.0 / 12;  // minus the whole-mm rounding
            lx.push_back(std::log(depthSum[b] / s.second / 1000));
            ly.push_back(0.5 * std::log(var));
        }
        QVERIFY2(lx.size() >= 6, qPrintable(QStringLiteral("%1 depth bins").arg(lx.size())));
        QVERIFY(std::exp(*std::max_element(lx.begin(), lx.end()) - *std::min_element(lx.begin(), lx.end())) > 2);
        const double n = double(lx.size());
        const double mx = std::accumulate(lx.begin(), lx.end(), 0.0) / n, my = std::accumulate(ly.begin(), ly.end(), 0.0) / n;
        double sxy = 0, sxx = 0;
        for (std::size_t i = 0; i < lx.size(); ++i) sxy += (lx[i] - mx) * (ly[i] - my), sxx += (lx[i] - mx) * (lx[i] - mx);
        const double slope = sxy / sxx, sigma1m = std::exp(my - slope * mx);
        QVERIFY2(std::abs(slope - 2) < 0.15, qPrintable(QStringLiteral("σ ∝ z^%1").arg(slope)));
        QVERIFY2(std::abs(sigma1m - 10) < 1.0, qPrintable(QStringLiteral("σ(1 m) = %1 mm").arg(sigma1m)));
    }

    void depthsAreQuantisedInDisparitySteps() {
        RgbdSensorFaults f;
        f.depthSigmaAt1m_mm = 10;  // quantised after the noise, as a stereo matcher does
        f.disparitySubpixel_px = 0.08;
        f.stereoBaseline_mm = 50;
        f.stereoFocal_px = 447;  // the 848-px stream's (the test's images are smaller)
        const auto quantised = simulator(quietNoise(), f);
        RgbdSensorFaults plain = f;
        plain.disparitySubpixel_px = 0;
        const auto continuous = simulator(quietNoise(), plain);
        const double fbs = 447.0 * 50 / 0.08;
        // Beyond 0.9 m a disparity step is more than 2.9 mm, so whole-mm depths still sit within
        // 0.5 / 2.9 < 0.2 of a step of a level z = f b / (k s).
        const auto onLevels = [&](const RgbdSimulator& sim, std::set<int>* values) {
            int near = 0, all = 0;
            for (int c = 0; c < 8; ++c) {
                const RgbdFrame fr = sim.frame(c, 9, 0);
                for (const std::uint16_t d : fr.depth_mm) {
                    if (d < 900) continue;
                    const double k = fbs / d;
                    near += std::abs(k - std::round(k)) < 0.2;
                    ++all;
                    if (values && d >= 1400 && d < 1500) values->insert(d);
                }
            }
            return std::pair<double, int>(double(near) / std::max(1, all), all);
        };
        std::set<int> levels, raw;
        const auto q = onLevels(*quantised, &levels), c = onLevels(*continuous, &raw);
        QVERIFY2(q.second > 2000, qPrintable(QString::number(q.second)));
        QVERIFY2(q.first > 0.999, qPrintable(QString::number(q.first)));
        QVERIFY2(c.first < 0.6, qPrintable(QString::number(c.first)));  // the test can tell
        // 1.4-1.5 m: steps of 7-8 mm, so at most 15 distinct depths, against nearly every mm.
        QVERIFY2(levels.size() <= 15 && levels.size() >= 5, qPrintable(QString::number(levels.size())));
        QVERIFY2(raw.size() > 60, qPrintable(QString::number(raw.size())));
    }

    void speckleHolesAreClusteredBlobs() {
        const auto lostSizes = [&](const RgbdNoiseModel& noise, const RgbdSensorFaults& f, int* frames) {
            const auto sim = simulator(noise, f);
            std::vector<int> sizes;
            *frames = 0;
            for (int c = 0; c < 8; ++c)
                for (int k = 0; k < 2; ++k, ++*frames) {
                    const RgbdFrame fr = sim->frame(c, 4, k);
                    std::vector<std::uint8_t> lost(fr.depth_mm.size(), 0);
                    for (std::size_t i = 0; i < lost.size(); ++i)
                        lost[i] = sim->idealDepth(c)[i] > 0 && fr.depth_mm[i] == 0;
                    const auto s = components(lost, fr.width, fr.height);
                    sizes.insert(sizes.end(), s.begin(), s.end());
                }
            return sizes;
        };
        const auto singletonShare = [](const std::vector<int>& sizes) {
            int singles = 0, total = 0;
            for (const int s : sizes) singles += s == 1, total += s;
            return double(singles) / std::max(1, total);
        };
        RgbdSensorFaults f;
        f.speckleHolesPer100kPixels = 40;
        f.speckleHoleRadius_px = 4;
        int frames = 0;
        const auto holes = lostSizes(quietNoise(), f, &frames);
        const double expected = 40.0 * kW * kH / 1e5 * frames;  // blobs, some on invalid pixels
        QVERIFY2(holes.size() >= 0.25 * expected && holes.size() <= 1.3 * expected,
                 qPrintable(QStringLiteral("%1 holes, %2 expected").arg(holes.size()).arg(expected)));
        const double mean = std::accumulate(holes.begin(), holes.end(), 0.0) / double(holes.size());
        QVERIFY2(mean >= 6, qPrintable(QStringLiteral("mean hole %1 px").arg(mean)));
        QVERIFY2(singletonShare(holes) < 0.05, qPrintable(QString::number(singletonShare(holes))));
        // Random dropout of single pixels, for contrast: the statistics tell them apart.
        RgbdNoiseModel dropout = quietNoise();
        dropout.dropoutProbability = 0.01;
        const auto singles = lostSizes(dropout, RgbdSensorFaults{}, &frames);
        QVERIFY(singletonShare(singles) > 0.5);
    }

    void multipathOffsetsTheFootNearTheFloorOnly() {
        RgbdSensorFaults f;
        f.multipath_mm = 6;
        f.multipathDecay_mm = 15;
        const auto sim = simulator(quietNoise(), f, false);  // no background: off the floor is the subject
        // The feet's footprint (true feet, 2 mm cells, grown by 6 mm): floor pixels there may be
        // the soles' rim, which has the bias.
        constexpr int kCells = 600;
        std::vector<std::uint8_t> footprint(std::size_t(kCells) * kCells, 0);
        const auto cell = [](double w) { return int(std::floor((w + 600) / 2)); };
        for (const auto* m : {&scene_.feet.left, &scene_.feet.right})
            for (const auto& p : m->vertices_mm) {
                if (p.y() > 3) continue;
                for (int dz = -3; dz <= 3; ++dz)
                    for (int dx = -3; dx <= 3; ++dx) {
                        const int i = cell(p.x()) + dx, j = cell(p.z()) + dz;
                        if (i >= 0 && j >= 0 && i < kCells && j < kCells) footprint[std::size_t(j) * kCells + i] = 1;
                    }
            }
        int low = 0, high = 0, floor = 0;
        double lowSum = 0, lowExpected = 0, worst = 0;
        for (int c = 0; c < 8; ++c) {
            const auto& cam = rig_.cameras[std::size_t(c)];
            const Eigen::Isometry3d S_inv = scene_.sway[std::size_t(c)].S.inverse();
            const RgbdFrame fr = sim->frame(c, 2, 0);
            const auto& ideal = sim->idealDepth(c);
            for (int v = 0; v < kH; ++v)
                for (int u = 0; u < kW; ++u) {
                    const std::size_t i = std::size_t(v) * kW + u;
                    if (ideal[i] == 0 || fr.depth_mm[i] == 0) continue;
                    const Eigen::Vector3d pw = cam.T_world_camera * cam.backProject(u, v, ideal[i]);
                    const double h = pw.y(), offset = fr.depth_mm[i] - ideal[i];
                    if (h < 0.02) {  // the floor, away from the soles' rim: no bias
                        const Eigen::Vector3d pt = S_inv * pw;
                        const int ci = cell(pt.x()), cj = cell(pt.z());
                        if (ci >= 0 && cj >= 0 && ci < kCells && cj < kCells && footprint[std::size_t(cj) * kCells + ci])
                            continue;
                        QVERIFY2(std::abs(offset) <= 0.5 + 1e-3, qPrintable(QString::number(offset)));
                        ++floor;
                        continue;
                    }
                    if (h < 0.5) continue;  // the sole's rim: foot or floor
                    // The foot (and the legs): every pixel on the model, to the whole-mm rounding.
                    const double expected = 6 * std::exp(-h / 15);
                    worst = std::max(worst, std::abs(offset - expected));
                    if (h < 20) ++low, lowSum += offset, lowExpected += expected;
                    if (h > 80) {  // what is left of the multipath there is under 0.03 mm
                        QVERIFY2(std::abs(offset) <= 0.5 + expected + 1e-3, qPrintable(QString::number(offset)));
                        ++high;
                    }
                }
        }
        QVERIFY2(worst <= 0.5 + 1e-3, qPrintable(QStringLiteral("multipath off its model by %1 mm").arg(worst)));
        QVERIFY2(low > 20 && high > 500 && floor > 1000,
                 qPrintable(QStringLiteral("%1 low, %2 high, %3 floor pixels").arg(low).arg(high).arg(floor)));
        // Pulled out along the ray near the floor, by what the model says.
        QVERIFY2(lowSum / low > 1.0 && std::abs(lowSum - lowExpected) / low < 0.2,
                 qPrintable(QStringLiteral("%1 mm near the floor, %2 expected").arg(lowSum / low).arg(lowExpected / low)));
    }

    void nominalPosesAreOffByTheRequestedRanges() {
        const RgbdRig rig = turntableRig();
        for (std::uint64_t seed = 1; seed <= 6; ++seed)
            for (int c = 0; c < 8; ++c) {
                const auto& exact = rig.cameras[std::size_t(c)];
                PoseError e;
                const geometry::Camera nominal = nominalCameraInRange(exact, c, 10, 30, 3, 10, seed, &e);
                const double offset = (nominal.T_world_camera.translation() - exact.T_world_camera.translation()).norm();
                const double angle = angle_deg(nominal.T_world_camera.rotation() * exact.T_world_camera.rotation().transpose());
                QVERIFY2(offset >= 10 - 1e-9 && offset <= 30 + 1e-9, qPrintable(QString::number(offset)));
                QVERIFY2(angle >= 3 - 1e-6 && angle <= 10 + 1e-6, qPrintable(QString::number(angle)));
                QVERIFY(std::abs(offset - e.offset_mm.norm()) < 1e-9 && std::abs(angle - e.angle_deg) < 1e-6);
                QVERIFY(nominal.intrinsics.fx == exact.intrinsics.fx);
            }
        // Deterministic, and different per view and seed.
        const auto a = nominalCameraInRange(rig.cameras[0], 0, 10, 30, 3, 10, 7);
        const auto b = nominalCameraInRange(rig.cameras[0], 0, 10, 30, 3, 10, 7);
        const auto c = nominalCameraInRange(rig.cameras[0], 0, 10, 30, 3, 10, 8);
        QVERIFY(a.T_world_camera.matrix() == b.T_world_camera.matrix());
        QVERIFY(!(a.T_world_camera.matrix() == c.T_world_camera.matrix()));
    }

    void feetAreYawedApartOffCentreAndSway() {
        const double canonicalAxis[2] = {longAxis_deg(canonical_.left), longAxis_deg(canonical_.right)};
        int differentYaws = 0;
        for (std::uint64_t seed = 1; seed <= 6; ++seed) {
            const RealisticScene s = makeRealisticScene(canonical_, d435_, 8, seed);
            const geometry::TriangleMesh* posed[2] = {&s.feet.left, &s.feet.right};
            const geometry::TriangleMesh* canon[2] = {&canonical_.left, &canonical_.right};
            for (int f = 0; f < 2; ++f) {
                QVERIFY(std::abs(s.yaw_deg[f]) <= 25);
                // The foot on the floor turned by its yaw: its long axis, and every vertex.
                const double turned = std::remainder(longAxis_deg(*posed[f]) - canonicalAxis[f], 360.0);
                QVERIFY2(std::abs(turned - s.yaw_deg[f]) < 0.05,
                         qPrintable(QStringLiteral("axis turned %1°, yaw %2°").arg(turned).arg(s.yaw_deg[f])));
                double worst = 0;
                for (std::size_t k = 0; k < canon[f]->vertices_mm.size(); ++k)
                    worst = std::max(worst, (s.T_world_canonical[f] * canon[f]->vertices_mm[k].cast<double>() -
                                             posed[f]->vertices_mm[k].cast<double>()).norm());
                QVERIFY(worst < 1e-3);
                QVERIFY(std::abs(s.T_world_canonical[f].linear().col(1).y() - 1) < 1e-9);  // still on the floor
            }
            differentYaws += std::abs(s.yaw_deg[0] - s.yaw_deg[1]) > 2;
            // Apart as the truth says, within the requested range.
            QVERIFY(std::abs(feetGapAlongX(s.feet.left, s.feet.right) - s.gap_mm) < 1e-9);
            QVERIFY2(s.gap_mm >= 15 - 1 && s.gap_mm <= 150 + 1, qPrintable(QString::number(s.gap_mm)));
            QVERIFY(std::abs(s.stanceOffset_mm.x()) <= 50 && std::abs(s.stanceOffset_mm.y()) <= 50);
            // Legs: up to the knee, starting at the ankle cut.
            QVERIFY(!s.legs.empty());
            float top = 0, bottom = 1e9f;
            for (const auto& v : s.legs.vertices_mm) top = std::max(top, v.y()), bottom = std::min(bottom, v.y());
            QCOMPARE(double(top), 450.0);
            QVERIFY(std::abs(bottom - 105) < 1);  // 5 mm under the 110 mm cut
            // Sway: the truth is view 1; the others move rigidly, on the floor, by at most 5 mm.
            QCOMPARE(int(s.sway.size()), 8);
            QVERIFY(s.sway[0].S.matrix() == Eigen::Matrix4d::Identity());
            double largest = 0;
            for (std::size_t v = 1; v < 8; ++v) {
                const Eigen::Isometry3d& S = s.sway[v].S;
                QVERIFY(std::abs(S.translation().y()) < 1e-9 && std::abs(S.linear().col(1).y() - 1) < 1e-9);
                double moved = 0;
                for (const auto* m : posed)
                    for (const auto& p : m->vertices_mm)
                        moved = std::max(moved, (S * p.cast<double>() - p.cast<double>()).norm());
                QVERIFY2(moved <= 5 + 1e-6, qPrintable(QString::number(moved)));
                QVERIFY(std::abs(moved - s.sway[v].maxDisplacement_mm) < 1e-9);
                largest = std::max(largest, moved);
            }
            QVERIFY(largest > 0.5);
        }
        QVERIFY(differentYaws >= 4);  // independent per foot
        // Background objects beyond the turntable circle.
        QCOMPARE(scene_.objects.size(), qsizetype(d435_.backgroundObjects + 1));  // + the backdrop
        for (const auto& v : scene_.background.vertices_mm)
            QVERIFY(std::hypot(v.x(), v.z()) > 500 || v.z() <= -1500 + 1e-3);
    }

    void turntableSeesTheFeetAndItsFaultsAreDeterministic() {
        const auto sim = simulator(d435Noise_, d435_.sensor);
        for (int c = 0; c < 8; ++c) {
            const RgbdFrame a = sim->frame(c, 1, 0), b = sim->frame(c, 1, 0), other = sim->frame(c, 1, 1);
            QVERIFY(a.depth_mm == b.depth_mm && a.ir == b.ir);
            QVERIFY(a.depth_mm != other.depth_mm);
            // The feet (above the floor, inside 200 mm of the centre) fill part of every view.
            const auto& cam = rig_.cameras[std::size_t(c)];
            int feet = 0;
            for (int v = 0; v < kH; ++v)
                for (int u = 0; u < kW; ++u) {
                    const float z = sim->idealDepth(c)[std::size_t(v) * kW + u];
                    if (z == 0) continue;
                    const Eigen::Vector3d p = cam.T_world_camera * cam.backProject(u, v, z);
                    feet += p.y() > 5 && p.y() < 100 && std::hypot(p.x(), p.z()) < 350;
                }
            QVERIFY2(feet > 300, qPrintable(QStringLiteral("camera %1: %2 foot pixels").arg(c + 1).arg(feet)));
        }
    }
};

QTEST_GUILESS_MAIN(TestRgbdRealism)
#include "test_rgbd_realism.moc"
