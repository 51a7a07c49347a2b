#include "simulation/RgbdRig.h"

#include "core/Error.h"
#include "geometry/MeshBuilders.h"

#include "simulation/Random.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace pedis::simulation {
namespace {

// Seeds independent streams for (seed, camera, frame) reproducibly.
std::uint64_t mix(std::uint64_t x) { return splitmix64(x); }

// Small deterministic generator (xorshift128+) with uniform and Box-Muller normal draws, so the
// same seed gives the same frames with any standard library.
class Rng {
public:
    explicit Rng(std::uint64_t seed) : a_(mix(seed)), b_(mix(seed ^ 0x5851f42d4c957f2dULL)) {}
    double uniform() {
        std::uint64_t x = a_;
        const std::uint64_t y = b_;
        a_ = y;
        x ^= x << 23;
        b_ = x ^ y ^ (x >> 17) ^ (y >> 26);
        return double((b_ + y) >> 11) * (1.0 / 9007199254740992.0);
    }
    double normal() {
        if (hasSpare_) {
            hasSpare_ = false;
            return spare_;
        }
        const double u = std::max(uniform(), 1e-300), v = uniform();
        const double r = std::sqrt(-2 * std::log(u));
        spare_ = r * std::sin(2 * M_PI * v);
        hasSpare_ = true;
        return r * std::cos(2 * M_PI * v);
    }

private:
    std::uint64_t a_, b_;
    double spare_ = 0;
    bool hasSpare_ = false;
};

constexpr float kAlbedoFoot = 0.75f, kAlbedoPlatform = 0.12f, kAlbedoRig = 0.25f,
                kAlbedoBackground = 0.4f;

// IR speckle holes of one frame (issue 19 part 5): discs of random radius with a ragged rim,
// from their own stream so that the other noise of the frame does not change with them.
std::vector<std::uint8_t> speckleHoles(const RgbdSensorFaults& f, int width, int height, std::uint64_t seed) {
    std::vector<std::uint8_t> mask(std::size_t(width) * height, 0);
    Rng rng(seed);
    const double expected = f.speckleHolesPer100kPixels * double(width) * height / 1e5;
    const int count = int(std::floor(expected + rng.uniform()));
    for (int k = 0; k < count; ++k) {
        const double cx = rng.uniform() * width, cy = rng.uniform() * height;
        const double R = 1 + rng.uniform() * (f.speckleHoleRadius_px - 1);
        const int r = int(std::ceil(1.3 * R));
        for (int y = std::max(0, int(cy) - r); y <= std::min(height - 1, int(cy) + r); ++y)
            for (int x = std::max(0, int(cx) - r); x <= std::min(width - 1, int(cx) + r); ++x) {
                const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
                if (d <= R || (d <= 1.3 * R && rng.uniform() < 0.5)) mask[std::size_t(y) * width + x] = 1;
            }
    }
    return mask;
}

}  // namespace

RgbdRig defaultRgbdRig() {
    RgbdRig rig;
    // #1, #2 behind the heels (-Z) at 100 mm, #3, #4 in front of the toes (+Z) at 120 mm;
    // #1 on the +X side, numbering around the platform.
    const Eigen::Vector3d positions[4] = {
        {300, 100, -300}, {-300, 100, -300}, {-300, 120, 300}, {300, 120, 300}};
    for (int i = 0; i < 4; ++i) {
        geometry::Camera c;
        c.name = QStringLiteral("camera_%1").arg(i + 1);
        c.serial = QStringLiteral("sim-rgbd-%1").arg(i + 1);
        c.intrinsics = geometry::Intrinsics::fromFov(640, 480, 71.5, 55.0);
        const Eigen::Vector3d target(0, positions[i].y(), 0);  // horizontal optical axis
        c.T_world_camera = geometry::lookAt(positions[i], target);
        rig.cameras.push_back(c);
    }
    return rig;
}

