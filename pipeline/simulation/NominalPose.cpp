#include "simulation/NominalPose.h"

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

}  // namespace pedis::simulation
