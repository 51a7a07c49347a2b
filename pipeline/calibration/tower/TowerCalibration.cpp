#include "calibration/tower/TowerCalibration.h"

#include <Eigen/Eigenvalues>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/JsonFile.h"

namespace pedis::calibration {

// ---------------------------------------------------------------------------------------------
// Step 4: Horn's unit-quaternion method.

Eigen::Isometry3d hornAbsoluteOrientation(const std::vector<Eigen::Vector3d>& from,
                                          const std::vector<Eigen::Vector3d>& to) {
    if (from.size() != to.size() || from.size() < 3)
        throw Error(QStringLiteral("absolute orientation needs at least 3 point pairs (got %1 and %2)")
                        .arg(from.size())
                        .arg(to.size()));
    const double n = double(from.size());
    Eigen::Vector3d mc = Eigen::Vector3d::Zero(), mw = Eigen::Vector3d::Zero();  // eq. 4, 5
    for (std::size_t i = 0; i < from.size(); ++i) mc += from[i], mw += to[i];
    mc /= n, mw /= n;
    Eigen::Matrix3d D = Eigen::Matrix3d::Zero();  // eq. 6, D_cw
    for (std::size_t i = 0; i < from.size(); ++i) D += (from[i] - mc) * (to[i] - mw).transpose();
    D /= n;
    // eq. 7: Q = [tr D, Δ^T; Δ, D + D^T - tr(D) I], Δ = [A23 A31 A12], A = D - D^T.
    const Eigen::Matrix3d A = D - D.transpose();
    const Eigen::Vector3d delta(A(1, 2), A(2, 0), A(0, 1));
    Eigen::Matrix4d Q;
    Q(0, 0) = D.trace();
    Q.block<1, 3>(0, 1) = delta.transpose();
    Q.block<3, 1>(1, 0) = delta;
    Q.block<3, 3>(1, 1) = D + D.transpose() - D.trace() * Eigen::Matrix3d::Identity();
    // The unit quaternion is the eigenvector of Q's largest eigenvalue (eigenvalues ascending).
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> es(Q);
    Eigen::Vector4d q = es.eigenvectors().col(3);
    if (q(0) < 0) q = -q;  // eq. 3: q0 >= 0
    q.normalize();
    const double q0 = q(0), q1 = q(1), q2 = q(2), q3 = q(3);
    Eigen::Matrix3d R;  // eq. 8 (with element (3,2) = 2(q2 q3 + q0 q1), Horn 1987 eq. 4)
    R << q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3, 2 * (q1 * q2 - q0 * q3), 2 * (q1 * q3 + q0 * q2),
        2 * (q1 * q2 + q0 * q3), q0 * q0 + q2 * q2 - q1 * q1 - q3 * q3, 2 * (q2 * q3 - q0 * q1),
        2 * (q1 * q3 - q0 * q2), 2 * (q2 * q3 + q0 * q1), q0 * q0 + q3 * q3 - q1 * q1 - q2 * q2;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = R;
    T.translation() = mw - R * mc;  // eq. 9, corrected: T = m_w - R m_c
    return T;
}

// ---------------------------------------------------------------------------------------------
// The block's geometry.

Eigen::Vector3d towerMarkWorld(const calibration::TowerBlock& block, int side, int mark) {
    if (mark < 1 || mark > 5) throw Error(QStringLiteral("tower mark %1 does not exist (1-5)").arg(mark));
    const int floorIndex = mark == 1 ? 2 : (mark <= 3 ? 1 : 0);  // bottom, middle, top
    const double half = 0.5 * block.floorWidth_mm[std::size_t(floorIndex)];
    const double height = block.baseHeight_mm + (floorIndex + 0.5) * block.floorHeight_mm;
    const Eigen::Vector3d n = block.sideNormal(side);
    // The facing camera looks along -n with world up as image up: its x axis (image right) is
    // y x z = (-up) x (-n) = up x n.
    const Eigen::Vector3d imageRight = Eigen::Vector3d::UnitY().cross(n);
    const double lateral = mark == 1 ? 0.0 : ((mark % 2 == 0) ? -0.5 : 0.5) * half;
    return half * n + lateral * imageRight + height * Eigen::Vector3d::UnitY();
}

int facingSide(const calibration::TowerBlock& block, const Eigen::Isometry3d& T_world_camera) {
    Eigen::Vector3d toCamera = T_world_camera.translation();
    toCamera.y() = 0;
    if (toCamera.norm() < 1e-9) {  // no position: use the viewing direction instead
        toCamera = -T_world_camera.linear().col(2);
        toCamera.y() = 0;
    }
    int side = 0;
    double best = -2;
    for (int k = 0; k < 4; ++k) {
        const double d = block.sideNormal(k).dot(toCamera.normalized());
        if (d > best) best = d, side = k;
    }
    return side;
}

Eigen::Vector3d backProjectMark(const geometry::Camera& camera, double u, double v, double z,
                                const TowerCalibrationOptions& o) {
    const auto& k = camera.intrinsics;
    if (k.fx > 0 && k.fy > 0) return camera.backProject(u, v, z);
    // Eq. 1 with (u0, v0) the centre of the image.
    const double u0 = 0.5 * k.width, v0 = 0.5 * k.height;
    const double deg = M_PI / 180;
    return {z * (u / u0 - 1) * std::tan(0.5 * o.documentHfov_deg * deg),
            z * (v / v0 - 1) * std::tan(0.5 * o.documentVfov_deg * deg), z};
}

// ---------------------------------------------------------------------------------------------
// Steps 1-2: marks in the IR image and their depth.

namespace {

struct Candidate {
    Eigen::Vector2d pixel;
    double radius = 0;
    double contrast = 0;
    double depth = 0;
    Eigen::Vector3d camera;
};

// Mean IR on rings of 1 px width around c, r = 0 .. rMax.
std::vector<double> radialProfile(const cv::Mat& ir, const Eigen::Vector2d& c, int rMax) {
    std::vector<double> sum(std::size_t(rMax + 1), 0.0), count(std::size_t(rMax + 1), 0.0);
    const int x0 = int(std::floor(c.x())) - rMax, x1 = int(std::ceil(c.x())) + rMax;
    const int y0 = int(std::floor(c.y())) - rMax, y1 = int(std::ceil(c.y())) + rMax;
    for (int y = std::max(0, y0); y <= std::min(ir.rows - 1, y1); ++y)
        for (int x = std::max(0, x0); x <= std::min(ir.cols - 1, x1); ++x) {
            const int r = int(std::lround(std::hypot(x - c.x(), y - c.y())));
            if (r > rMax) continue;
            sum[std::size_t(r)] += ir.at<std::uint8_t>(y, x);
            count[std::size_t(r)] += 1;
        }
    for (std::size_t r = 0; r < sum.size(); ++r) sum[r] = count[r] > 0 ? sum[r] / count[r] : -1;
    return sum;
}

// Scores a Hough circle as a black ring with a white inside and surround and refines its centre
// to the darkness-weighted centroid of the ring. Returns false when it is not such a ring.
bool examine(const cv::Mat& ir, Candidate& cand, double minContrast) {
    for (int iteration = 0; iteration < 4; ++iteration) {
        const int rMax = int(std::ceil(2.0 * cand.radius)) + 2;
        const std::vector<double> p = radialProfile(ir, cand.pixel, rMax);
        const int innerLimit = std::max(1, int(0.4 * cand.radius));
        double inside = 0;
        int n = 0;
        for (int r = 0; r < innerLimit; ++r)
            if (p[std::size_t(r)] >= 0) inside += p[std::size_t(r)], ++n;
        if (n == 0) return false;
        inside /= n;
        int ring = -1;
        for (int r = innerLimit; r <= int(std::ceil(1.2 * cand.radius)) && r <= rMax; ++r)
            if (p[std::size_t(r)] >= 0 && (ring < 0 || p[std::size_t(r)] < p[std::size_t(ring)])) ring = r;
        if (ring < 0) return false;
        const double black = p[std::size_t(ring)];
        double outside = -1;
        int outer = -1;  // first radius beyond the ring that is white again
        for (int r = ring + 1; r <= rMax; ++r) {
            if (p[std::size_t(r)] < 0) continue;
            outside = std::max(outside, p[std::size_t(r)]);
            if (outer < 0 && p[std::size_t(r)] > 0.5 * (black + inside)) outer = r;
        }
        cand.contrast = std::min(inside, outside) - black;
        if (cand.contrast < minContrast || outer < 0) return false;
        // Darkness-weighted centroid of the ring within its outer edge.
        const double threshold = 0.5 * (black + std::min(inside, outside));
        const double R = outer + 1.5;
        double sw = 0;
        Eigen::Vector2d s(0, 0);
        for (int y = std::max(0, int(cand.pixel.y() - R)); y <= std::min(ir.rows - 1, int(cand.pixel.y() + R) + 1); ++y)
            for (int x = std::max(0, int(cand.pixel.x() - R)); x <= std::min(ir.cols - 1, int(cand.pixel.x() + R) + 1); ++x) {
                if (std::hypot(x - cand.pixel.x(), y - cand.pixel.y()) > R) continue;
                const double w = threshold - ir.at<std::uint8_t>(y, x);
                if (w > 0) sw += w, s += w * Eigen::Vector2d(x, y);
            }
        if (sw <= 0) return false;
        const Eigen::Vector2d next = s / sw;
        const bool converged = (next - cand.pixel).norm() < 0.01;
        cand.pixel = next;
        if (converged) break;
    }
    return true;
}

double medianDepth(const acquisition::AveragedView& v, const Eigen::Vector2d& c, int radius) {
    std::vector<float> values;
    const int cx = int(std::lround(c.x())), cy = int(std::lround(c.y()));
    for (int y = std::max(0, cy - radius); y <= std::min(v.height - 1, cy + radius); ++y)
        for (int x = std::max(0, cx - radius); x <= std::min(v.width - 1, cx + radius); ++x) {
            if ((x - cx) * (x - cx) + (y - cy) * (y - cy) > radius * radius) continue;
            const float z = v.depth_mm[std::size_t(y) * std::size_t(v.width) + std::size_t(x)];
            if (z > 0) values.push_back(z);
        }
    if (values.empty()) return 0;
    const std::size_t mid = values.size() / 2;
    std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(mid), values.end());
    double m = values[mid];
    if (values.size() % 2 == 0) {
        const float lower = *std::max_element(values.begin(), values.begin() + std::ptrdiff_t(mid));
        m = 0.5 * (m + lower);
    }
    return m;
}

// Orders five marks as the document numbers them: 1 the top one, 2-3 the middle pair, 4-5 the
// bottom pair, each pair left to right in the image.
std::array<int, 5> documentOrder(const std::vector<Candidate>& c, const std::array<int, 5>& idx) {
    std::array<int, 5> o = idx;
    std::sort(o.begin(), o.end(), [&](int a, int b) { return c[std::size_t(a)].pixel.y() < c[std::size_t(b)].pixel.y(); });
    const auto byU = [&](int a, int b) { return c[std::size_t(a)].pixel.x() < c[std::size_t(b)].pixel.x(); };
    std::sort(o.begin() + 1, o.begin() + 3, byU);
    std::sort(o.begin() + 3, o.begin() + 5, byU);
    return o;
}

}  // namespace

