#include "segmentation/wound/WoundTissue.h"

#include <QCoreApplication>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <opencv2/imgproc.hpp>

#include "segmentation/wound/CvInternal.h"
#include "core/Error.h"

namespace pedis::segmentation {

namespace {

// clang-format off
constexpr TissueClassInfo kTissueClasses[] = {
    {TissueClass::Granulation, "granulation", QT_TRANSLATE_NOOP("Tissue", "Granulation"),     220,  40,  40},
    {TissueClass::Slough,      "slough",      QT_TRANSLATE_NOOP("Tissue", "Slough (fibrin)"), 240, 220,  40},
    {TissueClass::Necrosis,    "necrosis",    QT_TRANSLATE_NOOP("Tissue", "Necrosis"),         20,  20,  20},
    {TissueClass::Other,       "other",       QT_TRANSLATE_NOOP("Tissue", "Other (white)"),   245, 245, 245},
};
// clang-format on

}  // namespace

std::span<const TissueClassInfo> tissueClasses() { return kTissueClasses; }

const TissueClassInfo* tissueClassInfo(TissueClass c) {
    for (const TissueClassInfo& info : kTissueClasses)
        if (info.cls == c) return &info;
    return nullptr;
}

QString tissueClassName(TissueClass c) {
    const TissueClassInfo* info = tissueClassInfo(c);
    return info ? QString::fromLatin1(info->key) : QStringLiteral("none");
}

io::RgbaImage tissueColourMap(const io::GrayImage& labels) {
    std::array<std::array<std::uint8_t, 4>, 256> rgba{};  // label -> R G B A; 0: transparent
    for (int label = 1; label < 256; ++label)
        if (const TissueClassInfo* info =
                tissueClassInfo(TissueClass(std::min(label, int(TissueClass::Other)))))
            rgba[std::size_t(label)] = {info->r, info->g, info->b, 255};
    io::RgbaImage out;
    out.width = labels.width;
    out.height = labels.height;
    out.channels = 4;
    out.pixels.resize(std::size_t(labels.width) * std::size_t(labels.height) * 4);
    for (int v = 0; v < labels.height; ++v)
        for (int u = 0; u < labels.width; ++u) {
            const auto& c = rgba[labels.at(u, v)];
            std::copy(c.begin(), c.end(), out.pixels.begin() + ((std::ptrdiff_t(v) * labels.width + u) * 4));
        }
    return out;
}

double TissueResult::share(TissueClass c) const {
    switch (c) {
        case TissueClass::Granulation: return granulation;
        case TissueClass::Slough: return slough;
        case TissueClass::Necrosis: return necrosis;
        case TissueClass::Other: return other;
        case TissueClass::None: break;
    }
    return 0;
}

void TissueOptions::describe(core::OptionBinder<TissueOptions>& b) {
    b.real("lightness_weight", &TissueOptions::lightnessWeight, "", 0.25, 10,
           "kL of the colour distance: lightness differences count 1/kL (flash and shading change "
           "lightness more than hue)");
    b.real("granulation_tolerance_de", &TissueOptions::granulationToleranceDe, "dE", 1, 200,
           "Tolerance of the red class (granulation) in CIELAB units (§1.4.1: each colour has a "
           "degree of tolerance)");
    b.real("slough_tolerance_de", &TissueOptions::sloughToleranceDe, "dE", 1, 200,
           "Tolerance of the yellow class (slough/fibrin) in CIELAB units");
    b.real("necrosis_tolerance_de", &TissueOptions::necrosisToleranceDe, "dE", 1, 200,
           "Tolerance of the black class (necrosis) in CIELAB units");
    b.real("other_tolerance_de", &TissueOptions::otherToleranceDe, "dE", 1, 200,
           "Tolerance of the white class (maceration/infection) in CIELAB units");
    b.flag("majority_filter", &TissueOptions::majorityFilter,
           "Replace each wound pixel's class by the majority of its 3x3 neighbourhood");
    b.real("necrosis_present_percent", &TissueOptions::necrosisPresentPercent, "%", 0, 50,
           "WBP score D when necrosis covers more of the wound than this (photo noise makes a "
           "few dark pixels common)");
    b.real("granulation_full_percent", &TissueOptions::granulationFullPercent, "%", 50, 100,
           "WBP score A when granulation covers at least this share of the wound");
    b.integer("exudate_score", &TissueOptions::exudateScore, "", 0, 3,
              "Exudate score entered by the clinician: 1 under control, 2 partially controlled, "
              "3 out of control; 0 = not assessed");
}

QString TissueOptions::validate() const { return {}; }

QString wbpTissueScore(double granulation, double necrosis, double necrosisPresent, double granulationFull) {
    if (necrosis > necrosisPresent) return QStringLiteral("D");
    if (granulation >= granulationFull) return QStringLiteral("A");
    if (granulation >= 0.5) return QStringLiteral("B");
    return QStringLiteral("C");
}

QString exudateScoreText(int score) {
    switch (score) {
    case 1: return QStringLiteral("under control");
    case 2: return QStringLiteral("partially controlled");
    case 3: return QStringLiteral("out of control");
    default: return QStringLiteral("not assessed");
    }
}

namespace {

std::array<cv::Vec3f, 4> prototypesLab() {
    static const std::array<cv::Vec3f, 4> lab = [] {
        cv::Mat rgb = (cv::Mat_<cv::Vec3f>(1, 4) << cv::Vec3f(176, 60, 54), cv::Vec3f(205, 172, 105),
                       cv::Vec3f(55, 38, 35), cv::Vec3f(220, 208, 196));
        rgb /= 255.0f;
        cv::Mat out;
        cv::cvtColor(rgb, out, cv::COLOR_RGB2Lab);
        std::array<cv::Vec3f, 4> r;
        for (int i = 0; i < 4; ++i) r[std::size_t(i)] = out.at<cv::Vec3f>(0, i);
        return r;
    }();
    return lab;
}

}  // namespace

TissueResult classifyTissue(const io::RgbImage& photo, const io::GrayImage& mask, const TissueOptions& o) {
    if (photo.channels != 3 || photo.empty())
        throw Error(QStringLiteral("tissue classes: the photo is empty or not RGB; load a colour photo"));
    if (mask.width != photo.width || mask.height != photo.height || mask.channels != 1)
        throw Error(QStringLiteral("tissue classes: the wound mask is %1x%2 but the photo is %3x%4; "
                                   "segment this photo or give its own outline")
                        .arg(mask.width).arg(mask.height).arg(photo.width).arg(photo.height));
    TissueResult r;
    const int W = photo.width, H = photo.height;
    cv::Mat labels = cv::Mat::zeros(H, W, CV_8U);
    const auto protos = prototypesLab();
    const double tol[4] = {o.granulationToleranceDe, o.sloughToleranceDe, o.necrosisToleranceDe, o.otherToleranceDe};
    const float invKL = float(1.0 / o.lightnessWeight);
    const cv::Mat rgb = detail::view(photo), m = detail::view(mask);
    std::uint64_t unmatched = 0;
    // Only the wound's bounding box is classified (the rest is outside the mask).
    const cv::Rect box = cv::boundingRect(m > 127);
    for (int v = box.y; v < box.y + box.height; ++v) {
        // One row at a time keeps the float copy small on 12 MP photos.
        cv::Mat rowF, rowLab;
        rgb.row(v).colRange(box.x, box.x + box.width).convertTo(rowF, CV_32F, 1.0 / 255);
        cv::cvtColor(rowF, rowLab, cv::COLOR_RGB2Lab);
        const auto* lab = rowLab.ptr<cv::Vec3f>(0);
        const auto* mk = m.ptr<std::uint8_t>(v);
        auto* out = labels.ptr<std::uint8_t>(v);
        for (int u = box.x; u < box.x + box.width; ++u) {
            if (mk[u] <= 127) continue;
            int best = 0;
            float bestD = 1e30f;
            for (int c = 0; c < 4; ++c) {
                const float dl = (lab[u - box.x][0] - protos[std::size_t(c)][0]) * invKL;
                const float da = lab[u - box.x][1] - protos[std::size_t(c)][1];
                const float db = lab[u - box.x][2] - protos[std::size_t(c)][2];
                const float d = std::sqrt(dl * dl + da * da + db * db);
                if (d < bestD) bestD = d, best = c;
            }
            if (bestD > tol[best]) ++unmatched;
            out[u] = std::uint8_t(best + 1);
        }
    }
    if (o.majorityFilter) {
        const cv::Mat src = labels.clone();
        for (int v = box.y; v < box.y + box.height; ++v) {
            auto* out = labels.ptr<std::uint8_t>(v);
            for (int u = box.x; u < box.x + box.width; ++u) {
                const std::uint8_t own = src.at<std::uint8_t>(v, u);
                if (!own) continue;
                int count[5] = {0, 0, 0, 0, 0};
                for (int dv = -1; dv <= 1; ++dv)
                    for (int du = -1; du <= 1; ++du) {
                        const int y = v + dv, x = u + du;
                        if (y >= 0 && y < H && x >= 0 && x < W) ++count[src.at<std::uint8_t>(y, x)];
                    }
                int best = own;
                for (int c = 1; c <= 4; ++c)
                    if (count[c] > count[best]) best = c;
                out[u] = std::uint8_t(best);
            }
        }
    }
    std::uint64_t n[5] = {0, 0, 0, 0, 0};
    for (int v = 0; v < H; ++v) {
        const auto* l = labels.ptr<std::uint8_t>(v);
        for (int u = 0; u < W; ++u) ++n[l[u]];
    }
    r.woundPixels = n[1] + n[2] + n[3] + n[4];
    r.labels = detail::toGray(labels);
    if (r.woundPixels == 0) return r;
    const double t = double(r.woundPixels);
    r.granulation = n[1] / t;
    r.slough = n[2] / t;
    r.necrosis = n[3] / t;
    r.other = n[4] / t;
    r.unmatched = unmatched / t;
    r.wbp = wbpTissueScore(r.granulation, r.necrosis, o.necrosisPresentPercent / 100.0,
                           o.granulationFullPercent / 100.0);
    return r;
}

QString WoundTissueData::summary() const {
    if (result.woundPixels == 0) return QStringLiteral("tissue: no wound pixels");
    return QStringLiteral("tissue: granulation %1 %, slough %2 %, necrosis %3 %, other %4 %; WBP %5; exudate %6")
        .arg(100 * result.granulation, 0, 'f', 1).arg(100 * result.slough, 0, 'f', 1)
        .arg(100 * result.necrosis, 0, 'f', 1).arg(100 * result.other, 0, 'f', 1)
        .arg(result.wbp, exudateScore ? QString::number(exudateScore) : QStringLiteral("not assessed"));
}

QString WoundTissueStage::title() const {
    return QCoreApplication::translate("Stages", "Tissue classes and WBP score");
}

std::shared_ptr<const WoundTissueData> WoundTissueStage::compute(core::StageContext& ctx) const {
    const auto photo = ctx.input<io::WoundPhotoData>("photo");
    const auto mask = ctx.input<WoundMaskData>("mask");
    ctx.report(0.0, QCoreApplication::translate("Stages", "classifying wound tissue"));
    auto out = std::make_shared<WoundTissueData>();
    out->result = classifyTissue(photo->image, mask->mask, options_);
    out->exudateScore = options_.exudateScore;
    ctx.throwIfCancelled();
    ctx.report(1.0);
    return out;
}

}  // namespace pedis::segmentation
