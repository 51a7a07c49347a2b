#pragma once
// Averaged depth images to point clouds in the world frame: band-pass (RGB-D document eq. 10)
// and the coarse alignment by each camera's pose (§4.3).
#include "acquisition/RgbdCapture.h"
#include "geometry/Mesh.h"

namespace pedis::reconstruction {

struct DepthCloudOptions {
    double zMin_mm = 240;  ///< band-pass, eq. 10
    double zMax_mm = 750;
    static void describe(core::OptionBinder<DepthCloudOptions>& b) {
        b.real("z_min_mm", &DepthCloudOptions::zMin_mm, "mm", 0, 5000,
               "Nearest depth kept (band-pass, RGB-D document eq. 10)");
        b.real("z_max_mm", &DepthCloudOptions::zMax_mm, "mm", 1, 5000,
               "Farthest depth kept (band-pass, RGB-D document eq. 10)");
    }
};

/// Back-projects every pixel with z_min <= z <= z_max through the camera's intrinsics and maps
/// it to the world frame with the view's T_world_camera. IR becomes the grey colour.
geometry::CameraClouds depthToClouds(const acquisition::AveragedCapture& capture, const DepthCloudOptions& o);

class DepthToCloudsStage
    : public core::TypedStage<DepthToCloudsStage, DepthCloudOptions, geometry::CameraClouds> {
public:
    QString typeName() const override { return QStringLiteral("reconstruction.depth_to_clouds"); }
    QString title() const override;
    QString validate() const override;
    QList<core::InputPort> inputs() const override {
        return {core::port<acquisition::AveragedCapture>("capture")};
    }
    std::shared_ptr<const geometry::CameraClouds> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::reconstruction
