#pragma once
// Surface of the wound region (ulcer document §2.10), coloured from the first photo, in the
// camera-1 frame (mm after the marker scale).
//
//   WoundMeshOptions o;                       // "image_delaunay"
//   geometry::TriangleMesh m = meshWound(reconstruction, o);
//
// Methods:
// - image_delaunay (default): Delaunay triangulation of the points' positions in the undistorted
//   first photo, lifted to 3D. The first camera sees the wound region as a height field, so this
//   gives one hole-free sheet over the ROI (no parameters to tune per wound); triangles with a
//   side longer than max_edge_factor x the median spacing (gaps, the ROI's concave parts) are
//   dropped.
// - greedy_projection: PCL's greedy projection triangulation (§2.10), normals towards camera 1.
#include "core/Stage.h"
#include "geometry/Mesh.h"
#include "wound/WoundData.h"

namespace pedis::wound {

struct WoundMeshOptions {
    QString method = QStringLiteral("image_delaunay");
    double maxEdgeFactor = 6;   ///< image_delaunay: longest triangle side / median point spacing (photo 1)
    double searchRadiusFactor = 4;  ///< greedy_projection: search radius / median 3D point spacing
    int greedyNeighbours = 60;  ///< greedy_projection: nearest neighbours considered
    static void describe(core::OptionBinder<WoundMeshOptions>& b) {
        b.choice("method", &WoundMeshOptions::method, {QStringLiteral("image_delaunay"), QStringLiteral("greedy_projection")},
                 "§2.10: image_delaunay (a sheet seen from camera 1, hole-free) or greedy_projection (PCL)");
        b.real("max_edge_factor", &WoundMeshOptions::maxEdgeFactor, "", 1.5, 100,
               "image_delaunay: triangles with a side longer than this x the median spacing are dropped");
        b.real("search_radius_factor", &WoundMeshOptions::searchRadiusFactor, "", 1, 50,
               "greedy_projection: search radius as a multiple of the median 3D point spacing (§2.10 threshold distance)");
        b.integer("greedy_neighbours", &WoundMeshOptions::greedyNeighbours, "points", 10, 500,
                  "greedy_projection: nearest neighbours considered per point");
    }
};

/// Throws pedis::Error when there are too few points for a surface.
geometry::TriangleMesh meshWound(const TwoViewReconstruction& r, const WoundMeshOptions& options);

class WoundMeshStage : public core::TypedStage<WoundMeshStage, WoundMeshOptions, geometry::MeshData> {
public:
    QString typeName() const override { return QStringLiteral("wound.mesh"); }
    QString title() const override;
    QList<core::InputPort> inputs() const override { return {core::port<TwoViewReconstruction>("reconstruction")}; }
    std::shared_ptr<const geometry::MeshData> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::wound
