#include "segmentation/wound/CvInternal.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace pedis::segmentation::detail {

cv::Mat view(const io::Image<std::uint8_t>& image) {
    return cv::Mat(image.height, image.width, CV_8UC(image.channels),
                   const_cast<std::uint8_t*>(image.pixels.data()));
}

io::GrayImage toGray(const cv::Mat& mask8u) {
    CV_Assert(mask8u.type() == CV_8UC1);
    io::GrayImage g;
    g.width = mask8u.cols;
    g.height = mask8u.rows;
    g.channels = 1;
    g.pixels.resize(std::size_t(g.width) * g.height);
    for (int v = 0; v < g.height; ++v)
        std::copy_n(mask8u.ptr<std::uint8_t>(v), g.width, g.pixels.data() + std::size_t(v) * g.width);
    return g;
}

cv::Mat membershipMap(const cv::Mat& rgb, const std::vector<float>& table, int bits) {
    cv::Mat g(rgb.size(), CV_32F);
    const int s = 8 - bits;
    for (int v = 0; v < rgb.rows; ++v) {
        const auto* p = rgb.ptr<cv::Vec3b>(v);
        auto* o = g.ptr<float>(v);
        for (int u = 0; u < rgb.cols; ++u)
            o[u] = table[std::size_t(((p[u][0] >> s) << (2 * bits)) | ((p[u][1] >> s) << bits) | (p[u][2] >> s))];
    }
    return g;
}

