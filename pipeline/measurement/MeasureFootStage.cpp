#include "measurement/MeasureFootStage.h"

#include <QCoreApplication>

namespace pedis::measurement {

QString FootMeasurementData::summary() const {
    return measurements.summary();
}

QString MeasureFootStage::title() const {
    return QCoreApplication::translate("Stages", "Measure foot");
}

QString MeasureFootStage::validate() const {
    const MeasureFootOptions& o = options_;
    if (o.ballFromFraction >= o.ballToFraction)
        return QCoreApplication::translate(
                   "Stages", "ball_from_fraction (%1) must be smaller than ball_to_fraction (%2)")
            .arg(o.ballFromFraction)
            .arg(o.ballToFraction);
    if (o.minFootLength_mm >= o.maxFootLength_mm)
        return QCoreApplication::translate(
                   "Stages", "min_foot_length_mm (%1) must be smaller than max_foot_length_mm (%2)")
            .arg(o.minFootLength_mm)
            .arg(o.maxFootLength_mm);
    if (o.talusFraction >= o.instepFraction)
        return QCoreApplication::translate(
                   "Stages",
                   "talus_fraction (%1) must be smaller than instep_fraction (%2): the talus "
                   "point lies behind the instep point")
            .arg(o.talusFraction)
            .arg(o.instepFraction);
    return {};
}

std::shared_ptr<const FootMeasurementData> MeasureFootStage::compute(
    core::StageContext& ctx) const {
    const auto mesh = ctx.input<geometry::MeshData>("mesh");
    const MeasureFootOptions& o = options_;
    auto out = std::make_shared<FootMeasurementData>();
    ctx.report(0.0, QCoreApplication::translate("Stages", "finding landmarks"));
    FootSide side = FootSide::Right;
    if (o.side == QLatin1String("auto")) {
        side = decideFootSide(mesh->mesh, o.autoCentreMargin_mm, o, &out->sideReason);
    } else {
        side = parseFootSide(o.side);
        out->sideReason = QCoreApplication::translate("Stages", "%1 foot: chosen in the options")
                              .arg(footSideName(side));
    }
    ctx.throwIfCancelled();
    const FootLandmarks landmarks = detectLandmarks(mesh->mesh, side, o);
    ctx.throwIfCancelled();
    ctx.report(0.2, QCoreApplication::translate("Stages", "measuring girths"));
    core::SubProgress measuring(ctx, 0.2, 1.0);
    out->measurements = measureFoot(mesh->mesh, landmarks, o, measuring);
    ctx.report(1.0);
    return out;
}

}  // namespace pedis::measurement
