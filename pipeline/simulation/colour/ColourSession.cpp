#include "simulation/colour/ColourSession.h"
#include "core/SessionFiles.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>

#include "simulation/colour/ColourRender.h"
#include "segmentation/Hsi.h"
#include "simulation/colour/LineGrid.h"
#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/Session.h"
#include "io/Images.h"
#include "simulation/NominalPose.h"
#include "render/Rasterizer.h"

namespace pedis::simulation::colour {
namespace {

QJsonArray matrix(const Eigen::MatrixXd& m) { return geometry::matrixToJson(m); }
QJsonArray vec(const Eigen::VectorXd& v) {
    QJsonArray a;
    for (int i = 0; i < v.size(); ++i) a.append(v[i]);
    return a;
}
QJsonArray rgb(const std::array<int, 3>& c) { return QJsonArray{c[0], c[1], c[2]}; }

QByteArray jsonBytes(const QJsonObject& o) { return QJsonDocument(o).toJson(QJsonDocument::Indented); }

// A mounting bracket sits within a few mm and a degree or two of the rig drawing: the pose a
// real rig knows before calibration. Deterministic in (seed, camera).
geometry::Camera nominalCamera(const geometry::Camera& exact, int index, const ColourSimOptions& o,
                               std::uint64_t seed) {
    return simulation::nominalCamera(exact, index, o.rigPoseError_mm, o.rigPoseError_deg, seed);
}

}  // namespace

ColourSessionSummary writeColourSession(const QString& dir, const geometry::TriangleMesh& feet,
                                        const ColourSimOptions& o, std::uint64_t seed) {
    const QDir folder(dir);
    if (QFileInfo::exists(folder.filePath(core::Session::kFileName)))
        throw Error(QStringLiteral("'%1' already holds a session (session.json); choose an empty "
                                   "folder for the simulated colour capture")
                        .arg(dir));
    if (feet.empty())
        throw Error(QStringLiteral("cannot simulate the colour capture: the feet mesh has no "
                                   "triangles; load or build the foot phantom first"));
    if (feet.frame != QLatin1String("world"))
        throw Error(QStringLiteral("cannot simulate the colour capture: the feet mesh is in the "
                                   "'%1' frame; place the feet on the platform (world frame) first")
                        .arg(feet.frame));
    if (const QString why = o.validate(); !why.isEmpty())
        throw Error(QStringLiteral("cannot simulate the colour capture: %1").arg(why));
    for (const char* sub : {"frames", "calibration", "ground_truth"})
        if (!QDir().mkpath(folder.filePath(QLatin1String(sub))))
            throw Error(QStringLiteral("cannot create the folder '%1'; check that '%2' is writable")
                            .arg(folder.filePath(QLatin1String(sub)), dir));

    const ColourRig rig = defaultColourRig(o);
    const LineGridPattern pattern = defaultLineGridPattern();
    ColourSessionSummary summary;
    summary.folder = QFileInfo(dir).absoluteFilePath();
    summary.cameraCount = int(rig.cameras.size());
    summary.linegridPointCount = int(pattern.points.size());

    QJsonArray rigCameras, matrices, observations;
    QJsonObject frameFiles, calibrationFiles, silhouetteFiles;
    for (int i = 0; i < int(rig.cameras.size()); ++i) {
        const geometry::Camera& cam = rig.cameras[std::size_t(i)];
        const QString frame = core::files::colourFrame(cam.name);
        const QString silhouette = QStringLiteral("ground_truth/silhouette_%1.png").arg(cam.name);
        const QString grid = core::files::lineGridImage(cam.name);

        const FeetView view = renderFeetView(feet, cam, o, seed, i);
        io::writePng(folder.filePath(frame), view.image);
        io::writePng(folder.filePath(silhouette), view.silhouette);

        const render::RasterFrame gridFrame = render::rasterize(pattern.mesh, cam);
        io::writePng(folder.filePath(grid), renderLineGridView(pattern, cam, o, seed, i, &gridFrame));
        const auto seen = visibleIntersections(pattern, cam, gridFrame);
        summary.visiblePointsPerCamera.push_back(int(seen.size()));
        QJsonArray seenJson;
        for (const GridObservation& s : seen)
            seenJson.append(QJsonObject{{"id", s.pointId}, {"pixel_px", QJsonArray{s.pixel.x(), s.pixel.y()}}});
        observations.append(QJsonObject{{"camera", cam.name}, {"image", grid}, {"visible", seenJson}});

        const Eigen::Isometry3d T_camera_world = cam.T_world_camera.inverse();
        const Eigen::Matrix<double, 3, 4> P = cam.projectionMatrix();
        matrices.append(QJsonObject{
            {"camera", cam.name},
            {"serial", cam.serial},
            {"width_px", cam.intrinsics.width},
            {"height_px", cam.intrinsics.height},
            {"P", matrix(P)},
            {"P_m34_1", matrix(P / P(2, 3))},
            {"K", matrix(cam.intrinsics.K())},
            {"R_camera_world", matrix(T_camera_world.rotation())},
            {"t_camera_world_mm", vec(T_camera_world.translation())},
            {"T_world_camera_mm", matrix(cam.T_world_camera.matrix())},
            {"centre_world_mm", vec(cam.T_world_camera.translation())},
        });
        QJsonObject nominal = geometry::toJson(nominalCamera(cam, i, o, seed));
        nominal["pose_source"] = o.rigPoseError_mm == 0 && o.rigPoseError_deg == 0
                                     ? QStringLiteral("exact (simulation)")
                                     : QStringLiteral("nominal (rig drawing); calibrate with the "
                                                      "line-grid pattern");
        rigCameras.append(nominal);
        frameFiles[cam.name] = frame;
        calibrationFiles[cam.name] = grid;
        silhouetteFiles[cam.name] = silhouette;
    }

    writeFileAtomically(
        folder.filePath(core::files::kLineGridPoints),
        jsonBytes(QJsonObject{
            {"pattern", toJson(pattern)},
            {"pixel_convention",
             "exact pinhole projection P X of each world point; (0, 0) is the centre of the "
             "top-left pixel; only intersections on a face turned towards the camera (cosine "
             ">= 0.3), inside the image and not hidden (z-buffer) are listed"},
            {"cameras", observations},
        }));
    writeFileAtomically(
        folder.filePath("ground_truth/projection_matrices.json"),
        jsonBytes(QJsonObject{
            {"convention",
             "s (u, v, 1)^T = P (X, Y, Z, 1)^T with world mm and pixels ((0, 0) = centre of the "
             "top-left pixel); P = K [R | t], R and t map world to camera (OpenCV axes); "
             "P_m34_1 is P scaled so that m34 = 1 as in the line-grid document's DLT (§2.2.1)"},
            {"cameras", matrices},
        }));

    const geometry::Bounds b = geometry::boundsOf(feet.vertices_mm);
    const segmentation::Hsi bgHsi = segmentation::rgbToHsi8(std::uint8_t(o.backgroundRed), std::uint8_t(o.backgroundGreen),
                                std::uint8_t(o.backgroundBlue));
    const BoothLighting light = boothLighting(o, seed);
    QJsonArray lamps;
    for (const Lamp& l : light.lamps)
        lamps.append(QJsonObject{{"towards", vec(l.towards)}, {"intensity", l.intensity}});

    // Reproducible: the id follows from the seed and no time stamps are written, so the same
    // seed gives a byte-identical session.json as well.
    core::Session session = core::Session::createReproducible(
        QStringLiteral("foot-color"), QStringLiteral("sim-foot-color-%1").arg(seed));
    QJsonObject& doc = session.json();
    doc["rig"] = QJsonObject{
        {"type", "simulated colour rig x5 (line-grid document)"},
        {"pose_error_bound", QJsonObject{{"mm_per_axis", o.rigPoseError_mm}, {"deg", o.rigPoseError_deg}}},
        {"cameras", rigCameras},
    };
    doc["capture"] = QJsonObject{
        {"source", "simulation"},
        {"seed", QString::number(seed)},
        {"simulation_options", QJsonObject::fromVariantMap(core::toVariantMap(o))},
        {"background_srgb", rgb(o.backgroundSrgb())},
        {"background_hsi", QJsonObject{{"hue_deg", bgHsi.hue_deg}, {"saturation", bgHsi.saturation},
                                       {"intensity", bgHsi.intensity}}},
        {"skin_tone", o.skinTone},
        {"skin_srgb", rgb(skinToneSrgb(o.skinTone))},
        {"lighting", QJsonObject{{"model", "ambient + wrapped Lambert (w) per lamp, no shadows"},
                                 {"ambient", light.ambient},
                                 {"wrap", light.wrap},
                                 {"lamps", lamps}}},
        {"platform", "transparent glass at y = 0; the sole camera sees through it"},
        {"feet", QJsonObject{{"frame", feet.frame},
                             {"vertices", int(feet.vertices_mm.size())},
                             {"triangles", int(feet.triangles.size())},
                             {"bounds_min_mm", vec(b.min_mm.cast<double>())},
                             {"bounds_max_mm", vec(b.max_mm.cast<double>())}}},
    };
    doc["files"] = QJsonObject{
        {"frames", frameFiles},
        {"calibration", calibrationFiles},
        {"linegrid_points", core::files::kLineGridPoints},
        {"silhouettes", silhouetteFiles},
        {"projection_matrices", "ground_truth/projection_matrices.json"},
    };
    session.save(dir);  // last: a session.json means the capture is complete
    return summary;
}

}  // namespace pedis::simulation::colour
