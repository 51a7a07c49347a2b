#include "segmentation/wound/WoundSegmentation.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "segmentation/wound/CvInternal.h"
#include "segmentation/wound/ForestRuntime.h"
#include "segmentation/wound/WoundNet.h"
#include "core/Error.h"

namespace pedis::segmentation {

void SegmentOptions::describe(core::OptionBinder<SegmentOptions>& b) {
    b.choice("method", &SegmentOptions::method,
             {QStringLiteral("net"), QStringLiteral("forest"), QStringLiteral("knowledge"),
              QStringLiteral("gradient"), QStringLiteral("combined")},
             "net: the learned U-Net (ONNX, OpenCV dnn; the default, best on FUSeg); forest: "
             "random forest on colour and texture; knowledge: the colour-knowledge cellular network "
             "(ulcer document eq. 1.1); gradient: blue/green gradients with the 5x5 matrix C "
             "(§1.4.1); combined: knowledge grown by gradient");
    b.text("knowledge_file", &SegmentOptions::knowledgeFile,
           "Knowledge file from 'pedis-cli wound train'; empty = the shipped FUSeg knowledge");
    b.text("net_file", &SegmentOptions::netFile,
           "Net: ONNX network from tools/wound/train_unet.py; empty = the shipped FUSeg U-Net");
    b.integer("net_input_px", &SegmentOptions::netInputPx, "px", 0, 2048,
              "Net: side of the square input (multiple of 8); 0 = the size in the network's "
              "sidecar FILE.json, 256 without one");
    b.real("net_threshold", &SegmentOptions::netThreshold, "", 0, 1,
           "Net: wound where the network's probability exceeds it");
    b.flag("net_flips", &SegmentOptions::netFlips,
           "Net: average the probability over the photo and its flips (the three flips, or those "
           "the network's sidecar names)");
    b.real("net_min_area_percent", &SegmentOptions::netMinAreaPercent, "%", 0, 50,
           "Net: clean-up drops wound components smaller than this share of the photo");
    b.integer("neighbourhood_n", &SegmentOptions::neighbourhoodN, "px", 1, 51,
              "Eq. 1.1 N: side of the neighbourhood counted (odd; the document gives no value)");
    b.real("theta", &SegmentOptions::theta, "", 0, 1,
           "Eq. 1.1 cell threshold: a pixel's colour counts as wound when its learned membership "
           "g exceeds it");
    b.integer("rho", &SegmentOptions::rho, "px", 0, 2600,
              "Eq. 1.1 automaton threshold: wound when more than rho of the N x N cells are wound "
              "colours (below N^2)");
    b.real("gradient_threshold", &SegmentOptions::gradientThreshold, "", 0, 1,
           "§1.4.1: seeds where the blue/green gradient, normalised by the photo's strongest, "
           "exceeds 0.75");
    b.integer("average_window_px", &SegmentOptions::averageWindowPx, "px", 1, 301,
              "Gradient method: window of the averaging after the 5x5 weights C (§1.4.1)");
    b.real("average_threshold", &SegmentOptions::averageThreshold, "", 0, 1,
           "Gradient method: averaged weighted seeds above this are the wound edge zone");
    b.real("forest_threshold", &SegmentOptions::forestThreshold, "", -1, 1,
           "Forest: wound when the trees' vote share exceeds it; -1 = the knowledge file's value");
    b.integer("open_radius_px", &SegmentOptions::openRadiusPx, "px", 0, 50,
              "Clean-up: morphological opening radius (removes specks)");
    b.integer("close_radius_px", &SegmentOptions::closeRadiusPx, "px", 0, 50,
              "Clean-up: morphological closing radius (bridges gaps)");
    b.flag("fill_holes", &SegmentOptions::fillHoles, "Clean-up: fill regions enclosed by the wound");
    b.real("min_area_percent", &SegmentOptions::minAreaPercent, "%", 0, 50,
           "Clean-up: wound components smaller than this share of the photo are dropped");
}

QString SegmentOptions::validate() const {
    if (neighbourhoodN % 2 == 0)
        return QStringLiteral("neighbourhood_n must be odd (got %1); use %2").arg(neighbourhoodN).arg(neighbourhoodN + 1);
    if (netInputPx % 8 != 0 || (netInputPx > 0 && netInputPx < 8))
        return QStringLiteral("net_input_px must be 0 (the network's size) or a multiple of 8 (got %1)")
            .arg(netInputPx);
    if (rho >= neighbourhoodN * neighbourhoodN)
        return QStringLiteral("rho (%1) must be below neighbourhood_n^2 (%2), otherwise no pixel can be wound")
            .arg(rho).arg(neighbourhoodN * neighbourhoodN);
    return {};
}

double MaskScores::dice() const {
    const double d = 2.0 * tp + fp + fn;
    return d == 0 ? 1.0 : 2.0 * tp / d;
}
double MaskScores::iou() const {
    const double d = double(tp) + fp + fn;
    return d == 0 ? 1.0 : tp / d;
}

MaskScores compareMasks(const io::GrayImage& a, const io::GrayImage& b) {
    if (a.width != b.width || a.height != b.height || a.channels != 1 || b.channels != 1)
        throw Error(QStringLiteral("masks of different sizes (%1x%2 and %3x%4) cannot be compared; "
                                   "give the reference mask of the same photo")
                        .arg(a.width).arg(a.height).arg(b.width).arg(b.height));
    MaskScores s;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        const bool p = a.pixels[i] > 127, r = b.pixels[i] > 127;
        if (p && r) ++s.tp;
        else if (p) ++s.fp;
        else if (r) ++s.fn;
        else ++s.tn;
    }
    return s;
}

