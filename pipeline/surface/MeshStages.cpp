#include "surface/MeshStages.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <unordered_map>


namespace pedis::surface {

MeshReport checkMesh(const geometry::TriangleMesh& mesh) {
    MeshReport r;
    r.vertexCount = mesh.vertices_mm.size();
    r.triangleCount = mesh.triangles.size();
    r.bounds = geometry::boundsOf(mesh.vertices_mm);
    std::unordered_map<std::uint64_t, int> edgeUse;
    edgeUse.reserve(mesh.triangles.size() * 3);
    double volume6 = 0;
    for (const auto& t : mesh.triangles) {
        const Eigen::Vector3d a = mesh.vertices_mm[t[0]].cast<double>();
        const Eigen::Vector3d b = mesh.vertices_mm[t[1]].cast<double>();
        const Eigen::Vector3d c = mesh.vertices_mm[t[2]].cast<double>();
        const double area = 0.5 * (b - a).cross(c - a).norm();
        if (area < 1e-6) ++r.degenerateTriangles;
        r.area_mm2 += area;
        volume6 += a.dot(b.cross(c));  // divergence theorem: sum of signed tetrahedra
        for (int e = 0; e < 3; ++e) {
            const std::uint32_t u = std::uint32_t(t[e]), v = std::uint32_t(t[(e + 1) % 3]);
            ++edgeUse[(std::uint64_t(std::min(u, v)) << 32) | std::max(u, v)];
        }
    }
    for (const auto& [edge, uses] : edgeUse) {
        if (uses == 1) ++r.boundaryEdges;
        if (uses > 2) ++r.nonManifoldEdges;
    }
    r.volume_mm3 = std::abs(volume6) / 6.0;
    return r;
}

QString MeshReport::summary() const {
    return QCoreApplication::translate("Stages",
                                       "%1 triangles, area %2 cm², %3, %4 boundary edges")
        .arg(triangleCount)
        .arg(area_mm2 / 100.0, 0, 'f', 1)
        .arg(watertight() ? QCoreApplication::translate("Stages", "watertight, volume %1 cm³")
                                .arg(volume_mm3 / 1000.0, 0, 'f', 1)
                          : QCoreApplication::translate("Stages", "not watertight"))
        .arg(boundaryEdges);
}

QString MeshCheckStage::title() const { return QCoreApplication::translate("Stages", "Check mesh"); }

std::shared_ptr<const MeshReport> MeshCheckStage::compute(core::StageContext& ctx) const {
    auto mesh = ctx.input<geometry::MeshData>("mesh");
    ctx.throwIfCancelled();
    auto report = std::make_shared<MeshReport>(checkMesh(mesh->mesh));
    ctx.report(1.0);
    return report;
}

}  // namespace pedis::surface
