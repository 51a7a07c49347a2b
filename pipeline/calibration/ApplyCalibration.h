#pragma once
// The calibrated poses onto an RGB-D capture (coarse alignment, RGB-D document §4.3).
#include "acquisition/RgbdCapture.h"
#include "core/Stage.h"

namespace pedis::calibration {

/// Stage "calibration.apply": inputs "capture" (AveragedCapture) and "calibration"
/// (calibration::TowerCalibration); output the capture with every camera's T_world_camera
/// replaced by the calibrated one (coarse alignment, RGB-D document §4.3).
class ApplyCalibrationStage
    : public core::TypedStage<ApplyCalibrationStage, core::NoOptions, acquisition::AveragedCapture> {
public:
    QString typeName() const override { return QStringLiteral("calibration.apply"); }
    QString title() const override;
    QList<core::InputPort> inputs() const override;
    std::shared_ptr<const acquisition::AveragedCapture> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::calibration
