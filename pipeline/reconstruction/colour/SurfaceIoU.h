#pragma once
// The final surfaces (both feet's meshes) reprojected into every calibrated colour view and
// compared with that view's silhouette: the IoU of what the workflow delivers, where the carve
// stage's IoU is that of the voxel cubes.
#include <QJsonObject>
#include <vector>

#include "core/Stage.h"
#include "geometry/Mesh.h"

namespace pedis::reconstruction {

struct SurfaceIoUData : core::Data {
    std::vector<QString> cameras;
    std::vector<double> iou;  ///< per view: mesh silhouette vs segmented silhouette
    QString summary() const override;
    QJsonObject toJson() const;  ///< {"source": "final surface", "cameras", "iou", "iou_min"}
};

/// Stage "reconstruction.surface_iou": inputs "calibration" (ColourCalibration), "silhouettes"
/// (SilhouetteSet), "left" and "right" (MeshData, world mm); output SurfaceIoUData.
class SurfaceIoUStage : public core::TypedStage<SurfaceIoUStage, core::NoOptions, SurfaceIoUData> {
  public:
    QString typeName() const override { return QStringLiteral("reconstruction.surface_iou"); }
    QString title() const override;
    QList<core::InputPort> inputs() const override;
    std::shared_ptr<const SurfaceIoUData> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::reconstruction