CameraTowerCalibration calibrateCamera(const acquisition::AveragedView& view,
                                       const TowerCalibrationOptions& o,
                                       const calibration::TowerBlock& block) {
    const QString name = view.camera.name.isEmpty() ? QStringLiteral("camera") : view.camera.name;
    const std::size_t pixels = std::size_t(std::max(0, view.width)) * std::size_t(std::max(0, view.height));
    if (pixels == 0 || view.ir.size() != pixels || view.depth_mm.size() != pixels)
        throw Error(QStringLiteral("%1: the tower capture has no IR or depth image of %2 x %3 pixels; "
                                   "capture the calibration block again")
                        .arg(name)
                        .arg(view.width)
                        .arg(view.height));
    if (o.minRadius_px >= o.maxRadius_px)
        throw Error(QStringLiteral("min_radius_px (%1) must be below max_radius_px (%2)")
                        .arg(o.minRadius_px)
                        .arg(o.maxRadius_px));
    geometry::Camera camera = view.camera;
    if (!(camera.intrinsics.fx > 0)) camera.intrinsics.width = view.width, camera.intrinsics.height = view.height;

    // Step 1: circular Hough transform on the (lightly smoothed) averaged IR image.
    const cv::Mat ir(view.height, view.width, CV_8U, const_cast<std::uint8_t*>(view.ir.data()));
    cv::Mat smooth;
    cv::GaussianBlur(ir, smooth, cv::Size(5, 5), 1.2);
    std::vector<cv::Vec3f> circles;
    cv::HoughCircles(smooth, circles, cv::HOUGH_GRADIENT, 1, std::max(4, o.minRadius_px), o.cannyThreshold,
                     o.accumulatorThreshold, o.minRadius_px, o.maxRadius_px);
    std::vector<Candidate> cands;
    for (const auto& c : circles) {
        Candidate cand;
        cand.pixel = {c[0], c[1]};
        cand.radius = c[2];
        if (!examine(ir, cand, o.minContrast)) continue;
        bool duplicate = false;  // the inner and outer edges of one ring
        for (const auto& other : cands)
            if ((other.pixel - cand.pixel).norm() < 0.5 * o.minRadius_px) duplicate = true;
        if (duplicate) continue;
        cand.depth = medianDepth(view, cand.pixel, o.depthDiscRadius_px);
        if (cand.depth <= 0) continue;  // Step 2 needs depth at the centre
        cand.camera = backProjectMark(camera, cand.pixel.x(), cand.pixel.y(), cand.depth, o);
        cands.push_back(cand);
    }
    if (cands.size() < 5)
        throw Error(QStringLiteral("%1: only %2 of 5 tower marks found in the IR image; check that the "
                                   "block faces the camera")
                        .arg(name)
                        .arg(cands.size()));
    const std::size_t ringsFound = cands.size();
    std::stable_sort(cands.begin(), cands.end(),
                     [](const Candidate& a, const Candidate& b) { return a.contrast > b.contrast; });
    if (int(cands.size()) > o.maxCandidates) cands.resize(std::size_t(o.maxCandidates));

    // Step 3: pick the five that fit the facing side of the block best (rejects reflections and
    // marks of the neighbouring sides), ordered as the document numbers them.
    const int side = facingSide(block, view.camera.T_world_camera);
    std::vector<Eigen::Vector3d> world;
    for (int m = 1; m <= 5; ++m) world.push_back(towerMarkWorld(block, side, m));
    const int n = int(cands.size());
    double bestScore = std::numeric_limits<double>::infinity();
    std::array<int, 5> best{};
    Eigen::Isometry3d bestT = Eigen::Isometry3d::Identity();
    std::array<int, 5> idx{};
    std::vector<Eigen::Vector3d> pc(5);
    for (idx[0] = 0; idx[0] < n; ++idx[0])
        for (idx[1] = idx[0] + 1; idx[1] < n; ++idx[1])
            for (idx[2] = idx[1] + 1; idx[2] < n; ++idx[2])
                for (idx[3] = idx[2] + 1; idx[3] < n; ++idx[3])
                    for (idx[4] = idx[3] + 1; idx[4] < n; ++idx[4]) {
                        const auto ord = documentOrder(cands, idx);
                        for (int k = 0; k < 5; ++k) pc[std::size_t(k)] = cands[std::size_t(ord[std::size_t(k)])].camera;
                        const Eigen::Isometry3d T = hornAbsoluteOrientation(pc, world);
                        double score = 0;
                        for (int k = 0; k < 5; ++k) score += (T * pc[std::size_t(k)] - world[std::size_t(k)]).squaredNorm();
                        if (score < bestScore) bestScore = score, best = ord, bestT = T;
                    }

    CameraTowerCalibration out;
    out.camera = view.camera.name;
    out.serial = view.camera.serial;
    out.side = side;
    out.ringsFound = int(ringsFound);
    out.T_world_camera = bestT;
    for (int k = 0; k < 5; ++k) {
        const Candidate& c = cands[std::size_t(best[std::size_t(k)])];
        TowerMark& m = out.marks[std::size_t(k)];
        m.number = k + 1;
        m.pixel = c.pixel;
        m.radius_px = c.radius;
        m.depth_mm = c.depth;
        m.camera_mm = c.camera;
        m.world_mm = world[std::size_t(k)];
        m.residual_mm = (bestT * c.camera - m.world_mm).norm();
        out.meanResidual_mm += m.residual_mm / 5;
        out.maxResidual_mm = std::max(out.maxResidual_mm, m.residual_mm);
    }
    // Step 4 check (§5.1): the mean distance between transformed and drawn marks.
    if (out.meanResidual_mm > o.maxMeanResidual_mm)
        throw Error(QStringLiteral("%1: the tower marks fit the block with a mean residual of %2 mm "
                                   "(largest %3 mm, limit %4 mm); check that the block stands at the "
                                   "platform centre with a side facing the camera, and that its marks "
                                   "are clean")
                        .arg(name)
                        .arg(out.meanResidual_mm, 0, 'f', 2)
                        .arg(out.maxResidual_mm, 0, 'f', 2)
                        .arg(o.maxMeanResidual_mm, 0, 'g', 3));
    return out;
}

