#include "calibration/linegrid/LineGridCalibration.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <Eigen/Dense>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <algorithm>
#include <cmath>
#include <map>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/JsonFile.h"
#include "core/Session.h"

namespace pedis::calibration {
namespace {

Eigen::Vector3d vec3(const QJsonValue& v) {
    const QJsonArray a = v.toArray();
    return a.size() == 3 ? Eigen::Vector3d(a[0].toDouble(), a[1].toDouble(), a[2].toDouble())
                         : Eigen::Vector3d(NAN, NAN, NAN);
}
Eigen::Vector2d vec2(const QJsonValue& v) {
    const QJsonArray a = v.toArray();
    return a.size() == 2 ? Eigen::Vector2d(a[0].toDouble(), a[1].toDouble()) : Eigen::Vector2d(NAN, NAN);
}

double angleBetween(const DetectedLine& a, const DetectedLine& b) {  // [0, pi/2]
    const double c = std::abs(a.abc.x() * b.abc.x() + a.abc.y() * b.abc.y());
    return std::acos(std::clamp(c, 0.0, 1.0));
}

// Weighted total least squares line through (u, v, w) samples.
bool fitLine(const std::vector<Eigen::Vector3d>& s, Eigen::Vector3d* abc) {
    double W = 0;
    Eigen::Vector2d m = Eigen::Vector2d::Zero();
    for (const auto& p : s) {
        W += p.z();
        m += p.z() * p.head<2>();
    }
    if (W <= 0 || s.size() < 10) return false;
    m /= W;
    Eigen::Matrix2d C = Eigen::Matrix2d::Zero();
    for (const auto& p : s) C += p.z() * (p.head<2>() - m) * (p.head<2>() - m).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(C);
    const Eigen::Vector2d n = es.eigenvectors().col(0);  // smallest eigenvalue: the normal
    *abc = Eigen::Vector3d(n.x(), n.y(), -n.dot(m));
    return true;
}

// Does segment a->b cross the rectangle of `f` outside its hidden part, strictly between them?
bool segmentHitsFace(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const PatternFace& f) {
    const Eigen::Vector3d n = f.axisA.cross(f.axisB);
    const double da = n.dot(a - f.origin_mm), db = n.dot(b - f.origin_mm);
    if (da * db >= 0) return false;
    const double t = da / (da - db);
    if (t < 1e-6 || t > 1 - 1e-6) return false;
    const Eigen::Vector3d p = a + t * (b - a) - f.origin_mm;
    const double sa = p.dot(f.axisA), sb = p.dot(f.axisB);
    if (sa < 0 || sb < 0 || sa > f.sizeA_mm || sb > f.sizeB_mm) return false;
    if (f.hiddenMin_mm.x() <= f.hiddenMax_mm.x() && sa > f.hiddenMin_mm.x() && sa < f.hiddenMax_mm.x() &&
        sb > f.hiddenMin_mm.y() && sb < f.hiddenMax_mm.y())
        return false;
    return true;
}

Eigen::Vector2d project(const geometry::Matrix34& M, const Eigen::Vector3d& X) {
    const Eigen::Vector3d p = M.leftCols<3>() * X + M.col(3);
    return p.head<2>() / p.z();
}

// Mutual nearest neighbours between predicted[i] (+ shift) and detected within radius.
std::vector<geometry::Correspondence> matchPoints(const std::vector<Eigen::Vector2d>& predicted,
                                        const std::vector<const PatternPoint*>& points,
                                        const std::vector<Eigen::Vector2d>& detected, double radius) {
    std::vector<int> bestForDetected(detected.size(), -1);
    std::vector<double> bestDist(detected.size(), 1e300);
    std::vector<int> bestForPredicted(predicted.size(), -1);
    for (std::size_t i = 0; i < predicted.size(); ++i) {
        double best = radius;
        for (std::size_t j = 0; j < detected.size(); ++j) {
            const double d = (predicted[i] - detected[j]).norm();
            if (d < best) {
                best = d;
                bestForPredicted[i] = int(j);
            }
            if (d < bestDist[j]) {
                bestDist[j] = d;
                bestForDetected[j] = int(i);
            }
        }
    }
    std::vector<geometry::Correspondence> out;
    for (std::size_t i = 0; i < predicted.size(); ++i) {
        const int j = bestForPredicted[i];
        if (j >= 0 && bestForDetected[std::size_t(j)] == int(i))
            out.push_back({points[i]->world_mm, detected[std::size_t(j)], points[i]->id});
    }
    return out;
}

}  // namespace

LineGridPattern3d readLineGridPattern(const QString& path) {
    const QJsonObject root = core::readRequiredJsonObjectFile(
        path, QStringLiteral("the line-grid pattern file cannot be read: check that the session is "
                             "complete"));
    const QJsonObject p = root.value("pattern").toObject();
    if (p.isEmpty())
        throw Error(QStringLiteral("'%1' has no \"pattern\" object; it is not a line-grid pattern file").arg(path));
    LineGridPattern3d out;
    out.spacing_mm = p.value("spacing_mm").toDouble(20);
    out.lineWidth_mm = p.value("line_width_mm").toDouble(3);
    std::map<QString, int> faceIndex;
    for (const QJsonValue& fv : p.value("faces").toArray()) {
        const QJsonObject f = fv.toObject();
        PatternFace face;
        face.name = f.value("name").toString();
        face.origin_mm = vec3(f.value("origin_mm"));
        face.axisA = vec3(f.value("axis_a"));
        face.axisB = vec3(f.value("axis_b"));
        face.sizeA_mm = f.value("size_a_mm").toDouble();
        face.sizeB_mm = f.value("size_b_mm").toDouble();
        if (f.contains("hidden_part_mm")) {
            face.hiddenMin_mm = vec2(f.value("hidden_part_mm").toObject().value("min"));
            face.hiddenMax_mm = vec2(f.value("hidden_part_mm").toObject().value("max"));
        }
        if (!face.origin_mm.allFinite() || !face.axisA.allFinite() || !face.axisB.allFinite())
            throw Error(QStringLiteral("'%1': face '%2' lacks origin_mm, axis_a or axis_b").arg(path, face.name));
        faceIndex[face.name] = int(out.faces.size());
        out.faces.push_back(face);
    }
    for (const QJsonValue& pv : p.value("points").toArray()) {
        const QJsonObject o = pv.toObject();
        PatternPoint pt;
        pt.id = o.value("id").toInt();
        const auto it = faceIndex.find(o.value("face").toString());
        if (it == faceIndex.end())
            throw Error(QStringLiteral("'%1': point %2 names an unknown face '%3'").arg(path).arg(pt.id).arg(o.value("face").toString()));
        pt.face = it->second;
        pt.world_mm = vec3(o.value("world_mm"));
        if (!pt.world_mm.allFinite()) throw Error(QStringLiteral("'%1': point %2 has no world_mm").arg(path).arg(pt.id));
        out.points.push_back(pt);
    }
    if (out.points.size() < 6)
        throw Error(QStringLiteral("'%1' lists %2 pattern points; the calibration needs at least 6").arg(path).arg(out.points.size()));
    return out;
}

GridDetection detectLineGrid(const io::RgbImage& image, const LineGridDetectOptions& o, const QString& camera) {
    if (image.empty() || image.channels != 3)
        throw Error(QStringLiteral("camera %1: the calibration image is empty or not RGB").arg(camera));
    const int W = image.width, H = image.height;
    GridDetection det;
    det.width = W;
    det.height = H;
    // HSI intensity I = (R + G + B) / 3 (Hsi.h); ink = dark.
    cv::Mat intensity(H, W, CV_32F), ink(H, W, CV_8U);
    for (int v = 0; v < H; ++v)
        for (int u = 0; u < W; ++u) {
            const float I = float(image.at(u, v, 0) + image.at(u, v, 1) + image.at(u, v, 2)) / (3 * 255.0f);
            intensity.at<float>(v, u) = I;
            ink.at<uchar>(v, u) = I < o.inkMaxIntensity ? 255 : 0;
        }
    const int inkPixels = cv::countNonZero(ink);
    if (inkPixels < 20 * o.houghMinVotes)
        throw Error(QStringLiteral("camera %1: line-grid pattern not found (only %2 dark pixels); check "
                                   "that the pattern is in view, lit, and that the image is the "
                                   "calibration capture")
                        .arg(camera)
                        .arg(inkPixels));
    std::vector<cv::Vec3f> hough;
    cv::HoughLines(ink, hough, 1.0, o.houghThetaStep_deg * CV_PI / 180.0, o.houghMinVotes);
    std::sort(hough.begin(), hough.end(), [](const cv::Vec3f& a, const cv::Vec3f& b) {
        if (a[2] != b[2]) return a[2] > b[2];
        if (a[0] != b[0]) return a[0] < b[0];
        return a[1] < b[1];
    });
    // Non-maximum suppression in (rho, theta), with the wrap (rho, pi) = (-rho, 0).
    std::vector<DetectedLine> lines;
    for (const cv::Vec3f& h : hough) {
        const double rho = h[0], theta = h[1];
        bool near = false;
        for (const DetectedLine& l : lines) {
            double dt = std::abs(theta - l.theta_rad), dr = std::abs(rho - l.rho_px);
            if (dt > CV_PI / 2) {
                dt = CV_PI - dt;
                dr = std::abs(rho + l.rho_px);
            }
            if (dt < 2.0 * CV_PI / 180 && dr < o.minLineSeparation_px) {
                near = true;
                break;
            }
        }
        if (near) continue;
        DetectedLine l;
        l.rho_px = rho;
        l.theta_rad = theta;
        l.votes = int(h[2]);
        l.abc = Eigen::Vector3d(std::cos(theta), std::sin(theta), -rho);
        lines.push_back(l);
        if (lines.size() >= 2000) break;
    }
    if (lines.size() < 4)
        throw Error(QStringLiteral("camera %1: line-grid pattern not found (%2 straight lines detected); "
                                   "check that the pattern is in view and in focus")
                        .arg(camera)
                        .arg(lines.size()));

    // "+" junctions: ink along all four arms around the crossing.
    const auto inkAt = [&](const Eigen::Vector2d& q) {
        const int u = int(std::lround(q.x())), v = int(std::lround(q.y()));
        return u >= 0 && v >= 0 && u < W && v < H && ink.at<uchar>(v, u) != 0;
    };
    // Least-squares refinement of both lines on the pixels of their bands around the junction
    // (the four arms, darkness-weighted: a symmetric weight of the band's symmetric profile
    // keeps its centre line; the crossing square itself is left out). Local, so that nothing
    // but the two lines' own ink enters the fit; twice, re-centred on the new intersection.
    const double hw = o.fitHalfWidth_px;
    const auto refineJunction = [&](Eigen::Vector2d p, Eigen::Vector3d l1, Eigen::Vector3d l2) {
        for (int pass = 0; pass < 3; ++pass) {
            Eigen::Vector3d fitted[2];
            bool ok = true;
            for (int k = 0; k < 2; ++k) {
                const Eigen::Vector3d& l = k == 0 ? l1 : l2;
                const Eigen::Vector3d& other = k == 0 ? l2 : l1;
                const Eigen::Vector2d n = l.head<2>(), d(-n.y(), n.x());
                std::vector<Eigen::Vector3d> samples;
                const int R = int(std::ceil(o.armLength_px + 6 + hw));
                for (int dv = -R; dv <= R; ++dv)
                    for (int du = -R; du <= R; ++du) {
                        const int u = int(std::lround(p.x())) + du, v = int(std::lround(p.y())) + dv;
                        if (u < 0 || v < 0 || u >= W || v >= H) continue;
                        const Eigen::Vector3d q(u, v, 1);
                        const double along = (q.head<2>() - p).dot(d);
                        if (std::abs(l.dot(q)) > hw || std::abs(along) > o.armLength_px + 5) continue;
                        if (std::abs(other.dot(q)) < hw + 1.5) continue;
                        const double w = std::max(0.0, 0.5 - double(intensity.at<float>(v, u)));
                        if (w > 0) samples.emplace_back(u, v, w);
                    }
                if (!fitLine(samples, &fitted[k])) ok = false;
                else if (fitted[k].head<2>().dot(l.head<2>()) < 0) fitted[k] = -fitted[k];
            }
            if (!ok) break;
            const Eigen::Vector3d x = fitted[0].cross(fitted[1]);
            if (std::abs(x.z()) < 1e-12) break;
            const Eigen::Vector2d np = x.head<2>() / x.z();
            if ((np - p).norm() > 3) break;  // a fit that runs away: keep the previous estimate
            p = np;
            l1 = fitted[0];
            l2 = fitted[1];
        }
        return p;
    };
    std::vector<Eigen::Vector2d> found;
    const double start = 5.0, end = 5.0 + o.armLength_px;
    for (std::size_t i = 0; i < lines.size(); ++i)
        for (std::size_t j = i + 1; j < lines.size(); ++j) {
            if (angleBetween(lines[i], lines[j]) < o.minCrossingAngle_deg * CV_PI / 180) continue;
            const Eigen::Vector3d x = lines[i].abc.cross(lines[j].abc);
            if (std::abs(x.z()) < 1e-12) continue;
            const Eigen::Vector2d p = x.head<2>() / x.z();
            if (p.x() < end || p.y() < end || p.x() > W - 1 - end || p.y() > H - 1 - end) continue;
            bool ok = true;
            for (const DetectedLine* l : {&lines[i], &lines[j]}) {
                const Eigen::Vector2d d(-l->abc.y(), l->abc.x());
                for (int sgn : {-1, 1}) {
                    int hits = 0, total = 0;
                    for (double s = start; s <= end; s += 1.0, ++total) hits += inkAt(p + sgn * s * d) ? 1 : 0;
                    if (hits < 0.9 * total) ok = false;
                }
            }
            if (ok) found.push_back(refineJunction(p, lines[i].abc, lines[j].abc));
        }
    // Duplicates (two lines found for one band) give near-identical points: keep one.
    for (const Eigen::Vector2d& p : found) {
        bool dup = false;
        for (const Eigen::Vector2d& q : det.intersections)
            if ((p - q).norm() < 3) dup = true;
        if (!dup) det.intersections.push_back(p);
    }
    det.lines = std::move(lines);
    return det;
}

CameraCalibration calibrateCamera(const GridDetection& det, const LineGridPattern3d& pattern,
                                  const geometry::Camera& nominal, const LineGridCalibOptions& o) {
    CameraCalibration out;
    out.camera = nominal.name;
    out.linesDetected = int(det.lines.size());
    out.intersectionsDetected = int(det.intersections.size());
    const geometry::DltMethod method = geometry::parseDltMethod(o.method);
    out.method = o.method;
    // Predicted pixels of the intersections the nominal pose should see.
    const Eigen::Vector3d C = nominal.T_world_camera.translation();
    const geometry::Matrix34 P0 = nominal.projectionMatrix();
    std::vector<const PatternPoint*> points;
    for (const PatternPoint& pt : pattern.points) {
        const PatternFace& f = pattern.faces[std::size_t(pt.face)];
        const Eigen::Vector3d n = f.axisA.cross(f.axisB).normalized();
        if (n.dot((C - pt.world_mm).normalized()) < o.minFaceCosine) continue;
        bool hidden = false;
        for (std::size_t k = 0; k < pattern.faces.size() && !hidden; ++k)
            if (int(k) != pt.face) hidden = segmentHitsFace(pt.world_mm, C, pattern.faces[k]);
        if (hidden) continue;
        const Eigen::Vector3d h = P0.leftCols<3>() * pt.world_mm + P0.col(3);
        if (h.z() <= 0) continue;
        points.push_back(&pt);
    }
    const auto predictAll = [&](const geometry::Matrix34& M) {
        std::vector<Eigen::Vector2d> p;
        for (const PatternPoint* pt : points) p.push_back(project(M, pt->world_mm));
        return p;
    };
    std::vector<Eigen::Vector2d> predicted = predictAll(P0);
    // Vote on the image shift of the whole prediction (the nominal pose is a few mm and a degree
    // or two off: mostly a shift of the image).
    const double bin = 4;
    const int nb = int(std::ceil(o.maxShift_px / bin));
    const int side = 2 * nb + 1;
    std::vector<int> votes(std::size_t(side * side), 0);
    for (const auto& p : predicted)
        for (const auto& d : det.intersections) {
            const Eigen::Vector2d s = d - p;
            if (std::abs(s.x()) > o.maxShift_px || std::abs(s.y()) > o.maxShift_px) continue;
            ++votes[std::size_t((int(std::lround(s.y() / bin)) + nb) * side + int(std::lround(s.x() / bin)) + nb)];
        }
    int bestScore = -1;
    Eigen::Vector2d shift = Eigen::Vector2d::Zero();
    for (int by = 1; by < side - 1; ++by)
        for (int bx = 1; bx < side - 1; ++bx) {
            int score = 0;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) score += votes[std::size_t((by + dy) * side + bx + dx)];
            if (score > bestScore) {
                bestScore = score;
                shift = Eigen::Vector2d((bx - nb) * bin, (by - nb) * bin);
            }
        }
    for (auto& p : predicted) p += shift;
    std::vector<geometry::Correspondence> matches = matchPoints(predicted, points, det.intersections, o.initialRadius_px);
    geometry::checkCorrespondences(matches, nominal.name, o.minIntersections);
    geometry::Matrix34 M = geometry::solveProjection(matches, geometry::DltMethod::NormalisedSvd);
    for (double radius : {o.initialRadius_px / 2, o.matchRadius_px, o.matchRadius_px}) {
        matches = matchPoints(predictAll(M), points, det.intersections, std::max(radius, o.matchRadius_px));
        geometry::checkCorrespondences(matches, nominal.name, o.minIntersections);
        M = geometry::solveProjection(matches, geometry::DltMethod::NormalisedSvd);
    }
    M = geometry::solveProjection(matches, method);
    if (o.refine) M = geometry::refineProjection(M, matches);
    out.matches = matches;
    out.rms_px = geometry::reprojectionRms(M, matches, &out.max_px);
    out.linearRms_px = out.rms_px;
    double k1 = 0, k2 = 0;
    if (o.distortion == QLatin1String("radial")) {
        const geometry::RadialRefinement r = geometry::refineWithRadialDistortion(M, matches, det.width, det.height);
        M = r.M;
        k1 = r.k1;
        k2 = r.k2;
        out.rms_px = r.rms_px;
        out.max_px = r.max_px;
    } else if (o.distortion != QLatin1String("none")) {
        throw Error(QStringLiteral("unknown lens model '%1'; choose none or radial").arg(o.distortion));
    }
    out.M = M;
    const geometry::DecomposedProjection d = geometry::decomposeProjection(M);
    out.orthonormalityError = d.orthonormalityError;
    out.calibrated = geometry::cameraFromProjection(M, det.width, det.height, nominal.name);
    out.calibrated.intrinsics.k1 = k1;
    out.calibrated.intrinsics.k2 = k2;
    out.calibrated.serial = nominal.serial;
    return out;
}