void EvaluationSummary::add(const MaskScores& s) {
    ++images;
    diceSum_ += s.dice();
    iouSum_ += s.iou();
    sum_.tp += s.tp;
    sum_.fp += s.fp;
    sum_.fn += s.fn;
    sum_.tn += s.tn;
    const double total = double(s.tp + s.fp + s.fn + s.tn);
    const std::uint64_t reference = s.tp + s.fn;
    if (reference == 0) {  // no wound on the photo: any predicted area is a false positive
        ++emptyImages;
        const double predictedPercent = total > 0 ? 100.0 * double(s.fp) / total : 0;
        emptyPredictedSum_ += predictedPercent;
        if (s.fp > 0 && predictedPercent > falsePositiveMinPercent) ++emptyPositives_;
    } else if (100.0 * double(reference) < smallBelowPercent * total) {
        ++smallImages;
        smallDiceSum_ += s.dice();
        smallSum_.tp += s.tp;
        smallSum_.fp += s.fp;
        smallSum_.fn += s.fn;
        smallSum_.tn += s.tn;
    }
}

void EvaluationSummary::finish() {
    diceMean = images ? diceSum_ / images : 0;
    iouMean = images ? iouSum_ / images : 0;
    dicePooled = sum_.dice();
    precision = sum_.tp + sum_.fp ? double(sum_.tp) / double(sum_.tp + sum_.fp) : 0;
    recall = sum_.tp + sum_.fn ? double(sum_.tp) / double(sum_.tp + sum_.fn) : 0;
    smallDiceMean = smallImages ? smallDiceSum_ / smallImages : 0;
    smallDicePooled = smallImages ? smallSum_.dice() : 0;
    emptyFalsePositiveRate = emptyImages ? double(emptyPositives_) / emptyImages : 0;
    emptyMeanPredictedPercent = emptyImages ? emptyPredictedSum_ / emptyImages : 0;
}

void selectPairsByName(QStringList* images, QStringList* masks, const QStringList& names,
                       const QString& origin) {
    QStringList im, ma;
    for (const QString& n : names) {
        int found = -1;
        for (int i = 0; i < images->size() && found < 0; ++i)
            if (QFileInfo((*images)[i]).fileName() == n) found = i;
        if (found < 0)
            throw Error(QStringLiteral("'%1' names the photo '%2', which has no photo and mask pair; "
                                       "give the folders of the data set the list was made for")
                            .arg(origin, n));
        im << (*images)[found];
        ma << (*masks)[found];
    }
    *images = im;
    *masks = ma;
}

QStringList readNameList(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text))
        throw Error(QStringLiteral("name list '%1' cannot be read (%2); give a text file of photo "
                                   "names, one a line (e.g. tools/wound/fuseg_report_split.txt)")
                        .arg(path, f.errorString()));
    QStringList names;
    for (const QByteArray& raw : f.readAll().split('\n')) {
        const QString line = QString::fromUtf8(raw).section('#', 0, 0).trimmed();
        if (!line.isEmpty()) names << line;
    }
    if (names.isEmpty())
        throw Error(QStringLiteral("name list '%1' lists no photo; give photo names, one a line")
                        .arg(path));
    return names;
}

