#include "calibration/tower/TowerBlock.h"

#include "geometry/MeshBuilders.h"

#include <Eigen/Geometry>
#include <cmath>

namespace pedis::calibration {

namespace {
// The block's own frame has its sides facing ±X and ±Z; the world turns it by 45° about Y.
const Eigen::Matrix3d& R_world_block() {
    static const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitY()).toRotationMatrix();
    return R;
}
// Side k faces block direction: 0 +X, 1 +Z, 2 -X, 3 -Z (turned to +X+Z, -X+Z, -X-Z, +X-Z).
Eigen::Vector3d blockNormal(int side) {
    static const Eigen::Vector3d n[4] = {{1, 0, 0}, {0, 0, 1}, {-1, 0, 0}, {0, 0, -1}};
    return n[side & 3];
}
}  // namespace

Eigen::Vector3d TowerBlock::sideNormal(int side) const { return R_world_block() * blockNormal(side); }

Eigen::Vector3d TowerBlock::markCentre(int side, int mark) const {
    // Mark 1: top floor centre; 2, 3: middle floor left, right; 4, 5: bottom floor left, right.
    const int floorIndex = mark == 1 ? 2 : (mark <= 3 ? 1 : 0);
    const double half = 0.5 * floorWidth_mm[std::size_t(floorIndex)];
    const double height = baseHeight_mm + (floorIndex + 0.5) * floorHeight_mm;
    const double lateral = mark == 1 ? 0.0 : ((mark % 2 == 0) ? -0.5 : 0.5) * half;
    const Eigen::Vector3d n = blockNormal(side);
    // "Left" as the facing camera sees it: the camera looks along f = -n with up Y, so its
    // image right is f x up = up x n.
    const Eigen::Vector3d right = Eigen::Vector3d::UnitY().cross(n);
    const Eigen::Vector3d p = half * n + lateral * right + height * Eigen::Vector3d::UnitY();
    return R_world_block() * p;
}

geometry::TriangleMesh TowerBlock::mesh() const {
    geometry::TriangleMesh m;
    const float hb = float(0.5 * baseWidth_mm);
    geometry::appendMesh(m, geometry::boxMesh({-hb, 0, -hb}, {hb, float(baseHeight_mm), hb}));
    for (int f = 0; f < 3; ++f) {
        const float h = float(0.5 * floorWidth_mm[std::size_t(f)]);
        const float y0 = float(baseHeight_mm + f * floorHeight_mm);
        geometry::appendMesh(m, geometry::boxMesh({-h, y0, -h}, {h, y0 + float(floorHeight_mm), h}));
    }
    const Eigen::Matrix3f R = R_world_block().cast<float>();
    for (auto& v : m.vertices_mm) v = R * v;
    return m;
}

float TowerBlock::albedoAt(const Eigen::Vector3f& p, const Eigen::Vector3f& n) const {
    constexpr float kWhite = 0.85f, kBlack = 0.04f;
    if (std::abs(n.y()) > 0.5f) return kWhite;  // tops of the floors
    int side = 0;
    double bestDot = -2;
    for (int k = 0; k < 4; ++k) {
        const double d = sideNormal(k).cast<float>().dot(n);
        if (d > bestDot) bestDot = d, side = k;
    }
    const Eigen::Vector3d pd = p.cast<double>();
    for (int mark = 1; mark <= 5; ++mark) {
        const Eigen::Vector3d c = markCentre(side, mark);
        if (std::abs((pd - c).dot(sideNormal(side))) > 1.0) continue;  // another floor's face
        const double r = (pd - c).norm();
        if (r >= markInnerRadius_mm && r <= markOuterRadius_mm) return kBlack;
    }
    return kWhite;
}

}  // namespace pedis::calibration
