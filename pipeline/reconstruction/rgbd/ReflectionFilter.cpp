#include "reconstruction/rgbd/ReflectionFilter.h"

#include <QCoreApplication>
#include <QStringList>
#include <opencv2/imgproc.hpp>

namespace pedis::reconstruction {

QString ReflectionFilteredCapture::report() const {
    QStringList parts;
    for (const auto& s : stats)
        parts << QCoreApplication::translate("Stages", "%1: %2 of %3 depth pixels removed (IR threshold %4)")
                     .arg(s.camera)
                     .arg(s.removed)
                     .arg(s.validBefore)
                     .arg(s.threshold, 0, 'f', 0);
    return parts.join(QStringLiteral(", "));
}

ReflectionFilteredCapture filterReflections(const acquisition::AveragedCapture& capture,
                                            const ReflectionFilterOptions& o) {
    ReflectionFilteredCapture out;
    static_cast<acquisition::AveragedCapture&>(out) = capture;
    for (auto& v : out.views) {
        const std::size_t n = std::size_t(v.width) * std::size_t(v.height);
        if (v.ir.size() != n || v.depth_mm.size() != n)
            throw Error(QCoreApplication::translate("Stages",
                            "Reflection filter: camera %1 has no IR image of %2 x %3 pixels to go "
                            "with its depth; capture the IR frames or turn the filter off.")
                            .arg(v.camera.name).arg(v.width).arg(v.height));
        ReflectionFilterStats s;
        s.camera = v.camera.name;
        const cv::Mat ir(v.height, v.width, CV_8U, v.ir.data());
        // b) Otsu threshold (minimum intra-class variance) of the IR grey levels.
        std::vector<std::uint8_t> samples;
        if (o.histogramOfValidDepth) {
            samples.reserve(n);
            for (std::size_t i = 0; i < n; ++i)
                if (v.depth_mm[i] > 0) samples.push_back(v.ir[i]);
        }
        cv::Mat scratch;
        double t = 0;
        if (o.histogramOfValidDepth) {
            if (!samples.empty())
                t = cv::threshold(cv::Mat(1, int(samples.size()), CV_8U, samples.data()), scratch, 0,
                                  255, cv::THRESH_BINARY | cv::THRESH_OTSU);
        } else {
            t = cv::threshold(ir, scratch, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
        }
        t = std::max(t, o.minThreshold);
        s.threshold = t;
        cv::Mat bw;
        cv::threshold(ir, bw, t, 255, cv::THRESH_BINARY);
        // c) opening removes isolated bright outliers of BW_i, giving BM_i.
        cv::Mat bm;
        const int k = std::max(1, o.openingKernel_px | 1);
        const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k));
        cv::morphologyEx(bw, bm, cv::MORPH_OPEN, kernel);
        // d) BM_i as an index map on the depth pixels.
        io::GrayImage removed{v.width, v.height, 1, std::vector<std::uint8_t>(n, 0)};
        for (int y = 0; y < v.height; ++y) {
            const std::uint8_t* m = bm.ptr<std::uint8_t>(y);
            for (int x = 0; x < v.width; ++x) {
                const std::size_t i = std::size_t(y) * v.width + x;
                if (v.depth_mm[i] <= 0) continue;
                ++s.validBefore;
                if (m[x] == 0) {
                    v.depth_mm[i] = 0;
                    if (i < v.validFrames.size()) v.validFrames[i] = 0;
                    removed.pixels[i] = 255;
                    ++s.removed;
                }
            }
        }
        out.stats.push_back(s);
        out.removed.push_back(std::move(removed));
    }
    return out;
}

std::vector<IrMaskOverlay> irMaskOverlays(const ReflectionFilteredCapture& filtered, double zMin_mm,
                                          double zMax_mm) {
    std::vector<IrMaskOverlay> out;
    for (std::size_t k = 0; k < filtered.views.size() && k < filtered.removed.size(); ++k) {
        const acquisition::AveragedView& v = filtered.views[k];
        const io::GrayImage& removed = filtered.removed[k];
        const std::size_t n = std::size_t(v.width) * std::size_t(v.height);
        if (v.ir.size() != n || removed.pixels.size() != n || v.depth_mm.size() != n) continue;
        IrMaskOverlay o;
        o.camera = v.camera.name;
        o.overlay = io::RgbImage{v.width, v.height, 3, std::vector<std::uint8_t>(3 * n)};
        std::size_t nRemoved = 0, nRejected = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint8_t* tint = nullptr;
            const float z = v.depth_mm[i];
            if (removed.pixels[i]) {
                tint = kIrRemovedRgb;
                ++nRemoved;
            } else if (z > 0 && (z < zMin_mm || z > zMax_mm)) {
                tint = kIrBandRejectedRgb;
                ++nRejected;
            }
            for (int c = 0; c < 3; ++c)
                o.overlay.pixels[3 * i + c] =
                    tint ? std::uint8_t((v.ir[i] * 3 + tint[c] * 7) / 10) : v.ir[i];
        }
        const std::size_t before = k < filtered.stats.size() ? filtered.stats[k].validBefore : 0;
        o.depthPixels = before;
        o.removedPixels = nRemoved;
        o.bandRejectedPixels = nRejected;
        o.removedFraction = before ? double(nRemoved) / double(before) : 0;
        o.bandRejectedFraction = before ? double(nRejected) / double(before) : 0;
        out.push_back(std::move(o));
    }
    return out;
}

QString ReflectionFilterStage::title() const {
    return QCoreApplication::translate("Stages", "Reflection filter (IR Otsu mask)");
}

QString ReflectionFilterStage::validate() const {
    if (options_.openingKernel_px % 2 == 0)
        return QCoreApplication::translate("Stages", "opening_kernel_px must be odd");
    return {};
}

std::shared_ptr<const acquisition::AveragedCapture> ReflectionFilterStage::compute(core::StageContext& ctx) const {
    auto capture = ctx.input<acquisition::AveragedCapture>("capture");
    ctx.throwIfCancelled();
    auto out = std::make_shared<ReflectionFilteredCapture>(filterReflections(*capture, options_));
    ctx.report(1.0, out->report());
    return out;
}

}  // namespace pedis::reconstruction
