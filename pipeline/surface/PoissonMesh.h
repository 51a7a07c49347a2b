#pragma once
// Meshing one foot's cloud (RGB-D document §4.5): voxel-grid down-sampling, normals oriented
// consistently outwards, Poisson surface reconstruction (PCL; depth 8 by default), the largest
// connected component kept. World frame, mm.
#include "core/Stage.h"
#include "geometry/Mesh.h"

namespace pedis::surface {

struct PoissonOptions {
    double voxel_mm = 2.0;         ///< voxel-grid leaf before meshing
    int depth = 8;                 ///< §4.5: Poisson octree depth
    double samplesPerNode = 4.0;   ///< PCL Poisson: points per octree node (noise tolerance, speed)
    int normalNeighbours = 20;     ///< k for normals when the cloud has none
    /// Re-orient normals by the foot-shape heuristic even when the cloud brings its own (the
    /// registration orients them towards the cameras that saw each point, which is more
    /// reliable); clouds without normals always get the heuristic.
    bool reorientNormals = false;
    /// A standing foot cannot reach below the platform: vertices below platform_y_mm (world
    /// frame) are moved up onto it (Poisson overshoots where the sole had no points).
    bool clampToPlatform = true;
    double platformY_mm = 0;
    /// Poisson's smoothing moves a convex surface inwards (girths come short): each vertex is
    /// moved along the local normal onto the plane of its nearest measured points within this
    /// radius (their weighted mean offset); inserted (hole-filling) points never pull. 0: off.
    double refineRadius_mm = 3.0;
    int refineNeighbours = 8;  ///< measured points considered per vertex
    static void describe(core::OptionBinder<PoissonOptions>& b) {
        b.real("voxel_mm", &PoissonOptions::voxel_mm, "mm", 0.2, 10, "Voxel-grid leaf size before meshing");
        b.integer("depth", &PoissonOptions::depth, "", 5, 11, "Poisson octree depth (RGB-D document §4.5: 8)");
        b.real("samples_per_node", &PoissonOptions::samplesPerNode, "", 1, 20,
               "Points per octree node: higher smooths noisier clouds");
        b.integer("normal_neighbours", &PoissonOptions::normalNeighbours, "", 5, 100,
                  "Neighbours for normal estimation when the cloud has no normals");
        b.flag("reorient_normals", &PoissonOptions::reorientNormals,
               "Re-orient the cloud's normals away from the foot's long axis (top and sole: up and "
               "down); off: keep the normals the registration oriented towards the cameras");
        b.flag("clamp_to_platform", &PoissonOptions::clampToPlatform,
               "Move vertices below the platform up onto it (the foot stands on it; Poisson "
               "overshoots under the arch where the sole had no points)");
        b.real("platform_y_mm", &PoissonOptions::platformY_mm, "mm", -1000, 1000,
               "Height of the platform plane in the world frame (the rig's world has it at 0)");
        b.real("refine_radius_mm", &PoissonOptions::refineRadius_mm, "mm", 0, 20,
               "Move each vertex onto the local plane of the measured points within this radius "
               "(undoes Poisson's inward smoothing of convex parts; inserted points do not pull; "
               "0: off)");
        b.integer("refine_neighbours", &PoissonOptions::refineNeighbours, "points", 1, 100,
                  "Nearest measured points weighed for each vertex by the refinement");
    }
};

/// Throws pedis::Error for fewer than 100 points or a failed reconstruction. The first
/// `seenPoints` points of `cloud` were measured (the rest inserted, e.g. by the hole filling):
/// only they pull the vertices in the refinement (refine_radius_mm). World mm. Cancel: between
/// the steps; the reconstruction runs in a worker process that is killed on cancel
/// (surface/PoissonWorker.h); vtkFillHolesFilter is one uninterruptible call.
geometry::TriangleMesh poissonMesh(const geometry::PointCloud& cloud, const PoissonOptions& options,
                                   std::size_t seenPoints = SIZE_MAX,
                                   core::Progress& progress = core::Progress::none());

class PoissonStage : public core::TypedStage<PoissonStage, PoissonOptions, geometry::MeshData> {
public:
    QString typeName() const override { return QStringLiteral("surface.poisson"); }
    QString title() const override;
    QList<core::InputPort> inputs() const override { return {core::port<geometry::CloudData>("cloud")}; }
    std::shared_ptr<const geometry::MeshData> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::surface
