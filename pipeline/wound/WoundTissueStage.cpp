#include "WoundTissueStage.h"

#include <QCoreApplication>

#include "core/Error.h"
#include "io/Images.h"

namespace pedis::wound {

QString ReconstructionTissueStage::title() const {
    return QCoreApplication::translate("Stages", "Tissue classes and WBP score of the wound");
}

std::shared_ptr<const woundtissue::WoundTissueData> ReconstructionTissueStage::compute(core::StageContext& ctx) const {
    const auto r = ctx.input<TwoViewReconstruction>("reconstruction");
    if (r->outlineMask.isEmpty())
        throw Error(QStringLiteral("tissue classes: the reconstruction has no wound outline of photo 1; give one "
                                   "(a mask, 255 inside the wound edge) or segment the wound first"));
    ctx.progress(0.1, QCoreApplication::translate("Stages", "classifying the wound bed's tissue"));
    const io::RgbImage photo = io::readRgbImage(r->photo1);
    const io::GrayImage mask = io::readGrayImage(r->outlineMask);
    auto out = std::make_shared<woundtissue::WoundTissueData>();
    out->result = woundtissue::classifyTissue(photo, mask, options_);
    out->exudateScore = options_.exudateScore;
    return out;
}

}  // namespace pedis::wound
