#pragma once
// CPU z-buffer rasterizer for the simulated rigs: renders a triangle mesh (world mm) through a
// Camera into per-pixel depth, triangle id, barycentric coordinates and surface normal.
// Deterministic, thread-safe (no GL context), usable from QThreadPool workers.
//
//   RasterFrame f = rasterize(mesh, camera);
//   float z = f.depthAt(u, v);      // mm along the optical axis, 0 where nothing was hit
//
// Distortion: rasterization is done in undistorted pixel coordinates (exact pinhole); a caller
// that simulates lens distortion remaps the result (see simulation/wound/WoundPhotos.cpp).
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "geometry/Camera.h"
#include "geometry/Mesh.h"

namespace pedis::render {

struct RasterFrame {
    int width = 0, height = 0;
    std::vector<float> depth_mm;        ///< z in the camera frame, 0 = no surface
    std::vector<std::int32_t> triangle;  ///< index into mesh.triangles, -1 = none
    std::vector<Eigen::Vector2f> bary;   ///< weights of triangle vertices 1 and 2 (w0 = 1-w1-w2)
    std::vector<Eigen::Vector3f> normal_camera;  ///< unit, camera frame, facing the camera

    std::size_t index(int u, int v) const { return std::size_t(v) * width + u; }
    float depthAt(int u, int v) const { return depth_mm[index(u, v)]; }
    /// World position (mm) of the surface seen at pixel (u, v), from the barycentrics.
    Eigen::Vector3f worldPointAt(const geometry::TriangleMesh& mesh, int u, int v) const;
};

struct RasterOptions {
    bool cullBackFaces = false;  ///< keep false for open meshes (platform, marks)
};

/// Renders `mesh` seen by `camera` (its intrinsics and T_world_camera; distortion ignored).
RasterFrame rasterize(const geometry::TriangleMesh& mesh, const geometry::Camera& camera,
                      const RasterOptions& options = {});

}  // namespace pedis::render
