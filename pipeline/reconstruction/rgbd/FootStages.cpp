#include "reconstruction/rgbd/FootStages.h"

#include "core/Error.h"

#include <QCoreApplication>

#include "reconstruction/rgbd/FeetRegistration.h"

namespace pedis::reconstruction {

QString SelectFootStage::title() const {
    return options_.foot == "left" ? QCoreApplication::translate("Stages", "Left foot")
                                   : QCoreApplication::translate("Stages", "Right foot");
}

QList<core::InputPort> SelectFootStage::inputs() const { return {core::port<FeetClouds>("feet")}; }

std::shared_ptr<const geometry::CloudData> SelectFootStage::compute(core::StageContext& ctx) const {
    auto feet = ctx.input<FeetClouds>("feet");
    auto out = std::make_shared<geometry::CloudData>();
    out->cloud = options_.foot == "left" ? feet->left : feet->right;
    if (out->cloud.points_mm.empty())
        throw Error(QCoreApplication::translate("Stages", "There is no %1 foot in this capture (the "
                                                "registration's 'feet' option leaves it out).")
                        .arg(options_.foot));
    out->source = options_.foot;
    ctx.report(1.0);
    return out;
}

}  // namespace pedis::reconstruction
