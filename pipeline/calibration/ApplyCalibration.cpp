#include "calibration/ApplyCalibration.h"

#include <QCoreApplication>

#include "calibration/tower/TowerCalibration.h"

namespace pedis::calibration {

QString ApplyCalibrationStage::title() const {
    return QCoreApplication::translate("Stages", "Apply the calibration");
}

QList<core::InputPort> ApplyCalibrationStage::inputs() const {
    return {core::port<acquisition::AveragedCapture>("capture"),
            core::port<TowerCalibration>("calibration")};
}

std::shared_ptr<const acquisition::AveragedCapture> ApplyCalibrationStage::compute(core::StageContext& ctx) const {
    auto out = std::make_shared<acquisition::AveragedCapture>(*ctx.input<acquisition::AveragedCapture>("capture"));
    applyCalibration(*out, *ctx.input<TowerCalibration>("calibration"));
    ctx.report(1.0);
    return out;
}

}  // namespace pedis::calibration
