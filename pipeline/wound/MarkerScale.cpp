#include "wound/MarkerScale.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <Eigen/SVD>
#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/Error.h"
#include "wound/WoundCv.h"

namespace pedis::wound {

void MarkerScaleOptions::describe(core::OptionBinder<MarkerScaleOptions>& b) {
    using O = MarkerScaleOptions;
    b.text("session", &O::session, "Wound session folder: the marker's dictionary, id and side (session.json capture.marker)");
    b.choice("source", &O::source, {QStringLiteral("auto"), QStringLiteral("marker"), QStringLiteral("none")},
             "Scale source (§2: SfM has no scale): auto = the marker when seen in both photos, else relative "
             "shape only; marker = required; none = relative shape only (no mm, cm2, cm3)");
    b.text("dictionary", &O::dictionary, "ArUco dictionary, e.g. DICT_4X4_50; empty: the session's (DICT_4X4_50 without one)");
    b.integer("marker_id", &O::markerId, "", -1, 999, "Marker id; -1: the session's (0 without one)");
    b.real("side_mm", &O::side_mm, "mm", 0, 500, "Printed side of the marker's black square; 0: the session's");
    b.choice("pose", &O::pose, {QStringLiteral("marker"), QStringLiteral("epipolar")},
             "marker: the camera poses from the marker square (PnP), the matches triangulated again; "
             "epipolar: keep the two-view pose (§2.7) and scale it by the triangulated marker");
    b.flag("joint_refinement", &O::jointRefinement,
           "pose marker: refine both marker poses together with the two-view matches' epipolar distances");
    b.real("max_reprojection_px", &O::maxReprojection_px, "px", 0.1, 20,
           "pose marker: matches reprojecting farther than this with the marker's pose are dropped (§2.9)");
    b.real("max_pose_difference_deg", &O::maxPoseDifferenceDeg, "deg", 0.1, 90,
           "pose marker: a rotation this far from the epipolar one means a misdetected marker: refused");
    b.real("max_side_spread_percent", &O::maxSideSpreadPercent, "%", 0.1, 50,
           "The four triangulated sides may differ by this much (more: bent, hidden or misdetected marker)");
}

namespace {

cv::Ptr<cv::aruco::Dictionary> dictionaryByName(const QString& name) {
    static const std::map<QString, int> names = {
        {"DICT_4X4_50", cv::aruco::DICT_4X4_50},     {"DICT_4X4_100", cv::aruco::DICT_4X4_100},
        {"DICT_4X4_250", cv::aruco::DICT_4X4_250},   {"DICT_4X4_1000", cv::aruco::DICT_4X4_1000},
        {"DICT_5X5_50", cv::aruco::DICT_5X5_50},     {"DICT_5X5_100", cv::aruco::DICT_5X5_100},
        {"DICT_5X5_250", cv::aruco::DICT_5X5_250},   {"DICT_6X6_50", cv::aruco::DICT_6X6_50},
        {"DICT_6X6_250", cv::aruco::DICT_6X6_250},   {"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL}};
    const auto it = names.find(name);
    if (it == names.end()) {
        QStringList known;
        for (const auto& [k, v] : names) known << k;
        throw Error(QStringLiteral("marker scale: unknown ArUco dictionary '%1'; use one of %2").arg(name, known.join(", ")));
    }
    return cv::aruco::getPredefinedDictionary(cv::aruco::PREDEFINED_DICTIONARY_NAME(it->second));
}

/// The marker's corners (undistorted pixels; photo pixels in `raw`) in one photo; empty when not seen.
std::vector<cv::Point2d> detect(const QString& photo, const geometry::Intrinsics& cam,
                                const cv::Ptr<cv::aruco::Dictionary>& dict, int id,
                                std::vector<cv::Point2d>* raw) {
    cv::Mat gray;
    cv::cvtColor(readPhoto(photo), gray, cv::COLOR_BGR2GRAY);
    // Large photos: found on a level reduced to at most 2000 px wide (the detector's adaptive
    // thresholds and contours dominate at 12 MP), the corners then refined in the photo itself.
    const int f = std::max(1, int(std::ceil(gray.cols / 2000.0 - 1e-9)));
    cv::Mat level = gray;
    if (f > 1) cv::resize(gray, level, cv::Size(), 1.0 / f, 1.0 / f, cv::INTER_AREA);
    auto params = cv::aruco::DetectorParameters::create();
    params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
    params->cornerRefinementWinSize = 5;
    params->cornerRefinementMaxIterations = 50;
    params->cornerRefinementMinAccuracy = 0.005;
    std::vector<std::vector<cv::Point2f>> corners, rejected;
    std::vector<int> ids;
    cv::aruco::detectMarkers(level, dict, corners, ids, params, rejected);
    for (std::size_t i = 0; i < ids.size(); ++i)
        if (ids[i] == id) {
            std::vector<cv::Point2f> c = corners[i];
            if (f > 1) {
                for (auto& p : c) p = (p + cv::Point2f(0.5f, 0.5f)) * float(f) - cv::Point2f(0.5f, 0.5f);
                cv::cornerSubPix(gray, c, cv::Size(5 * f, 5 * f), cv::Size(-1, -1),
                                 cv::TermCriteria(cv::TermCriteria::MAX_ITER | cv::TermCriteria::EPS, 50, 0.005));
            }
            std::vector<cv::Point2d> in(c.begin(), c.end()), out;
            *raw = in;
            cv::undistortPoints(in, out, cameraMatrix(cam), distortion(cam), cv::noArray(), cameraMatrix(cam));
            return out;
        }
    return {};
}

void refineWithMatches(const Eigen::Matrix3d& K, const std::vector<cv::Point3f>& square,
                       const std::vector<cv::Point2d>& c1, const std::vector<cv::Point2d>& c2,
                       const std::vector<Eigen::Vector2d>& m1, const std::vector<Eigen::Vector2d>& m2,
                       Eigen::Isometry3d& T1, Eigen::Isometry3d& T2) {
    const Eigen::Matrix3d Ki = K.inverse();
    const int n = int(m1.size());
    const auto apply = [](const Eigen::Isometry3d& T, const double* d) {
        const Eigen::Vector3d w(d[0], d[1], d[2]);
        const double a = w.norm();
        Eigen::Isometry3d out = T;
        if (a > 1e-15) out.linear() = Eigen::AngleAxisd(a, w / a).toRotationMatrix() * T.linear();
        out.translation() += Eigen::Vector3d(d[3], d[4], d[5]);
        return out;
    };
    const auto residuals = [&](const Eigen::Isometry3d& A, const Eigen::Isometry3d& B) {
        Eigen::VectorXd r(16 + n);
        for (int j = 0; j < 4; ++j) {
            const Eigen::Vector3d X(square[j].x, square[j].y, square[j].z);
            const Eigen::Vector2d p = (K * (A * X)).hnormalized(), q = (K * (B * X)).hnormalized();
            r.segment<2>(2 * j) = (p - Eigen::Vector2d(c1[j].x, c1[j].y)) / 0.1;
            r.segment<2>(8 + 2 * j) = (q - Eigen::Vector2d(c2[j].x, c2[j].y)) / 0.1;
        }
        const Eigen::Isometry3d T21 = B * A.inverse();
        const Eigen::Vector3d t = T21.translation();
        Eigen::Matrix3d S;
        S << 0, -t.z(), t.y(), t.z(), 0, -t.x(), -t.y(), t.x(), 0;
        const Eigen::Matrix3d F = Ki.transpose() * S * T21.linear() * Ki;
        for (int i = 0; i < n; ++i) {
            const Eigen::Vector3d x1(m1[i].x(), m1[i].y(), 1), x2(m2[i].x(), m2[i].y(), 1);
            const Eigen::Vector3d Fx1 = F * x1, Ftx2 = F.transpose() * x2;
            double e = x2.dot(Fx1) / std::sqrt(std::max(1e-30, Fx1.head<2>().squaredNorm() + Ftx2.head<2>().squaredNorm())) / 0.3;
            if (std::abs(e) > 2) e = std::copysign(std::sqrt(4 * std::abs(e) - 4), e);  // Huber at 2 sigma
            r(16 + i) = e;
        }
        return r;
    };
    Eigen::VectorXd r0 = residuals(T1, T2);
    double lambda = 1e-3;
    for (int iter = 0; iter < 20; ++iter) {
        Eigen::MatrixXd J(r0.size(), 12);
        for (int k = 0; k < 12; ++k) {
            double d[12] = {0};
            d[k] = k % 6 < 3 ? 1e-7 : 1e-5;
            J.col(k) = (residuals(apply(T1, d), apply(T2, d + 6)) - r0) / d[k];
        }
        const Eigen::Matrix<double, 12, 12> H = J.transpose() * J;
        const Eigen::Matrix<double, 12, 1> g = J.transpose() * r0;
        bool improved = false;
        for (int tries = 0; tries < 8 && !improved; ++tries) {
            Eigen::Matrix<double, 12, 12> A = H;
            A.diagonal() *= 1 + lambda;
            const Eigen::Matrix<double, 12, 1> step = -A.ldlt().solve(g);
            const Eigen::Isometry3d N1 = apply(T1, step.data()), N2 = apply(T2, step.data() + 6);
            const Eigen::VectorXd rn = residuals(N1, N2);
            if (rn.squaredNorm() < r0.squaredNorm()) {
                const double gain = r0.squaredNorm() - rn.squaredNorm();
                T1 = N1; T2 = N2; r0 = rn;
                lambda = std::max(1e-9, lambda * 0.3);
                improved = true;
                if (gain < 1e-9 * r0.squaredNorm()) return;
            } else {
                lambda *= 10;
            }
        }
        if (!improved) return;
    }
}

}  // namespace

TwoViewReconstruction applyMarkerScale(const TwoViewReconstruction& in, const MarkerScaleOptions& o0, QString* message) {
    MarkerScaleOptions o = o0;
    if (!o.session.isEmpty()) {
        const WoundSessionFiles s = readWoundSession(o.session);
        if (s.hasMarker) {
            if (o.markerId < 0) o.markerId = s.markerId;
            if (o.side_mm <= 0) o.side_mm = s.markerSide_mm;
            if (o.dictionary.isEmpty()) o.dictionary = s.markerDictionary;
        }
    }
    if (o.markerId < 0) o.markerId = 0;
    if (o.dictionary.isEmpty()) o.dictionary = QStringLiteral("DICT_4X4_50");
    TwoViewReconstruction r = in;
    const auto relative = [&](const QString& why) {
        r.scaleSource = QStringLiteral("none");
        r.unitsToMm = 0;
        if (message) *message = why;
        return r;
    };
    if (o.source == QLatin1String("none"))
        return relative(QStringLiteral("scale source 'none': relative shape only"));
    if (o.side_mm <= 0) {
        const QString why = QStringLiteral("no marker side known: set side_mm (the printed side of the marker) or use a "
                                           "session that names its marker");
        if (o.source == QLatin1String("marker")) throw Error(QStringLiteral("marker scale: ") + why);
        return relative(why);
    }
    const auto dict = dictionaryByName(o.dictionary);
    std::vector<cv::Point2d> rawA, rawB;
    const std::vector<cv::Point2d> a = detect(r.photo1, r.intrinsics, dict, o.markerId, &rawA);
    const std::vector<cv::Point2d> b = detect(r.photo2, r.intrinsics, dict, o.markerId, &rawB);
    if (a.empty() != b.empty())
        throw Error(QStringLiteral("marker scale: the %1 marker %2 is seen in photo %3 only; it is partly hidden or "
                                   "out of view in the other; take both photos with the whole marker visible")
                        .arg(o.dictionary).arg(o.markerId).arg(a.empty() ? 2 : 1));
    if (a.empty()) {
        const QString why = QStringLiteral("the %1 marker %2 is not seen in the photos: relative shape only, no mm, "
                                           "cm2 or cm3; put the marker on the skin beside the wound for measurements")
                                .arg(o.dictionary).arg(o.markerId);
        if (o.source == QLatin1String("marker")) throw Error(QStringLiteral("marker scale: ") + why);
        return relative(why);
    }
    const Eigen::Matrix3d K = r.intrinsics.K();
    double s = 1;  // mm per baseline unit of the two-view reconstruction
    if (o.pose == QLatin1String("marker")) {
        // Each photo's pose from the square (IPPE), marker frame: corners TL, TR, BR, BL at z = 0.
        const float h = float(o.side_mm / 2);
        const std::vector<cv::Point3f> square = {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
        Eigen::Isometry3d T_cam_marker[2];
        for (int k = 0; k < 2; ++k) {
            cv::Mat rv, tv, Rm;
            if (!cv::solvePnP(square, k == 0 ? rawA : rawB, cameraMatrix(r.intrinsics), distortion(r.intrinsics), rv, tv,
                              false, cv::SOLVEPNP_IPPE_SQUARE))
                throw Error(QStringLiteral("marker scale: the marker's pose in photo %1 could not be computed").arg(k + 1));
            cv::Rodrigues(rv, Rm);
            Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
            for (int i = 0; i < 3; ++i) {
                T.translation()(i) = tv.at<double>(i);
                for (int j = 0; j < 3; ++j) T.linear()(i, j) = Rm.at<double>(i, j);
            }
            T_cam_marker[k] = T;
        }
        if (o.jointRefinement && r.pixels1.size() >= 8)
            refineWithMatches(K, square, a, b, r.pixels1, r.pixels2, T_cam_marker[0], T_cam_marker[1]);
        const Eigen::Isometry3d T21 = T_cam_marker[1] * T_cam_marker[0].inverse();
        const double dRot = Eigen::AngleAxisd(T21.linear() * r.T_camera2_camera1.linear().transpose()).angle() * 180 / M_PI;
        r.poseDifferenceDeg = dRot;
        if (dRot > o.maxPoseDifferenceDeg)
            throw Error(QStringLiteral("marker scale: the marker's pose differs by %1 deg from the photos' epipolar pose "
                                       "(more than %2 deg); the marker is misdetected, bent or moved between the photos")
                            .arg(dRot, 0, 'f', 1).arg(o.maxPoseDifferenceDeg));
        s = T21.translation().norm() / std::max(1e-12, r.T_camera2_camera1.translation().norm());
        r.T_camera2_camera1 = T21;
        // Photos 3+: the marker's pose when the whole marker is seen there, else the registered
        // pose scaled to mm.
        for (auto& e : r.extraViews) {
            std::vector<cv::Point2d> raw;
            const std::vector<cv::Point2d> c = detect(e.photo, r.intrinsics, dict, o.markerId, &raw);
            cv::Mat rv, tv, Rm;
            if (!c.empty() && cv::solvePnP(square, raw, cameraMatrix(r.intrinsics), distortion(r.intrinsics), rv, tv, false,
                                           cv::SOLVEPNP_IPPE_SQUARE)) {
                cv::Rodrigues(rv, Rm);
                Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
                for (int i = 0; i < 3; ++i) {
                    T.translation()(i) = tv.at<double>(i);
                    for (int j = 0; j < 3; ++j) T.linear()(i, j) = Rm.at<double>(i, j);
                }
                e.T_camera_camera1 = T * T_cam_marker[0].inverse();
            } else {
                e.T_camera_camera1.translation() *= s;
            }
        }
        // Then each photo 3+ is fitted (LM, PnP) to the points the first pair triangulates with
        // the marker's poses: the pair's metric geometry stays, the photo agrees with it.
        if (!r.extraViews.empty()) {
            Eigen::Matrix<double, 3, 4> M1, M2;
            M1 << K, Eigen::Vector3d::Zero();
            M2 << K * T21.linear(), K * T21.translation();
            std::vector<Eigen::Vector3d> pair(r.pixels1.size());
            std::vector<char> valid(r.pixels1.size(), 0);
            for (std::size_t i = 0; i < r.pixels1.size(); ++i)
                valid[i] = triangulateLinear(M1, M2, r.pixels1[i], r.pixels2[i], pair[i]);
            for (int k = 2; k < r.viewCount(); ++k) {
                ExtraView& e = r.extraViews[std::size_t(k - 2)];
                for (double gate : {1e9, 3 * o.maxReprojection_px}) {
                    std::vector<cv::Point3d> obj;
                    std::vector<cv::Point2d> img;
                    for (std::size_t i = 0; i < r.pixels1.size(); ++i) {
                        const Eigen::Vector2d x = r.pixel(k, i);
                        if (!valid[i] || !x.allFinite()) continue;
                        if (((K * (e.T_camera_camera1 * pair[i])).hnormalized() - x).norm() > gate) continue;
                        obj.emplace_back(pair[i].x(), pair[i].y(), pair[i].z());
                        img.emplace_back(x.x(), x.y());
                    }
                    if (obj.size() < 6) break;
                    cv::Mat rv, tv(3, 1, CV_64F), Rm(3, 3, CV_64F);
                    for (int a = 0; a < 3; ++a) {
                        tv.at<double>(a) = e.T_camera_camera1.translation()(a);
                        for (int b = 0; b < 3; ++b) Rm.at<double>(a, b) = e.T_camera_camera1.linear()(a, b);
                    }
                    cv::Rodrigues(Rm, rv);
                    cv::solvePnPRefineLM(obj, img, cameraMatrix(r.intrinsics), cv::noArray(), rv, tv);
                    cv::Rodrigues(rv, Rm);
                    for (int a = 0; a < 3; ++a) {
                        e.T_camera_camera1.translation()(a) = tv.at<double>(a);
                        for (int b = 0; b < 3; ++b) e.T_camera_camera1.linear()(a, b) = Rm.at<double>(a, b);
                    }
                }
            }
        }
        std::vector<Eigen::Matrix<double, 3, 4>> Q(std::size_t(r.viewCount()));
        for (int k = 0; k < r.viewCount(); ++k) Q[std::size_t(k)] = K * r.pose(k).matrix().topRows<3>();
        TwoViewReconstruction out = r;
        out.points_camera1.clear(); out.pixels1.clear(); out.pixels2.clear(); out.colours.clear();
        for (auto& v : out.pixelsExtra) v.clear();
        double sq = 0;
        const double thr2 = o.maxReprojection_px * o.maxReprojection_px;
        for (std::size_t i = 0; i < r.pixels1.size(); ++i) {
            // Every photo that sees the point (eq. 2.51 stacked); a photo 3+ reprojecting too far
            // is left out and the point triangulated again without it.
            std::vector<int> views;
            for (int k = 0; k < r.viewCount(); ++k)
                if (r.pixel(k, i).allFinite()) views.push_back(k);
            Eigen::Vector3d p;
            bool ok = false;
            double e1 = 0, e2 = 0;
            for (int attempt = 0; attempt < 2 && !ok; ++attempt) {
                std::vector<Eigen::Matrix<double, 3, 4>> P;
                std::vector<Eigen::Vector2d> x;
                for (int k : views) {
                    P.push_back(Q[std::size_t(k)]);
                    x.push_back(r.pixel(k, i));
                }
                if (!triangulateViews(P, x, p)) break;
                bool front = true;
                for (int k = 0; k < r.viewCount(); ++k) front = front && (r.pose(k) * p).z() > 0;
                if (!front) break;
                e1 = ((Q[0] * p.homogeneous()).hnormalized() - r.pixels1[i]).squaredNorm();
                e2 = ((Q[1] * p.homogeneous()).hnormalized() - r.pixels2[i]).squaredNorm();
                std::vector<int> kept = {0, 1};
                for (std::size_t j = 2; j < views.size(); ++j)
                    if (((Q[std::size_t(views[j])] * p.homogeneous()).hnormalized() - x[j]).squaredNorm() <= thr2)
                        kept.push_back(views[j]);
                ok = kept.size() == views.size();
                views = kept;
            }
            if (!ok || std::max(e1, e2) > thr2) continue;
            sq += e1 + e2;
            out.points_camera1.push_back(p);
            out.pixels1.push_back(r.pixels1[i]);
            out.pixels2.push_back(r.pixels2[i]);
            for (int k = 2; k < r.viewCount(); ++k)
                out.pixelsExtra[std::size_t(k - 2)].push_back(
                    std::find(views.begin(), views.end(), k) != views.end()
                        ? r.pixel(k, i)
                        : Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN()));
            if (i < r.colours.size()) out.colours.push_back(r.colours[i]);
        }
        if (out.points_camera1.size() < 0.5 * r.points_camera1.size())
            throw Error(QStringLiteral("marker scale: with the marker's pose only %1 of %2 points reproject within %3 px; the "
                                       "marker moved between the photos or is misdetected")
                            .arg(out.points_camera1.size()).arg(r.points_camera1.size()).arg(o.maxReprojection_px));
        out.reprojectionRms_px = std::sqrt(sq / std::max<std::size_t>(1, 2 * out.points_camera1.size()));
        out.densePoints = int(out.points_camera1.size());
        out.rotationDeg = Eigen::AngleAxisd(T21.linear()).angle() * 180 / M_PI;
        out.computeViewResiduals();
        r = out;
    }
    // Triangulate the corners (eq. 2.51) with P1 = K [I | 0], P2 = K [R2 | t2].
    Eigen::Matrix<double, 3, 4> P1, P2;
    P1 << K, Eigen::Vector3d::Zero();
    P2 << K * r.T_camera2_camera1.linear(), K * r.T_camera2_camera1.translation();
    cv::Mat P1c(3, 4, CV_64F), P2c(3, 4, CV_64F), X;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j) {
            P1c.at<double>(i, j) = P1(i, j);
            P2c.at<double>(i, j) = P2(i, j);
        }
    cv::triangulatePoints(P1c, P2c, a, b, X);
    r.markerCorners_camera1.clear();
    for (int i = 0; i < 4; ++i)
        r.markerCorners_camera1.push_back(Eigen::Vector3d(X.at<double>(0, i), X.at<double>(1, i), X.at<double>(2, i)) /
                                          X.at<double>(3, i));
    double sides[4], sum = 0;
    for (int i = 0; i < 4; ++i) {
        sides[i] = (r.markerCorners_camera1[(i + 1) % 4] - r.markerCorners_camera1[i]).norm();
        sum += sides[i];
    }
    const double mean = sum / 4;
    const auto [lo, hi] = std::minmax_element(sides, sides + 4);
    r.markerSideSpread = (*hi - *lo) / mean;
    if (!(mean > 0) || r.markerSideSpread * 100 > o.maxSideSpreadPercent)
        throw Error(QStringLiteral("marker scale: the triangulated marker's sides differ by %1 % (more than %2 %); the "
                                   "marker is bent, partly hidden or misdetected; lay it flat and fully visible")
                        .arg(r.markerSideSpread * 100, 0, 'f', 1).arg(o.maxSideSpreadPercent));
    if (o.pose != QLatin1String("marker")) {
        s = o.side_mm / mean;
        for (auto& p : r.points_camera1) p *= s;
        for (auto& p : r.markerCorners_camera1) p *= s;
        r.T_camera2_camera1.translation() *= s;
        for (auto& e : r.extraViews) e.T_camera_camera1.translation() *= s;
        r.markerSideMeasured = mean;
    } else {
        r.markerSideMeasured = mean / s;  // in the two-view's baseline units, as documented
    }
    r.scaleFactor = s;
    r.unitsToMm = 1;
    r.scaleSource = QStringLiteral("marker");
    if (message)
        *message = QStringLiteral("marker %1 (pose %2): baseline %3 mm, triangulated side %4 mm (spread %5 %), "
                                  "%6 points")
                       .arg(o.markerId).arg(o.pose).arg(r.T_camera2_camera1.translation().norm(), 0, 'f', 2)
                       .arg(mean * (o.pose == QLatin1String("marker") ? 1 : s), 0, 'f', 3)
                       .arg(r.markerSideSpread * 100, 0, 'f', 2).arg(r.points_camera1.size());
    return r;
}

QString MarkerScaleStage::title() const {
    return QCoreApplication::translate("Stages", "Scale from the marker");
}

std::shared_ptr<const TwoViewReconstruction> MarkerScaleStage::compute(core::StageContext& ctx) const {
    auto in = ctx.input<TwoViewReconstruction>("reconstruction");
    QString message;
    auto out = std::make_shared<TwoViewReconstruction>(applyMarkerScale(*in, options_, &message));
    ctx.report(1.0, message);
    return out;
}

}  // namespace pedis::wound