TowerCalibration calibrateTower(const acquisition::AveragedCapture& capture,
                                const TowerCalibrationOptions& o, const calibration::TowerBlock& block,
                                core::Progress& progress) {
    if (capture.views.empty())
        throw Error(QStringLiteral("the tower capture of '%1' has no cameras").arg(capture.session));
    TowerCalibration out;
    double sum = 0;
    for (std::size_t i = 0; i < capture.views.size(); ++i) {
        progress.throwIfCancelled();
        out.cameras.push_back(calibrateCamera(capture.views[i], o, block));
        for (const auto& m : out.cameras.back().marks) sum += m.residual_mm;
        progress.report(double(i + 1) / double(capture.views.size()));
    }
    out.meanResidual_mm = sum / double(5 * out.cameras.size());
    return out;
}

const CameraTowerCalibration* TowerCalibration::find(const QString& camera) const {
    for (const auto& c : cameras)
        if (c.camera == camera) return &c;
    return nullptr;
}

QString TowerCalibration::summary() const {
    QStringList per;
    for (const auto& c : cameras) per << QStringLiteral("%1 %2 mm").arg(c.camera).arg(c.meanResidual_mm, 0, 'f', 2);
    return QCoreApplication::translate("Stages",
                                       "tower calibration of %1 cameras, mean residual %2 mm (%3)")
               .arg(cameras.size())
               .arg(meanResidual_mm, 0, 'f', 2)
               .arg(per.join(", ")) +
           (source == QLatin1String("saved")
                ? QCoreApplication::translate("Stages", "; saved by the calibration wizard on %1")
                      .arg(date)
            : source.isEmpty() ? QString()
                               : QCoreApplication::translate(
                                     "Stages", "; computed from the session's tower frames"));
}

