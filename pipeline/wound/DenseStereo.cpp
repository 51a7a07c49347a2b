#include "wound/DenseStereo.h"

#include <Eigen/SVD>
#include <QCoreApplication>
#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <set>

#include "core/Error.h"
#include "core/Progress.h"
#include "wound/WoundCv.h"

namespace pedis::wound {

namespace {

/// Semi-global matching of photo 1 with photo `k` + 1 (k >= 1) rectified by their pose; the ROI's
/// points in the camera-1 frame.
std::vector<Eigen::Vector3d> densePair(const TwoViewReconstruction& r, int k,
                                       const DenseStereoOptions& o, core::Progress& progress) {
    progress.throwIfCancelled();
    const Eigen::Isometry3d T_k1 = r.pose(k);
    const QString photoK = k == 1 ? r.photo2 : r.extraViews.at(std::size_t(k - 2)).photo;
    // Large photos are rectified and matched on a level reduced by an integer factor (area
    // average, camera K / f): at 12 MP one pixel is ~0.07 mm of skin, where skin shows too little
    // texture within the SGBM window and the matches turn noisy; no full-resolution maps either.
    const geometry::Intrinsics& full = r.intrinsics;
    const int f = workingFactor(full.width, full.height, o.matchMaxSide_px);
    const geometry::Intrinsics cam = reducedCamera(full, f);
    const cv::Size size(cam.width, cam.height);
    const cv::Mat K = cameraMatrix(cam), D = distortion(cam);
    cv::Mat g1, g2;
    cv::cvtColor(readPhoto(r.photo1), g1, cv::COLOR_BGR2GRAY);
    cv::cvtColor(readPhoto(photoK), g2, cv::COLOR_BGR2GRAY);
    progress.throwIfCancelled();
    g1 = reduceImage(g1, f);
    g2 = reduceImage(g2, f);
    progress.throwIfCancelled();
    cv::Mat Rm(3, 3, CV_64F), T(3, 1, CV_64F);
    for (int i = 0; i < 3; ++i) {
        T.at<double>(i) = T_k1.translation()(i);
        for (int j = 0; j < 3; ++j) Rm.at<double>(i, j) = T_k1.linear()(i, j);
    }
    // Rectification (p_2 = R p_1 + T, OpenCV's convention): R1 turns camera 1 into rectified
    // camera 1.
    cv::Mat R1, R2, P1, P2, Q;
    cv::stereoRectify(K, D, K, D, size, Rm, T, R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, -1,
                      size);
    const bool vertical = std::abs(P2.at<double>(1, 3)) > std::abs(P2.at<double>(0, 3));
    cv::Mat m1x, m1y, m2x, m2y, r1, r2, mask, roiR;
    cv::initUndistortRectifyMap(K, D, R1, P1, size, CV_32FC1, m1x, m1y);
    cv::initUndistortRectifyMap(K, D, R2, P2, size, CV_32FC1, m2x, m2y);
    cv::remap(g1, r1, m1x, m1y, cv::INTER_LINEAR);
    cv::remap(g2, r2, m2x, m2y, cv::INTER_LINEAR);
    progress.throwIfCancelled();
    mask = reduceMask(readMask(r.outlineMask, cv::Size(full.width, full.height)), f);
    {
        const double area = cv::countNonZero(mask);
        const int margin =
            std::max(3, int(std::lround(o.roiMarginPercent / 100.0 * std::sqrt(4 * area / M_PI))));
        mask = growMask(mask, margin);
        cv::remap(mask, roiR, m1x, m1y, cv::INTER_NEAREST);
    }
    Eigen::Matrix<double, 3, 4> P1e, P2e;
    Eigen::Matrix3d R1e;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 4; ++j) {
            P1e(i, j) = P1.at<double>(i, j);
            P2e(i, j) = P2.at<double>(i, j);
        }
        for (int j = 0; j < 3; ++j) R1e(i, j) = R1.at<double>(i, j);
    }
    // Disparity range (along the rectified axis) from the KLT points.
    std::vector<double> disp;
    for (const auto& p : r.points_camera1) {
        const Eigen::Vector3d q = R1e * p;
        const Eigen::Vector2d a = (P1e * q.homogeneous()).hnormalized(),
                              b = (P2e * q.homogeneous()).hnormalized();
        disp.push_back(vertical ? a.y() - b.y() : a.x() - b.x());
    }
    if (disp.size() < 10)
        throw Error(QStringLiteral("dense stereo: too few points to bound the disparity search"));
    std::sort(disp.begin(), disp.end());
    const double lo = disp[disp.size() / 50], hi = disp[disp.size() - 1 - disp.size() / 50];
    const bool flip = lo < 0 && hi <= 0;
    if (lo < 0 && hi > 0)
        throw Error(QStringLiteral(
            "dense stereo: the disparities change sign over the wound; the pose is not usable for "
            "rectification (set dense.method=none)"));
    double dMin = flip ? -hi : lo, dMax = flip ? -lo : hi;
    const double span = dMax - dMin;
    dMin = std::max(0.0, dMin - o.disparityMargin * span - 8);
    dMax = dMax + o.disparityMargin * span + 8;
    // Work images: the matching axis horizontal (transpose) and disparities positive (flip).
    const auto orient = [&](const cv::Mat& in) {
        cv::Mat out = in;
        if (vertical) out = in.t();
        if (flip) cv::flip(out, out, 1);
        return out;
    };
    cv::Mat a = orient(r1), b = orient(r2), roi = orient(roiR);
    const cv::Rect box = cv::boundingRect(roi);
    if (box.area() == 0)
        throw Error(
            QStringLiteral("dense stereo: the wound ROI falls outside the rectified photo"));
    const int x0 = std::max(0, box.x - int(std::ceil(dMax)) - 1), x1 = box.x + box.width;
    const cv::Rect crop(x0, box.y, x1 - x0, box.height);
    const int minD = int(std::floor(dMin));
    const int numD = ((int(std::ceil(dMax)) - minD) / 16 + 1) * 16;
    const int bs = o.blockSize_px | 1;
    auto sgbm = cv::StereoSGBM::create(minD, numD, bs, int(std::lround(o.p1 * bs * bs)),
                                       int(std::lround(std::max(o.p1, o.p2) * bs * bs)), 1, 0,
                                       o.uniqueness, 100, 2, cv::StereoSGBM::MODE_SGBM);
    cv::Mat dispC;
    cv::Mat ac = a(crop), bc = b(crop);
    if (o.highpass_px > 0) {
        // SGBM's cost also compares raw intensities: without the local mean, the flash's shading
        // (different in each photo) outweighs faint skin texture and biases the skin's depth.
        const auto highpass = [&](const cv::Mat& in) {
            cv::Mat f, low, out;
            in.convertTo(f, CV_32F);
            cv::GaussianBlur(f, low, cv::Size(0, 0), o.highpass_px);
            cv::Mat(f - low).convertTo(out, CV_8U, 1, 128);
            return out;
        };
        ac = highpass(ac);
        bc = highpass(bc);
    }
    if (o.equalizeClip > 0) {  // local contrast (CLAHE, 8 x 8 tiles) for dark, low-contrast skin
        auto clahe = cv::createCLAHE(o.equalizeClip, cv::Size(8, 8));
        cv::Mat ae, be;
        clahe->apply(ac, ae);
        clahe->apply(bc, be);
        ac = ae;
        bc = be;
    }
    progress.throwIfCancelled();
    sgbm->compute(ac, bc, dispC);  // one uninterruptible call (core/Progress.h)
    progress.throwIfCancelled();
    // Back to rectified photo-1 coordinates, triangulated with P1, P2 (eq. 2.51), then camera 1.
    // Chunks of rows on the pool's free threads, each row into its own list, joined in row order
    // (deterministic).
    const int W = a.cols;
    const int rows = (crop.height + o.step_px - 1) / o.step_px;
    std::vector<std::vector<Eigen::Vector3d>> perRow(std::size_t(std::max(0, rows)));
    core::parallelFor(progress, rows, [&](int rowBegin, int rowEnd) {
        for (int row = rowBegin; row < rowEnd; ++row) {
            const int y = row * o.step_px;
            std::vector<Eigen::Vector3d>& lifted = perRow[std::size_t(row)];
            for (int x = 0; x < crop.width; x += o.step_px) {
                const int xa = x + crop.x, ya = y + crop.y;
                if (!roi.at<uchar>(ya, xa)) continue;
                const short dv = dispC.at<short>(y, x);
                if (dv < minD * 16) continue;  // invalid
                const double d = dv / 16.0;
                double u1 = flip ? W - 1 - xa : xa,
                       u2 = flip ? W - 1 - (xa - d) : xa - d;  // along the axis
                double v1 = ya;
                Eigen::Vector2d p1r, p2r;
                if (vertical) {
                    p1r = {v1, u1};
                    p2r = {v1, u2};
                } else {
                    p1r = {u1, v1};
                    p2r = {u2, v1};
                }
                Eigen::Vector3d rectified;
                if (!triangulateLinear(P1e, P2e, p1r, p2r, rectified)) continue;
                const Eigen::Vector3d p = R1e.transpose() * rectified;  // rectified -> camera 1
                if (p.z() <= 0 || (T_k1 * p).z() <= 0) continue;
                lifted.push_back(p);
            }
        }
    }, 8);
    std::vector<Eigen::Vector3d> lifted;
    for (const auto& row : perRow) lifted.insert(lifted.end(), row.begin(), row.end());
    if (lifted.size() < 50)
        throw Error(QStringLiteral("dense stereo: only %1 pixels of the wound ROI were matched "
                                   "between photos 1 and %2; "
                                   "check focus and light, or set dense.method=none")
                        .arg(lifted.size())
                        .arg(k + 1));
    return lifted;
}

