#pragma once
// Small mesh builders for scenes and targets (mm, the caller's frame).
#include <Eigen/Core>
#include <cstddef>

#include "geometry/Mesh.h"

namespace pedis::geometry {

/// Closed axis-aligned box mesh [lo, hi] (mm), outward triangles.
TriangleMesh boxMesh(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi);
/// Appends `part` to `mesh`; returns the index of its first triangle.
std::size_t appendMesh(TriangleMesh& mesh, const TriangleMesh& part);

}  // namespace pedis::geometry