QString ColourCalibration::summary() const {
    return QStringLiteral("line-grid calibration: %1 cameras, RMS %2 px")
               .arg(cameras.size())
               .arg(rms_px, 0, 'f', 3) +
           (source == QLatin1String("saved")
                ? QStringLiteral("; saved by the calibration wizard on %1").arg(date)
                : QString());
}

ColourCalibration colourCalibrationFromJson(const QJsonObject& json) {
    ColourCalibration cal;
    if (!json.value("rms_px").isDouble())
        throw Error(QStringLiteral("line-grid calibration: 'rms_px' is missing"));
    cal.rms_px = json.value("rms_px").toDouble();
    const QJsonArray cams = json.value("cameras").toArray();
    if (cams.isEmpty())
        throw Error(QStringLiteral("line-grid calibration: 'cameras' is missing or empty"));
    for (const QJsonValue& v : cams) {
        const QJsonObject o = v.toObject();
        CameraCalibration c;
        c.calibrated = geometry::cameraFromJson(o);
        c.camera = c.calibrated.name;
        const QJsonArray rows = o.value("M_m34_1").toArray();
        if (rows.size() != 3)
            throw Error(
                QStringLiteral("line-grid calibration: %1 M_m34_1 must have 3 rows").arg(c.camera));
        for (int r = 0; r < 3; ++r) {
            const QJsonArray row = rows[r].toArray();
            if (row.size() != 4)
                throw Error(
                    QStringLiteral("line-grid calibration: %1 M_m34_1 row %2 must have 4 numbers")
                        .arg(c.camera)
                        .arg(r + 1));
            for (int k = 0; k < 4; ++k) c.M(r, k) = row[k].toDouble();
        }
        c.rms_px = o.value("rms_px").toDouble();
        c.max_px = o.value("max_px").toDouble();
        c.linearRms_px = o.value("rms_px_linear").toDouble();
        c.linesDetected = o.value("lines").toInt();
        c.intersectionsDetected = o.value("intersections_detected").toInt();
        c.orthonormalityError = o.value("orthonormality_error").toDouble();
        c.method = o.value("method").toString();
        cal.cameras.push_back(std::move(c));
    }
    return cal;
}