/// Photos 3+: the points of every pair (1, k) on one grid of photo-1 pixels (step_px): in each
/// cell, the points within 0.3 % of the median depth averaged (fewer outliers, less noise).
/// holesOnly: a cell the pair (1, 2) (pairs[0]) covers keeps that pair's points alone.
std::vector<Eigen::Vector3d> fuseOnGrid(const std::vector<std::vector<Eigen::Vector3d>>& pairs,
                                        const Eigen::Matrix3d& K, int step, bool holesOnly) {
    std::map<std::pair<int, int>, std::vector<Eigen::Vector3d>> cells;
    std::set<std::pair<int, int>> first;  // holesOnly: the cells the pair (1, 2) covers
    for (std::size_t k = 0; k < pairs.size(); ++k)
        for (const auto& p : pairs[k]) {
            const Eigen::Vector2d x = (K * p).hnormalized();
            const std::pair<int, int> cell{int(std::floor(x.y() / step)),
                                           int(std::floor(x.x() / step))};
            if (holesOnly && k == 0) first.insert(cell);
            if (holesOnly && k > 0 && first.count(cell)) continue;
            cells[cell].push_back(p);
        }
    std::vector<Eigen::Vector3d> out;
    out.reserve(cells.size());
    for (auto& [key, pts] : cells) {
        std::vector<double> z;
        for (const auto& p : pts) z.push_back(p.z());
        std::nth_element(z.begin(), z.begin() + long(z.size() / 2), z.end());
        const double zm = z[z.size() / 2];
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        int n = 0;
        for (const auto& p : pts)
            if (std::abs(p.z() - zm) <= 0.003 * zm) {
                sum += p;
                ++n;
            }
        if (n) out.push_back(sum / n);
    }
    return out;
}

}  // namespace

