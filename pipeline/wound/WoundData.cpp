#include "wound/WoundData.h"
#include "core/SessionFiles.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/JsonFile.h"

namespace pedis::wound {
namespace {

QJsonArray numbers(const std::vector<double>& v) {
    QJsonArray a;
    for (double x : v) a.append(x);
    return a;
}

}  // namespace

QString CameraCalibration::summary() const {
    return QStringLiteral("camera %1x%2 px, fx %3 px, rms %4 px from %5 photos")
        .arg(intrinsics.width).arg(intrinsics.height).arg(intrinsics.fx, 0, 'f', 1)
        .arg(rms_px, 0, 'f', 3).arg(images.size());
}

QJsonObject toJson(const CameraCalibration& c) {
    geometry::Camera cam;
    cam.name = c.camera.isEmpty() ? QStringLiteral("phone") : c.camera;
    cam.serial = QStringLiteral("chessboard-calibrated");
    cam.intrinsics = c.intrinsics;
    QJsonObject json = geometry::toJson(cam);
    json["calibration"] = QJsonObject{
        {"method", "chessboard (OpenCV findChessboardCorners, cornerSubPix, calibrateCamera)"},
        {"rms_px", c.rms_px},
        {"per_view_rms_px", numbers(c.perViewRms_px)},
        {"images", QJsonArray::fromStringList(c.images)},
        {"rejected", QJsonArray::fromStringList(c.rejected)},
        {"pattern", QJsonObject{{"inner_corners", QJsonArray{c.cols, c.rows}}, {"square_mm", c.square_mm}}},
    };
    if (!c.calibratedUtc.isEmpty()) {
        QJsonObject cal = json["calibration"].toObject();
        cal["calibrated_utc"] = c.calibratedUtc;
        json["calibration"] = cal;
    }
    return json;
}

CameraCalibration calibrationFromJson(const QJsonObject& json) {
    CameraCalibration c;
    const geometry::Camera camera = geometry::cameraFromJson(json);
    c.intrinsics = camera.intrinsics;
    if (!camera.name.isEmpty()) c.camera = camera.name;
    const QJsonObject cal = json.value("calibration").toObject();
    c.rms_px = cal.value("rms_px").toDouble();
    c.calibratedUtc = cal.value("calibrated_utc").toString();
    for (const auto& v : cal.value("per_view_rms_px").toArray()) c.perViewRms_px.push_back(v.toDouble());
    for (const auto& v : cal.value("images").toArray()) c.images << v.toString();
    for (const auto& v : cal.value("rejected").toArray()) c.rejected << v.toString();
    const QJsonObject pattern = cal.value("pattern").toObject();
    const QJsonArray inner = pattern.value("inner_corners").toArray();
    if (inner.size() == 2) {
        c.cols = inner[0].toInt();
        c.rows = inner[1].toInt();
    }
    c.square_mm = pattern.value("square_mm").toDouble(10);
    if (c.intrinsics.fx <= 0 || c.intrinsics.fy <= 0)
        throw Error(QStringLiteral("camera file: fx_px and fy_px must be positive"));
    return c;
}

CameraCalibration readCameraFile(const QString& path) {
    CameraCalibration c = calibrationFromJson(core::readRequiredJsonObjectFile(
        path, QStringLiteral("the camera file cannot be read: check its path, or calibrate the "
                             "phone again (chessboard)")));
    c.source = QFileInfo(path).absoluteFilePath();
    return c;
}

void writeCameraFile(const CameraCalibration& c, const QString& path) {
    writeFileAtomically(path, QJsonDocument(toJson(c)).toJson(QJsonDocument::Indented));
}

Eigen::Isometry3d TwoViewReconstruction::pose(int k) const {
    if (k == 0) return Eigen::Isometry3d::Identity();
    if (k == 1) return T_camera2_camera1;
    return extraViews.at(std::size_t(k - 2)).T_camera_camera1;
}

Eigen::Vector2d TwoViewReconstruction::pixel(int k, std::size_t i) const {
    if (k == 0) return pixels1.at(i);
    if (k == 1) return pixels2.at(i);
    const auto& v = pixelsExtra.at(std::size_t(k - 2));
    return i < v.size() ? v[i] : Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
}

void TwoViewReconstruction::computeViewResiduals() {
    const Eigen::Matrix3d K = intrinsics.K();
    viewResiduals.assign(std::size_t(viewCount()), ViewResidual{});
    for (int k = 0; k < viewCount(); ++k) {
        const Eigen::Isometry3d T = pose(k);
        double sq = 0;
        int n = 0;
        for (std::size_t i = 0; i < points_camera1.size(); ++i) {
            const Eigen::Vector2d x = pixel(k, i);
            if (!x.allFinite()) continue;
            sq += ((K * (T * points_camera1[i])).hnormalized() - x).squaredNorm();
            ++n;
        }
        viewResiduals[std::size_t(k)] = {n, n ? std::sqrt(sq / n) : 0.0};
    }
}

QJsonObject BundleReport::toJson() const {
    QJsonObject j{{"run", run}, {"note", note}};
    if (run) {
        j["photos"] = photos;
        j["points"] = points;
        j["observations"] = observations;
        j["iterations"] = iterations;
        j["initial_rms_px"] = initialRms_px;
        j["final_rms_px"] = finalRms_px;
        j["dropped_observations"] = droppedObservations;
        j["removed_points"] = removedPoints;
    }
    return j;
}

QJsonObject TwoViewReconstruction::statsJson() const {
    QJsonArray views;
    for (int k = 0; k < int(viewResiduals.size()); ++k) {
        QJsonObject v{{"photo", k + 1}, {"points", viewResiduals[std::size_t(k)].points},
                      {"rms_px", viewResiduals[std::size_t(k)].rms_px}};
        if (k >= 2 && k - 2 < int(extraViews.size())) {
            const ExtraView& e = extraViews[std::size_t(k - 2)];
            v["tracked"] = e.tracked;
            v["pnp_inliers"] = e.inliers;
        }
        if (k > 0 && k < viewCount()) v["T_camera_camera1"] = geometry::matrixToJson(pose(k).matrix());
        views.append(v);
    }
    QJsonArray surface;
    for (int k = 0; k < viewCount(); ++k)
        if (surfacePhotos.empty() || std::count(surfacePhotos.begin(), surfacePhotos.end(), k + 1))
            surface.append(k + 1);
    return QJsonObject{{"photos", viewCount()},
                       {"views", views},
                       {"bundle_adjustment", bundle.toJson()},
                       {"surface_photos", surface},
                       {"corners", corners},
                       {"tracked", tracked},
                       {"inliers", inliers},
                       {"dense_points", densePoints},
                       {"dense_corners", denseCorners},
                       {"dense_tracked", denseTracked},
                       {"dense_epipolar", denseEpipolar},
                       {"triangulated", triangulated},
                       {"stereo_points", stereoPoints},
                       {"rotation_deg", rotationDeg},
                       {"median_parallax_deg", medianParallaxDeg},
                       {"reprojection_rms_px", reprojectionRms_px},
                       {"essential", essentialMethod},
                       {"scale_factor", scaleFactor},
                       {"marker_side_spread", markerSideSpread},
                       {"pose_difference_deg", poseDifferenceDeg},
                       {"marker_side_measured", markerSideMeasured},
                       {"T_camera2_camera1", geometry::matrixToJson(T_camera2_camera1.matrix())}};
}

QString TwoViewReconstruction::summary() const {
    return QStringLiteral("%1 points (%2), %3 inliers, rotation %4 deg")
        .arg(points_camera1.size())
        .arg(metric() ? QStringLiteral("mm, scale from the marker") : QStringLiteral("relative units"))
        .arg(inliers).arg(rotationDeg, 0, 'f', 1);
}

QJsonObject WoundMeasurements::toJson() const {
    QJsonObject j{{"scale_source", metric ? "marker" : "none"},
                  {"relative", QJsonObject{{"length_to_width", lengthToWidth},
                                           {"depth_to_length", depthToLength}}},
                  {"reconstruction", reconstruction}};
    if (!metric) {
        j["message"] = message;
        return j;
    }
    j["area_cm2"] = area_cm2;
    j["perimeter_mm"] = perimeter_mm;
    j["length_mm"] = length_mm;
    j["width_mm"] = width_mm;
    j["max_depth_mm"] = maxDepth_mm;
    j["volume_cm3"] = volume_cm3;
    j["lw_cm2"] = lw_cm2;
    j["kundin_area_cm2"] = kundin_cm2;
    j["bed_area_cm2"] = bedArea_cm2;
    j["reference_rms_mm"] = referenceRms_mm;
    return j;
}

QString WoundMeasurements::summary() const {
    if (!metric) return QStringLiteral("relative shape only: ") + message;
    return QStringLiteral("area %1 cm2, depth %2 mm, volume %3 cm3, %4 x %5 mm")
        .arg(area_cm2, 0, 'f', 2).arg(maxDepth_mm, 0, 'f', 1).arg(volume_cm3, 0, 'f', 2)
        .arg(length_mm, 0, 'f', 1).arg(width_mm, 0, 'f', 1);
}

WoundSessionFiles readWoundSession(const QString& folder) {
    const QDir dir(folder);
    const QJsonObject s = core::readRequiredJsonObjectFile(
        dir.filePath("session.json"),
        QStringLiteral("the wound session cannot be read: check that the folder is a wound capture"));
    WoundSessionFiles w;
    w.folder = QFileInfo(folder).absoluteFilePath();
    const QJsonObject capture = s.value("capture").toObject();
    for (const auto& p : capture.value("photos").toArray()) {
        const QString file = p.isObject() ? p.toObject().value("file").toString() : p.toString();
        if (file.isEmpty()) continue;
        w.photos << dir.absoluteFilePath(file);
        w.photoCameras << (p.isObject() ? p.toObject().value("camera").toString() : QString());
    }
    // The rig's cameras (their recorded intrinsics), to check a camera file against the photos.
    for (const auto& c : s.value("rig").toObject().value("cameras").toArray()) {
        const QJsonObject o = c.toObject();
        if (o.value("name").toString().isEmpty() || !o.value("intrinsics").isObject()) continue;
        try {
            w.rigCameras.insert(o.value("name").toString(), geometry::cameraFromJson(o).intrinsics);
        } catch (const Error&) {
            // an incomplete rig entry: nothing to check against
        }
    }
    if (w.photos.size() < 2)
        throw Error(QStringLiteral("wound session '%1' names %2 photo(s); the two-view reconstruction "
                                   "needs two photos of the wound from angles 10-20 degrees apart (§2.3)")
                        .arg(folder).arg(w.photos.size()));
    const QJsonObject cal = capture.value("calibration").toObject();
    const QJsonArray files = cal.value("files").toArray();
    if (!files.isEmpty())
        w.calibrationFolder = QFileInfo(dir.absoluteFilePath(files.first().toString())).absolutePath();
    else if (dir.exists("calibration"))
        w.calibrationFolder = dir.absoluteFilePath("calibration");
    const QJsonArray inner = cal.value("inner_corners").toArray();
    if (inner.size() == 2) {
        w.cols = inner[0].toInt(9);
        w.rows = inner[1].toInt(6);
    }
    w.square_mm = cal.value("square_mm").toDouble(10);
    const QJsonObject marker = capture.value("marker").toObject();
    w.hasMarker = !marker.isEmpty() && marker.value("side_mm").toDouble() > 0;
    if (w.hasMarker) {
        w.markerDictionary = marker.value("dictionary").toString(w.markerDictionary);
        w.markerId = marker.value("id").toInt();
        w.markerSide_mm = marker.value("side_mm").toDouble();
    }
    const QString outline = dir.absoluteFilePath(core::files::kAutomaticOutline);
    if (QFileInfo::exists(outline)) w.outline1 = outline;
    return w;
}

QString differentCamera(const geometry::Intrinsics& calibrated, const WoundSessionFiles& s) {
    for (int i = 0; i < s.photos.size() && i < s.photoCameras.size(); ++i) {
        const auto it = s.rigCameras.find(s.photoCameras[i]);
        if (it == s.rigCameras.end() || it->fx <= 0) continue;
        const geometry::Intrinsics& rig = *it;
        const double df = std::abs(calibrated.fx / rig.fx - 1);
        if (rig.width != calibrated.width || rig.height != calibrated.height || df > 0.05)
            return QStringLiteral("photo %1 was taken with the camera '%2' (%3x%4 px, fx %5 px in session.json) but the "
                                  "calibration is of another camera (%6x%7 px, fx %8 px); calibrate the camera that took "
                                  "the photos (pedis-cli calibrate chessboard) or choose its camera file")
                .arg(i + 1).arg(s.photoCameras[i]).arg(rig.width).arg(rig.height).arg(rig.fx, 0, 'f', 1)
                .arg(calibrated.width).arg(calibrated.height).arg(calibrated.fx, 0, 'f', 1);
    }
    return {};
}

}  // namespace pedis::wound