void applyCalibration(acquisition::AveragedCapture& capture, const TowerCalibration& calibration) {
    for (auto& v : capture.views) {
        const CameraTowerCalibration* c = calibration.find(v.camera.name);
        if (!c)
            throw Error(QStringLiteral("%1: no tower calibration for this camera; calibrate the rig again")
                            .arg(v.camera.name));
        if (!c->serial.isEmpty() && !v.camera.serial.isEmpty() && c->serial != v.camera.serial)
            throw Error(QStringLiteral("%1: the calibration was made with serial %2 but the capture has "
                                       "serial %3; calibrate the rig again")
                            .arg(v.camera.name, c->serial, v.camera.serial));
        v.camera.T_world_camera = c->T_world_camera;
    }
}

// ---------------------------------------------------------------------------------------------
// JSON.

namespace {
QJsonArray vecJson(const Eigen::VectorXd& v) {
    QJsonArray a;
    for (Eigen::Index i = 0; i < v.size(); ++i) a.append(v(i));
    return a;
}
Eigen::VectorXd vecFrom(const QJsonValue& value, int n, const QString& what) {
    const QJsonArray a = value.toArray();
    if (a.size() != n) throw Error(QStringLiteral("tower calibration: '%1' must hold %2 numbers").arg(what).arg(n));
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) {
        if (!a[i].isDouble()) throw Error(QStringLiteral("tower calibration: '%1' must hold numbers").arg(what));
        v(i) = a[i].toDouble();
    }
    return v;
}
double numberFrom(const QJsonObject& o, const char* key, const QString& where) {
    const QJsonValue v = o.value(QLatin1String(key));
    if (!v.isDouble()) throw Error(QStringLiteral("tower calibration: %1 has no number '%2'").arg(where, QLatin1String(key)));
    return v.toDouble();
}
}  // namespace