TwoViewReconstruction denseStereo(const TwoViewReconstruction& r, const DenseStereoOptions& o,
                                  core::Progress& progress) {
    if (o.method == QLatin1String("none")) return r;
    if (r.outlineMask.isEmpty())
        throw Error(QStringLiteral(
            "dense stereo: no wound outline for the ROI; give the outline to the two-view stage or "
            "set dense.method=none"));
    const geometry::Intrinsics& cam = r.intrinsics;
    const cv::Size size(cam.width, cam.height);
    const cv::Mat K = cameraMatrix(cam), D = distortion(cam);
    const Eigen::Matrix3d Ke = cam.K();
    std::vector<Eigen::Vector3d> pts = densePair(r, 1, o, progress);
    if (r.viewCount() > 2 && o.allPairs) {
        std::vector<std::vector<Eigen::Vector3d>> pairs{std::move(pts)};
        for (int k = 2; k < r.viewCount(); ++k) {
            progress.report(double(k - 1) / (r.viewCount() - 1),
                            QStringLiteral("matching photos 1 and %1").arg(k + 1));
            pairs.push_back(densePair(r, k, o, progress));
        }
        const int f = workingFactor(cam.width, cam.height, o.matchMaxSide_px);
        pts = fuseOnGrid(pairs, Ke, o.step_px * f, o.fusion == QLatin1String("holes"));
    }
    progress.throwIfCancelled();
    TwoViewReconstruction out = r;
    if (!o.keepKlt) {
        out.points_camera1.clear();
        out.pixels1.clear();
        out.pixels2.clear();
        out.colours.clear();
    }
    out.pixelsExtra.assign(r.extraViews.size(),
                           {});  // dense points: projections of photos 1-2 only
    const std::size_t first = out.points_camera1.size();
    std::vector<cv::Point3d> lifted;
    for (const auto& p : pts) {
        out.points_camera1.push_back(p);
        out.pixels1.push_back((Ke * p).hnormalized());
        out.pixels2.push_back((Ke * (r.T_camera2_camera1 * p)).hnormalized());
        lifted.emplace_back(p.x(), p.y(), p.z());
    }
    const cv::Mat colour1 = readPhoto(r.photo1);
    std::vector<cv::Point2d> px;
    cv::projectPoints(lifted, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, D, px);
    out.colours.resize(first);
    for (const auto& q : px) {
        const int u = std::clamp(int(std::lround(q.x)), 0, size.width - 1),
                  v = std::clamp(int(std::lround(q.y)), 0, size.height - 1);
        const cv::Vec3b c = colour1.at<cv::Vec3b>(v, u);
        out.colours.push_back({c[2], c[1], c[0]});
    }
    out.densePoints = int(out.points_camera1.size());
    out.stereoPoints = int(lifted.size());
    out.surfacePhotos = {1, 2};  // wound.json "surface_photos"
    if (r.viewCount() > 2 && o.allPairs)
        for (int k = 2; k < r.viewCount(); ++k) out.surfacePhotos.push_back(k + 1);
    return out;
}

QString DenseStereoStage::title() const {
    return QCoreApplication::translate("Stages", "Dense matching along the epipolar lines");
}

std::shared_ptr<const TwoViewReconstruction> DenseStereoStage::compute(
    core::StageContext& ctx) const {
    auto in = ctx.input<TwoViewReconstruction>("reconstruction");
    auto out = std::make_shared<TwoViewReconstruction>(denseStereo(*in, options_, ctx));
    ctx.report(1.0, QStringLiteral("%1 points (%2 from semi-global matching)")
                        .arg(out->densePoints)
                        .arg(out->stereoPoints));
    return out;
}

}  // namespace pedis::wound