RgbdRig turntableRig(int width_px, int height_px, double radius_mm, double height_mm, double target_mm,
                     int stations) {
    RgbdRig rig;
    for (int k = 0; k < stations; ++k) {
        const double a = 2 * M_PI * k / stations;
        geometry::Camera c;
        c.name = QStringLiteral("camera_%1").arg(k + 1);
        c.serial = QStringLiteral("sim-d435-%1").arg(k + 1);
        c.intrinsics = geometry::Intrinsics::fromFov(width_px, height_px, 87.0, 58.0);
        const Eigen::Vector3d eye(radius_mm * std::sin(a), height_mm, -radius_mm * std::cos(a));
        c.T_world_camera = geometry::lookAt(eye, Eigen::Vector3d(0, target_mm, 0));
        rig.cameras.push_back(c);
    }
    return rig;
}

namespace {

void addRig(RgbdScene& s, const RgbdRig& rig) {
    // Platform: a dark mat 640 x 640 mm, top at y = 0.
    geometry::appendMesh(s.mesh, geometry::boxMesh({-320, -20, -320}, {320, 0, 320}));
    s.part.resize(s.mesh.triangles.size(), RgbdScene::Platform);
    // Each camera body (110 x 30 x 25 mm) on a bracket post from the platform up to it.
    for (const auto& c : rig.cameras) {
        const Eigen::Vector3f p = c.T_world_camera.translation().cast<float>();
        geometry::appendMesh(s.mesh, geometry::boxMesh(p - Eigen::Vector3f(15, p.y() + 20, 15),
                                   Eigen::Vector3f(p.x() + 15, p.y() - 14, p.z() + 15)));
        geometry::TriangleMesh body = geometry::boxMesh({-55, -14, -12}, {55, 14, 12});
        const Eigen::Matrix3f R = c.T_world_camera.rotation().cast<float>();
        for (auto& v : body.vertices_mm) v = R * v + p - R.col(2) * 13.f;  // behind the lens
        geometry::appendMesh(s.mesh, body);
    }
    s.part.resize(s.mesh.triangles.size(), RgbdScene::Rig);
}

}  // namespace

RgbdScene RgbdScene::withFeet(const measurement::FootPair& feet, const RgbdRig& rig) {
    RgbdScene s;
    addRig(s, rig);
    geometry::appendMesh(s.mesh, feet.left);
    geometry::appendMesh(s.mesh, feet.right);
    s.part.resize(s.mesh.triangles.size(), Foot);
    s.mirroredFeet = feet.left;
    geometry::appendMesh(s.mirroredFeet, feet.right);
    for (auto& v : s.mirroredFeet.vertices_mm) v.y() = -v.y();
    return s;
}

RgbdScene RgbdScene::withTower(const calibration::TowerBlock& tower, const RgbdRig& rig) {
    RgbdScene s;
    addRig(s, rig);
    geometry::appendMesh(s.mesh, tower.mesh());
    s.part.resize(s.mesh.triangles.size(), Tower);
    s.tower = tower;
    s.hasTower = true;
    return s;
}

RgbdSimulator::RgbdSimulator(RgbdRig rig, RgbdScene scene, RgbdNoiseModel noise)
    : rig_(std::move(rig)), noise_(noise) {
    scenes_.push_back(std::move(scene));
    build();
}

RgbdSimulator::RgbdSimulator(RgbdRig rig, std::vector<RgbdScene> scenePerCamera, RgbdNoiseModel noise,
                             RgbdSensorFaults faults)
    : rig_(std::move(rig)), scenes_(std::move(scenePerCamera)), noise_(noise), faults_(faults) {
    if (scenes_.size() != 1 && scenes_.size() != rig_.cameras.size())
        throw Error(QStringLiteral("RGB-D simulator: %1 scenes for %2 cameras; give one scene or one per camera")
                        .arg(scenes_.size())
                        .arg(rig_.cameras.size()));
    build();
}

