#include "wound/WoundMeasurement.h"

#include <Eigen/Dense>
#include <QCoreApplication>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "core/Error.h"
#include "wound/WoundCv.h"
#include "wound/WoundMeasureCore.h"

namespace pedis::wound {

void WoundMeasureOptions::describe(core::OptionBinder<WoundMeasureOptions>& b) {
    using O = WoundMeasureOptions;
    b.text("session", &O::session, "Wound session folder: masks/photo_1_outline.png is the wound edge");
    b.text("outline", &O::outline, "Wound mask of photo 1 (255 inside the edge); overrides the session's");
    b.real("ring_gap_mm", &O::ringGap_mm, "mm", 0, 20, "Peri-wound skin ring: starts this far outside the wound edge");
    b.real("ring_width_mm", &O::ringWidth_mm, "mm", 1, 40, "Peri-wound skin ring: its width (the reference surface is fitted to it)");
    b.real("ring_tolerance_mm", &O::ringTolerance_mm, "mm", 0.02, 5,
           "Skin-ring points this close to a RANSAC quadric are the skin; farther ones are "
           "matching errors (the smallest tolerance; see ring_noise_factor)");
    b.real("ring_noise_factor", &O::ringNoiseFactor, "", 0, 10,
           "The RANSAC tolerance grows to this many times the ring's measured noise (robust spread "
           "about its least-median quadric) when that is larger than ring_tolerance_mm; 0: fixed "
           "tolerance");
    b.real("ring_max_tolerance_mm", &O::ringMaxTolerance_mm, "mm", 0.02, 5,
           "Largest RANSAC tolerance the ring's noise may set");
    b.real("ring_max_noise_mm", &O::ringMaxNoise_mm, "mm", 0.02, 5,
           "Skin-ring matches noisier than this (robust spread about the least-median quadric) are "
           "refused");
    b.integer("reference_degree", &O::referenceDegree, "", 1, 4,
              "Degree of the polynomial reference surface (1 plane, 2 quadric, 4 follows a limb's curvature)");
    b.real("depth_smoothing_mm", &O::depthSmoothing_mm, "mm", 0, 5, "Gaussian sigma of the depth map before its maximum");
    b.real("contour_smoothing_px", &O::contourSmoothing_px, "px", 0, 10,
           "Gaussian sigma along the wound edge (pixel staircase), in pixels of the measuring level");
    b.integer("work_max_side_px", &O::workMaxSide_px, "px", 400, 20000,
              "Photos whose longer side exceeds this are measured on a level reduced by the smallest integer factor "
              "that fits (outline area-averaged; the model's accuracy, not the 12 MP pixel grid, limits the result)");
    b.real("min_coverage_percent", &O::minCoveragePercent, "%", 10, 100,
           "Share of the wound's pixels the 3D model must cover; less: the reconstruction is refused");
}

namespace {

/// Polynomial height field h = sum c_ij x^i y^j (i + j <= degree) in the reference frame, with
/// coordinates divided by `scale` for conditioning.
struct Reference {
    Eigen::Vector3d origin, e1, e2, n;  // camera-1 frame; n towards the camera
    int degree = 4;
    double scale = 1;
    Eigen::VectorXd c;
    double rms = 0;
    double ransacInliers = 1;  // share of the ring within the tolerance of the RANSAC quadric
    double tolerance = 0;      // the RANSAC tolerance used (units of the points)
    double noise = 0;          // ring's robust spread about its least-median quadric (0: none)

