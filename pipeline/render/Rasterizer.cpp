#include "render/Rasterizer.h"

#include <algorithm>
#include <cmath>

namespace pedis::render {

Eigen::Vector3f RasterFrame::worldPointAt(const geometry::TriangleMesh& mesh, int u, int v) const {
    const std::size_t i = index(u, v);
    const int t = triangle[i];
    if (t < 0) return Eigen::Vector3f::Constant(std::nanf(""));
    const auto& tri = mesh.triangles[std::size_t(t)];
    const Eigen::Vector2f b = bary[i];
    return (1 - b.x() - b.y()) * mesh.vertices_mm[tri[0]] + b.x() * mesh.vertices_mm[tri[1]] +
           b.y() * mesh.vertices_mm[tri[2]];
}

RasterFrame rasterize(const geometry::TriangleMesh& mesh, const geometry::Camera& camera,
                      const RasterOptions& options) {
    const auto& K = camera.intrinsics;
    RasterFrame f;
    f.width = K.width;
    f.height = K.height;
    const std::size_t n = std::size_t(f.width) * f.height;
    f.depth_mm.assign(n, 0.f);
    f.triangle.assign(n, -1);
    f.bary.assign(n, Eigen::Vector2f::Zero());
    f.normal_camera.assign(n, Eigen::Vector3f::Zero());

    // Vertices in the camera frame, then in undistorted pixels (u, v) with depth z.
    const Eigen::Isometry3f T_camera_world = camera.T_world_camera.inverse().cast<float>();
    std::vector<Eigen::Vector3f> pc(mesh.vertices_mm.size());
    for (std::size_t i = 0; i < pc.size(); ++i) pc[i] = T_camera_world * mesh.vertices_mm[i];
    constexpr float kNear = 1.0f;  // mm: triangles crossing this plane are skipped
    const float fx = float(K.fx), fy = float(K.fy), cx = float(K.cx), cy = float(K.cy);

    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto& tri = mesh.triangles[t];
        const Eigen::Vector3f& a = pc[tri[0]];
        const Eigen::Vector3f& b = pc[tri[1]];
        const Eigen::Vector3f& c = pc[tri[2]];
        if (a.z() < kNear || b.z() < kNear || c.z() < kNear) continue;
        Eigen::Vector3f nrm = (b - a).cross(c - a);
        const float len = nrm.norm();
        if (len <= 0) continue;
        nrm /= len;
        const bool facing = nrm.dot(a) < 0;  // normal points back to the camera centre
        if (options.cullBackFaces && !facing) continue;
        if (!facing) nrm = -nrm;
        const Eigen::Vector2f pa(fx * a.x() / a.z() + cx, fy * a.y() / a.z() + cy);
        const Eigen::Vector2f pb(fx * b.x() / b.z() + cx, fy * b.y() / b.z() + cy);
        const Eigen::Vector2f pcx(fx * c.x() / c.z() + cx, fy * c.y() / c.z() + cy);
        const float area = (pb - pa).x() * (pcx - pa).y() - (pb - pa).y() * (pcx - pa).x();
        if (std::abs(area) < 1e-12f) continue;
        const int u0 = std::max(0, int(std::ceil(std::min({pa.x(), pb.x(), pcx.x()}))));
        const int u1 = std::min(f.width - 1, int(std::floor(std::max({pa.x(), pb.x(), pcx.x()}))));
        const int v0 = std::max(0, int(std::ceil(std::min({pa.y(), pb.y(), pcx.y()}))));
        const int v1 = std::min(f.height - 1, int(std::floor(std::max({pa.y(), pb.y(), pcx.y()}))));
        if (u0 > u1 || v0 > v1) continue;
        // Perspective-correct interpolation: screen-space weights divided by z.
        const float iza = 1 / a.z(), izb = 1 / b.z(), izc = 1 / c.z();
        for (int v = v0; v <= v1; ++v)
            for (int u = u0; u <= u1; ++u) {
                const Eigen::Vector2f p{float(u), float(v)};
                const float w1 = ((p - pa).x() * (pcx - pa).y() - (p - pa).y() * (pcx - pa).x()) / area;
                const float w2 = ((pb - pa).x() * (p - pa).y() - (pb - pa).y() * (p - pa).x()) / area;
                const float w0 = 1 - w1 - w2;
                if (w0 < 0 || w1 < 0 || w2 < 0) continue;
                const float iz = w0 * iza + w1 * izb + w2 * izc;
                const float z = 1 / iz;
                const std::size_t i = f.index(u, v);
                if (f.depth_mm[i] != 0 && f.depth_mm[i] <= z) continue;
                f.depth_mm[i] = z;
                f.triangle[i] = std::int32_t(t);
                f.bary[i] = Eigen::Vector2f(w1 * izb * z, w2 * izc * z);
                f.normal_camera[i] = nrm;
            }
    }
    return f;
}

}  // namespace pedis::render
