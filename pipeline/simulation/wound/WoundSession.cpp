#include "simulation/wound/WoundSession.h"
#include "core/SessionFiles.h"

#include <Eigen/Geometry>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/Session.h"
#include "io/Images.h"
#include "simulation/wound/Noise.h"
#include "simulation/wound/WoundPhotos.h"

namespace pedis::simulation::wound {
namespace {

constexpr double kPi = 3.14159265358979323846;

QJsonArray toArray(const Eigen::Vector3d& v, double resolution = 0) {
    auto r = [&](double x) { return resolution > 0 ? std::round(x / resolution) * resolution : x; };
    return QJsonArray{r(v.x()), r(v.y()), r(v.z())};
}

}  // namespace

double opticalAxisAngleDeg(const geometry::Camera& a, const geometry::Camera& b) {
    const Eigen::Vector3d za = a.T_world_camera.linear().col(2), zb = b.T_world_camera.linear().col(2);
    return std::acos(std::clamp(za.normalized().dot(zb.normalized()), -1.0, 1.0)) * 180 / kPi;
}

double relativeRotationDeg(const geometry::Camera& a, const geometry::Camera& b) {
    const Eigen::Matrix3d R = a.T_world_camera.linear().transpose() * b.T_world_camera.linear();
    return Eigen::AngleAxisd(R).angle() * 180 / kPi;
}

QJsonObject groundTruthJson(const WoundPhantom& ph, const std::array<geometry::Camera, 2>& cameras,
                            std::uint64_t seed, const std::vector<geometry::Camera>& chessboardCameras) {
    return groundTruthJson(ph, std::vector<geometry::Camera>(cameras.begin(), cameras.end()), seed, chessboardCameras);
}

QJsonObject groundTruthJson(const WoundPhantom& ph, const std::vector<geometry::Camera>& cameras,
                            std::uint64_t seed, const std::vector<geometry::Camera>& chessboardCameras) {
    const WoundGroundTruth& g = ph.groundTruth();
    const MarkerGeometry& m = ph.marker();
    QJsonArray corners;
    for (const auto& c : m.corners_mm) corners.append(toArray(c));
    QJsonArray cams;
    for (int i = 0; i < int(cameras.size()); ++i) {
        QJsonObject c = geometry::toJson(cameras[std::size_t(i)]);
        c["photo"] = core::files::woundPhoto(int(i) + 1, QStringLiteral("jpg"));
        c["outline_mask"] = core::files::outlineMask(int(i) + 1);
        c["tissue_mask"] = core::files::tissueMask(int(i) + 1);
        c["distance_to_wound_mm"] =
            (cameras[std::size_t(i)].T_world_camera.translation() - ph.woundCentre()).norm();
        cams.append(c);
    }
    QJsonArray boards;
    for (std::size_t i = 0; i < chessboardCameras.size(); ++i) {
        QJsonObject c = geometry::toJson(chessboardCameras[i]);
        c["photo"] = core::files::chessboardPhoto(int(i) + 1);
        boards.append(c);
    }
    const ChessboardTarget target;
    QJsonArray outline;
    for (const auto& p : ph.outlineWorld()) outline.append(toArray(p, 1e-4));
    return QJsonObject{
        {"scale_source", "marker"},
        {"area_cm2", g.area_cm2},
        {"perimeter_mm", g.perimeter_mm},
        {"length_mm", g.length_mm},
        {"width_mm", g.width_mm},
        {"max_depth_mm", g.max_depth_mm},
        {"volume_cm3", g.volume_cm3},
        {"kundin_area_cm2", g.kundin_area_cm2},
        {"tissue", QJsonObject{{"granulation", g.granulation},
                               {"slough", g.slough},
                               {"necrosis", g.necrosis},
                               {"other", g.other}}},
        {"wbp_tissue", g.wbp_tissue},
        {"marker", QJsonObject{{"dictionary", m.dictionary},
                               {"id", m.id},
                               {"side_mm", m.side_mm},
                               {"border_mm", m.border_mm},
                               {"corners_world_mm", corners},
                               {"corner_order", "top-left, top-right, bottom-right, bottom-left "
                                                "of the marker image (cv::aruco)"},
                               {"centre_world_mm", toArray(m.centre_mm)},
                               {"normal_world", toArray(m.normal)},
                               {"flat", true}}},
        {"cameras", cams},
        {"calibration",
         QJsonObject{{"target", QJsonObject{{"pattern", "chessboard"},
                                            {"inner_corners", QJsonArray{target.innerColumns, target.innerRows}},
                                            {"square_mm", target.square_mm},
                                            {"margin_mm", target.margin_mm},
                                            {"placement", "world plane Y = 0, centred at the origin, "
                                                          "columns along +X, rows along +Z"}}},
                     {"cameras", boards}}},
        {"photo_axis_angle_deg", opticalAxisAngleDeg(cameras[0], cameras[1])},
        {"photo_relative_rotation_deg", relativeRotationDeg(cameras[0], cameras[1])},
        {"bed_area_cm2", g.bed_area_cm2},
        {"length_endpoints_world_mm", QJsonArray{toArray(g.lengthFrom_mm), toArray(g.lengthTo_mm)}},
        {"width_axis_world", toArray(g.widthAxis)},
        {"deepest_point_world_mm", toArray(g.deepest_mm)},
        {"wound_centre_world_mm", toArray(ph.woundCentre())},
        {"wound_normal_world", toArray(ph.woundNormal())},
        {"outline_world_mm", outline},
        {"tissue_labels", QJsonObject{{"0", "none"},
                                      {"1", "granulation"},
                                      {"2", "slough"},
                                      {"3", "necrosis"},
                                      {"4", "maceration (counted as other)"}}},
        {"skin_tone", ph.skinToneName()},
        {"seed", QString::number(seed)},
        {"frame", "world mm: Y up, Z along the leg from proximal to distal, X = Y x Z; the "
                  "wound is on the anterior (+Y) skin"},
        {"definitions",
         QJsonObject{
             {"area_cm2", "undisturbed skin surface inside the wound edge (planimetric area "
                          "on the 3D surface)"},
             {"bed_area_cm2", "surface of the wound bed itself (floor and walls)"},
             {"perimeter_mm", "length of the wound edge on the skin"},
             {"length_mm", "longest extent: largest distance between two edge points"},
             {"width_mm", "longest extent perpendicular to the length, in the skin's tangent "
                          "plane at the wound centre"},
             {"max_depth_mm", "deepest point of the bed below the peri-wound skin surface "
                              "(the undisturbed leg surface)"},
             {"volume_cm3", "space between the peri-wound reference surface and the bed"},
             {"kundin_area_cm2", "length x width x pi / 4"},
             {"tissue", "shares of the bed's surface area; other = maceration"},
             {"wbp_tissue", "Wound Bed Preparation tissue score: D necrosis present, A 100 % "
                            "granulation, B 50-100 %, C < 50 %"},
             {"outline_world_mm", "the wound edge, a closed polyline on the skin"},
             {"masks", "outline masks: 255 where the wound is seen in the photo; tissue masks: "
                       "tissue_labels per pixel"}}},
    };
}

WoundSessionResult writeWoundSession(const QString& dir, const WoundSimOptions& options, std::uint64_t seed) {
    const auto start = std::chrono::steady_clock::now();
    if (const QString why = options.validate(); !why.isEmpty())
        throw Error(QStringLiteral("simulated wound session: %1").arg(why));
    QDir root(dir);
    if (QFileInfo::exists(root.filePath(core::Session::kFileName)))
        throw Error(QStringLiteral("'%1' already holds a session (%2); choose an empty folder for "
                                   "the simulated wound capture, or remove that session first")
                        .arg(dir, core::Session::kFileName));
    for (const char* sub : {"photos", "calibration", "masks"})
        if (!QDir().mkpath(root.filePath(QLatin1String(sub))))
            throw Error(QStringLiteral("cannot create the folder '%1'; check that '%2' is writable")
                            .arg(root.filePath(QLatin1String(sub)), dir));

    WoundSessionResult result;
    result.folder = QFileInfo(dir).absoluteFilePath();
    auto write = [&](const QString& relative, const QByteArray& bytes) {
        writeFileAtomically(root.filePath(relative), bytes);
        result.files << relative;
    };

    const WoundPhantom phantom(options, seed);
    result.truth = phantom.groundTruth();
    const auto cameras = woundPhotoCameras(phantom, seed, options.photoCount);
    QStringList photos, masks;
    for (int i = 0; i < int(cameras.size()); ++i) {
        const WoundPhoto photo = renderWoundPhoto(phantom, cameras[std::size_t(i)], noise::subSeed(seed, 300 + i));
        const QString name = core::files::woundPhoto(int(i) + 1, QStringLiteral("jpg"));
        write(name, io::encodeJpeg(photo.rgb, options.jpegQuality));
        photos << name;
        const QString outline = core::files::outlineMask(int(i) + 1);
        const QString tissue = core::files::tissueMask(int(i) + 1);
        write(outline, io::encodePng(photo.outlineMask));
        write(tissue, io::encodePng(photo.tissueLabels));
        masks << outline << tissue;
    }
    QStringList boards;
    const auto boardCameras = chessboardCameras(options, seed);
    for (std::size_t i = 0; i < boardCameras.size(); ++i) {
        const io::RgbImage img = renderChessboardPhoto(options, boardCameras[i], noise::subSeed(seed, 400 + i));
        // Phone photos are JPEG, as the camera writes them (a 12 MP noisy PNG is ~18 MB).
        const QString name = core::files::chessboardPhoto(int(i) + 1);
        write(name, io::encodeJpeg(img, options.jpegQuality));
        boards << name;
    }
    write(QStringLiteral("ground_truth.json"),
          QJsonDocument(groundTruthJson(phantom, cameras, seed, boardCameras)).toJson(QJsonDocument::Indented));

    // Reproducible: the same options and seed give a byte-identical session.json.
    core::Session session = core::Session::createReproducible(
        QStringLiteral("wound"), QStringLiteral("sim-wound-%1").arg(seed));
    QJsonObject& doc = session.json();
    const geometry::Camera phone = phoneCamera(options);
    doc["rig"] = QJsonObject{{"name", "simulated phone camera"},
                             {"cameras", QJsonArray{geometry::toJson(phone)}}};
    const ChessboardTarget target;
    QJsonArray photoEntries;
    for (const auto& p : photos) photoEntries.append(QJsonObject{{"file", p}, {"camera", phone.name}});
    doc["capture"] = QJsonObject{
        {"source", "simulation"},
        {"simulator", "pedis_sim_wound"},
        {"seed", QString::number(seed)},
        {"photos", photoEntries},
        {"photo_format", "jpeg"},
        {"jpeg_quality", options.jpegQuality},
        {"lighting", "flash beside the lens, ambient room light"},
        {"calibration", QJsonObject{{"pattern", "chessboard"},
                                    {"inner_corners", QJsonArray{target.innerColumns, target.innerRows}},
                                    {"square_mm", target.square_mm},
                                    {"camera", phone.name},
                                    {"files", QJsonArray::fromStringList(boards)}}},
        {"marker", QJsonObject{{"dictionary", phantom.marker().dictionary},
                               {"id", phantom.marker().id},
                               {"side_mm", phantom.marker().side_mm}}},
    };
    doc["files"] = QJsonObject{{"photos", QJsonArray::fromStringList(photos)},
                               {"calibration", QJsonArray::fromStringList(boards)},
                               {"masks", QJsonArray::fromStringList(masks)},
                               {"ground_truth", "ground_truth.json"}};
    QJsonArray outlineMasks, tissueMasks;
    for (int i = 0; i + 1 < int(masks.size()); i += 2) {
        outlineMasks.append(masks[i]);
        tissueMasks.append(masks[i + 1]);
    }
    doc["ground_truth"] = QJsonObject{{"file", "ground_truth.json"},
                                      {"outline_masks", outlineMasks},
                                      {"tissue_masks", tissueMasks}};
    QVariantMap stage = core::toVariantMap(options);
    stage.insert(QStringLiteral("seed"), QString::number(seed));
    session.setStageOptions(QStringLiteral("simulate_wound"), stage);
    session.save(dir);
    result.files << QString::fromLatin1(core::Session::kFileName);
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace pedis::simulation::wound