    static int terms(int d) { return (d + 1) * (d + 2) / 2; }
    Eigen::VectorXd basis(double x, double y) const {
        Eigen::VectorXd b(terms(degree));
        int k = 0;
        for (int s = 0; s <= degree; ++s)
            for (int i = s; i >= 0; --i) b(k++) = std::pow(x / scale, i) * std::pow(y / scale, s - i);
        return b;
    }
    double height(double x, double y) const {  // basis(x, y).dot(c) without allocating
        const double u = x / scale, v = y / scale;
        double pu[5] = {1, u, u * u, u * u * u, u * u * u * u}, pv[5] = {1, v, v * v, v * v * v, v * v * v * v};
        double h = 0;
        int k = 0;
        for (int s = 0; s <= degree; ++s)
            for (int i = s; i >= 0; --i) h += c(k++) * pu[i] * pv[s - i];
        return h;
    }
    Eigen::Vector2d gradient(double x, double y) const {
        const double h = 1e-4 * scale;
        return {(height(x + h, y) - height(x - h, y)) / (2 * h), (height(x, y + h) - height(x, y - h)) / (2 * h)};
    }
    Eigen::Vector3d local(const Eigen::Vector3d& p) const {
        const Eigen::Vector3d d = p - origin;
        return {d.dot(e1), d.dot(e2), d.dot(n)};
    }
    /// Signed distance of p below the surface (positive under the skin), to first order.
    double depthBelow(const Eigen::Vector3d& p) const {
        const Eigen::Vector3d l = local(p);
        const Eigen::Vector2d g = gradient(l.x(), l.y());
        return (height(l.x(), l.y()) - l.z()) / std::sqrt(1 + g.squaredNorm());
    }
    /// Depth t along the ray t (x, y, 1) where it meets the surface (secant iterations).
    double intersect(const Eigen::Vector3d& ray, double t0) const {
        const auto f = [&](double t) { const Eigen::Vector3d l = local(t * ray); return l.z() - height(l.x(), l.y()); };
        double a = t0, fa = f(a), b = t0 * 1.01, fb = f(b);
        for (int i = 0; i < 20 && std::abs(fb) > 1e-9 * t0; ++i) {
            if (fb == fa) break;
            const double c2 = b - fb * (b - a) / (fb - fa);
            a = b; fa = fb; b = c2; fb = f(b);
        }
        return b;
    }
};

/// `inlierTolerance` is the smallest RANSAC tolerance; with noiseFactor > 0 it grows to
/// noiseFactor x the ring's noise (robust spread about the least-median-of-squares quadric), at
/// most to maxTolerance.
Reference fitReference(const std::vector<Eigen::Vector3d>& pts, int degree, double inlierTolerance,
                       double noiseFactor, double maxTolerance) {
    Reference ref;
    ref.degree = degree;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : pts) mean += p;
    mean /= double(pts.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    ref.origin = mean;
    ref.n = es.eigenvectors().col(0);
    if (ref.n.dot(-mean) < 0) ref.n = -ref.n;  // towards camera 1 (at the origin)
    ref.e1 = es.eigenvectors().col(2);
    ref.e2 = ref.n.cross(ref.e1);
    ref.scale = std::sqrt(std::max(1e-12, es.eigenvalues()(2) / double(pts.size()))) * 2;
    std::vector<Eigen::Vector3d> loc;
    for (const auto& p : pts) loc.push_back(ref.local(p));
    // RANSAC of a quadric height field (6 points, fixed seed) against gross matching errors on
    // weakly textured skin; the least-squares fit of `degree` below starts from its inliers.
    std::vector<char> use(pts.size(), 1);
    {
        Reference q = ref;
        q.degree = 2;
        std::mt19937 rng(777u);
        std::uniform_int_distribution<int> pick(0, int(loc.size()) - 1);
        // The quadric's monomials of every point, in height()'s order (1; u, v; u2, uv, v2).
        std::vector<std::array<double, 6>> mono(loc.size());
        for (std::size_t i = 0; i < loc.size(); ++i) {
            const double u = loc[i].x() / q.scale, v = loc[i].y() / q.scale;
            mono[i] = {1, u, v, u * u, u * v, v * v};
        }
        const auto quadric = [&](const std::size_t i) {
            const auto& b = mono[i];
            return q.c(0) * b[0] + q.c(1) * b[1] + q.c(2) * b[2] + q.c(3) * b[3] + q.c(4) * b[4] + q.c(5) * b[5];
        };
        const auto hypothesis = [&](std::mt19937& g) {
            Eigen::Matrix<double, 6, 6> A;
            Eigen::Matrix<double, 6, 1> h;
            for (int k = 0; k < 6; ++k) {
                const Eigen::Vector3d& l = loc[pick(g)];
                A.row(k) = q.basis(l.x(), l.y()).transpose();
                h(k) = l.z();
            }
            const Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(A);
            if (!lu.isInvertible()) return false;
            q.c = lu.solve(h);
            return true;
        };
        if (noiseFactor > 0 && loc.size() > 12) {
            // Least median of squares: the ring's noise whatever its share of gross errors.
            std::mt19937 g(778u);
            std::vector<double> res(loc.size());
            double bestMedian = std::numeric_limits<double>::max();
            for (int it = 0; it < 300; ++it) {
                if (!hypothesis(g)) continue;
                for (std::size_t i = 0; i < loc.size(); ++i)
                    res[i] = std::abs(loc[i].z() - quadric(i));
                std::nth_element(res.begin(), res.begin() + long(res.size() / 2), res.end());
                bestMedian = std::min(bestMedian, res[res.size() / 2]);
            }
            if (bestMedian < std::numeric_limits<double>::max()) {
                ref.noise = 1.4826 * (1 + 5.0 / double(loc.size() - 6)) * bestMedian;
                inlierTolerance = std::clamp(noiseFactor * ref.noise, inlierTolerance,
                                             std::max(inlierTolerance, maxTolerance));
            }
        }
        ref.tolerance = inlierTolerance;
        std::size_t best = 0;
        for (int it = 0; it < 300; ++it) {
            if (!hypothesis(rng)) continue;
            std::size_t count = 0;
            for (std::size_t i = 0; i < loc.size(); ++i) count += std::abs(loc[i].z() - quadric(i)) < inlierTolerance;
            if (count > best) {
                best = count;
                for (std::size_t i = 0; i < loc.size(); ++i) use[i] = std::abs(loc[i].z() - quadric(i)) < 2 * inlierTolerance;
            }
        }
        ref.ransacInliers = double(best) / double(loc.size());
    }
    for (int iter = 0; iter < 4; ++iter) {
        int m = 0;
        for (char u : use) m += u;
        Eigen::MatrixXd A(m, Reference::terms(degree));
        Eigen::VectorXd h(m);
        for (std::size_t i = 0, r = 0; i < loc.size(); ++i)
            if (use[i]) {
                A.row(Eigen::Index(r)) = ref.basis(loc[i].x(), loc[i].y()).transpose();
                h(Eigen::Index(r++)) = loc[i].z();
            }
        ref.c = A.colPivHouseholderQr().solve(h);
        std::vector<double> res(loc.size());
        for (std::size_t i = 0; i < loc.size(); ++i) res[i] = std::abs(loc[i].z() - ref.height(loc[i].x(), loc[i].y()));
        std::vector<double> sorted;
        for (std::size_t i = 0; i < loc.size(); ++i) if (use[i]) sorted.push_back(res[i]);
        std::nth_element(sorted.begin(), sorted.begin() + long(sorted.size() / 2), sorted.end());
        const double sigma = 1.4826 * sorted[sorted.size() / 2];
        double sq = 0;
        int k = 0;
        for (std::size_t i = 0; i < loc.size(); ++i) {
            if (!use[i] && res[i] > 2 * inlierTolerance) continue;  // RANSAC outliers stay out
            use[i] = res[i] <= std::max(3 * sigma, 1e-9);
            if (use[i]) { sq += res[i] * res[i]; ++k; }
        }
        ref.rms = std::sqrt(sq / std::max(1, k));
    }
    return ref;
}

double bilinear(const cv::Mat& z, double u, double v) {
    const int x = int(std::floor(u)), y = int(std::floor(v));
    if (x < 0 || y < 0 || x + 1 >= z.cols || y + 1 >= z.rows) return std::numeric_limits<double>::quiet_NaN();
    const double fx = u - x, fy = v - y;
    const double a = z.at<float>(y, x), b = z.at<float>(y, x + 1), c = z.at<float>(y + 1, x), d = z.at<float>(y + 1, x + 1);
    if (std::isnan(a) || std::isnan(b) || std::isnan(c) || std::isnan(d)) {
        double best = std::numeric_limits<double>::quiet_NaN(), bw = -1;
        const double w[4] = {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy};
        const double vals[4] = {a, b, c, d};
        for (int k = 0; k < 4; ++k) if (!std::isnan(vals[k]) && w[k] > bw) { bw = w[k]; best = vals[k]; }
        return best;
    }
    return (1 - fy) * ((1 - fx) * a + fx * b) + fy * ((1 - fx) * c + fx * d);
}

}  // namespace

cv::Mat rasteriseDepth(const geometry::TriangleMesh& mesh, const geometry::Intrinsics& cam) {
    cv::Mat z(cam.height, cam.width, CV_32F, cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
    std::vector<Eigen::Vector3d> q(mesh.vertices_mm.size());  // (u, v, 1/z)
    for (std::size_t i = 0; i < q.size(); ++i) {
        const Eigen::Vector3d p = mesh.vertices_mm[i].cast<double>();
        q[i] = {cam.fx * p.x() / p.z() + cam.cx, cam.fy * p.y() / p.z() + cam.cy, 1 / p.z()};
    }
    for (const auto& t : mesh.triangles) {
        const Eigen::Vector3d &a = q[t[0]], &b = q[t[1]], &c = q[t[2]];
        const double den = (b.y() - c.y()) * (a.x() - c.x()) + (c.x() - b.x()) * (a.y() - c.y());
        if (std::abs(den) < 1e-12) continue;
        const int u0 = std::max(0, int(std::ceil(std::min({a.x(), b.x(), c.x()}))));
        const int u1 = std::min(cam.width - 1, int(std::floor(std::max({a.x(), b.x(), c.x()}))));
        const int v0 = std::max(0, int(std::ceil(std::min({a.y(), b.y(), c.y()}))));
        const int v1 = std::min(cam.height - 1, int(std::floor(std::max({a.y(), b.y(), c.y()}))));
        for (int v = v0; v <= v1; ++v)
            for (int u = u0; u <= u1; ++u) {
                const double l1 = ((b.y() - c.y()) * (u - c.x()) + (c.x() - b.x()) * (v - c.y())) / den;
                const double l2 = ((c.y() - a.y()) * (u - c.x()) + (a.x() - c.x()) * (v - c.y())) / den;
                const double l3 = 1 - l1 - l2;
                if (l1 < -1e-9 || l2 < -1e-9 || l3 < -1e-9) continue;
                const double invz = l1 * a.z() + l2 * b.z() + l3 * c.z();  // 1/z is linear in the image
                float& out = z.at<float>(v, u);
                const float zz = float(1 / invz);
                if (std::isnan(out) || zz < out) out = zz;  // the nearest surface
            }
    }
    return z;
}

WoundMeasurements measureWound(const TwoViewReconstruction& r, const geometry::TriangleMesh& mesh,
                               const WoundMeasureOptions& o) {
    const geometry::Intrinsics& cam = r.intrinsics;
    const cv::Size size(cam.width, cam.height);
    QString outlinePath = o.outline;
    if (outlinePath.isEmpty() && !o.session.isEmpty()) outlinePath = readWoundSession(o.session).outline1;
    if (outlinePath.isEmpty()) outlinePath = r.outlineMask;
    if (outlinePath.isEmpty())
        throw Error(QStringLiteral("wound measurement: no wound outline of photo 1; give 'outline' (a mask, 255 inside "
                                   "the wound edge) or segment the wound first"));
    const cv::Mat mask = readMask(outlinePath, size);
    checkNotTouchingBorder(mask, outlinePath);
    if (mesh.triangles.empty()) throw Error(QStringLiteral("wound measurement: the mesh has no triangles"));
    return measureWoundMask(r, mesh, rasteriseDepth(mesh, measuringCamera(cam, o)), mask, o, nullptr);
}

geometry::Intrinsics measuringCamera(const geometry::Intrinsics& cam, const WoundMeasureOptions& o) {
    return reducedCamera(cam, workingFactor(cam.width, cam.height, o.workMaxSide_px));
}

WoundMeasurements measureWoundMask(const TwoViewReconstruction& r, const geometry::TriangleMesh& mesh,
                                   const cv::Mat& zu, const cv::Mat& maskFull, const WoundMeasureOptions& o,
                                   WoundMeasureExtras* extras) {
    const geometry::Intrinsics& camFull = r.intrinsics;
    if (maskFull.size() != cv::Size(camFull.width, camFull.height) || cv::countNonZero(maskFull) == 0)
        throw Error(QStringLiteral("wound measurement: the wound outline is empty or not of the photo's size; draw "
                                   "the wound edge (brush or polygon) first"));
    if (mesh.triangles.empty()) throw Error(QStringLiteral("wound measurement: the mesh has no triangles"));
    // Large photos are measured on a reduced level (measuringCamera): every pixel below is of it.
    const int f = workingFactor(camFull.width, camFull.height, o.workMaxSide_px);
    const geometry::Intrinsics cam = reducedCamera(camFull, f);
    const cv::Size size(cam.width, cam.height);
    if (zu.size() != size)
        throw Error(QStringLiteral("wound measurement: the rasterised depth is %1x%2 px, the measuring level %3x%4 px")
                        .arg(zu.cols).arg(zu.rows).arg(size.width).arg(size.height));
    const cv::Mat mask = reduceMask(maskFull, f);
    if (cv::countNonZero(mask) == 0)
        throw Error(QStringLiteral("wound measurement: the wound outline is too small to measure; draw the wound edge "
                                   "(brush or polygon) first"));

    // Scale of a photo pixel on the skin: units per pixel at the model's median depth.
    std::vector<double> zs;
    for (const auto& p : mesh.vertices_mm) zs.push_back(p.z());
    std::nth_element(zs.begin(), zs.begin() + long(zs.size() / 2), zs.end());
    const double unitsPerPx = zs[zs.size() / 2] / cam.fx;
    // Ring sizes: in mm with a metric scale; without one, the same fractions of a 36 mm wound's
    // equivalent diameter (the relative shape does not depend on them much).
    const double area0 = cv::countNonZero(mask);
    const double mmPerUnit = r.metric() ? 1.0 : 36.0 / (std::sqrt(4 * area0 / M_PI) * unitsPerPx);
    const auto px = [&](double mm) { return mm / mmPerUnit / unitsPerPx; };
    const int gapPx = std::max(1, int(std::lround(px(o.ringGap_mm))));
    const int outerPx = gapPx + std::max(2, int(std::lround(px(o.ringWidth_mm))));
    const auto disk = [](int rad) { return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * rad + 1, 2 * rad + 1)); };
    // Dilations on the part of the photo within outerPx of the wound only (the same result, and
    // fast enough for the review's re-measurement of every edit).
    cv::Rect near = cv::boundingRect(mask);
    near = cv::Rect(near.x - outerPx - 1, near.y - outerPx - 1, near.width + 2 * outerPx + 2, near.height + 2 * outerPx + 2) &
           cv::Rect(0, 0, size.width, size.height);
    // The skin ring lies outside the wound's outer edge: holes of the outline (islands the
    // clinician cut out) are not skin to fit the reference to.
    cv::Mat solid = mask.clone();
    {
        std::vector<std::vector<cv::Point>> outerEdges;
        cv::findContours(mask.clone(), outerEdges, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
        cv::drawContours(solid, outerEdges, -1, cv::Scalar(255), cv::FILLED);
    }
    cv::Mat inner(size, CV_8U, cv::Scalar(0)), outer(size, CV_8U, cv::Scalar(0)), ring;
    {
        cv::Mat in, out;
        cv::dilate(solid(near), in, disk(gapPx));
        cv::dilate(solid(near), out, disk(outerPx));
        in.copyTo(inner(near));
        out.copyTo(outer(near));
    }
    cv::subtract(outer, inner, ring);
    // The marker lies beside the wound, often within the ring: a printed card is not skin, so
    // its square (seen in photo 1) and a gap round it are left out of the ring.
    if (r.markerCorners_camera1.size() == 4) {
        std::vector<cv::Point3d> corners;
        for (const auto& c : r.markerCorners_camera1) corners.emplace_back(c.x(), c.y(), c.z());
        std::vector<cv::Point2d> px;
        cv::projectPoints(corners, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cameraMatrix(cam), distortion(cam), px);
        std::vector<cv::Point> poly;
        for (const auto& q : px) poly.emplace_back(int(std::lround(q.x)), int(std::lround(q.y)));
        cv::Mat card(size, CV_8U, cv::Scalar(0));
        cv::fillConvexPoly(card, poly, cv::Scalar(255));
        ring.setTo(0, growMask(card, gapPx));
    }
    cv::Rect box = cv::boundingRect(outer);
    box = cv::Rect(box.x - 2, box.y - 2, box.width + 4, box.height + 4) & cv::Rect(0, 0, size.width, size.height);

    // Normalised rays of every photo pixel of the box (the photo is distorted: undistortPoints).
    std::vector<cv::Point2f> pix, norm;
    for (int v = box.y; v < box.y + box.height; ++v)
        for (int u = box.x; u < box.x + box.width; ++u) pix.emplace_back(float(u), float(v));
    cv::undistortPoints(pix, norm, cameraMatrix(cam), distortion(cam));
    const auto at = [&](int u, int v) { return std::size_t(v - box.y) * box.width + std::size_t(u - box.x); };
    const auto ray = [&](int u, int v) { const cv::Point2f& p = norm[at(u, v)]; return Eigen::Vector3d(p.x, p.y, 1); };

    // Bed depth through each pixel from the mesh (rasterised in the undistorted photo: zu).
    cv::Mat zb(box.size(), CV_64F);
    int woundPx = 0, covered = 0;
    for (int v = box.y; v < box.y + box.height; ++v)
        for (int u = box.x; u < box.x + box.width; ++u) {
            const cv::Point2f& p = norm[at(u, v)];
            const double z = bilinear(zu, cam.fx * p.x + cam.cx, cam.fy * p.y + cam.cy);
            zb.at<double>(v - box.y, u - box.x) = z;
            if (mask.at<uchar>(v, u)) {
                ++woundPx;
                covered += !std::isnan(z);
            }
        }
    if (covered < o.minCoveragePercent / 100.0 * woundPx)
        throw Error(QStringLiteral("wound measurement: the 3D model covers %1 % of the wound (at least %2 % needed); the "
                                   "wound region was not reconstructed: check focus, light and the wound ROI")
                        .arg(100.0 * covered / std::max(1, woundPx), 0, 'f', 0).arg(o.minCoveragePercent));
    // Holes inside the wound: filled from their neighbours.
    for (int iter = 0; iter < 200; ++iter) {
        int missing = 0, filled = 0;
        cv::Mat next = zb.clone();
        for (int y = 1; y + 1 < zb.rows; ++y)
            for (int x = 1; x + 1 < zb.cols; ++x) {
                if (!std::isnan(zb.at<double>(y, x)) || !mask.at<uchar>(y + box.y, x + box.x)) continue;
                double s = 0;
                int k = 0;
                for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
                    if (!std::isnan(zb.at<double>(y + dy, x + dx))) { s += zb.at<double>(y + dy, x + dx); ++k; }
                if (k) { next.at<double>(y, x) = s / k; ++filled; }
                else ++missing;
            }
        zb = next;
        if (!missing || !filled) break;
    }

    // Reference surface fitted to the skin ring.
    std::vector<Eigen::Vector3d> ringPts;
    int ringTotal = 0;
    for (int v = box.y; v < box.y + box.height; ++v)
        for (int u = box.x; u < box.x + box.width; ++u) {
            if (!ring.at<uchar>(v, u)) continue;
            ++ringTotal;
            const double z = zb.at<double>(v - box.y, u - box.x);
            if (!std::isnan(z)) ringPts.push_back(z * ray(u, v));
        }
    const double ringCoverage = double(ringPts.size()) / std::max(1, ringTotal);
    const int minRing = Reference::terms(o.referenceDegree) * 20;
    if (int(ringPts.size()) < minRing)
        throw Error(QStringLiteral("wound measurement: the 3D model covers %1 % of the skin ring round the wound (%2 "
                                   "points, %3 needed for the reference surface): the photos must show at least %4 mm of "
                                   "skin all round the wound; take them with more skin round the wound (a little "
                                   "farther away), or widen the reconstructed area (two_view.roi_margin_percent, "
                                   "dense.roi_margin_percent)")
                        .arg(100 * ringCoverage, 0, 'f', 0).arg(ringPts.size()).arg(minRing)
                        .arg(o.ringGap_mm + o.ringWidth_mm, 0, 'f', 1));
    const Reference ref = fitReference(ringPts, o.referenceDegree, o.ringTolerance_mm / mmPerUnit,
                                       o.ringNoiseFactor, o.ringMaxTolerance_mm / mmPerUnit);
    if (r.metric() && o.ringNoiseFactor > 0 && ref.noise * mmPerUnit > o.ringMaxNoise_mm)
        throw Error(
            QStringLiteral(
                "wound measurement: the skin ring round the wound is reconstructed with %1 mm of "
                "noise (at most %2 mm; the model covers %3 % of the ring, %4 mm per pixel): the "
                "peri-wound skin was not reconstructed reliably. Take the photos again in focus, "
                "lit evenly (no shadow or glare on the skin) and 10-20 degrees apart; if the skin "
                "shows little texture, take them a little closer; or widen "
                "measure.ring_max_noise_mm")
                .arg(ref.noise * mmPerUnit, 0, 'f', 2)
                .arg(o.ringMaxNoise_mm)
                .arg(100 * ringCoverage, 0, 'f', 0)
                .arg(unitsPerPx * mmPerUnit, 0, 'f', 3));
    if (r.metric() && ref.ransacInliers < 0.5)  // the relative shape is reported anyway
        throw Error(
            QStringLiteral(
                "wound measurement: only %1 % of the skin ring round the wound lies on one smooth "
                "surface within %2 mm (the model covers %3 % of the ring, %4 mm per pixel): the "
                "peri-wound skin was not reconstructed reliably. Take the photos again with the "
                "whole wound and %5 mm of skin round it in view, in focus, lit evenly (no shadow "
                "or glare on the skin) and 10-20 degrees apart; if the skin shows little texture, "
                "take them a little closer; or lower dense.match_max_side_px, or widen "
                "measure.ring_max_tolerance_mm")
                .arg(100 * ref.ransacInliers, 0, 'f', 0)
                .arg(ref.tolerance * mmPerUnit, 0, 'f', 2)
                .arg(100 * ringCoverage, 0, 'f', 0)
                .arg(unitsPerPx * mmPerUnit, 0, 'f', 3)
                .arg(o.ringGap_mm + o.ringWidth_mm, 0, 'f', 1));

    // Reference surface through every pixel of the box.
    cv::Mat zs_(box.size(), CV_64F);
    for (int v = box.y; v < box.y + box.height; ++v)
        for (int u = box.x; u < box.x + box.width; ++u) {
            const Eigen::Vector3d d = ray(u, v);
            const double t0 = (ref.height(0, 0) + ref.n.dot(ref.origin)) / ref.n.dot(d);
            zs_.at<double>(v - box.y, u - box.x) = ref.intersect(d, t0);
        }
    const auto S = [&](int u, int v) { return Eigen::Vector3d(zs_.at<double>(v - box.y, u - box.x) * ray(u, v)); };
    const auto B = [&](int u, int v) { return Eigen::Vector3d(zb.at<double>(v - box.y, u - box.x) * ray(u, v)); };

    double area = 0, bedArea = 0, volume = 0;
    cv::Mat depth(box.size(), CV_64F, cv::Scalar(0)), weight(box.size(), CV_64F, cv::Scalar(0));
    for (int v = box.y + 1; v < box.y + box.height - 1; ++v)
        for (int u = box.x + 1; u < box.x + box.width - 1; ++u) {
            if (!mask.at<uchar>(v, u)) continue;
            const Eigen::Vector3d su = (S(u + 1, v) - S(u - 1, v)) / 2, sv = (S(u, v + 1) - S(u, v - 1)) / 2;
            area += su.cross(sv).norm();
            const double zB = zb.at<double>(v - box.y, u - box.x), zS = zs_.at<double>(v - box.y, u - box.x);
            if (std::isnan(zB)) continue;
            const Eigen::Vector3d bu = (B(u + 1, v) - B(u - 1, v)) / 2, bv = (B(u, v + 1) - B(u, v - 1)) / 2;
            if (bu.allFinite() && bv.allFinite()) bedArea += bu.cross(bv).norm();
            const Eigen::Vector3d ru = (ray(u + 1, v) - ray(u - 1, v)) / 2, rv = (ray(u, v + 1) - ray(u, v - 1)) / 2;
            const double an = std::abs(ru.x() * rv.y() - ru.y() * rv.x());  // normalised area of the pixel
            volume += an * (zB * zB * zB - zS * zS * zS) / 3;
            depth.at<double>(v - box.y, u - box.x) = ref.depthBelow(B(u, v));
            weight.at<double>(v - box.y, u - box.x) = 1;
        }
    // Deepest point: maximum of the lightly smoothed depth map (normalised convolution).
    double maxDepth = 0;
    {
        cv::Mat d = depth.mul(weight), w = weight.clone();
        const double sigma = px(o.depthSmoothing_mm);
        if (sigma > 0.3) {
            cv::GaussianBlur(d, d, cv::Size(0, 0), sigma);
            cv::GaussianBlur(w, w, cv::Size(0, 0), sigma);
        }
        cv::Mat core;
        cv::erode(mask(box), core, disk(2));
        maxDepth = -1e30;
        for (int y = 0; y < box.height; ++y)
            for (int x = 0; x < box.width; ++x)
                if (core.at<uchar>(y, x) && w.at<double>(y, x) > 0.5)
                    maxDepth = std::max(maxDepth, d.at<double>(y, x) / w.at<double>(y, x));
        if (maxDepth < -1e29) maxDepth = 0;
    }

    // The wound edge on the skin: the outline's contour, smoothed, moved out by half a pixel
    // (the contour runs through the centres of the outermost wound pixels), lifted onto the reference.
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    const auto largest = std::max_element(contours.begin(), contours.end(), [](const auto& a, const auto& b) {
        return cv::contourArea(a) < cv::contourArea(b);
    });
    const std::vector<cv::Point>& c = *largest;
    const int nc = int(c.size());
    std::vector<cv::Point2d> sm(nc);
    {
        const double sigma = std::max(1e-3, o.contourSmoothing_px);
        const int half = int(std::ceil(3 * sigma));
        for (int i = 0; i < nc; ++i) {
            double sx = 0, sy = 0, sw = 0;
            for (int k = -half; k <= half; ++k) {
                const double w = std::exp(-0.5 * k * k / (sigma * sigma));
                const cv::Point& p = c[((i + k) % nc + nc) % nc];
                sx += w * p.x; sy += w * p.y; sw += w;
            }
            sm[i] = {sx / sw, sy / sw};
        }
        double signedArea = 0;
        for (int i = 0; i < nc; ++i) signedArea += sm[i].x * sm[(i + 1) % nc].y - sm[(i + 1) % nc].x * sm[i].y;
        std::vector<cv::Point2d> moved(nc);
        for (int i = 0; i < nc; ++i) {
            const cv::Point2d tng = sm[(i + 1) % nc] - sm[(i + nc - 1) % nc];
            const double len = std::max(1e-9, std::hypot(tng.x, tng.y));
            cv::Point2d nrm(tng.y / len, -tng.x / len);  // right of the direction of travel
            if (signedArea < 0) nrm = -nrm;               // outwards either way
            moved[i] = sm[i] + 0.5 * nrm;
        }
        sm.swap(moved);
    }
    std::vector<cv::Point2d> smn;
    cv::undistortPoints(sm, smn, cameraMatrix(cam), distortion(cam));
    std::vector<Eigen::Vector3d> edge;
    for (const auto& p : smn) {
        const Eigen::Vector3d d(p.x, p.y, 1);
        const double t0 = (ref.height(0, 0) + ref.n.dot(ref.origin)) / ref.n.dot(d);
        edge.push_back(ref.intersect(d, t0) * d);
    }
    double perimeter = 0, length = 0;
    int ia = 0, ib = 0;
    for (int i = 0; i < nc; ++i) perimeter += (edge[(i + 1) % nc] - edge[i]).norm();
    for (int i = 0; i < nc; ++i)
        for (int j = i + 1; j < nc; ++j) {
            const double d = (edge[i] - edge[j]).squaredNorm();
            if (d > length) { length = d; ia = i; ib = j; }
        }
    length = std::sqrt(length);
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const auto& e : edge) centre += e;
    centre /= double(nc);
    const Eigen::Vector3d lc = ref.local(centre);
    const Eigen::Vector2d g = ref.gradient(lc.x(), lc.y());
    const Eigen::Vector3d nc3 = (ref.n - g.x() * ref.e1 - g.y() * ref.e2).normalized();  // tangent-plane normal
    const Eigen::Vector3d lAxis = (edge[ib] - edge[ia]).normalized();
    const Eigen::Vector3d wAxis = nc3.cross(lAxis).normalized();
    double wMin = 1e30, wMax = -1e30;
    for (const auto& e : edge) {
        wMin = std::min(wMin, e.dot(wAxis));
        wMax = std::max(wMax, e.dot(wAxis));
    }
    const double width = wMax - wMin;

