#include "segmentation/HsiSegmentation.h"
#include "core/SessionFiles.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonObject>
#include <algorithm>

#include "core/Error.h"
#include "core/Session.h"
#include "segmentation/Hsi.h"

namespace pedis::segmentation {
namespace {

using segmentation::Hsi;
using segmentation::hueDistance_deg;
using segmentation::rgbToHsi8;

cv::Mat toMat(const io::GrayImage& g) {
    return cv::Mat(g.height, g.width, CV_8U, const_cast<std::uint8_t*>(g.pixels.data())).clone();
}
io::GrayImage fromMat(const cv::Mat& m) {
    io::GrayImage g;
    g.width = m.cols;
    g.height = m.rows;
    g.channels = 1;
    g.pixels.assign(m.datastart, m.dataend);
    return g;
}

// Opening, then reconstruction by dilation of the opened mask under `mask` (8-connected): the
// geodesic dilation iterated to stability keeps exactly the connected parts of `mask` that
// contain a pixel of the opened mask, which connected components give in one pass.
cv::Mat openAndReconstruct(const cv::Mat& mask, int radius, int minArea) {
    cv::Mat opened = mask;
    if (radius > 0) {
        const cv::Mat se = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * radius + 1, 2 * radius + 1));
        cv::morphologyEx(mask, opened, cv::MORPH_OPEN, se);
    }
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
    std::vector<char> keep(std::size_t(n), 0);
    for (int v = 0; v < mask.rows; ++v) {
        const uchar* o = opened.ptr<uchar>(v);
        const int* l = labels.ptr<int>(v);
        for (int u = 0; u < mask.cols; ++u)
            if (o[u]) keep[std::size_t(l[u])] = 1;
    }
    cv::Mat out = cv::Mat::zeros(mask.size(), CV_8U);
    for (int v = 0; v < mask.rows; ++v) {
        const int* l = labels.ptr<int>(v);
        uchar* d = out.ptr<uchar>(v);
        for (int u = 0; u < mask.cols; ++u)
            if (l[u] > 0 && keep[std::size_t(l[u])] && stats.at<int>(l[u], cv::CC_STAT_AREA) >= minArea) d[u] = 255;
    }
    return out;
}

}  // namespace

io::GrayImage cleanMask(const io::GrayImage& raw, const SilhouetteOptions& o, const QString& camera) {
    cv::Mat fg = openAndReconstruct(toMat(raw), o.openingRadius_px, o.minArea_px);
    // Holes: the same on the background, then back.
    cv::Mat bg;
    cv::bitwise_not(fg, bg);
    bg = openAndReconstruct(bg, o.openingRadius_px, o.minArea_px);
    cv::bitwise_not(bg, fg);
    if (cv::countNonZero(fg) == 0)
        throw Error(QStringLiteral("camera %1: no foot found in the image (everything is background); "
                                   "check that the feet stand on the platform in view")
                        .arg(camera));
    if (o.rejectBorderTouch) {
        const int m = std::max(1, o.borderMargin_px);
        const cv::Rect inner(m, m, fg.cols - 2 * m, fg.rows - 2 * m);
        const int all = cv::countNonZero(fg), inside = cv::countNonZero(fg(inner));
        if (inside < all)
            throw Error(QStringLiteral("camera %1: the silhouette touches the image border (%2 pixels "
                                       "within %3 px of it): the foot is partly outside the field of "
                                       "view; centre the feet on the platform")
                            .arg(camera)
                            .arg(all - inside)
                            .arg(m));
    }
    return fromMat(fg);
}

io::GrayImage segmentHsi(const io::RgbImage& img, const SilhouetteOptions& o, const QString& camera, double* bgHueOut) {
    if (img.empty() || img.channels != 3)
        throw Error(QStringLiteral("camera %1: the foot image is empty or not RGB").arg(camera));
    const int W = img.width, H = img.height;
    std::vector<Hsi> hsi(std::size_t(W) * H);
    for (int v = 0; v < H; ++v)
        for (int u = 0; u < W; ++u) hsi[std::size_t(v) * W + u] = rgbToHsi8(img.at(u, v, 0), img.at(u, v, 1), img.at(u, v, 2));
    double bgHue = o.backgroundHue_deg;
    // The background hue measured on a 10-px frame along the border (the feet stand in the middle).
    std::vector<double> hues;
    const int frame = std::max(1, std::min({10, W / 8, H / 8}));
    for (int v = 0; v < H; ++v)
        for (int u = 0; u < W; ++u) {
            if (u >= frame && v >= frame && u < W - frame && v < H - frame) continue;
            const Hsi& h = hsi[std::size_t(v) * W + u];
            if (h.hueDefined) hues.push_back(h.hue_deg);
        }
    double borderHue = -1;
    if (!hues.empty()) {
        // Circular mean (hues wrap at 360).
        double sx = 0, sy = 0;
        for (double h : hues) {
            sx += std::cos(h * M_PI / 180);
            sy += std::sin(h * M_PI / 180);
        }
        borderHue = std::fmod(std::atan2(sy, sx) * 180 / M_PI + 360, 360);
    }
    if (bgHue < 0) {
        if (borderHue < 0 || borderHue < o.blueHueMin_deg || borderHue > o.blueHueMax_deg)
            throw Error(QStringLiteral("camera %1: the background is not blue: its hue on the image border is "
                                       "%2 deg (blue is %3-%4 deg); check the booth background and lighting, "
                                       "or set background_hue_deg")
                            .arg(camera)
                            .arg(borderHue < 0 ? QStringLiteral("undefined (grey)") : QString::number(borderHue, 'f', 1))
                            .arg(o.blueHueMin_deg)
                            .arg(o.blueHueMax_deg));
        bgHue = borderHue;
    }
    io::GrayImage raw;
    raw.width = W;
    raw.height = H;
    raw.channels = 1;
    raw.pixels.assign(std::size_t(W) * H, 0);
    for (std::size_t i = 0; i < hsi.size(); ++i) {
        const Hsi& h = hsi[i];
        const bool background = h.hueDefined && h.saturation >= o.minSaturation &&
                                hueDistance_deg(h.hue_deg, bgHue) <= o.hueWindow_deg;
        raw.pixels[i] = background ? 0 : 255;
    }
    if (bgHueOut) *bgHueOut = bgHue;
    return cleanMask(raw, o, camera);
}

