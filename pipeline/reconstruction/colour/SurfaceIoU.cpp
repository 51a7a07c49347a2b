#include "reconstruction/colour/SurfaceIoU.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <algorithm>

#include "segmentation/HsiSegmentation.h"
#include "calibration/linegrid/LineGridCalibration.h"
#include "reconstruction/colour/VisualHull.h"
#include "core/Error.h"

namespace pedis::reconstruction {

QString SurfaceIoUData::summary() const {
    const double mn = iou.empty() ? 0 : *std::min_element(iou.begin(), iou.end());
    return QCoreApplication::translate("Stages",
                                       "final surface reprojected into %1 views: IoU min %2")
        .arg(iou.size())
        .arg(mn, 0, 'f', 4);
}

QJsonObject SurfaceIoUData::toJson() const {
    QJsonArray a, cams;
    double mn = iou.empty() ? 0 : 1;
    for (double x : iou) {
        a.append(x);
        mn = std::min(mn, x);
    }
    for (const QString& c : cameras) cams.append(c);
    return QJsonObject{{"source", "final surface (both feet's meshes) reprojected"},
                       {"cameras", cams},
                       {"iou", a},
                       {"iou_min", mn}};
}

QString SurfaceIoUStage::title() const {
    return QCoreApplication::translate("Stages", "Surface reprojection IoU");
}

QList<core::InputPort> SurfaceIoUStage::inputs() const {
    return {core::port<calibration::ColourCalibration>("calibration"), core::port<segmentation::SilhouetteSet>("silhouettes"),
            core::port<geometry::MeshData>("left"), core::port<geometry::MeshData>("right")};
}

std::shared_ptr<const SurfaceIoUData> SurfaceIoUStage::compute(core::StageContext& ctx) const {
    const auto cal = ctx.input<calibration::ColourCalibration>("calibration");
    const auto sil = ctx.input<segmentation::SilhouetteSet>("silhouettes");
    geometry::TriangleMesh both = ctx.input<geometry::MeshData>("left")->mesh;
    const geometry::TriangleMesh& right = ctx.input<geometry::MeshData>("right")->mesh;
    const int offset = int(both.vertices_mm.size());
    both.vertices_mm.insert(both.vertices_mm.end(), right.vertices_mm.begin(),
                            right.vertices_mm.end());
    for (const auto& t : right.triangles)
        both.triangles.push_back(t + Eigen::Vector3i::Constant(offset));
    both.normals.clear();
    both.colors.clear();
    auto out = std::make_shared<SurfaceIoUData>();
    for (std::size_t i = 0; i < cal->cameras.size(); ++i) {
        ctx.throwIfCancelled();
        const calibration::CameraCalibration& c = cal->cameras[i];
        const segmentation::ViewSilhouette* s = nullptr;
        for (const segmentation::ViewSilhouette& v : sil->views)
            if (v.camera == c.camera) s = &v;
        if (!s)
            throw Error(
                QStringLiteral("camera %1 is calibrated but has no silhouette").arg(c.camera));
        // M projects into the undistorted image (as in the carving).
        const io::GrayImage mask = c.calibrated.intrinsics.hasDistortion()
                                       ? undistortMask(s->mask, c.calibrated)
                                       : s->mask;
        out->cameras.push_back(c.camera);
        out->iou.push_back(segmentation::maskIoU(projectMeshMask(both, c.M, mask.width, mask.height), mask));
        ctx.report(double(i + 1) / double(cal->cameras.size()));
    }
    return out;
}

}  // namespace pedis::reconstruction
