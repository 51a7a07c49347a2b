#pragma once
// The pose a real rig knows before calibration: each bracket is mounted within a few mm and a
// degree or two of the rig drawing. Simulated sessions record these in session.json and keep the
// exact poses for the ground truth, so that calibration has something to recover.
#include <cstdint>

#include "geometry/Camera.h"

namespace pedis::simulation {

/// `exact` tilted by up to `maxTilt_deg` about a random axis and moved by up to `maxOffset_mm`
/// along each world axis; deterministic in (seed, index).
geometry::Camera nominalCamera(const geometry::Camera& exact, int index, double maxOffset_mm,
                               double maxTilt_deg, std::uint64_t seed);

/// The error of a nominal pose: nominal = exact moved by `offset_mm` (world mm) and turned by
/// `angle_deg` about `axis` (world, through the camera centre).
struct PoseError {
    Eigen::Vector3d offset_mm = Eigen::Vector3d::Zero();
    Eigen::Vector3d axis = Eigen::Vector3d::UnitY();
    double angle_deg = 0;
};
/// A rough pose as another rig gives it (issue 19: "10-20 mm and a few degrees off"): `exact`
/// moved by a distance uniform in [minOffset_mm, maxOffset_mm] in a random direction and turned
/// by an angle uniform in [minTilt_deg, maxTilt_deg] about a random axis through its centre;
/// deterministic in (seed, index). `error` (optional) receives what was applied.
geometry::Camera nominalCameraInRange(const geometry::Camera& exact, int index, double minOffset_mm,
                                      double maxOffset_mm, double minTilt_deg, double maxTilt_deg,
                                      std::uint64_t seed, PoseError* error = nullptr);

}  // namespace pedis::simulation