QJsonObject toJson(const TowerCalibration& cal) {
    QJsonArray cams;
    for (const auto& c : cal.cameras) {
        QJsonArray marks;
        for (const auto& m : c.marks)
            marks.append(QJsonObject{{"number", m.number},
                                     {"pixel_px", vecJson(m.pixel)},
                                     {"radius_px", m.radius_px},
                                     {"depth_mm", m.depth_mm},
                                     {"camera_mm", vecJson(m.camera_mm)},
                                     {"world_mm", vecJson(m.world_mm)},
                                     {"residual_mm", m.residual_mm}});
        cams.append(QJsonObject{{"camera", c.camera},
                                {"serial", c.serial},
                                {"side", c.side},
                                {"rings_found", c.ringsFound},
                                {"T_world_camera_mm", geometry::matrixToJson(c.T_world_camera.matrix())},
                                {"mean_residual_mm", c.meanResidual_mm},
                                {"max_residual_mm", c.maxResidual_mm},
                                {"marks", marks}});
    }
    return QJsonObject{{"method", "tower"},
                       {"units", "mm"},
                       {"mean_residual_mm", cal.meanResidual_mm},
                       {"mean_error_mm", cal.meanResidual_mm},  // the name of the foot issue's schema
                       {"cameras", cams}};
}