    if (extras) {
        extras->edge_camera1 = edge;
        // Which vertices are seen inside the wound in photo 1 (distorted photo pixels).
        std::vector<cv::Point3d> vs;
        vs.reserve(mesh.vertices_mm.size());
        for (const auto& p : mesh.vertices_mm) vs.emplace_back(p.x(), p.y(), p.z());
        std::vector<cv::Point2d> px;
        if (!vs.empty())
            cv::projectPoints(vs, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cameraMatrix(camFull), distortion(camFull), px);
        extras->vertexInWound.resize(px.size());
        for (std::size_t i = 0; i < px.size(); ++i) {
            const int u = int(std::lround(px[i].x)), v = int(std::lround(px[i].y));
            extras->vertexInWound[i] =
                u >= 0 && v >= 0 && u < maskFull.cols && v < maskFull.rows && maskFull.at<uchar>(v, u);
        }
        extras->vertexDepth.resize(mesh.vertices_mm.size());
        for (std::size_t i = 0; i < mesh.vertices_mm.size(); ++i)
            extras->vertexDepth[i] = float(ref.depthBelow(mesh.vertices_mm[i].cast<double>()));
    }
    WoundMeasurements m;
    m.metric = r.metric();
    m.reconstruction = r.statsJson();
    m.woundPixels = woundPx;
    m.ringPixels = int(ringPts.size());
    m.lengthToWidth = length / std::max(1e-12, width);
    m.depthToLength = maxDepth / std::max(1e-12, length);
    if (!m.metric) {
        m.message = QStringLiteral("no metric scale (no marker seen): relative shape only; area, perimeter, length, width, "
                                   "depth and volume need a marker of known size beside the wound");
        return m;
    }
    m.area_cm2 = area / 100;
    m.bedArea_cm2 = bedArea / 100;
    m.perimeter_mm = perimeter;
    m.length_mm = length;
    m.width_mm = width;
    m.maxDepth_mm = maxDepth;
    m.volume_cm3 = volume / 1000;
    m.lw_cm2 = length * width / 100;
    m.kundin_cm2 = m.lw_cm2 * M_PI / 4;
    m.referenceRms_mm = ref.rms;
    return m;
}

QString WoundMeasureStage::title() const {
    return QCoreApplication::translate("Stages", "Measure the wound");
}

std::shared_ptr<const WoundMeasurements> WoundMeasureStage::compute(core::StageContext& ctx) const {
    auto r = ctx.input<TwoViewReconstruction>("reconstruction");
    auto mesh = ctx.input<geometry::MeshData>("mesh");
    auto m = std::make_shared<WoundMeasurements>(measureWound(*r, mesh->mesh, options_));
    ctx.report(1.0, m->summary());
    return m;
}

}  // namespace pedis::wound
