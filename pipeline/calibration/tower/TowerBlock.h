#pragma once
// The tower-type calibration block of the RGB-D document (§3.1): a white base 18 mm high and
// three 50 mm floors 200, 160 and 120 mm wide, with black hollow circular marks: two per side on
// the lower and middle floors, one on the top floor (five per side, numbered 1-5 from top to
// bottom and left to right as the facing camera sees them, §3.2).
//
// World frame (mm): the block stands at the platform centre on y = 0, turned 45° about Y so that
// each side faces one camera of the square rig (cameras on the diagonals).
#include <array>
#include <vector>

#include "geometry/Mesh.h"

namespace pedis::calibration {

struct TowerBlock {
    double baseWidth_mm = 220, baseHeight_mm = 18;
    std::array<double, 3> floorWidth_mm{200, 160, 120};  ///< bottom, middle, top
    double floorHeight_mm = 50;
    double markOuterRadius_mm = 13, markInnerRadius_mm = 8;  ///< the black ring

    /// Outward unit normal of side k (0-3) in the world frame: sides face the diagonals
    /// (+X+Z, -X+Z, -X-Z, +X-Z) / sqrt(2).
    Eigen::Vector3d sideNormal(int side) const;
    /// World centre (mm) of mark m (1-5) on side k, on the face surface.
    Eigen::Vector3d markCentre(int side, int mark) const;
    /// Closed mesh of the block (world mm).
    geometry::TriangleMesh mesh() const;
    /// IR albedo at a world point on the block with face normal n: white, black on the rings.
    float albedoAt(const Eigen::Vector3f& p_world, const Eigen::Vector3f& n_world) const;
};

}  // namespace pedis::calibration
