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
    if (out->cloud.points_mm.empty()) {
        // Registered (its views are in the diagnostics) yet empty: the registration's filters
        // removed every point, which is not the 'feet' option's doing (issue 18).
        std::size_t given = 0;
        bool registered = false;
        for (const ViewRegistration& v : feet->diagnostics)
            if (v.foot == options_.foot) registered = true, given += v.points;
        if (registered)
            throw Error(QCoreApplication::translate(
                            "Stages", "The registration kept none of the %1 points of the %2 foot: the platform "
                                      "cut and the isolated-point filter removed them all. The cloud may be too "
                                      "sparse (see register.outlier_radius_mm and register.outlier_min_neighbours), "
                                      "below the platform or in other units (--units); check the cloud files.")
                            .arg(given)
                            .arg(options_.foot));
        throw Error(QCoreApplication::translate("Stages", "There is no %1 foot in this capture (the "
                                                "registration's 'feet' option leaves it out).")
                        .arg(options_.foot));
    }
    out->source = options_.foot;
    ctx.report(1.0);
    return out;
}

}  // namespace pedis::reconstruction
