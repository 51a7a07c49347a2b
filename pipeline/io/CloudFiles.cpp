#include "io/CloudFiles.h"

#include <QCoreApplication>
#include <QFileInfo>

#include "core/Error.h"
#include "io/CloudIO.h"
#include "io/MeshIO.h"

namespace pedis::io {

geometry::CameraClouds loadClouds(const LoadCloudsOptions& o) {
    const double toMm = o.units == QLatin1String("m") ? 1000.0 : 1.0;
    geometry::CameraClouds out;
    bool allPosed = true;
    for (const QString& item : o.files.split(QLatin1Char(';'), Qt::SkipEmptyParts)) {
        const QStringList parts = item.trimmed().split(QLatin1Char(','));
        if (parts.size() > 2)
            throw Error(QStringLiteral("'%1': give a view as FILE or FILE,POSE").arg(item));
        geometry::PointCloud cloud = io::readCloud(parts[0].trimmed(), toMm);
        Eigen::Vector3f centre = Eigen::Vector3f::Zero();
        if (parts.size() == 2) {
            // T_world_view, translation in the file's units.
            Eigen::Matrix4d T = io::readPose4x4(parts[1].trimmed());
            T.topRightCorner<3, 1>() *= toMm;
            const Eigen::Matrix4f Tf = T.cast<float>();
            for (auto& p : cloud.points_mm) p = Tf.topLeftCorner<3, 3>() * p + Tf.topRightCorner<3, 1>();
            for (auto& n : cloud.normals) n = Tf.topLeftCorner<3, 3>() * n;
            centre = Tf.topRightCorner<3, 1>();
        } else {
            allPosed = false;
        }
        cloud.frame = QStringLiteral("world");
        out.cameras.push_back(QFileInfo(parts[0].trimmed()).completeBaseName());
        out.clouds.push_back(std::move(cloud));
        out.viewpoints_mm.push_back(centre);
    }
    if (out.clouds.empty())
        throw Error(QStringLiteral("no cloud files given; name one PLY or PCD file per view"));
    // Without a pose for every view the view centres are unknown: the registration then orients
    // normals away from the foot's centre instead of towards the cameras.
    if (!allPosed) out.viewpoints_mm.clear();
    return out;
}

QString LoadCloudsStage::title() const { return QCoreApplication::translate("Stages", "Load point clouds"); }

QString LoadCloudsStage::validate() const {
    if (options_.files.trimmed().isEmpty())
        return QCoreApplication::translate("Stages", "choose the cloud files (PLY or PCD), one per view");
    return {};
}

std::shared_ptr<const geometry::CameraClouds> LoadCloudsStage::compute(core::StageContext& ctx) const {
    auto out = std::make_shared<geometry::CameraClouds>(loadClouds(options_));
    ctx.report(1.0);
    return out;
}

}  // namespace pedis::io
