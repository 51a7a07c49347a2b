#pragma once
// Tissue classes and the WBP score of the reconstructed wound (ulcer document §1.4.1; the
// Wound Viewer's tissue map): the segmentation tissue classifier applied to the first photo inside the
// outline the reconstruction used, so that wound.json carries the fractions and the score.
#include "core/Stage.h"
#include "wound/WoundData.h"
#include "segmentation/wound/WoundTissue.h"

namespace pedis::wound {

class ReconstructionTissueStage
    : public core::TypedStage<ReconstructionTissueStage, segmentation::TissueOptions, segmentation::WoundTissueData> {
public:
    QString typeName() const override { return QStringLiteral("wound.tissue"); }
    QString title() const override;
    QString validate() const override { return options_.validate(); }
    QList<core::InputPort> inputs() const override { return {core::port<TwoViewReconstruction>("reconstruction")}; }
    /// Throws pedis::Error when the reconstruction has no outline of photo 1 or the files differ in size.
    std::shared_ptr<const segmentation::WoundTissueData> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::wound