namespace {

void checkPhoto(const io::RgbImage& photo) {
    if (photo.empty() || photo.channels != 3 || photo.pixels.size() != std::size_t(photo.width) * photo.height * 3)
        throw Error(QStringLiteral("wound segmentation: the photo is empty or not RGB; load a colour "
                                   "PNG or JPEG"));
}

// Eq. 1.1: cells h(g - theta), their N x N count, the automaton threshold rho.
cv::Mat knowledgeMask(const cv::Mat& rgb, const WoundKnowledge& k, const SegmentOptions& o,
                      cv::Mat* gOut = nullptr, cv::Mat* cellsOut = nullptr) {
    const cv::Mat g = detail::membershipMap(rgb, k.colour.membershipTable(), k.colour.bitsPerChannel);
    cv::Mat cells = g > o.theta;  // 255 where h(g - theta) = 1
    cv::Mat count;
    cv::boxFilter(cells / 255, count, CV_32F, cv::Size(o.neighbourhoodN, o.neighbourhoodN),
                  cv::Point(-1, -1), false, cv::BORDER_CONSTANT);
    if (gOut) *gOut = g;
    if (cellsOut) *cellsOut = cells;
    return count > double(o.rho);
}

// §1.4.1 gradient method. Returns the mask; `seedsOut` the thresholded gradient.
cv::Mat gradientMask(const cv::Mat& rgb, const SegmentOptions& o, cv::Mat* seedsOut = nullptr) {
    std::vector<cv::Mat> ch;
    cv::split(rgb, ch);  // R, G, B
    const double sigma = std::max(1.0, std::max(rgb.cols, rgb.rows) / 1000.0);
    cv::Mat grad = cv::Mat::zeros(rgb.size(), CV_32F);
    for (int c : {1, 2}) {  // green and blue
        cv::Mat f, gx, gy, mag;
        ch[std::size_t(c)].convertTo(f, CV_32F, 1.0 / 255);
        cv::GaussianBlur(f, f, cv::Size(), sigma, sigma, cv::BORDER_REFLECT);
        cv::Sobel(f, gx, CV_32F, 1, 0);  // horizontal gradient
        cv::Sobel(f, gy, CV_32F, 0, 1);  // vertical gradient
        cv::magnitude(gx, gy, mag);
        grad = cv::max(grad, mag);
    }
    double maxV = 0;
    cv::minMaxLoc(grad, nullptr, &maxV);
    if (maxV > 0) grad /= maxV;
    const cv::Mat seeds = grad > o.gradientThreshold;
    if (seedsOut) *seedsOut = seeds;
    // Eq. 1.2: the 5 x 5 weights C, normalised to sum 1.
    cv::Mat C = (cv::Mat_<float>(5, 5) << 1, 1, 1, 1, 1, 1, 0.5, 0.5, 0.5, 1, 1, 0.5, 0, 0.5, 1,
                 1, 0.5, 0.5, 0.5, 1, 1, 1, 1, 1, 1);
    C /= cv::sum(C)[0];
    cv::Mat weighted, averaged, s;
    seeds.convertTo(s, CV_32F, 1.0 / 255);
    cv::filter2D(s, weighted, CV_32F, C, cv::Point(-1, -1), 0, cv::BORDER_CONSTANT);
    cv::blur(weighted, averaged, cv::Size(o.averageWindowPx, o.averageWindowPx), cv::Point(-1, -1),
             cv::BORDER_CONSTANT);
    return averaged > o.averageThreshold;
}

cv::Mat forestMask(const cv::Mat& rgb, const WoundKnowledge& k, const SegmentOptions& o) {
    if (k.forest.empty() || !k.forest.runtime)
        throw Error(QStringLiteral("wound segmentation: the knowledge file has no forest model; train "
                                   "it with 'pedis-cli wound train' (without --no-forest) or choose "
                                   "method knowledge, gradient or combined"));
    const cv::Mat small = detail::toWorkingSize(rgb, k.forest.workingSizePx);
    const cv::Mat f = detail::forestFeatures(small, k.colour.membershipTable(), k.colour.bitsPerChannel);
    cv::Mat prob = k.forest.runtime->predict(f).reshape(1, small.rows);
    cv::Mat full;
    cv::resize(prob, full, rgb.size(), 0, 0, cv::INTER_LINEAR);
    const double thr = o.forestThreshold >= 0 ? o.forestThreshold : k.forest.threshold;
    return full > thr;
}

cv::Mat netMask(const io::RgbImage& photo, const SegmentOptions& o) {
    const auto net = loadWoundNetCached(resolveWoundNetPath(o.netFile));
    std::vector<float> p = net->probability(photo, o.netInputPx, o.netFlips);
    return cv::Mat(photo.height, photo.width, CV_32F, p.data()) > o.netThreshold;  // copies
}

}  // namespace