TowerCalibration towerCalibrationFromJson(const QJsonObject& json) {
    if (json.value("method").toString() != QLatin1String("tower"))
        throw Error(QStringLiteral("tower calibration: 'method' must be \"tower\""));
    TowerCalibration cal;
    cal.meanResidual_mm = numberFrom(json, "mean_residual_mm", QStringLiteral("the file"));
    const QJsonArray cams = json.value("cameras").toArray();
    if (cams.isEmpty()) throw Error(QStringLiteral("tower calibration: 'cameras' is missing or empty"));
    for (const auto& cv : cams) {
        const QJsonObject co = cv.toObject();
        CameraTowerCalibration c;
        c.camera = co.value("camera").toString();
        if (c.camera.isEmpty()) throw Error(QStringLiteral("tower calibration: a camera has no name"));
        c.serial = co.value("serial").toString();
        c.side = int(numberFrom(co, "side", c.camera));
        c.ringsFound = co.value("rings_found").toInt(5);
        c.meanResidual_mm = numberFrom(co, "mean_residual_mm", c.camera);
        c.maxResidual_mm = numberFrom(co, "max_residual_mm", c.camera);
        const QJsonArray rows = co.value("T_world_camera_mm").toArray();
        if (rows.size() != 4) throw Error(QStringLiteral("tower calibration: %1 T_world_camera_mm must be 4x4").arg(c.camera));
        Eigen::Matrix4d M;
        for (int r = 0; r < 4; ++r) M.row(r) = vecFrom(rows[r], 4, c.camera + " T_world_camera_mm").transpose();
        const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
        if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0)
            throw Error(QStringLiteral("tower calibration: %1 T_world_camera_mm is not a rigid transform").arg(c.camera));
        c.T_world_camera.matrix() = M;
        const QJsonArray marks = co.value("marks").toArray();
        if (marks.size() != 5) throw Error(QStringLiteral("tower calibration: %1 must have 5 marks").arg(c.camera));
        for (int k = 0; k < 5; ++k) {
            const QJsonObject mo = marks[k].toObject();
            TowerMark& m = c.marks[std::size_t(k)];
            const QString where = QStringLiteral("%1 mark %2").arg(c.camera).arg(k + 1);
            m.number = int(numberFrom(mo, "number", where));
            m.pixel = vecFrom(mo.value("pixel_px"), 2, where + " pixel_px");
            m.radius_px = numberFrom(mo, "radius_px", where);
            m.depth_mm = numberFrom(mo, "depth_mm", where);
            m.camera_mm = vecFrom(mo.value("camera_mm"), 3, where + " camera_mm");
            m.world_mm = vecFrom(mo.value("world_mm"), 3, where + " world_mm");
            m.residual_mm = numberFrom(mo, "residual_mm", where);
        }
        cal.cameras.push_back(c);
    }
    return cal;
}

