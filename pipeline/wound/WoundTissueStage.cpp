#include "wound/WoundTissueStage.h"

#include <QCoreApplication>

#include "core/Error.h"
#include "io/Images.h"
#include "wound/WoundCv.h"

#include <opencv2/imgproc.hpp>

namespace pedis::wound {

QString ReconstructionTissueStage::title() const {
    return QCoreApplication::translate("Stages", "Tissue classes and WBP score of the wound");
}

std::shared_ptr<const segmentation::WoundTissueData> ReconstructionTissueStage::compute(core::StageContext& ctx) const {
    const auto r = ctx.input<TwoViewReconstruction>("reconstruction");
    if (r->outlineMask.isEmpty())
        throw Error(QStringLiteral("tissue classes: the reconstruction has no wound outline of photo 1; give one "
                                   "(a mask, 255 inside the wound edge) or segment the wound first"));
    ctx.report(0.1, QCoreApplication::translate("Stages", "classifying the wound bed's tissue"));
    io::RgbImage photo;  // photo 1 as the other stages decoded it (readPhoto keeps it), in RGB order
    {
        cv::Mat rgb;
        cv::cvtColor(readPhoto(r->photo1), rgb, cv::COLOR_BGR2RGB);
        photo.width = rgb.cols;
        photo.height = rgb.rows;
        photo.channels = 3;
        photo.pixels.assign(rgb.data, rgb.data + rgb.total() * 3);
    }
    const io::GrayImage mask = io::readGrayImage(r->outlineMask);
    auto out = std::make_shared<segmentation::WoundTissueData>();
    out->result = segmentation::classifyTissue(photo, mask, options_);
    out->exudateScore = options_.exudateScore;
    return out;
}

}  // namespace pedis::wound
