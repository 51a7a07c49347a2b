#pragma once
// Hoppe's surface from unorganised points (line-grid document §2.4.3, [Hop94]): a tangent plane
// per point (centroid o_i and least-variance direction n_i of its k nearest neighbours), the
// signed distance of every grid node x to the plane of its nearest centre, f(x) = (x - o_j) . n_j,
// contoured at zero (vtkContourFilter), the largest connected piece kept, triangles oriented
// outwards. World frame, mm.
//
// The planes' orientation -- the step that decides inside from outside -- comes by default from
// the cloud's own normals (orientation "normals": the visual hull's outward occupancy gradient,
// which knows the outside). Hoppe's original propagation of orientation along a minimal spanning
// tree of the neighbourhood graph (orientation "propagate", VTK's vtkSurfaceReconstructionFilter)
// is kept for clouds without normals; it is quadratic in the number of points (about 25 s for one
// foot's 67 000 surface voxels) and flips across the sharp rims of a carved hull (the ankle cut,
// the sole's edge), which gives a field of the wrong sign over whole regions and a contour that
// runs along the grid's boundary.
//
//   HoppeOptions o;                         // neighbourhood 20 points, spacing 2 mm, normals
//   geometry::TriangleMesh m = hoppeSurface(cloud_world, o);
#include "geometry/VoxelGrid.h"
#include "core/Stage.h"
#include "geometry/Mesh.h"

namespace pedis::surface {

struct HoppeOptions {
    /// "hoppe" (the document's §2.4.3) or "poisson": the RGB-D issue's path (surface::poissonMesh
    /// with its defaults: 1.5 mm voxel grid, depth 8, the cloud's outward normals), for comparison.
    QString method = QStringLiteral("hoppe");
    int neighbourhoodSize = 20;  ///< points per tangent plane (VTK's default, "reasonable for most uses")
    double sampleSpacing_mm = 2.0;  ///< grid of the signed distance (0: VTK's estimate)
    QString orientation = QStringLiteral("normals");  ///< "normals" (the cloud's) or "propagate" (VTK, MST)
    bool keepLargest = true;
    bool clampToPlatform = true;   ///< vertices below platform_y_mm are moved onto it
    double platformY_mm = 0;
    static void describe(core::OptionBinder<HoppeOptions>& b) {
        b.choice("method", &HoppeOptions::method, {QStringLiteral("hoppe"), QStringLiteral("poisson")},
                 "Surface from the hull's surface voxels: Hoppe's signed distance (§2.4.3) or the RGB-D "
                 "pipeline's Poisson (depth 8), for comparison");
        b.integer("neighbourhood_size", &HoppeOptions::neighbourhoodSize, "points", 4, 200,
                  "Points of each tangent-plane neighbourhood (§2.4.3: the default gives reasonable results)");
        b.real("sample_spacing_mm", &HoppeOptions::sampleSpacing_mm, "mm", 0, 20,
               "Spacing of the signed-distance grid (0: estimated by VTK; §2.4.3)");
        b.choice("orientation", &HoppeOptions::orientation, {QStringLiteral("normals"), QStringLiteral("propagate")},
                 "Orientation of the tangent planes: from the cloud's normals (the hull's outward direction; "
                 "fast, robust) or Hoppe's propagation along a minimal spanning tree (VTK's filter; slow, "
                 "for clouds without normals)");
        b.flag("keep_largest", &HoppeOptions::keepLargest, "Keep only the largest connected piece of the contour");
        b.flag("clamp_to_platform", &HoppeOptions::clampToPlatform,
               "Move vertices below the platform onto it (the foot stands on the glass)");
        b.real("platform_y_mm", &HoppeOptions::platformY_mm, "mm", -1000, 1000, "Height of the platform plane (world frame)");
    }
};

/// Throws pedis::Error for fewer than 50 points, orientation "normals" on a cloud without
/// normals, a grid too large, or an empty contour. Deterministic: the tangent planes and the
/// nodes' nearest centres run in chunks on progress.pool() (core::parallelFor), each chunk
/// writing its own points and nodes, the same result however the chunks are run. Cancel: polled
/// per chunk and between the steps; the VTK filters (contour, connectivity; orientation
/// "propagate": vtkSurfaceReconstructionFilter) are single uninterruptible calls.
geometry::TriangleMesh hoppeSurface(const geometry::PointCloud& cloud, const HoppeOptions& options,
                                    core::Progress& progress = core::Progress::none());

/// The carved hull's surface: the occupancy (1 inside, 0 carved, 0 around the grid) contoured
/// at 0.5, halfway between the outermost kept voxel centres and the first carved ones (the
/// best estimate of where the silhouettes' cones cut the grid). Closed; world frame.
geometry::TriangleMesh occupancySurface(const geometry::VoxelGrid& grid);

class HoppeStage : public core::TypedStage<HoppeStage, HoppeOptions, geometry::MeshData> {
public:
    QString typeName() const override { return QStringLiteral("surface.hoppe"); }
    QString title() const override;
    QList<core::InputPort> inputs() const override { return {core::port<geometry::CloudData>("cloud")}; }
    std::shared_ptr<const geometry::MeshData> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::surface
