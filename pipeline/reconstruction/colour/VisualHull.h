#pragma once
// Reconstruction by projection (line-grid document §2.4.1, eq. 4-5): a bounding volume from the
// silhouettes, every voxel projected through every calibrated camera with its full perspective
// matrix M and kept only when it falls inside every silhouette (eq. 4: V(i,j,k) = I(u,v) V(i,j,k),
// with (u, v) = M (X, Y, Z, 1) -- not an orthographic sweep, which §3.3 shows removes too much),
// then the surface voxels: filled voxels with at least one empty 6-neighbour (eq. 5: the sum
// over the voxel and its 6 neighbours is below 7).
//
//   std::vector<CarveView> views = {{M1, &mask1}, ...};
//   const Eigen::AlignedBox3d box = silhouetteBoundingVolume(views);
//   VoxelGrid hull = carveVolume(views, box, 1.0);
//   geometry::PointCloud skin = surfacePoints(hull, {});
//
// Frames and units: world frame of the rig (mm; or the data set's own unit for imported sets),
// M maps world points to pixels ((0, 0) = centre of the top-left pixel).
#include <Eigen/Geometry>
#include <QJsonObject>
#include <QString>
#include <functional>
#include <vector>

#include "segmentation/HsiSegmentation.h"
#include "geometry/ProjectionMatrix.h"
#include "core/Stage.h"
#include "geometry/Mesh.h"
#include "geometry/VoxelGrid.h"