// ---------------------------------------------------------------------------------------------
// Stage.

QString TowerCalibrationStage::title() const {
    return QCoreApplication::translate("Stages", "Tower-block calibration");
}

QString TowerCalibrationStage::validate() const {
    if (options_.minRadius_px >= options_.maxRadius_px)
        return QCoreApplication::translate("Stages", "min_radius_px must be below max_radius_px");
    return {};
}

std::shared_ptr<const TowerCalibration> TowerCalibrationStage::compute(core::StageContext& ctx) const {
    auto capture = ctx.input<acquisition::AveragedCapture>("capture");
    ctx.throwIfCancelled();
    auto out = std::make_shared<TowerCalibration>(calibrateTower(*capture, options_, {}, ctx));
    ctx.report(1.0);
    return out;
}

std::optional<TowerCalibration> readSavedTowerCalibration(const QString& sessionDir) {
    const QString path =
        QDir(sessionDir).filePath(QStringLiteral("calibration/tower_calibration.json"));
    return core::parseJsonObjectFile(
        path, QStringLiteral("calibrate the rig again (the wizard rewrites it)"),
        [](const QJsonObject& saved) {
            TowerCalibration cal = towerCalibrationFromJson(saved);
            cal.source = QStringLiteral("saved");
            cal.date = saved.value("date").toString();
            return cal;
        });
}

QString SessionTowerCalibrationStage::title() const {
    return QCoreApplication::translate("Stages", "Rig calibration (tower block)");
}

QString SessionTowerCalibrationStage::validate() const {
    if (options_.session.isEmpty())
        return QCoreApplication::translate("Stages",
                                           "choose the session folder (option 'session')");
    if (options_.minRadius_px >= options_.maxRadius_px)
        return QCoreApplication::translate("Stages", "min_radius_px must be below max_radius_px");
    return {};
}

std::shared_ptr<const TowerCalibration> SessionTowerCalibrationStage::compute(
    core::StageContext& ctx) const {
    if (options_.useSaved) {
        if (auto saved = readSavedTowerCalibration(options_.session)) {
            auto out = std::make_shared<TowerCalibration>(std::move(*saved));
            ctx.report(1.0,
                       QStringLiteral("saved calibration of %1, mean residual %2 mm")
                           .arg(out->date.isEmpty() ? QStringLiteral("unknown date") : out->date)
                           .arg(out->meanResidual_mm, 0, 'f', 3));
            return out;
        }
    }
    if (!QFileInfo(QDir(options_.session).filePath(QStringLiteral("calibration/tower"))).isDir())
        throw Error(
            QStringLiteral(
                "session '%1' has no rig calibration (calibration/tower_calibration.json) and no "
                "tower capture (calibration/tower/); calibrate the rig (Workflow > Calibrate "
                "the rig, Ctrl+Shift+K) and capture again")
                .arg(options_.session));
    acquisition::AverageOptions ao;
    ao.session = options_.session;
    ao.capture = QStringLiteral("calibration/tower");
    ao.maxFrames = options_.maxFrames;
    ctx.report(0.0, QStringLiteral("averaging the tower frames"));
    core::SubProgress averaging(ctx, 0.0, 0.3), calibrating(ctx, 0.3, 1.0);
    const acquisition::AveragedCapture tower = acquisition::averageCapture(ao, averaging);
    ctx.throwIfCancelled();
    auto out = std::make_shared<TowerCalibration>(calibrateTower(tower, options_, {}, calibrating));
    out->source = QStringLiteral("tower frames");
    ctx.report(1.0,
               QStringLiteral("calibrated from the session's tower frames, mean residual %1 mm")
                   .arg(out->meanResidual_mm, 0, 'f', 3));
    return out;
}

}  // namespace pedis::calibration