void RgbdSimulator::build() {
    const double cosGrazing = std::cos(noise_.grazingLimit_deg * M_PI / 180);
    for (std::size_t camIndex = 0; camIndex < rig_.cameras.size(); ++camIndex) {
        const auto& cam = rig_.cameras[camIndex];
        const RgbdScene& scene = scenes_.size() == 1 ? scenes_[0] : scenes_[camIndex];
        View v;
        v.raster = render::rasterize(scene.mesh, cam);
        const render::RasterFrame& r = v.raster;
        const std::size_t n = std::size_t(r.width) * r.height;
        v.depth.assign(n, 0.f);
        v.irIdeal.assign(n, 3.f);  // dark room
        render::RasterFrame mirror;
        if (!scene.mirroredFeet.triangles.empty()) mirror = render::rasterize(scene.mirroredFeet, cam);
        const Eigen::Matrix3f R_world_camera = cam.T_world_camera.rotation().cast<float>();
        if (faults_.multipath_mm > 0) v.multipath.assign(n, 0.f);
        for (int y = 0; y < r.height; ++y)
            for (int x = 0; x < r.width; ++x) {
                const std::size_t i = r.index(x, y);
                if (r.triangle[i] < 0) continue;
                float z = r.depth_mm[i];
                const Eigen::Vector3f ray = cam.backProject(x, y, 1.0).normalized().cast<float>();
                Eigen::Vector3f nrm = r.normal_camera[i];
                const float cosIncidence = std::abs(nrm.dot(ray));
                const std::uint8_t part = scene.part[std::size_t(r.triangle[i])];
                float albedo = part == RgbdScene::Foot ? kAlbedoFoot
                               : part == RgbdScene::Platform ? kAlbedoPlatform
                               : part == RgbdScene::Rig ? kAlbedoRig
                               : part == RgbdScene::Background ? kAlbedoBackground
                                                        : 0.85f;
                if (part == RgbdScene::Tower)
                    albedo = scene.tower.albedoAt(r.worldPointAt(scene.mesh, x, y), R_world_camera * nrm);
                // The "inverted image" under the contact surface (§4.2): the glossy platform
                // mirrors the parts of the feet near it; depth sees them below the platform,
                // darker in IR.
                if (part == RgbdScene::Platform && !mirror.depth_mm.empty() && mirror.triangle[i] >= 0 &&
                    mirror.depth_mm[i] > z) {
                    const Eigen::Vector3f pm = mirror.worldPointAt(scene.mirroredFeet, x, y);
                    if (-pm.y() < noise_.reflectionHeight_mm) {
                        z = mirror.depth_mm[i];
                        albedo = kAlbedoFoot * float(noise_.reflectionIrFactor);
                    }
                }
                if (cosIncidence < cosGrazing || z < noise_.minRange_mm || z > noise_.maxRange_mm) continue;
                v.depth[i] = z;
                // Multipath (issue 19 part 5): the floor's second bounce lengthens the path of
                // the foot surface near it, decaying with the height above the floor.
                if (!v.multipath.empty() && part == RgbdScene::Foot) {
                    const float h = std::max(0.f, r.worldPointAt(scene.mesh, x, y).y());
                    v.multipath[i] = float(faults_.multipath_mm * std::exp(-h / faults_.multipathDecay_mm));
                }
                // Active IR: reflectance x incidence, falling with the square of the distance;
                // the sensor gain saturates the nearest skin.
                v.irIdeal[i] = std::min(255.f, 3.f + 360.f * albedo * std::sqrt(cosIncidence) *
                                                        std::pow(420.f / z, 2.f));
            }
        // Depth edges: pixels next to a step of more than edge_jump_mm (flying pixels).
        v.edge.assign(n, 0);
        v.edgeOther.assign(n, 0.f);
        for (int y = 1; y + 1 < r.height; ++y)
            for (int x = 1; x + 1 < r.width; ++x) {
                const std::size_t i = r.index(x, y);
                const float z = v.depth[i];
                if (z == 0) continue;
                float farthest = z;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const float zn = v.depth[r.index(x + dx, y + dy)];
                        if (zn > 0 && std::abs(zn - z) > std::abs(farthest - z)) farthest = zn;
                    }
                if (std::abs(farthest - z) > noise_.edgeJump_mm && farthest > z) {
                    v.edge[i] = 1;
                    v.edgeOther[i] = farthest;
                }
            }
        views_.push_back(std::move(v));
    }
    // Pixels whose surface another projector also lights (for simultaneous projection).
    for (std::size_t c = 0; c < views_.size(); ++c) {
        View& v = views_[c];
        v.sharedLight.assign(v.depth.size(), 0);
        if (!noise_.simultaneousProjection) continue;
        const auto& cam = rig_.cameras[c];
        for (int y = 0; y < v.raster.height; ++y)
            for (int x = 0; x < v.raster.width; ++x) {
                const std::size_t i = v.raster.index(x, y);
                if (v.depth[i] == 0) continue;
                const Eigen::Vector3d pw = cam.T_world_camera * cam.backProject(x, y, v.depth[i]);
                for (std::size_t o = 0; o < views_.size(); ++o) {
                    if (o == c) continue;
                    const auto& other = rig_.cameras[o];
                    const Eigen::Vector3d pc = other.T_world_camera.inverse() * pw;
                    const auto uv = other.projectCamera(pc);
                    if (!uv) continue;
                    const int u = int(std::lround(uv->x())), w = int(std::lround(uv->y()));
                    if (u < 0 || w < 0 || u >= v.raster.width || w >= v.raster.height) continue;
                    const float zo = views_[o].raster.depth_mm[views_[o].raster.index(u, w)];
                    if (zo > 0 && std::abs(zo - pc.z()) < 5) v.sharedLight[i] = 1;
                }
            }
    }
}