namespace pedis::reconstruction {

struct CarveView {
    QString camera;
    geometry::Matrix34 M;                              ///< world -> pixel
    const io::GrayImage* silhouette = nullptr;  ///< 255 = object
};

/// A box (world) holding everything every silhouette can contain: the centroids' viewing rays
/// meet (least squares) at the object's centre, the silhouettes' extreme points (farthest from
/// their centroid) give its radius, and a coarse carve in that box (enlarged when the object
/// touches it) shrinks it to the hull's extent plus `margin` coarse voxels. Throws pedis::Error
/// for fewer than 2 views or silhouettes that do not intersect. The coarse carves run on
/// progress.pool() (core::parallelFor) and poll its cancel.
Eigen::AlignedBox3d silhouetteBoundingVolume(const std::vector<CarveView>& views, int margin = 2,
                                             core::Progress& progress = core::Progress::none());

/// Carves `box` at `voxel_mm` (voxel centres inside the box): a voxel stays when its centre
/// projects (nearest pixel) inside every silhouette. Voxels projecting outside an image are
/// carved (every camera of the rig sees the working volume). `minY` clips voxels below a plane
/// y = minY (the platform; NaN: none). Slices of the grid are spread over progress.pool()
/// (core::parallelFor; serial without one) and the cancel is polled per slice. Skips runs
/// of voxels whose pixels are provably of one class (distance transforms of the silhouettes):
/// the same voxels as carveVolumeReference, many times faster.
/// `tolerance`: a voxel also stays when at most this many views see it outside their
/// silhouette (0: the strict intersection of every view's cone).
geometry::VoxelGrid carveVolume(const std::vector<CarveView>& views, const Eigen::AlignedBox3d& box, double voxel_mm,
                      double minY = std::numeric_limits<double>::quiet_NaN(), int tolerance = 0,
                      core::Progress& progress = core::Progress::none());
/// The definition: every voxel projected through every view.
geometry::VoxelGrid carveVolumeReference(const std::vector<CarveView>& views, const Eigen::AlignedBox3d& box, double voxel_mm,
                               double minY = std::numeric_limits<double>::quiet_NaN(), int tolerance = 0,
                               core::Progress& progress = core::Progress::none());

/// 6-connected components of the filled voxels, largest first: a label per voxel (0 = empty).
std::vector<int> labelComponents(const geometry::VoxelGrid& grid, std::vector<std::size_t>* sizes);

/// Eq. 5: centres of the filled voxels (optionally only those labelled `label` in `labels`) with
/// an empty 6-neighbour, moved `offset_vox` voxels outward along their normal (the occupancy
/// gradient over the 26-neighbourhood): the true outline lies on average half a voxel beyond
/// the centres of the outermost filled voxels. Normals outward, unit.
geometry::PointCloud surfacePoints(const geometry::VoxelGrid& grid, const std::vector<int>* labels = nullptr, int label = 0,
                                   double offset_vox = 0.5);

/// The faces between filled and empty voxels as a closed triangle mesh (world): the carved hull
/// exactly, for reprojection checks.
geometry::TriangleMesh voxelBoundaryMesh(const geometry::VoxelGrid& grid);

/// `mask` resampled (nearest pixel) to the undistorted image of `camera` (OpenCV's model, same
/// K): what M = K [R | t] of a calibration with distortion projects into.
io::GrayImage undistortMask(const io::GrayImage& mask, const geometry::Camera& camera);

/// Silhouette of `mesh` through M (w x h px): 255 where a triangle covers the pixel centre.
io::GrayImage projectMeshMask(const geometry::TriangleMesh& mesh, const geometry::Matrix34& M, int width, int height);

/// Stage product: the carved hull and its reprojection IoU in every view.
struct HullData : core::Data {
    geometry::VoxelGrid grid;
    std::vector<QString> cameras;
    std::vector<double> iou;  ///< hull reprojected vs silhouette, per view
    double carve_s = 0;
    QString summary() const override;
    QJsonObject toJson() const;  ///< {"views", "iou", "iou_min", "voxels", "voxel_mm", ...}
};

struct CarveOptions {
    double voxel_mm = 1.0;            ///< §2.4.1: 1 mm voxels (the document's 1 mm precision)
    bool clipBelowPlatform = true;    ///< the feet stand on the glass: nothing below y = platform_y_mm
    double platformY_mm = 0;
    bool reprojectionCheck = true;    ///< compute the IoU of the hull in every view
    static void describe(core::OptionBinder<CarveOptions>& b) {
        b.real("voxel_mm", &CarveOptions::voxel_mm, "mm", 0.25, 10, "Voxel edge (line-grid document: 1 mm precision)");
        b.flag("clip_below_platform", &CarveOptions::clipBelowPlatform,
               "Carve everything below the platform plane (the cameras see through the glass, the hull would "
               "otherwise extend as a wedge under the soles)");
        b.real("platform_y_mm", &CarveOptions::platformY_mm, "mm", -1000, 1000, "Height of the platform plane (world frame)");
        b.flag("reprojection_check", &CarveOptions::reprojectionCheck, "Reproject the hull into every view and report the IoU");
    }
};

class CarveStage : public core::TypedStage<CarveStage, CarveOptions, HullData> {
public:
    QString typeName() const override { return QStringLiteral("reconstruction.carve"); }
    QString title() const override;
    QList<core::InputPort> inputs() const override;  ///< "calibration", "silhouettes"
    std::shared_ptr<const HullData> compute(core::StageContext& ctx) const override;
};

struct HullFootOptions {
    QString foot = QStringLiteral("left");  ///< left foot on +X (world), right foot on -X
    double offset_vox = 0.5;
    static void describe(core::OptionBinder<HullFootOptions>& b) {
        b.choice("foot", &HullFootOptions::foot, {QStringLiteral("left"), QStringLiteral("right")},
                 "Which foot's part of the hull (the left foot stands on the +X half of the platform)");
        b.real("offset_vox", &HullFootOptions::offset_vox, "voxels", 0, 1,
               "Surface points moved this far outward from the outermost voxel centres (0.5: the outline's mean)");
    }
};

/// One foot's surface voxels (eq. 5) as a cloud with outward normals: of the two largest
/// 6-connected parts of the hull, the one on the +X side is the left foot.
class HullFootStage : public core::TypedStage<HullFootStage, HullFootOptions, geometry::CloudData> {
public:
    QString typeName() const override { return QStringLiteral("reconstruction.hull_foot"); }
    QString title() const override;
    QList<core::InputPort> inputs() const override { return {core::port<HullData>("hull")}; }
    std::shared_ptr<const geometry::CloudData> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::reconstruction
