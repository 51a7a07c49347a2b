#include "io/LoadWoundPhoto.h"

#include <QCoreApplication>
#include <QFileInfo>

namespace pedis::io {

QString WoundPhotoData::summary() const {
    return QStringLiteral("wound photo: %1x%2 (%3)").arg(image.width).arg(image.height).arg(QFileInfo(path).fileName());
}

QString LoadWoundPhotoStage::title() const {
    return QCoreApplication::translate("Stages", "Load wound photo");
}

QString LoadWoundPhotoStage::validate() const {
    if (options_.path.isEmpty()) return QStringLiteral("path: give the wound photo (PNG or JPEG)");
    return {};
}

std::shared_ptr<const WoundPhotoData> LoadWoundPhotoStage::compute(core::StageContext& ctx) const {
    ctx.report(0.0, QCoreApplication::translate("Stages", "reading %1").arg(QFileInfo(options_.path).fileName()));
    auto out = std::make_shared<WoundPhotoData>();
    out->image = readRgbImage(options_.path);
    out->path = options_.path;
    ctx.report(1.0);
    return out;
}

}  // namespace pedis::io
