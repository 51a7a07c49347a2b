#include "wound/TwoViewReconstruction.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/point_types.h>
#include <limits>
#include <random>
#include <unordered_map>

#include "core/Error.h"
#include "wound/WoundCv.h"

namespace pedis::wound {

void TwoViewOptions::describe(core::OptionBinder<TwoViewOptions>& b) {
    using O = TwoViewOptions;
    b.text("session", &O::session, "Wound session folder (photos/photo_1.jpg, photo_2.jpg, masks/photo_1_outline.png)");
    b.text("photo_1", &O::photo1, "First photo (overrides the session's); its camera frame is the model's frame");
    b.text("photo_2", &O::photo2, "Second photo, 10-20 degrees from the first (§2.3)");
    b.flag("all_photos", &O::allPhotos,
           "Register the session's further photos (3, 4, ...) to the first pair and refine them together");
    b.text("outline", &O::outline, "Wound mask of photo 1 (255 inside) for the dense ROI; empty: the session's");
    b.integer("work_max_side_px", &O::workMaxSide_px, "px", 400, 20000,
              "Photos whose longer side exceeds this: undistortion, corners and KLT on a level reduced by the smallest "
              "integer factor that fits (pixel sizes below are of that level; the geometry uses the photo's pixels)");
    b.real("quality_level", &O::qualityLevel, "", 1e-5, 0.5,
           "§2.4 eq. 2.13: Shi-Tomasi threshold on min(lambda1, lambda2), fraction of the strongest corner");
    b.integer("max_corners", &O::maxCorners, "corners", 50, 1000000, "§2.4: most corners kept in the first photo");
    b.real("min_distance_px", &O::minDistance_px, "px", 1, 100, "§2.4: least distance between two corners");
    b.integer("block_size_px", &O::blockSize_px, "px", 3, 31, "§2.4 eq. 2.12: side of the window w(x) summing the gradients");
    b.integer("klt_window_px", &O::kltWindow_px, "px", 5, 101, "§2.5 eq. 2.14: side of the KLT window");
    b.integer("klt_levels", &O::kltLevels, "levels", 0, 8, "§2.5: pyramid levels of the KLT tracker");
    b.real("klt_min_eigen", &O::kltMinEigen, "", 1e-8, 1e-2,
           "§2.5 eq. 2.21: KLT drops a window whose normalised minimum eigenvalue of H is below this");
    b.real("fb_max_px", &O::fbMax_px, "px", 0.05, 10,
           "§2.5: a track is kept when tracking it back lands this close to where it started");
    b.choice("essential", &O::essential, {QStringLiteral("five_point"), QStringLiteral("eight_point")},
             "§2.6: five_point (default, calibrated solver, valid for near-planar skin) or eight_point "
             "(normalised 8-point F, rank 2, E = K^T F K, eq. 2.27-2.35)");
    b.flag("refine_pose", &O::refinePose,
           "§2.7: refine R2, t2 by Gauss-Newton on the Sampson distances of all sparse and dense matches");
    b.real("ransac_threshold_px", &O::ransacThreshold_px, "px", 0.1, 20, "§2.6: epipolar (Sampson) distance of an inlier");
    b.real("ransac_confidence", &O::ransacConfidence, "", 0.5, 0.999999, "§2.6: RANSAC confidence");
    b.integer("min_inliers", &O::minInliers, "points", 8, 100000, "§2.6: fewer epipolar inliers: the pair is refused");
    b.real("min_parallax_deg", &O::minParallaxDeg, "deg", 0, 30,
           "§2.3: median triangulation angle below this: no baseline (pure rotation), refused");
    b.real("dense_quality_level", &O::denseQualityLevel, "", 1e-6, 0.5,
           "§2.8: lower lambda threshold of the densification pass");
    b.real("dense_min_distance_px", &O::denseMinDistance_px, "px", 1, 50, "§2.8: least distance between dense corners");
    b.integer("dense_max_corners", &O::denseMaxCorners, "corners", 100, 2000000, "§2.8: most dense corners");
    b.choice("roi", &O::roi, {QStringLiteral("wound"), QStringLiteral("border")},
             "§2.8: wound = the outline plus a margin (needs the outline); border = the image minus its frame");
    b.real("roi_margin_percent", &O::roiMarginPercent, "%", 10, 400,
           "§2.8: margin of the wound ROI around the outline, % of the wound's equivalent diameter");
    b.integer("border_px", &O::border_px, "px", 0, 500, "§2.8: external pixel frame excluded from the search");
    b.real("max_reprojection_px", &O::maxReprojection_px, "px", 0.1, 20, "§2.9: triangulated points reprojecting farther are removed");
    b.real("duplicate_px", &O::duplicate_px, "px", 0.01, 10, "§2.10: points this close in photo 1 are duplicates");
    b.integer("outlier_neighbours", &O::outlierNeighbours, "points", 2, 200, "§2.10: neighbours of the statistical outlier filter");
    b.real("outlier_std_dev", &O::outlierStdDev, "", 0.5, 10, "§2.10: mean neighbour distance beyond mean + this x sigma: outlier");
    b.real("min_sharpness", &O::minSharpness, "", 0, 1000,
           "§2.3: variance of the Laplacian (grey levels^2) below this: the photo is blurred and refused (0: off)");
}

namespace {

using Vec2 = Eigen::Vector2d;

struct Tracks {
    std::vector<cv::Point2f> a, b;
    std::vector<float> fb;
    std::vector<int> index;  ///< of each track in the input points
};

/// Pyramidal KLT (§2.5 eq. 2.14-2.21) forward, then backward from the result; a track is kept
/// when the backward track returns within fb_max of its start (and stays inside the photo).
Tracks trackKlt(const std::vector<cv::Mat>& pyr1, const std::vector<cv::Mat>& pyr2, const cv::Size& size,
                const std::vector<cv::Point2f>& pts, const TwoViewOptions& o) {
    Tracks t;
    if (pts.empty()) return t;
    std::vector<cv::Point2f> fwd, back;
    std::vector<uchar> s1, s2;
    std::vector<float> e1, e2;
    const cv::TermCriteria crit(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 30, 0.01);
    const cv::Size win(o.kltWindow_px, o.kltWindow_px);
    cv::calcOpticalFlowPyrLK(pyr1, pyr2, pts, fwd, s1, e1, win, o.kltLevels, crit, 0, o.kltMinEigen);
    cv::calcOpticalFlowPyrLK(pyr2, pyr1, fwd, back, s2, e2, win, o.kltLevels, crit, 0, o.kltMinEigen);
    const cv::Rect2f inside(0, 0, float(size.width - 1), float(size.height - 1));
    for (std::size_t i = 0; i < pts.size(); ++i) {
        if (!s1[i] || !s2[i] || !inside.contains(fwd[i])) continue;
        const float fb = float(cv::norm(back[i] - pts[i]));
        if (fb > o.fbMax_px) continue;
        t.a.push_back(pts[i]);
        t.b.push_back(fwd[i]);
        t.fb.push_back(fb);
        t.index.push_back(int(i));
    }
    return t;
}

/// Whether the matches follow one rotation of the camera (no baseline): a homography H holds
/// for `share` of them and K^-1 H K is a rotation up to scale (equal singular values; a plane
/// seen with a baseline gives R + t n^T / d, whose singular values differ by about baseline /
/// distance). Fills `sv` and `inliers`.
bool pureRotation(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b, const Eigen::Matrix3d& K,
                  const TwoViewOptions& o, double share, Eigen::Vector3d& sv, int& inliers) {
    cv::Mat mask;
    const cv::Mat H = cv::findHomography(a, b, cv::RANSAC, o.ransacThreshold_px, mask, 2000, 0.999);
    inliers = H.empty() ? 0 : cv::countNonZero(mask);
    if (H.empty() || inliers < share * double(a.size())) return false;
    Eigen::Matrix3d He;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) He(i, j) = H.at<double>(i, j);
    sv = Eigen::JacobiSVD<Eigen::Matrix3d>(K.inverse() * He * K).singularValues();
    return sv(2) / sv(0) > 1 - 0.01 * o.minParallaxDeg;
}

/// When KLT loses the second photo (a large turn of the camera): ORB matches, only to tell a
/// pure rotation apart from photos that do not overlap, for the message.
bool rotatedOnTheSpot(const cv::Mat& g1, const cv::Mat& g2, const Eigen::Matrix3d& K, const TwoViewOptions& o,
                      Eigen::Vector3d& sv, int& inliers, int& matches) {
    auto orb = cv::ORB::create(3000);
    std::vector<cv::KeyPoint> k1, k2;
    cv::Mat d1, d2;
    orb->detectAndCompute(g1, cv::noArray(), k1, d1);
    orb->detectAndCompute(g2, cv::noArray(), k2, d2);
    matches = 0;
    if (d1.empty() || d2.empty()) return false;
    std::vector<cv::DMatch> m;
    cv::BFMatcher(cv::NORM_HAMMING, true).match(d1, d2, m);
    std::vector<cv::Point2f> a, b;
    for (const auto& x : m) {
        a.push_back(k1[std::size_t(x.queryIdx)].pt);
        b.push_back(k2[std::size_t(x.trainIdx)].pt);
    }
    matches = int(a.size());
    if (matches < o.minInliers) return false;
    TwoViewOptions loose = o;  // ORB's corners are coarser than KLT's (Suzanne pair: 113 of 308 within 3 px)
    loose.ransacThreshold_px = std::max(3.0, o.ransacThreshold_px);
    return pureRotation(a, b, K, loose, 0.3, sv, inliers) && inliers >= o.minInliers;
}

/// Tracks of a level reduced by `f` back to photo pixels ((x + 0.5) f - 0.5).
Tracks toPhotoPixels(Tracks t, int f) {
    if (f == 1) return t;
    const auto up = [f](cv::Point2f& p) { p = (p + cv::Point2f(0.5f, 0.5f)) * float(f) - cv::Point2f(0.5f, 0.5f); };
    for (auto& p : t.a) up(p);
    for (auto& p : t.b) up(p);
    for (auto& e : t.fb) e *= float(f);
    return t;
}

/// Squared Sampson distance (px^2) of x2^T F x1 = 0.
double sampson2(const Eigen::Matrix3d& F, const Vec2& p1, const Vec2& p2) {
    const Eigen::Vector3d x1(p1.x(), p1.y(), 1), x2(p2.x(), p2.y(), 1);
    const Eigen::Vector3d Fx1 = F * x1, Ftx2 = F.transpose() * x2;
    const double e = x2.dot(Fx1);
    return e * e / std::max(1e-30, Fx1.head<2>().squaredNorm() + Ftx2.head<2>().squaredNorm());
}

/// Normalised 8-point algorithm (eq. 2.25-2.29, Hartley's normalisation) on the points `idx`,
/// with the rank-2 constraint enforced by zeroing the smallest singular value (eq. 2.30-2.33).
Eigen::Matrix3d eightPoint(const std::vector<Vec2>& p1, const std::vector<Vec2>& p2, const std::vector<int>& idx) {
    const auto normaliser = [&](const std::vector<Vec2>& p) {
        Vec2 c = Vec2::Zero();
        for (int i : idx) c += p[i];
        c /= double(idx.size());
        double d = 0;
        for (int i : idx) d += (p[i] - c).norm();
        const double s = std::sqrt(2.0) / std::max(1e-12, d / double(idx.size()));
        Eigen::Matrix3d T;
        T << s, 0, -s * c.x(), 0, s, -s * c.y(), 0, 0, 1;
        return T;
    };
    const Eigen::Matrix3d T1 = normaliser(p1), T2 = normaliser(p2);
    Eigen::MatrixXd A(idx.size(), 9);
    for (std::size_t r = 0; r < idx.size(); ++r) {
        const Eigen::Vector3d a = T1 * Eigen::Vector3d(p1[idx[r]].x(), p1[idx[r]].y(), 1);
        const Eigen::Vector3d b = T2 * Eigen::Vector3d(p2[idx[r]].x(), p2[idx[r]].y(), 1);
        // Row of eq. 2.27 for F stored row-major: x'^T F x = sum_ij x'_i F_ij x_j.
        A.row(Eigen::Index(r)) << b.x() * a.x(), b.x() * a.y(), b.x(), b.y() * a.x(), b.y() * a.y(), b.y(), a.x(), a.y(), 1;
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
    const Eigen::VectorXd f = svd.matrixV().col(8);  // eq. 2.29: min ||A f||, ||f|| = 1
    Eigen::Matrix3d F;
    F << f(0), f(1), f(2), f(3), f(4), f(5), f(6), f(7), f(8);
    Eigen::JacobiSVD<Eigen::Matrix3d> s(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Vector3d sigma = s.singularValues();
    sigma(2) = 0;  // eq. 2.33
    F = s.matrixU() * sigma.asDiagonal() * s.matrixV().transpose();
    F = T2.transpose() * F * T1;
    return F / F.norm();
}

/// RANSAC over the 8-point solver (§2.6), fixed seed; refit on all inliers.
Eigen::Matrix3d eightPointRansac(const std::vector<Vec2>& p1, const std::vector<Vec2>& p2, double thr_px,
                                 double confidence, std::vector<uchar>& inlier) {
    const int n = int(p1.size());
    std::mt19937 rng(20240607u);
    std::uniform_int_distribution<int> pick(0, n - 1);
    const double thr2 = thr_px * thr_px;
    int best = -1;
    Eigen::Matrix3d bestF = Eigen::Matrix3d::Zero();
    long iterations = 2000;
    for (long it = 0; it < iterations && it < 20000; ++it) {
        std::vector<int> s;
        while (s.size() < 8) {
            const int k = pick(rng);
            if (std::find(s.begin(), s.end(), k) == s.end()) s.push_back(k);
        }
        const Eigen::Matrix3d F = eightPoint(p1, p2, s);
        int count = 0;
        for (int i = 0; i < n; ++i) count += sampson2(F, p1[i], p2[i]) < thr2;
        if (count > best) {
            best = count;
            bestF = F;
            const double w = double(count) / n;
            const double denom = std::log(std::max(1e-12, 1 - std::pow(w, 8)));
            iterations = denom < 0 ? long(std::ceil(std::log(1 - confidence) / denom)) : 1;
            iterations = std::clamp(iterations, 50L, 20000L);
        }
    }
    const auto mark = [&](const Eigen::Matrix3d& F) {
        std::vector<int> idx;
        inlier.assign(n, 0);
        for (int i = 0; i < n; ++i)
            if (sampson2(F, p1[i], p2[i]) < thr2) {
                inlier[i] = 1;
                idx.push_back(i);
            }
        return idx;
    };
    std::vector<int> idx = mark(bestF);
    if (idx.size() >= 8) {
        bestF = eightPoint(p1, p2, idx);
        mark(bestF);
    }
    return bestF;
}

Eigen::Matrix3d skew(const Eigen::Vector3d& t) {
    Eigen::Matrix3d S;
    S << 0, -t.z(), t.y(), t.z(), 0, -t.x(), -t.y(), t.x(), 0;  // eq. 2.37
    return S;
}

/// Gauss-Newton refinement of (R, t), |t| = 1, minimising the Sampson distances (px) of the
/// inliers under E = [t]x R (eq. 2.36), F = K^-T E K^-1. Starts from the cheirality-checked pose.
void refinePose(const Eigen::Matrix3d& K, const std::vector<Vec2>& p1, const std::vector<Vec2>& p2,
                Eigen::Matrix3d& R, Eigen::Vector3d& t) {
    const Eigen::Matrix3d Ki = K.inverse();
    const int n = int(p1.size());
    if (n < 8) return;
    const auto residuals = [&](const Eigen::Matrix3d& Rr, const Eigen::Vector3d& tt) {
        const Eigen::Matrix3d F = Ki.transpose() * skew(tt) * Rr * Ki;
        Eigen::VectorXd r(n);
        for (int i = 0; i < n; ++i) {
            const Eigen::Vector3d x1(p1[i].x(), p1[i].y(), 1), x2(p2[i].x(), p2[i].y(), 1);
            const Eigen::Vector3d Fx1 = F * x1, Ftx2 = F.transpose() * x2;
            r(i) = x2.dot(Fx1) / std::sqrt(std::max(1e-30, Fx1.head<2>().squaredNorm() + Ftx2.head<2>().squaredNorm()));
        }
        // Robust (Huber at 1 px) so that a few bad tracks do not pull the pose.
        for (int i = 0; i < n; ++i)
            if (std::abs(r(i)) > 1) r(i) = std::copysign(std::sqrt(2 * std::abs(r(i)) - 1), r(i));
        return r;
    };
    const auto apply = [&](const Eigen::Matrix<double, 5, 1>& d, Eigen::Matrix3d& Rr, Eigen::Vector3d& tt) {
        const Eigen::Vector3d w = d.head<3>();
        const double a = w.norm();
        const Eigen::Matrix3d dR = a < 1e-15 ? Eigen::Matrix3d::Identity()
                                             : Eigen::AngleAxisd(a, w / a).toRotationMatrix();
        Rr = dR * R;
        Eigen::Vector3d b1 = t.unitOrthogonal(), b2 = t.cross(b1).normalized();
        tt = (t + d(3) * b1 + d(4) * b2).normalized();
    };
    double lambda = 1e-3;
    Eigen::VectorXd r0 = residuals(R, t);
    for (int iter = 0; iter < 15; ++iter) {
        Eigen::MatrixXd J(n, 5);
        for (int k = 0; k < 5; ++k) {
            Eigen::Matrix<double, 5, 1> d = Eigen::Matrix<double, 5, 1>::Zero();
            const double h = 1e-6;
            d(k) = h;
            Eigen::Matrix3d Rp; Eigen::Vector3d tp;
            apply(d, Rp, tp);
            J.col(k) = (residuals(Rp, tp) - r0) / h;
        }
        const Eigen::Matrix<double, 5, 5> H = J.transpose() * J;
        const Eigen::Matrix<double, 5, 1> g = J.transpose() * r0;
        bool improved = false;
        for (int tries = 0; tries < 8 && !improved; ++tries) {
            Eigen::Matrix<double, 5, 5> A = H;
            A.diagonal() *= 1 + lambda;
            const Eigen::Matrix<double, 5, 1> d = -A.ldlt().solve(g);
            Eigen::Matrix3d Rn; Eigen::Vector3d tn;
            apply(d, Rn, tn);
            const Eigen::VectorXd rn = residuals(Rn, tn);
            if (rn.squaredNorm() < r0.squaredNorm()) {
                const double gain = r0.squaredNorm() - rn.squaredNorm();
                R = Rn; t = tn; r0 = rn;
                lambda = std::max(1e-9, lambda * 0.3);
                improved = true;
                if (gain < 1e-10 * std::max(1.0, r0.squaredNorm())) return;
            } else {
                lambda *= 10;
            }
        }
        if (!improved) return;
    }
}

double laplacianVariance(const cv::Mat& gray) {
    cv::Mat lap;
    cv::Laplacian(gray, lap, CV_16S);  // exact: |4 x 255| fits in 16 bits
    cv::Scalar mean, sd;
    cv::meanStdDev(lap, mean, sd);
    return sd[0] * sd[0];
}

Eigen::Isometry3d isometry(const cv::Mat& rvec, const cv::Mat& tvec) {
    cv::Mat Rm;
    cv::Rodrigues(rvec, Rm);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    for (int a = 0; a < 3; ++a) {
        T.translation()(a) = tvec.at<double>(a);
        for (int b = 0; b < 3; ++b) T.linear()(a, b) = Rm.at<double>(a, b);
    }
    return T;
}

void toRvecTvec(const Eigen::Isometry3d& T, cv::Mat& rvec, cv::Mat& tvec) {
    cv::Mat Rm(3, 3, CV_64F);
    tvec.create(3, 1, CV_64F);
    for (int a = 0; a < 3; ++a) {
        tvec.at<double>(a) = T.translation()(a);
        for (int b = 0; b < 3; ++b) Rm.at<double>(a, b) = T.linear()(a, b);
    }
    cv::Rodrigues(Rm, rvec);
}

/// Every point triangulated again from every photo that sees it (eq. 2.51 stacked); a point
/// whose new position lies behind a camera keeps the old one.
void retriangulate(TwoViewReconstruction& r) {
    const Eigen::Matrix3d K = r.intrinsics.K();
    std::vector<Eigen::Matrix<double, 3, 4>> P(std::size_t(r.viewCount()));
    for (int k = 0; k < r.viewCount(); ++k) P[std::size_t(k)] = K * r.pose(k).matrix().topRows<3>();
    for (std::size_t i = 0; i < r.points_camera1.size(); ++i) {
        std::vector<Eigen::Matrix<double, 3, 4>> Pi;
        std::vector<Vec2> xi;
        for (int k = 0; k < r.viewCount(); ++k)
            if (const Vec2 x = r.pixel(k, i); x.allFinite()) {
                Pi.push_back(P[std::size_t(k)]);
                xi.push_back(x);
            }
        if (Pi.size() < 3) continue;  // seen by photos 1-2 only: the two-view point stands
        Eigen::Vector3d X;
        if (!triangulateViews(Pi, xi, X)) continue;
        bool front = true;
        for (int k = 0; k < r.viewCount(); ++k) front = front && (r.pose(k) * X).z() > 0;
        if (front) r.points_camera1[i] = X;
    }
}

/// Photos 3, 4, ...: the photo-1 pixels of the reconstructed points are tracked into each one
/// (KLT, forward-backward check); its pose follows from these 2D-3D matches by PnP in RANSAC
/// (cv::solvePnPRansac) and Levenberg-Marquardt (cv::solvePnPRefineLM). Then, a few rounds of a
/// joint refinement (not a full bundle adjustment): every photo's pose but the first (the model
/// frame) refined by LM on the points it sees, every point seen by three or more photos
/// triangulated again from all of them; the gauge |t2| = 1 is kept.
void registerExtraViews(TwoViewReconstruction& r, const std::vector<cv::Mat>& pyr1, int f, const cv::Mat& mapX,
                        const cv::Mat& mapY, const QStringList& photos, const TwoViewOptions& o,
                        const core::Progress& progress) {
    // mapX, mapY: the undistortion maps of the working level (reduced by f).
    const geometry::Intrinsics& cam = r.intrinsics;
    const cv::Size size(cam.width, cam.height);
    const cv::Mat K = cameraMatrix(cam);
    const Eigen::Matrix3d Ke = cam.K();
    const std::size_t n = r.points_camera1.size();
    const Vec2 nan = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
    std::vector<cv::Point2f> from(n);
    for (std::size_t i = 0; i < n; ++i)  // photo pixels -> the working level's
        from[i] = cv::Point2f(float((r.pixels1[i].x() + 0.5) / f - 0.5), float((r.pixels1[i].y() + 0.5) / f - 0.5));
    const cv::Size win(o.kltWindow_px, o.kltWindow_px);
    for (int v = 0; v < int(photos.size()); ++v) {
        const int number = v + 3;
        const cv::Mat colour = readPhoto(photos[v]);
        if (colour.cols != cam.width || colour.rows != cam.height)
            throw Error(QStringLiteral("reconstruction: photo %1 '%2' is %3x%4 px but the camera was calibrated at "
                                       "%5x%6 px; every photo must come from the calibrated camera at the same "
                                       "resolution (leave this photo out, or calibrate its camera)")
                            .arg(number).arg(photos[v]).arg(colour.cols).arg(colour.rows).arg(cam.width).arg(cam.height));
        cv::Mat gray, g;
        cv::cvtColor(colour, gray, cv::COLOR_BGR2GRAY);
        if (o.minSharpness > 0) {
            const double s = laplacianVariance(gray);
            if (s < o.minSharpness)
                throw Error(QStringLiteral("reconstruction: photo %1 '%2' looks blurred (variance of the Laplacian %3 < "
                                           "%4); take it again in focus, or leave it out")
                                .arg(number).arg(photos[v]).arg(s, 0, 'f', 2).arg(o.minSharpness));
        }
        cv::remap(reduceImage(gray, f), g, mapX, mapY, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
        std::vector<cv::Mat> pyr;
        cv::buildOpticalFlowPyramid(g, pyr, win, o.kltLevels);
        const Tracks t = toPhotoPixels(trackKlt(pyr1, pyr, g.size(), from, o), f);
        ExtraView e;
        e.photo = QFileInfo(photos[v]).absoluteFilePath();
        e.tracked = int(t.a.size());
        if (e.tracked < o.minInliers)
            throw Error(QStringLiteral("reconstruction: photo %1: only %2 of %3 points of photo 1 could be tracked into "
                                       "it (%4 needed); too few tracked points: take it 10-20 degrees from photo 1, "
                                       "in focus and well lit, or leave it out")
                            .arg(number).arg(e.tracked).arg(n).arg(o.minInliers));
        std::vector<cv::Point3d> obj;
        std::vector<cv::Point2d> img;
        for (std::size_t j = 0; j < t.a.size(); ++j) {
            const Eigen::Vector3d& X = r.points_camera1[std::size_t(t.index[j])];
            obj.emplace_back(X.x(), X.y(), X.z());
            img.emplace_back(t.b[j].x, t.b[j].y);
        }
        cv::Mat rvec, tvec;
        std::vector<int> inl;
        cv::setRNGSeed(4242 + number);
        const bool ok = cv::solvePnPRansac(obj, img, K, cv::noArray(), rvec, tvec, false, 500,
                                           float(2 * o.maxReprojection_px), o.ransacConfidence, inl);
        e.inliers = int(inl.size());
        if (!ok || e.inliers < o.minInliers)
            throw Error(QStringLiteral("reconstruction: photo %1: too few inliers (%2 of %3 tracked points agree "
                                       "with one camera pose, %4 needed); take it again of the same wound, or leave "
                                       "it out")
                            .arg(number).arg(e.inliers).arg(e.tracked).arg(o.minInliers));
        std::vector<cv::Point3d> objIn;
        std::vector<cv::Point2d> imgIn;
        for (int k : inl) {
            objIn.push_back(obj[std::size_t(k)]);
            imgIn.push_back(img[std::size_t(k)]);
        }
        // The RANSAC's final fit can fall into a mirrored pose on near-planar skin: the pose is fitted
        // again on its inliers by SQPnP (globally optimal), then refined, then checked.
        cv::solvePnP(objIn, imgIn, K, cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_SQPNP);
        cv::solvePnPRefineLM(objIn, imgIn, K, cv::noArray(), rvec, tvec);
        e.T_camera_camera1 = isometry(rvec, tvec);
        {
            double sq = 0;
            int front = 0;
            for (std::size_t j = 0; j < objIn.size(); ++j) {
                const Eigen::Vector3d X = e.T_camera_camera1 * Eigen::Vector3d(objIn[j].x, objIn[j].y, objIn[j].z);
                front += X.z() > 0;
                sq += ((Ke * X).hnormalized() - Vec2(imgIn[j].x, imgIn[j].y)).squaredNorm();
            }
            const double rms = std::sqrt(sq / std::max<std::size_t>(1, objIn.size()));
            if (front < 0.99 * double(objIn.size()) || rms > 2 * o.maxReprojection_px)
                throw Error(QStringLiteral("reconstruction: photo %1: no consistent camera pose (%2 of %3 points in front, "
                                           "reprojection RMS %4 px); take it again of the same wound, 10-20 degrees from "
                                           "photo 1, or leave it out")
                                .arg(number).arg(front).arg(objIn.size()).arg(rms, 0, 'f', 2));
        }
        std::vector<Vec2> px(n, nan);
        for (int k : inl) px[std::size_t(t.index[std::size_t(k)])] = Vec2(img[std::size_t(k)].x, img[std::size_t(k)].y);
        r.extraViews.push_back(e);
        r.pixelsExtra.push_back(std::move(px));
        progress.throwIfCancelled();
    }
    // Joint refinement.
    for (int round = 0; round < 3; ++round) {
        for (int k = 1; k < r.viewCount(); ++k) {
            std::vector<cv::Point3d> obj;
            std::vector<cv::Point2d> img;
            for (std::size_t i = 0; i < n; ++i)
                if (const Vec2 x = r.pixel(k, i); x.allFinite()) {
                    obj.emplace_back(r.points_camera1[i].x(), r.points_camera1[i].y(), r.points_camera1[i].z());
                    img.emplace_back(x.x(), x.y());
                }
            if (obj.size() < 6) continue;
            cv::Mat rvec, tvec;
            toRvecTvec(r.pose(k), rvec, tvec);
            cv::solvePnPRefineLM(obj, img, K, cv::noArray(), rvec, tvec);
            if (k == 1)
                r.T_camera2_camera1 = isometry(rvec, tvec);
            else
                r.extraViews[std::size_t(k - 2)].T_camera_camera1 = isometry(rvec, tvec);
        }
        const double s = 1 / std::max(1e-12, r.T_camera2_camera1.translation().norm());  // gauge |t2| = 1
        r.T_camera2_camera1.translation() *= s;
        for (auto& e : r.extraViews) e.T_camera_camera1.translation() *= s;
        for (auto& p : r.points_camera1) p *= s;
        if (round == 2) {  // tracks of photos 3+ reprojecting too far are dropped before the last pass
            for (int k = 2; k < r.viewCount(); ++k) {
                const Eigen::Isometry3d T = r.pose(k);
                for (std::size_t i = 0; i < n; ++i) {
                    Vec2& x = r.pixelsExtra[std::size_t(k - 2)][i];
                    if (x.allFinite() && ((Ke * (T * r.points_camera1[i])).hnormalized() - x).norm() > o.maxReprojection_px)
                        x = nan;
                }
            }
        }
        retriangulate(r);
        progress.throwIfCancelled();
    }
    r.rotationDeg = Eigen::AngleAxisd(r.T_camera2_camera1.linear()).angle() * 180 / M_PI;
}

}  // namespace

TwoViewReconstruction reconstructTwoView(const geometry::Intrinsics& cam, const QString& photo1,
                                         const QString& photo2, const QString& outline,
                                         const TwoViewOptions& o, core::Progress& progressSink) {
    return reconstructViews(cam, {photo1, photo2}, outline, o, progressSink);
}

TwoViewReconstruction reconstructViews(const geometry::Intrinsics& cam, const QStringList& photos,
                                       const QString& outline, const TwoViewOptions& o,
                                       core::Progress& progressSink) {
    if (photos.size() < 2)
        throw Error(QStringLiteral("reconstruction: %1 photo(s) given; two or more photos of the wound are needed, "
                                   "10-20 degrees apart (§2.3)").arg(photos.size()));
    const QString& photo1 = photos[0];
    const QString& photo2 = photos[1];
    const auto progress = [&](double f, const QString& m) { progressSink.report(f, m); };
    const auto cancel = [&] { progressSink.throwIfCancelled(); };
    cv::setRNGSeed(4242);  // findEssentialMat's RANSAC draws from cv::theRNG(): reproducible runs
    const cv::Mat colour1 = readPhoto(photo1), colour2 = readPhoto(photo2);
    for (const auto& [img, path] : {std::pair{colour1, photo1}, std::pair{colour2, photo2}})
        if (img.cols != cam.width || img.rows != cam.height)
            throw Error(QStringLiteral("two-view reconstruction: '%1' is %2x%3 px but the camera was calibrated "
                                       "at %4x%5 px; the photos must come from the calibrated camera at the same "
                                       "resolution (calibrate this camera, or set the phone's resolution)")
                            .arg(path).arg(img.cols).arg(img.rows).arg(cam.width).arg(cam.height));
    const cv::Mat K = cameraMatrix(cam), D = distortion(cam);
    const cv::Size size(cam.width, cam.height);
    cv::Mat gray1, gray2;
    cv::cvtColor(colour1, gray1, cv::COLOR_BGR2GRAY);
    cv::cvtColor(colour2, gray2, cv::COLOR_BGR2GRAY);
    if (o.minSharpness > 0)
        for (const auto& [g, path] : {std::pair{gray1, photo1}, std::pair{gray2, photo2}}) {
            const double v = laplacianVariance(g);
            if (v < o.minSharpness)
                throw Error(QStringLiteral("two-view reconstruction: '%1' looks blurred (variance of the Laplacian "
                                           "%2 < %3); take the photo again, in focus and with the limb still (§2.3)")
                                .arg(path).arg(v, 0, 'f', 2).arg(o.minSharpness));
        }
    // Large photos are worked on a level reduced by an integer factor f (area average, the
    // working camera K / f): undistortion, corners and tracks there; the tracks return to photo
    // pixels at once, so the geometry below uses the photo's own pixels.
    const int f = workingFactor(cam.width, cam.height, o.workMaxSide_px);
    const geometry::Intrinsics camW = reducedCamera(cam, f);
    const cv::Size workSize(camW.width, camW.height);
    // §2.3: undistortion with the same K; every pixel below is an undistorted one.
    cv::Mat mapX, mapY;
    {
        const cv::Mat Kw = cameraMatrix(camW);
        cv::initUndistortRectifyMap(Kw, D, cv::Mat(), Kw, workSize, CV_32FC1, mapX, mapY);
    }
    cv::Mat w1, w2;
    cv::remap(reduceImage(gray1, f), w1, mapX, mapY, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
    cv::remap(reduceImage(gray2, f), w2, mapX, mapY, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
    progress(0.1, QStringLiteral("photos undistorted"));

    // ROI (§2.8), on the working level: the photo minus its frame, and around the wound when an
    // outline is known.
    cv::Mat roiW(workSize, CV_8U, cv::Scalar(0));
    const int bpx = std::min(o.border_px, std::min(workSize.width, workSize.height) / 4);
    roiW(cv::Rect(bpx, bpx, workSize.width - 2 * bpx, workSize.height - 2 * bpx)).setTo(255);
    const cv::Mat borderW = roiW.clone();
    QString outlineUsed;
    if (o.roi == QLatin1String("wound")) {
        if (outline.isEmpty())
            throw Error(QStringLiteral("two-view reconstruction: roi 'wound' needs the wound outline of photo 1; "
                                       "give 'outline' or set roi=border"));
        const cv::Mat m = readMask(outline, size);
        checkNotTouchingBorder(m, outline);
        cv::Mat mu;
        cv::remap(reduceMask(m, f), mu, mapX, mapY, cv::INTER_NEAREST, cv::BORDER_CONSTANT);
        const double area = cv::countNonZero(mu);
        const int margin = std::max(3, int(std::lround(o.roiMarginPercent / 100.0 * std::sqrt(4 * area / M_PI))));
        cv::Mat grown;
        grown = growMask(mu, margin);
        cv::bitwise_and(roiW, grown, roiW);
        outlineUsed = QFileInfo(outline).absoluteFilePath();
    } else if (!outline.isEmpty()) {
        outlineUsed = QFileInfo(outline).absoluteFilePath();
    }
    cancel();

    std::vector<cv::Mat> pyr1, pyr2;
    const cv::Size win(o.kltWindow_px, o.kltWindow_px);
    cv::buildOpticalFlowPyramid(w1, pyr1, win, o.kltLevels);
    cv::buildOpticalFlowPyramid(w2, pyr2, win, o.kltLevels);

    // §2.4: Shi-Tomasi corners of the first photo (eq. 2.13), inside the frame.
    std::vector<cv::Point2f> corners;
    cv::goodFeaturesToTrack(w1, corners, o.maxCorners, o.qualityLevel, o.minDistance_px, borderW, o.blockSize_px);
    TwoViewReconstruction r;
    r.intrinsics = cam;
    r.photo1 = QFileInfo(photo1).absoluteFilePath();
    r.photo2 = QFileInfo(photo2).absoluteFilePath();
    r.outlineMask = outlineUsed;
    r.corners = int(corners.size());
    // §2.5: KLT with the forward-backward check.
    Tracks sparse = toPhotoPixels(trackKlt(pyr1, pyr2, workSize, corners, o), f);
    r.tracked = int(sparse.a.size());
    progress(0.3, QStringLiteral("%1 corners, %2 tracked").arg(r.corners).arg(r.tracked));
    if (r.tracked < o.minInliers) {
        Eigen::Vector3d sv;
        int inl = 0, matches = 0;
        if (rotatedOnTheSpot(w1, w2, cam.K() / double(f), o, sv, inl, matches))
            throw Error(QStringLiteral("two-view reconstruction: no baseline: only %1 of %2 corners could be tracked, and "
                                       "%3 of %4 ORB matches follow one rotation of the camera (singular values %5, %6, "
                                       "%7); move the camera sideways round the wound between the photos instead of "
                                       "turning it on the spot (§2.3)")
                            .arg(r.tracked).arg(r.corners).arg(inl).arg(matches).arg(sv(0), 0, 'f', 4)
                            .arg(sv(1), 0, 'f', 4).arg(sv(2), 0, 'f', 4));
    }
    if (r.tracked < o.minInliers)
        throw Error(QStringLiteral("two-view reconstruction: only %1 of %2 corners could be tracked into the second "
                                   "photo (%3 needed); too few tracked points: take the photos closer together "
                                   "(10-20 degrees, §2.3), in focus and well lit")
                        .arg(r.tracked).arg(r.corners).arg(o.minInliers));
    cancel();

    // No baseline (pure rotation, §2.3): the matches then obey a homography H = K R K^-1, i.e.
    // K^-1 H K is a rotation up to scale (equal singular values). A plane seen with a baseline
    // gives R + t n^T / d instead, whose singular values differ by about baseline / distance.
    {
        Eigen::Vector3d sv;
        int inl = 0;
        if (pureRotation(sparse.a, sparse.b, cam.K(), o, 0.9, sv, inl))
            throw Error(QStringLiteral("two-view reconstruction: no baseline: %1 of %2 matches follow one rotation of the "
                                       "camera (singular values %3, %4, %5); move the camera sideways round the wound "
                                       "between the photos instead of turning it on the spot (§2.3)")
                            .arg(inl).arg(r.tracked).arg(sv(0), 0, 'f', 4).arg(sv(1), 0, 'f', 4).arg(sv(2), 0, 'f', 4));
    }
    // §2.6: essential matrix. Default five-point: the camera is calibrated, the five-point solver
    // enforces E's two equal singular values (eq. 2.36) inside RANSAC, and it stays valid when the
    // points lie near a plane (the skin round a wound), where the 8-point F is degenerate (a plane
    // fits a family of F). eight_point is the document's method, kept selectable.
    std::vector<Vec2> q1(sparse.a.size()), q2(sparse.a.size());
    for (std::size_t i = 0; i < q1.size(); ++i) {
        q1[i] = Vec2(sparse.a[i].x, sparse.a[i].y);
        q2[i] = Vec2(sparse.b[i].x, sparse.b[i].y);
    }
    const Eigen::Matrix3d Ke = cam.K();
    cv::Mat E, inlierMask;
    r.essentialMethod = o.essential;
    if (o.essential == QLatin1String("eight_point")) {
        std::vector<uchar> in;
        const Eigen::Matrix3d F = eightPointRansac(q1, q2, o.ransacThreshold_px, o.ransacConfidence, in);
        Eigen::Matrix3d Ee = Ke.transpose() * F * Ke;  // eq. 2.35
        Eigen::JacobiSVD<Eigen::Matrix3d> s(Ee, Eigen::ComputeFullU | Eigen::ComputeFullV);
        Ee = s.matrixU() * Eigen::Vector3d(1, 1, 0).asDiagonal() * s.matrixV().transpose();  // §2.6: equal singular values
        E = cv::Mat(3, 3, CV_64F);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) E.at<double>(i, j) = Ee(i, j);
        inlierMask = cv::Mat(in, true).reshape(1, int(in.size()));
    } else {
        E = cv::findEssentialMat(sparse.a, sparse.b, K, cv::RANSAC, o.ransacConfidence, o.ransacThreshold_px, inlierMask);
        if (E.rows > 3) E = E.rowRange(0, 3).clone();  // several solutions: the best comes first
    }
    if (E.empty() || cv::countNonZero(inlierMask) < o.minInliers)
        throw Error(QStringLiteral("two-view reconstruction: too few inliers (%1 of %2 tracked points respect the "
                                   "epipolar geometry, %3 needed); the photos may be too far apart or show "
                                   "moving parts")
                        .arg(E.empty() ? 0 : cv::countNonZero(inlierMask)).arg(r.tracked).arg(o.minInliers));
    // §2.7: the four (R, t) of the SVD (eq. 2.38-2.43); the one with the points in front of both cameras.
    cv::Mat Rcv, tcv;
    const int front = cv::recoverPose(E, sparse.a, sparse.b, K, Rcv, tcv, inlierMask);
    r.inliers = front;
    if (front < o.minInliers)
        throw Error(QStringLiteral("two-view reconstruction: too few inliers in front of both cameras (%1, %2 "
                                   "needed); take the photos again, 10-20 degrees apart (§2.3)")
                        .arg(front).arg(o.minInliers));
    Eigen::Matrix3d R;
    Eigen::Vector3d t;
    for (int i = 0; i < 3; ++i) {
        t(i) = tcv.at<double>(i);
        for (int j = 0; j < 3; ++j) R(i, j) = Rcv.at<double>(i, j);
    }
    std::vector<Vec2> in1, in2;
    for (int i = 0; i < inlierMask.rows; ++i)
        if (inlierMask.at<uchar>(i)) {
            in1.push_back(q1[i]);
            in2.push_back(q2[i]);
        }
    // No baseline: with a pure rotation the rays of a match are parallel once rotated (§2.3).
    const Eigen::Matrix3d Ki = Ke.inverse();
    const auto parallaxDeg = [&](const Vec2& a, const Vec2& b, const Eigen::Matrix3d& Rr) {
        const Eigen::Vector3d d1 = (Ki * Eigen::Vector3d(a.x(), a.y(), 1)).normalized();
        const Eigen::Vector3d d2 = (Rr.transpose() * Ki * Eigen::Vector3d(b.x(), b.y(), 1)).normalized();
        return std::acos(std::clamp(d1.dot(d2), -1.0, 1.0)) * 180 / M_PI;
    };
    {
        std::vector<double> par;
        for (std::size_t i = 0; i < in1.size(); ++i) par.push_back(parallaxDeg(in1[i], in2[i], R));
        std::nth_element(par.begin(), par.begin() + long(par.size() / 2), par.end());
        const double median = par[par.size() / 2];
        if (median < o.minParallaxDeg)
            throw Error(QStringLiteral("two-view reconstruction: no baseline: the second photo is a rotation of the "
                                       "first (median parallax %1 deg < %2 deg); move the camera sideways round the "
                                       "wound between the photos instead of turning it on the spot (§2.3)")
                            .arg(median, 0, 'f', 2).arg(o.minParallaxDeg));
    }
    progress(0.45, QStringLiteral("%1 epipolar inliers").arg(r.inliers));
    cancel();

    // §2.8: densification: corners again with the lower threshold, in the ROI, tracked by KLT.
    std::vector<cv::Point2f> dense;
    cv::goodFeaturesToTrack(w1, dense, o.denseMaxCorners, o.denseQualityLevel, o.denseMinDistance_px, roiW,
                            o.blockSize_px);
    Tracks dt = toPhotoPixels(trackKlt(pyr1, pyr2, workSize, dense, o), f);
    r.denseCorners = int(dense.size());
    r.denseTracked = int(dt.a.size());
    progress(0.65, QStringLiteral("densification: %1 corners, %2 tracked").arg(dense.size()).arg(dt.a.size()));
    cancel();
    // Epipolar filter with the current pose, then the pose refined on every consistent match.
    const auto fundamental = [&](const Eigen::Matrix3d& Rr, const Eigen::Vector3d& tt) {
        return Eigen::Matrix3d(Ki.transpose() * skew(tt) * Rr * Ki);
    };
    std::vector<Vec2> d1, d2;
    std::vector<float> dfb;
    {
        const Eigen::Matrix3d F = fundamental(R, t);
        const double thr2 = o.ransacThreshold_px * o.ransacThreshold_px;
        for (std::size_t i = 0; i < dt.a.size(); ++i) {
            const Vec2 a(dt.a[i].x, dt.a[i].y), b(dt.b[i].x, dt.b[i].y);
            if (sampson2(F, a, b) < thr2) {
                d1.push_back(a);
                d2.push_back(b);
                dfb.push_back(dt.fb[i]);
            }
        }
        r.denseEpipolar = int(d1.size());
        std::vector<Vec2> all1 = in1, all2 = in2;
        all1.insert(all1.end(), d1.begin(), d1.end());
        all2.insert(all2.end(), d2.begin(), d2.end());
        if (o.refinePose) refinePose(Ke, all1, all2, R, t);
    }
    // Also the sparse inliers inside the ROI.
    for (std::size_t i = 0; i < in1.size(); ++i) {
        const int u = int(std::lround((in1[i].x() + 0.5) / f - 0.5)), v = int(std::lround((in1[i].y() + 0.5) / f - 0.5));
        if (u >= 0 && v >= 0 && u < workSize.width && v < workSize.height && roiW.at<uchar>(v, u)) {
            d1.push_back(in1[i]);
            d2.push_back(in2[i]);
            dfb.push_back(float(o.fbMax_px * f));
        }
    }
    // §2.10: duplicates (the same photo-1 position, from both passes): the best-tracked one stays.
    {
        std::vector<std::size_t> order(d1.size());
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return dfb[a] < dfb[b]; });
        std::unordered_map<long long, char> seen;
        std::vector<Vec2> u1, u2;
        for (std::size_t k : order) {
            const long long key = (long long)std::floor(d1[k].x() / o.duplicate_px) * 1000003LL +
                                  (long long)std::floor(d1[k].y() / o.duplicate_px);
            if (!seen.emplace(key, 1).second) continue;
            u1.push_back(d1[k]);
            u2.push_back(d2[k]);
        }
        d1.swap(u1);
        d2.swap(u2);
    }
    // §2.9: linear triangulation (eq. 2.51) with P1 = K [I | 0], P2 = K [R2 | t2].
    Eigen::Matrix<double, 3, 4> P1, P2;
    P1 << Ke, Eigen::Vector3d::Zero();
    P2.leftCols<3>() = Ke * R;
    P2.col(3) = Ke * t;
    cv::Mat P1c(3, 4, CV_64F), P2c(3, 4, CV_64F);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j) {
            P1c.at<double>(i, j) = P1(i, j);
            P2c.at<double>(i, j) = P2(i, j);
        }
    std::vector<cv::Point2d> a(d1.size()), b(d2.size());
    for (std::size_t i = 0; i < d1.size(); ++i) {
        a[i] = {d1[i].x(), d1[i].y()};
        b[i] = {d2[i].x(), d2[i].y()};
    }
    cv::Mat X;
    if (!a.empty()) cv::triangulatePoints(P1c, P2c, a, b, X);
    std::vector<Eigen::Vector3d> pts;
    std::vector<Vec2> k1, k2;
    double sq = 0;
    std::vector<double> par;
    for (int i = 0; i < X.cols; ++i) {
        const double w = X.at<double>(3, i);
        if (std::abs(w) < 1e-12) continue;
        const Eigen::Vector3d p(X.at<double>(0, i) / w, X.at<double>(1, i) / w, X.at<double>(2, i) / w);
        const Eigen::Vector3d p2 = R * p + t;
        if (p.z() <= 0 || p2.z() <= 0) continue;  // cheirality
        const Eigen::Vector3d x1 = P1 * p.homogeneous(), x2 = P2 * p.homogeneous();
        const double e1 = (x1.hnormalized() - d1[i]).squaredNorm(), e2 = (x2.hnormalized() - d2[i]).squaredNorm();
        if (std::max(e1, e2) > o.maxReprojection_px * o.maxReprojection_px) continue;
        pts.push_back(p);
        k1.push_back(d1[i]);
        k2.push_back(d2[i]);
        sq += e1 + e2;
        par.push_back(parallaxDeg(d1[i], d2[i], R));
    }
    r.triangulated = int(pts.size());
    // §2.10: statistical outlier removal (mean distance to the k nearest neighbours).
    std::vector<int> keep(pts.size());
    std::iota(keep.begin(), keep.end(), 0);
    if (int(pts.size()) > o.outlierNeighbours + 1) {
        pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
        for (const auto& p : pts) cloud->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
        pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
        sor.setInputCloud(cloud);
        sor.setMeanK(o.outlierNeighbours);
        sor.setStddevMulThresh(o.outlierStdDev);
        pcl::Indices kept;
        sor.filter(kept);
        keep.assign(kept.begin(), kept.end());
    }
    for (int i : keep) {
        r.points_camera1.push_back(pts[i]);
        r.pixels1.push_back(k1[i]);
        r.pixels2.push_back(k2[i]);
    }
    // Colours from the full-resolution photo 1 (distorted): each point projected into it.
    if (!r.points_camera1.empty()) {
        std::vector<cv::Point3d> xs;
        for (const auto& p : r.points_camera1) xs.emplace_back(p.x(), p.y(), p.z());
        std::vector<cv::Point2d> px;
        cv::projectPoints(xs, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, D, px);
        for (const auto& q : px) {
            const int u = std::clamp(int(std::lround(q.x)), 0, size.width - 1);
            const int v = std::clamp(int(std::lround(q.y)), 0, size.height - 1);
            const cv::Vec3b bgr = colour1.at<cv::Vec3b>(v, u);
            r.colours.push_back({bgr[2], bgr[1], bgr[0]});
        }
    }
    r.densePoints = int(r.points_camera1.size());
    if (r.densePoints < o.minInliers)
        throw Error(QStringLiteral("two-view reconstruction: only %1 points could be triangulated in the ROI (%2 "
                                   "needed); check the focus and the lighting of the wound (§2.3)")
                        .arg(r.densePoints).arg(o.minInliers));
    r.T_camera2_camera1.linear() = R;
    r.T_camera2_camera1.translation() = t;
    r.rotationDeg = Eigen::AngleAxisd(R).angle() * 180 / M_PI;
    std::nth_element(par.begin(), par.begin() + long(par.size() / 2), par.end());
    r.medianParallaxDeg = par[par.size() / 2];
    r.reprojectionRms_px = std::sqrt(sq / std::max<std::size_t>(1, 2 * pts.size()));
    if (photos.size() > 2) {
        progress(0.9, QStringLiteral("registering %1 further photo(s)").arg(photos.size() - 2));
        registerExtraViews(r, pyr1, f, mapX, mapY, photos.mid(2), o, progressSink);
    }
    r.computeViewResiduals();
    progress(1.0, r.summary());
    return r;
}

QString TwoViewStage::title() const {
    return QCoreApplication::translate("Stages", "Reconstruct from two photos");
}

QString TwoViewStage::validate() const {
    if (options_.session.isEmpty() && (options_.photo1.isEmpty() || options_.photo2.isEmpty()))
        return QStringLiteral("set 'session' (a wound session) or both 'photo_1' and 'photo_2'");
    return {};
}

std::shared_ptr<const TwoViewReconstruction> TwoViewStage::compute(core::StageContext& ctx) const {
    auto cal = ctx.input<CameraCalibration>("calibration");
    QString p1 = options_.photo1, p2 = options_.photo2, outline = options_.outline;
    QStringList extra;
    if (!options_.session.isEmpty()) {
        const WoundSessionFiles s = readWoundSession(options_.session);
        if (p1.isEmpty()) p1 = s.photos[0];
        if (p2.isEmpty()) p2 = s.photos[1];
        if (outline.isEmpty()) outline = s.outline1;
        if (options_.allPhotos) extra = s.photos.mid(2);
        if (const QString why = differentCamera(cal->intrinsics, s); !why.isEmpty())
            throw Error(QStringLiteral("two-view reconstruction: ") + why);
    }
    TwoViewOptions o = options_;
    if (outline.isEmpty() && o.roi == QLatin1String("wound")) o.roi = QStringLiteral("border");
    return std::make_shared<TwoViewReconstruction>(reconstructViews(
        cal->intrinsics, QStringList{p1, p2} + extra, outline, o, ctx));
}

}  // namespace pedis::wound