RgbdFrame RgbdSimulator::frame(int camera, std::uint64_t seed, int frameIndex) const {
    const View& v = views_.at(std::size_t(camera));
    Rng rng(mix(seed) ^ mix(std::uint64_t(camera) * 1000003ULL + std::uint64_t(frameIndex)));
    RgbdFrame f;
    f.width = v.raster.width;
    f.height = v.raster.height;
    const std::size_t n = v.depth.size();
    f.depth_mm.assign(n, 0);
    f.ir.assign(n, 0);
    const std::vector<std::uint8_t> holes =
        faults_.speckleHolesPer100kPixels > 0
            ? speckleHoles(faults_, f.width, f.height,
                           mix(seed ^ 0x5bec71e5ULL) ^ mix(std::uint64_t(camera) * 1000003ULL + std::uint64_t(frameIndex)))
            : std::vector<std::uint8_t>{};
    const double fb = (faults_.stereoFocal_px > 0 ? faults_.stereoFocal_px
                                                  : rig_.cameras[std::size_t(camera)].intrinsics.fx) *
                      faults_.stereoBaseline_mm;
    for (std::size_t i = 0; i < n; ++i) {
        double ir = v.irIdeal[i] + noise_.irNoiseSigma * rng.normal();
        f.ir[i] = std::uint8_t(std::clamp(std::lround(ir), 0L, 255L));
        double z = v.depth[i];
        if (z == 0) continue;
        if (rng.uniform() < noise_.dropoutProbability) continue;
        if (!v.multipath.empty()) z += v.multipath[i];
        double sigma = faults_.depthSigmaAt1m_mm > 0 ? faults_.depthSigmaAt1m_mm * (z / 1000.0) * (z / 1000.0)
                                                     : noise_.axialSigmaAt500_mm * (z / 500.0) * (z / 500.0);
        if (v.sharedLight[i]) {  // two patterns overlap: holes and much larger noise
            if (rng.uniform() < 0.15) continue;
            sigma *= 4;
        }
        if (v.edge[i] && rng.uniform() < noise_.flyingPixelProbability)
            z += rng.uniform() * (v.edgeOther[i] - z);  // a mix of foreground and background
        z += sigma * rng.normal();
        if (!holes.empty() && holes[i]) continue;
        if (faults_.disparitySubpixel_px > 0) {  // z = f b / (k s), k whole
            const double k = std::round(fb / (z * faults_.disparitySubpixel_px));
            if (k < 1) continue;
            z = fb / (k * faults_.disparitySubpixel_px);
        }
        if (z < noise_.minRange_mm || z > noise_.maxRange_mm) continue;
        f.depth_mm[i] = std::uint16_t(std::lround(z));  // whole millimetres
    }
    return f;
}

}  // namespace pedis::simulation