io::GrayImage segmentBrightness(const io::RgbImage& img, double threshold, const SilhouetteOptions& o, const QString& camera) {
    io::GrayImage raw;
    raw.width = img.width;
    raw.height = img.height;
    raw.channels = 1;
    raw.pixels.assign(std::size_t(img.width) * img.height, 0);
    for (int v = 0; v < img.height; ++v)
        for (int u = 0; u < img.width; ++u) {
            const double g = img.channels == 3 ? (img.at(u, v, 0) + img.at(u, v, 1) + img.at(u, v, 2)) / (3 * 255.0)
                                               : img.at(u, v, 0) / 255.0;
            raw.pixels[std::size_t(v) * img.width + u] = g > threshold ? 255 : 0;
        }
    return cleanMask(raw, o, camera);
}

io::RgbImage silhouetteOverlay(const io::RgbImage& img, const io::GrayImage& mask) {
    io::RgbImage out = img;
    const cv::Mat m = toMat(mask);
    cv::Mat edge;
    cv::morphologyEx(m, edge, cv::MORPH_GRADIENT, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
    for (int v = 0; v < img.height; ++v)
        for (int u = 0; u < img.width; ++u) {
            std::uint8_t* p = &out.pixels[(std::size_t(v) * img.width + u) * 3];
            if (edge.at<uchar>(v, u)) {
                p[0] = 255;
                p[1] = 230;
                p[2] = 0;
            } else if (!m.at<uchar>(v, u)) {
                for (int c = 0; c < 3; ++c) p[c] = std::uint8_t(p[c] / 3);
            }
        }
    return out;
}

double maskIoU(const io::GrayImage& a, const io::GrayImage& b) {
    if (a.width != b.width || a.height != b.height)
        throw Error(QStringLiteral("cannot compare masks of %1x%2 and %3x%4 px").arg(a.width).arg(a.height).arg(b.width).arg(b.height));
    std::size_t inter = 0, uni = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        const bool x = a.pixels[i] != 0, y = b.pixels[i] != 0;
        inter += x && y;
        uni += x || y;
    }
    return uni ? double(inter) / double(uni) : 1.0;
}

QString SilhouetteSet::summary() const {
    return QStringLiteral("silhouettes: %1 views").arg(views.size());
}

QString HsiSegmentationStage::title() const { return QCoreApplication::translate("Stages", "HSI segmentation"); }

QString HsiSegmentationStage::validate() const {
    if (options_.session.isEmpty()) return QStringLiteral("choose the colour session folder (option 'session')");
    if (options_.blueHueMin_deg >= options_.blueHueMax_deg) return QStringLiteral("blue_hue_min_deg must be below blue_hue_max_deg");
    return {};
}

std::shared_ptr<const SilhouetteSet> HsiSegmentationStage::compute(core::StageContext& ctx) const {
    const core::Session s = core::Session::load(options_.session);
    const QJsonObject frames = s.json().value("files").toObject().value("frames").toObject();
    const QDir dir(options_.session);
    auto out = std::make_shared<SilhouetteSet>();
    out->session = options_.session;
    QStringList names;
    for (const QJsonValue& v : s.json().value("rig").toObject().value("cameras").toArray()) names << v.toObject().value("name").toString();
    if (names.isEmpty())
        throw Error(QStringLiteral("session '%1' lists no cameras; it is not a colour-rig capture").arg(options_.session));
    for (int i = 0; i < names.size(); ++i) {
        ctx.throwIfCancelled();
        ctx.report(double(i) / names.size(), QStringLiteral("segmenting %1").arg(names[i]));
        const QString rel = frames.value(names[i]).toString(core::files::colourFrame(names[i]));
        if (!QFileInfo::exists(dir.filePath(rel)))
            throw Error(QStringLiteral("camera %1: the foot image '%2' is missing; capture again with every camera")
                            .arg(names[i], rel));
        ViewSilhouette view;
        view.camera = names[i];
        const io::RgbImage image = io::readRgbImage(dir.filePath(rel));
        view.mask = segmentHsi(image, options_, names[i], &view.backgroundHue_deg);
        view.overlay = silhouetteOverlay(image, view.mask);
        out->views.push_back(std::move(view));
    }
    return out;
}

}  // namespace pedis::segmentation
