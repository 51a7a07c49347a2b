#pragma once
// A regular occupancy grid (the visual hull's voxels), world frame, mm.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace pedis::geometry {

/// Voxel (i, j, k) has its centre at origin_mm + voxel_mm * (i, j, k) in the world frame (mm).
struct VoxelGrid {
    Eigen::Vector3d origin_mm = Eigen::Vector3d::Zero();  ///< centre of voxel (0, 0, 0), world
    double voxel_mm = 1;
    Eigen::Vector3i dims = Eigen::Vector3i::Zero();
    std::vector<std::uint8_t> filled;  ///< x fastest, then y, then z
    std::size_t index(int i, int j, int k) const { return (std::size_t(k) * dims.y() + j) * dims.x() + i; }
    bool at(int i, int j, int k) const {
        return i >= 0 && j >= 0 && k >= 0 && i < dims.x() && j < dims.y() && k < dims.z() && filled[index(i, j, k)];
    }
    Eigen::Vector3d centre(int i, int j, int k) const { return origin_mm + voxel_mm * Eigen::Vector3d(i, j, k); }
    std::size_t count() const;
};

}  // namespace pedis::geometry