cv::Mat toWorkingSize(const cv::Mat& rgb, int size) {
    const double f = double(size) / std::max(rgb.cols, rgb.rows);
    if (std::abs(f - 1.0) < 1e-9) return rgb.clone();
    cv::Mat out;
    cv::resize(rgb, out, cv::Size(std::max(1, int(std::lround(rgb.cols * f))), std::max(1, int(std::lround(rgb.rows * f)))),
               0, 0, f < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
    return out;
}

namespace {
cv::Mat blur(const cv::Mat& m, double sigma) {
    cv::Mat out;
    cv::GaussianBlur(m, out, cv::Size(), sigma, sigma, cv::BORDER_REFLECT);
    return out;
}
}  // namespace

cv::Mat forestFeatures(const cv::Mat& rgb, const std::vector<float>& table, int bits) {
    const int n = rgb.rows * rgb.cols;
    cv::Mat f(n, kForestFeatureCount, CV_32F);
    cv::Mat rgbF, lab, hsv;
    rgb.convertTo(rgbF, CV_32F, 1.0 / 255);
    cv::cvtColor(rgbF, lab, cv::COLOR_RGB2Lab);  // L 0-100, a, b about -128..127
    cv::cvtColor(rgbF, hsv, cv::COLOR_RGB2HSV);  // H 0-360, S 0-1, V 0-1
    const double scales[4] = {1, 3, 8, 20};
    cv::Mat labS[4];
    for (int i = 0; i < 4; ++i) labS[i] = blur(lab, scales[i]);
    std::vector<cv::Mat> hsvC;
    cv::split(blur(hsv, 1), hsvC);
    std::vector<cv::Mat> l1;
    cv::split(labS[0], l1);
    // Local standard deviation of L (sigma 4) and gradient magnitudes of L.
    cv::Mat L = l1[0];
    cv::Mat mean4 = blur(L, 4), sq4 = blur(L.mul(L), 4), std4;
    cv::sqrt(cv::max(sq4 - mean4.mul(mean4), 0), std4);
    cv::Mat grad[2];
    {
        cv::Mat lc = blur(L, 1), gx, gy;
        cv::Sobel(lc, gx, CV_32F, 1, 0);
        cv::Sobel(lc, gy, CV_32F, 0, 1);
        cv::magnitude(gx, gy, grad[0]);
        cv::Mat l3 = blur(L, 3);
        cv::Sobel(l3, gx, CV_32F, 1, 0);
        cv::Sobel(l3, gy, CV_32F, 0, 1);
        cv::magnitude(gx, gy, grad[1]);
    }
    const cv::Mat g0 = membershipMap(rgb, table, bits);
    cv::Mat gS[4] = {blur(g0, 1), blur(g0, 3), blur(g0, 8), blur(g0, 20)};
    const double cx = 0.5 * (rgb.cols - 1), cy = 0.5 * (rgb.rows - 1);
    const double rmax = std::hypot(cx, cy) + 1e-9;
    int row = 0;
    for (int v = 0; v < rgb.rows; ++v) {
        const cv::Vec3f* ls[4];
        for (int i = 0; i < 4; ++i) ls[i] = labS[i].ptr<cv::Vec3f>(v);
        const float* hue = hsvC[0].ptr<float>(v);
        const float* sat = hsvC[1].ptr<float>(v);
        const float* sd = std4.ptr<float>(v);
        const float* gr0 = grad[0].ptr<float>(v);
        const float* gr1 = grad[1].ptr<float>(v);
        const float* gp[4];
        for (int i = 0; i < 4; ++i) gp[i] = gS[i].ptr<float>(v);
        for (int u = 0; u < rgb.cols; ++u, ++row) {
            float* o = f.ptr<float>(row);
            int k = 0;
            for (int i = 0; i < 4; ++i)
                for (int c = 0; c < 3; ++c) o[k++] = ls[i][u][c];
            o[k++] = sat[u];
            const float h = hue[u] * float(CV_PI / 180.0);
            o[k++] = std::cos(h) * sat[u];
            o[k++] = std::sin(h) * sat[u];
            o[k++] = ls[0][u][0] - ls[3][u][0];
            o[k++] = ls[0][u][1] - ls[3][u][1];
            o[k++] = ls[0][u][2] - ls[3][u][2];
            o[k++] = sd[u];
            o[k++] = gr0[u];
            o[k++] = gr1[u];
            for (int i = 0; i < 4; ++i) o[k++] = gp[i][u];
            o[k++] = float(std::hypot(u - cx, v - cy) / rmax);
        }
    }
    return f;
}

cv::Mat cleanUp(const cv::Mat& mask, int openRadius, int closeRadius, bool fillHoles,
                double minAreaPercent) {
    cv::Mat m = mask.clone();
    const auto disk = [](int r) {
        return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r + 1, 2 * r + 1));
    };
    if (openRadius > 0) cv::morphologyEx(m, m, cv::MORPH_OPEN, disk(openRadius));
    if (closeRadius > 0) cv::morphologyEx(m, m, cv::MORPH_CLOSE, disk(closeRadius));
    if (fillHoles) {
        // Background reachable from the border stays background; the rest is enclosed.
        cv::Mat padded;
        cv::copyMakeBorder(m, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
        cv::Mat flood = padded.clone();
        cv::floodFill(flood, cv::Point(0, 0), 255);
        cv::Mat holes = ~flood;
        padded |= holes;
        m = padded(cv::Rect(1, 1, m.cols, m.rows)).clone();
    }
    if (minAreaPercent > 0) {
        cv::Mat labels, stats, centroids;
        const int count = cv::connectedComponentsWithStats(m, labels, stats, centroids, 8, CV_32S);
        const double minArea = minAreaPercent / 100.0 * double(m.total());
        std::vector<std::uint8_t> keep(std::size_t(count), 0);
        for (int i = 1; i < count; ++i) keep[std::size_t(i)] = stats.at<int>(i, cv::CC_STAT_AREA) >= minArea;
        for (int v = 0; v < m.rows; ++v) {
            const int* l = labels.ptr<int>(v);
            auto* o = m.ptr<std::uint8_t>(v);
            for (int u = 0; u < m.cols; ++u) o[u] = keep[std::size_t(l[u])] ? 255 : 0;
        }
    }
    return m;
}

}  // namespace pedis::segmentation::detail
