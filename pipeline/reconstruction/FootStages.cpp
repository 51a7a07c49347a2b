#include "FootStages.h"

#include "core/Error.h"

#include <QCoreApplication>

#include "calibration/TowerCalibration.h"
#include "reconstruction/FeetRegistration.h"

namespace pedis::reconstruction {

QString ApplyCalibrationStage::title() const {
    return QCoreApplication::translate("Stages", "Apply the calibration");
}

QList<core::InputPort> ApplyCalibrationStage::inputs() const {
    return {core::port<acquisition::AveragedCapture>("capture"),
            core::port<calibration::TowerCalibration>("calibration")};
}

std::shared_ptr<const acquisition::AveragedCapture> ApplyCalibrationStage::compute(core::StageContext& ctx) const {
    auto out = std::make_shared<acquisition::AveragedCapture>(*ctx.input<acquisition::AveragedCapture>("capture"));
    calibration::applyCalibration(*out, *ctx.input<calibration::TowerCalibration>("calibration"));
    ctx.progress(1.0);
    return out;
}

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
    ctx.progress(1.0);
    return out;
}

}  // namespace pedis::reconstruction
