#include "reconstruction/rgbd/DepthClouds.h"

#include <QCoreApplication>

namespace pedis::reconstruction {

geometry::CameraClouds depthToClouds(const acquisition::AveragedCapture& capture, const DepthCloudOptions& o) {
    geometry::CameraClouds out;
    for (const auto& v : capture.views) {
        geometry::PointCloud cloud;
        cloud.frame = QStringLiteral("world");
        for (int y = 0; y < v.height; ++y)
            for (int x = 0; x < v.width; ++x) {
                const std::size_t i = std::size_t(y) * v.width + x;
                const float z = v.depth_mm[i];
                if (z <= 0 || z < o.zMin_mm || z > o.zMax_mm) continue;  // eq. 10
                const Eigen::Vector3d p = v.camera.T_world_camera * v.camera.backProject(x, y, z);
                cloud.points_mm.push_back(p.cast<float>());
                const std::uint8_t g = v.ir.empty() ? 200 : v.ir[i];
                cloud.colors.push_back({g, g, g});
            }
        out.clouds.push_back(std::move(cloud));
        out.cameras.push_back(v.camera.name);
        out.viewpoints_mm.push_back(v.camera.T_world_camera.translation().cast<float>());
    }
    return out;
}

QString DepthToCloudsStage::title() const {
    return QCoreApplication::translate("Stages", "Depth to clouds (band-pass)");
}

QString DepthToCloudsStage::validate() const {
    if (options_.zMin_mm >= options_.zMax_mm)
        return QCoreApplication::translate("Stages", "z_min_mm must be below z_max_mm");
    return {};
}

std::shared_ptr<const geometry::CameraClouds> DepthToCloudsStage::compute(core::StageContext& ctx) const {
    auto capture = ctx.input<acquisition::AveragedCapture>("capture");
    ctx.throwIfCancelled();
    auto out = std::make_shared<geometry::CameraClouds>(depthToClouds(*capture, options_));
    ctx.report(1.0);
    return out;
}

}  // namespace pedis::reconstruction