bool methodUsesKnowledge(const QString& method) { return method != QLatin1String("net"); }

io::GrayImage segmentWound(const io::RgbImage& photo, const WoundKnowledge& k, const SegmentOptions& o) {
    checkPhoto(photo);
    if (const QString why = o.validate(); !why.isEmpty())
        throw Error(QStringLiteral("wound segmentation: ") + why);
    const cv::Mat rgb = detail::view(photo);
    cv::Mat mask;
    if (o.method == QLatin1String("knowledge")) {
        mask = knowledgeMask(rgb, k, o);
    } else if (o.method == QLatin1String("gradient")) {
        mask = gradientMask(rgb, o);
    } else if (o.method == QLatin1String("combined")) {
        const cv::Mat km = knowledgeMask(rgb, k, o);
        cv::Mat grown;
        cv::dilate(km, grown, cv::getStructuringElement(cv::MORPH_ELLIPSE,
                                                        cv::Size(o.averageWindowPx, o.averageWindowPx)));
        mask = km | (gradientMask(rgb, o) & grown);
    } else if (o.method == QLatin1String("forest")) {
        mask = forestMask(rgb, k, o);
    } else if (o.method == QLatin1String("net")) {
        mask = netMask(photo, o);
    } else {
        throw Error(QStringLiteral("wound segmentation: unknown method '%1'; choose net, forest, "
                                   "knowledge, gradient or combined").arg(o.method));
    }
    const double minArea = o.method == QLatin1String("net") ? o.netMinAreaPercent : o.minAreaPercent;
    return detail::toGray(detail::cleanUp(mask, o.openRadiusPx, o.closeRadiusPx, o.fillHoles, minArea));
}

SegmentationMaps documentMaps(const io::RgbImage& photo, const WoundKnowledge& k, const SegmentOptions& o) {
    checkPhoto(photo);
    const cv::Mat rgb = detail::view(photo);
    cv::Mat g, cells, seeds;
    const cv::Mat km = knowledgeMask(rgb, k, o, &g, &cells);
    const cv::Mat gm = gradientMask(rgb, o, &seeds);
    cv::Mat g8;
    g.convertTo(g8, CV_8U, 255);
    SegmentationMaps m;
    m.membership = detail::toGray(g8);
    m.cells = detail::toGray(cells);
    m.knowledge = detail::toGray(km);
    m.seeds = detail::toGray(seeds);
    m.gradient = detail::toGray(gm);
    return m;
}

// --- Stages -------------------------------------------------------------------------------------

double WoundMaskData::woundShare() const {
    return mask.pixels.empty() ? 0.0 : double(woundPixels) / double(mask.pixels.size());
}

QString WoundMaskData::summary() const {
    return QStringLiteral("wound mask (%1): %2 px, %3 % of the photo")
        .arg(method).arg(woundPixels).arg(100.0 * woundShare(), 0, 'f', 2);
}

QString SegmentWoundStage::title() const {
    return QCoreApplication::translate("Stages", "Wound segmentation");
}

std::shared_ptr<const WoundMaskData> SegmentWoundStage::compute(core::StageContext& ctx) const {
    const auto photo = ctx.input<io::WoundPhotoData>("photo");
    const bool usesKnowledge = methodUsesKnowledge(options_.method);
    ctx.report(0.0, usesKnowledge ? QCoreApplication::translate("Stages", "loading the wound knowledge")
                                  : QCoreApplication::translate("Stages", "loading the wound network"));
    const QString path = usesKnowledge ? resolveKnowledgePath(options_.knowledgeFile)
                                       : resolveWoundNetPath(options_.netFile);
    const auto knowledge = usesKnowledge ? loadWoundKnowledgeCached(path)
                                         : std::make_shared<const WoundKnowledge>();
    ctx.throwIfCancelled();
    ctx.report(0.2, QCoreApplication::translate("Stages", "segmenting (%1)").arg(options_.method));
    auto out = std::make_shared<WoundMaskData>();
    out->mask = segmentWound(photo->image, *knowledge, options_);
    ctx.throwIfCancelled();
    out->method = options_.method;
    out->knowledgeFile = path;
    out->photoPath = photo->path;
    for (auto p : out->mask.pixels) out->woundPixels += p > 127;
    if (out->woundPixels == 0)
        ctx.report(1.0, QCoreApplication::translate("Stages", "no wound found; check the photo or draw the outline"));
    else
        ctx.report(1.0);
    return out;
}

}  // namespace pedis::segmentation
