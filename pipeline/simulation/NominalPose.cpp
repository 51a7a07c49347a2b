#include "simulation/NominalPose.h"

#include <algorithm>
#include <cmath>

#include "simulation/Random.h"

namespace pedis::simulation {

geometry::Camera nominalCamera(const geometry::Camera& exact, int index, double maxOffset_mm,
                               double maxTilt_deg, std::uint64_t seed) {
    const auto h = [&](int k) { return signedUnit(seed, std::uint64_t(index) * 16 + std::uint64_t(k)); };
    geometry::Camera c = exact;
    const Eigen::Vector3d axis = Eigen::Vector3d(h(0), h(1), h(2)).normalized();
    c.T_world_camera.linear() =
        Eigen::AngleAxisd(maxTilt_deg * M_PI / 180 * h(3), axis).toRotationMatrix() *
        exact.T_world_camera.linear();
    c.T_world_camera.translation() += maxOffset_mm * Eigen::Vector3d(h(4), h(5), h(6));
    return c;
}

geometry::Camera nominalCameraInRange(const geometry::Camera& exact, int index, double minOffset_mm,
                                      double maxOffset_mm, double minTilt_deg, double maxTilt_deg,
                                      std::uint64_t seed, PoseError* error) {
    // Streams 8-15 of the view: independent of nominalCamera's 0-6.
    const auto h = [&](int k) { return signedUnit(seed, std::uint64_t(index) * 16 + 8 + std::uint64_t(k)); };
    const auto unitVector = [&](int k) {  // uniform on the sphere (Marsaglia-free: z and azimuth)
        const double z = h(k), phi = M_PI * h(k + 1), r = std::sqrt(std::max(0.0, 1 - z * z));
        return Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), z);
    };
    const auto between = [](double lo, double hi, double u) { return lo + (hi - lo) * 0.5 * (u + 1); };
    PoseError e;
    e.offset_mm = between(minOffset_mm, maxOffset_mm, h(0)) * unitVector(1);
    e.axis = unitVector(3);
    e.angle_deg = between(minTilt_deg, maxTilt_deg, h(5));
    geometry::Camera c = exact;
    c.T_world_camera.linear() =
        Eigen::AngleAxisd(e.angle_deg * M_PI / 180, e.axis).toRotationMatrix() * exact.T_world_camera.linear();
    c.T_world_camera.translation() += e.offset_mm;
    if (error) *error = e;
    return c;
}

}  // namespace pedis::simulation
