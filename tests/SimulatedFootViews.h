#pragma once
// Views of the phantom feet from another rig with rough poses (issue 19 part 3), in memory: the
// surface sampled as seen from cameras on a circle, with noise, each view but the reference moved
// by a pose error and the foot's sway. For test_global_registration and bench_global_registration.
#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#include "geometry/Mesh.h"

namespace pedis::test {

constexpr int kViews = 5;

/// A rigid move (world mm): turned by minDeg..maxDeg about a random axis through `centre`, then
/// shifted by minMm..maxMm in a random direction.
inline Eigen::Isometry3d randomMove(std::mt19937& rng, double minMm, double maxMm, double minDeg, double maxDeg,
                             const Eigen::Vector3d& centre) {
    std::normal_distribution<double> g(0, 1);
    std::uniform_real_distribution<double> u(0, 1);
    const Eigen::Vector3d axis = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const Eigen::Vector3d dir = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const double deg = minDeg + (maxDeg - minDeg) * u(rng), mm = minMm + (maxMm - minMm) * u(rng);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T = Eigen::Translation3d(dir * mm + centre) * Eigen::AngleAxisd(deg * M_PI / 180, axis) * Eigen::Translation3d(-centre);
    return T;
}

/// Ranges of the simulated errors: a view's pose error (shift of the foot's centre, rotation
/// about it) and the foot's sway before the view, both drawn uniformly per view.
struct Errors {
    double poseMinMm = 10, poseMaxMm = 30, poseMinDeg = 3, poseMaxDeg = 10;
    double swayMinMm = 0, swayMaxMm = 5, swayMaxDeg = 1;
};

/// The views of `feet` from `views` cameras on a circle (radius 450 mm, 400 mm up) around
/// `centre`: per visible triangle (facing the camera) random surface points, 0.35 per mm^2, with
/// isotropic noise of sd 0.3 mm. View i's points are moved by truth[i] = pose error * sway
/// (truth[0] = identity: the reference camera_1 defines the frame).
struct Scene {
    geometry::CameraClouds clouds;
    std::vector<Eigen::Isometry3d> truth;
    std::vector<std::vector<Eigen::Vector3f>> exact;  ///< each view's points before the move
    std::vector<double> sway_mm;                      ///< the sway's shift of each view
};

inline Scene makeScene(const std::vector<const geometry::TriangleMesh*>& feet, const Eigen::Vector3d& centre,
                       const Errors& e, unsigned seed, int views = kViews) {
    Scene s;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::normal_distribution<float> noise(0, 0.3f);
    for (int v = 0; v < views; ++v) {
        const double phi = 2 * M_PI * v / views + 0.3;
        const Eigen::Vector3f cam(float(centre.x() + 450 * std::cos(phi)), 400.f, float(centre.z() + 450 * std::sin(phi)));
        Eigen::Isometry3d sway = Eigen::Isometry3d::Identity(), pose = Eigen::Isometry3d::Identity();
        if (v > 0) {
            sway = randomMove(rng, e.swayMinMm, e.swayMaxMm, 0, e.swayMaxDeg, centre);
            pose = randomMove(rng, e.poseMinMm, e.poseMaxMm, e.poseMinDeg, e.poseMaxDeg, centre);
        }
        const Eigen::Isometry3d T = pose * sway;
        std::vector<Eigen::Vector3f> pts;
        for (const geometry::TriangleMesh* mesh : feet)
            for (const Eigen::Vector3i& t : mesh->triangles) {
                const Eigen::Vector3f a = mesh->vertices_mm[t[0]], b = mesh->vertices_mm[t[1]], c = mesh->vertices_mm[t[2]];
                const Eigen::Vector3f n = (b - a).cross(c - a);
                const float area = 0.5f * n.norm();
                if (area <= 0) continue;
                const Eigen::Vector3f mid = (a + b + c) / 3;
                if (n.normalized().dot((cam - mid).normalized()) < 0.15f) continue;  // faces away
                const int k = int(std::floor(0.35 * area + u(rng)));
                for (int i = 0; i < k; ++i) {
                    const float r1 = float(std::sqrt(u(rng))), r2 = float(u(rng));
                    const Eigen::Vector3f p = (1 - r1) * a + r1 * (1 - r2) * b + r1 * r2 * c;
                    pts.push_back(p + Eigen::Vector3f(noise(rng), noise(rng), noise(rng)));
                }
            }
        geometry::PointCloud cloud;
        const Eigen::Matrix4f Tf = T.matrix().cast<float>();
        for (const auto& p : pts) cloud.points_mm.push_back(Tf.topLeftCorner<3, 3>() * p + Tf.topRightCorner<3, 1>());
        s.clouds.clouds.push_back(std::move(cloud));
        s.clouds.cameras.push_back(QStringLiteral("camera_%1").arg(v + 1));
        s.clouds.viewpoints_mm.push_back((T * cam.cast<double>()).cast<float>());
        s.truth.push_back(T);
        s.exact.push_back(std::move(pts));
        s.sway_mm.push_back((sway * centre - centre).norm());
    }
    return s;
}

}  // namespace pedis::test