std::optional<ColourCalibration> readSavedColourCalibration(const QString& sessionDir) {
    const QString path =
        QDir(sessionDir).filePath(QStringLiteral("calibration/linegrid_calibration.json"));
    return core::parseJsonObjectFile(
        path, QStringLiteral("calibrate the rig again (the wizard rewrites it)"),
        [&sessionDir](const QJsonObject& saved) {
            ColourCalibration cal = colourCalibrationFromJson(saved);
            cal.session = sessionDir;
            cal.source = QStringLiteral("saved");
            cal.date = saved.value("date").toString();
            return cal;
        });
}

QJsonObject ColourCalibration::toJson() const {
    QJsonArray cams;
    for (const CameraCalibration& c : cameras) {
        QJsonObject o = geometry::toJson(c.calibrated);
        o["rms_px"] = c.rms_px;
        o["max_px"] = c.max_px;
        o["rms_px_linear"] = c.linearRms_px;
        o["lines"] = c.linesDetected;
        o["intersections_detected"] = c.intersectionsDetected;
        o["intersections_matched"] = int(c.matches.size());
        o["orthonormality_error"] = c.orthonormalityError;
        o["M_m34_1"] = geometry::matrixToJson(c.M);
        o["method"] = c.method;
        cams.append(o);
    }
    return QJsonObject{{"rms_px", rms_px}, {"method", "line-grid pattern, 12-parameter matrix (line-grid document §2.2)"},
                       {"cameras", cams}};
}

