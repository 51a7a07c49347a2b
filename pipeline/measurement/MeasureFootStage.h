#pragma once
// The foot measurement as a pipeline stage: one foot mesh in, landmarks P1-P8 and the eight
// measurements of the RGB-D document §4.6 out.
//
//   p.addStage("measure", std::make_unique<measurement::MeasureFootStage>(), {{"mesh", "load"}});
//   p.setOptions("measure", {{"side", "right"}});
//   auto r = std::dynamic_pointer_cast<const
//   measurement::FootMeasurementData>(p.result("measure"));
//
// Frames and units: the input mesh is in the world frame of the rig (mm, Y up, Z heel to toe,
// X = Y x Z towards the subject's left, sole on y = 0); every output is in that frame, in mm.
#include "core/Stage.h"
#include "geometry/Mesh.h"
#include "measurement/FootMeasurement.h"
#include "measurement/FootQuality.h"

namespace pedis::measurement {

/// Options of MeasureFootStage: which foot, plus every landmark and measurement option, and the
/// thresholds of the plausibility checks on this foot's result (issue 19 part 6; read when the
/// results are written, workflows/FootQualityChecks.h).
struct MeasureFootOptions : LandmarkOptions, MeasureOptions, FootQualityOptions {
    /// "left", "right" or "auto". Auto follows the document's split by the sign of X: with X
    /// towards the subject's left, the LEFT foot stands on the +X half of the platform; a foot
    /// within ±autoCentreMargin_mm of x = 0 is decided by its longest toe (medial side).
    QString side = QStringLiteral("auto");
    double autoCentreMargin_mm = 15;

    static void describe(core::OptionBinder<MeasureFootOptions>& b) {
        b.choice("side", &MeasureFootOptions::side,
                 {QStringLiteral("auto"), QStringLiteral("left"), QStringLiteral("right")},
                 "Which foot (auto: the left foot stands on the +X half of the platform)");
        b.real("auto_centre_margin_mm", &MeasureFootOptions::autoCentreMargin_mm, "mm", 0, 200,
               "Auto side: a foot this close to the centre line is decided by its toes");
        LandmarkOptions::describe(b);
        MeasureOptions::describe(b);
        FootQualityOptions::describe(b);
    }
};

/// Output of MeasureFootStage (world frame, mm).
struct FootMeasurementData : core::Data {
    FootMeasurements measurements;
    QString sideReason;  ///< how the side was decided ("chosen by the user" or the auto rule)
    QString summary() const override;
};

class MeasureFootStage
    : public core::TypedStage<MeasureFootStage, MeasureFootOptions, FootMeasurementData> {
  public:
    QString typeName() const override { return QStringLiteral("measurement.foot"); }
    QString title() const override;
    QList<core::InputPort> inputs() const override {
        return {core::port<geometry::MeshData>("mesh")};
    }
    QString validate() const override;
    std::shared_ptr<const FootMeasurementData> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::measurement
