#pragma once
// Generic mesh stage available to every workflow: check and measure a mesh.
#include "core/Stage.h"
#include "geometry/Mesh.h"

namespace pedis::surface {

/// Surface checks a clinician and the later stages rely on.
struct MeshReport : core::Data {
    std::size_t vertexCount = 0, triangleCount = 0;
    std::size_t boundaryEdges = 0;      ///< 0 for a watertight surface
    std::size_t nonManifoldEdges = 0;
    std::size_t degenerateTriangles = 0;  ///< area below 1e-6 mm²
    double area_mm2 = 0;
    double volume_mm3 = 0;              ///< signed-tetrahedra volume; meaningful when watertight
    geometry::Bounds bounds;
    bool watertight() const { return boundaryEdges == 0 && nonManifoldEdges == 0; }
    QString summary() const override;
};

/// Pure function behind MeshCheckStage (used by tests and other stages).
MeshReport checkMesh(const geometry::TriangleMesh& mesh);

class MeshCheckStage : public core::TypedStage<MeshCheckStage, core::NoOptions, MeshReport> {
public:
    QString typeName() const override { return QStringLiteral("surface.mesh_check"); }
    QString title() const override;
    QList<core::InputPort> inputs() const override { return {core::port<geometry::MeshData>("mesh")}; }
    std::shared_ptr<const MeshReport> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::surface