std::vector<geometry::Camera> sessionCameras(const QString& session) {
    const core::Session s = core::Session::load(session);
    std::vector<geometry::Camera> cams;
    for (const QJsonValue& v : s.json().value("rig").toObject().value("cameras").toArray())
        cams.push_back(geometry::cameraFromJson(v.toObject()));
    if (cams.empty())
        throw Error(QStringLiteral("session '%1' lists no cameras under rig.cameras; it is not a colour-rig capture").arg(session));
    return cams;
}

QString LineGridCalibrationStage::title() const {
    return QCoreApplication::translate("Stages", "Line-grid calibration");
}

QString LineGridCalibrationStage::validate() const {
    if (options_.session.isEmpty()) return QStringLiteral("choose the colour session folder (option 'session')");
    return {};
}

std::shared_ptr<const ColourCalibration> LineGridCalibrationStage::compute(core::StageContext& ctx) const {
    const LineGridStageOptions& o = options_;
    if (o.useSaved) {
        if (auto saved = readSavedColourCalibration(o.session)) {
            // Every rig camera of the capture must have a saved calibration.
            for (const geometry::Camera& c : sessionCameras(o.session)) {
                const bool found =
                    std::any_of(saved->cameras.begin(), saved->cameras.end(),
                                [&](const CameraCalibration& s) { return s.camera == c.name; });
                if (!found)
                    throw Error(
                        QStringLiteral(
                            "camera %1 has no entry in the saved line-grid calibration of %2; "
                            "calibrate the rig again (Ctrl+Shift+K)")
                            .arg(c.name, o.session));
            }
            auto out = std::make_shared<ColourCalibration>(std::move(*saved));
            ctx.report(1.0, out->summary());
            return out;
        }
    }
    const QDir dir(o.session);
    const core::Session s = core::Session::load(o.session);
    const QJsonObject files = s.json().value("files").toObject();
    const QString patternFile = files.value("linegrid_points").toString(QStringLiteral("calibration/linegrid_points.json"));
    const LineGridPattern3d pattern = readLineGridPattern(dir.filePath(patternFile));
    const std::vector<geometry::Camera> cams = sessionCameras(o.session);
    auto out = std::make_shared<ColourCalibration>();
    out->session = o.session;
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < cams.size(); ++i) {
        ctx.throwIfCancelled();
        ctx.report(double(i) / cams.size(), QStringLiteral("calibrating %1").arg(cams[i].name));
        const QString rel = files.value("calibration").toObject().value(cams[i].name).toString(
            QStringLiteral("calibration/linegrid_%1.png").arg(cams[i].name));
        if (!QFileInfo::exists(dir.filePath(rel)))
            throw Error(QStringLiteral("camera %1: the calibration image '%2' is missing; capture the "
                                       "line-grid pattern with every camera")
                            .arg(cams[i].name, rel));
        const io::RgbImage img = io::readRgbImage(dir.filePath(rel));
        const GridDetection det = detectLineGrid(img, o, cams[i].name);
        CameraCalibration cal = calibrateCamera(det, pattern, cams[i], o);
        sum += cal.rms_px * cal.rms_px * double(cal.matches.size());
        n += cal.matches.size();
        out->cameras.push_back(std::move(cal));
    }
    out->rms_px = n ? std::sqrt(sum / double(n)) : 0.0;
    out->source = QStringLiteral("images");
    ctx.report(1.0, out->summary());
    return out;
}

}  // namespace pedis::calibration
