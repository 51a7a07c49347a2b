// pedis-cli commands of the colour-camera foot rig (line-grid document).
//
//   pedis-cli carve --images DIR --par FILE_par.txt [--threshold T] [--voxel-size S] --out DIR
//     visual hull of a calibrated image set (Middlebury format): silhouettes by the HSI
//     segmentation (blue background) or, with --threshold, pixels brighter than T in [0, 1] on a
//     dark background, cleaned by the same morphology; carving through every view (full
//     perspective); Hoppe surface. Writes hull.ply, hull.stl, silhouettes/<image>.png,
//     overlays/<image>.png and carve.json {"views", "iou", "iou_min", "voxels", ...}.
#include "CliCommands.h"

#include <QCommandLineParser>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include "colourfoot/HoppeSurface.h"
#include "colourfoot/HsiSegmentation.h"
#include "colourfoot/Middlebury.h"
#include "colourfoot/ProjectionMatrix.h"
#include "colourfoot/VisualHull.h"
#include "core/AtomicFile.h"
#include "core/Error.h"
#include "io/Images.h"
#include "io/MeshIO.h"

namespace pedis::cli {
namespace {

void parseColourArgs(QCommandLineParser& p, const QString& name, const QStringList& args) {
    QStringList full = args;
    full.prepend(QStringLiteral("pedis-cli ") + name);
    if (!p.parse(full)) throw UsageError_{QStringLiteral("%1: %2 (see 'pedis-cli %1 --help')").arg(name, p.errorText())};
}

int cmdCarve(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({"images", "Folder holding the set's images.", "dir"});
    p.addOption({"par", "The set's camera file (Middlebury *_par.txt: name K R t per image).", "file"});
    p.addOption({"threshold", "Silhouettes: grey level above T in [0, 1] is the object (dark background); "
                              "without it the HSI segmentation on a blue background.", "T"});
    p.addOption({"voxel-size", "Voxel edge in the set's unit (default: 1/200 of the bounding box).", "S"});
    p.addOption({"out", "Output folder.", "dir"});
    p.addOption({"json", "Print carve.json."});
    parseColourArgs(p, "carve", args);
    if (!p.isSet("images") || !p.isSet("par") || !p.isSet("out"))
        throw UsageError_{QStringLiteral("carve: give --images DIR, --par FILE_par.txt and --out DIR")};
    bool ok = true;
    const double threshold = p.isSet("threshold") ? p.value("threshold").toDouble(&ok) : -1;
    if (!ok || (p.isSet("threshold") && (threshold < 0 || threshold > 1)))
        throw UsageError_{QStringLiteral("carve: --threshold must be a grey level in [0, 1]")};
    const double voxelArg = p.isSet("voxel-size") ? p.value("voxel-size").toDouble(&ok) : 0;
    if (!ok || (p.isSet("voxel-size") && !(voxelArg > 0)))
        throw UsageError_{QStringLiteral("carve: --voxel-size must be a positive number")};

    QElapsedTimer timer;
    timer.start();
    const std::vector<colourfoot::ParCamera> cams = colourfoot::readMiddleburyPar(p.value("par"));
    const QDir images(p.value("images")), out(p.value("out"));
    if (!QDir().mkpath(out.filePath("silhouettes")) || !QDir().mkpath(out.filePath("overlays")))
        throw Error(QStringLiteral("cannot create the output folder '%1'; check the path and that you may write there")
                        .arg(p.value("out")));
    colourfoot::SilhouetteOptions so;
    so.rejectBorderTouch = false;  // imported sets may crop their object (the temple's base) at the border
    std::vector<io::GrayImage> masks;
    masks.reserve(cams.size());
    std::vector<colourfoot::CarveView> views;
    double eq3Worst = 0;
    for (const colourfoot::ParCamera& c : cams) {
        const QString path = images.filePath(c.image);
        if (!QFileInfo::exists(path))
            throw Error(QStringLiteral("camera %1: the image '%2' listed in '%3' is missing").arg(c.image, path, p.value("par")));
        const io::RgbImage img = io::readRgbImage(path);
        masks.push_back(threshold >= 0 ? colourfoot::segmentBrightness(img, threshold, so, c.image)
                                       : colourfoot::segmentHsi(img, so, c.image));
        const QString base = QFileInfo(c.image).completeBaseName() + ".png";
        io::writePng(out.filePath("silhouettes/" + base), masks.back());
        io::writePng(out.filePath("overlays/" + base), colourfoot::silhouetteOverlay(img, masks.back()));
        // Eq. 3 on P = K [R | t] must give K, R and t back.
        const colourfoot::DecomposedProjection d = colourfoot::decomposeProjection(c.P());
        eq3Worst = std::max({eq3Worst, (d.K - c.K).norm() / c.K.norm(), (d.R_camera_world - c.R_camera_world).norm(),
                             (d.t_camera_world_mm - c.t_camera_world).norm() / std::max(1e-12, c.t_camera_world.norm())});
    }
    for (std::size_t i = 0; i < cams.size(); ++i) views.push_back({cams[i].image, cams[i].P(), &masks[i]});
    const Eigen::AlignedBox3d box = colourfoot::silhouetteBoundingVolume(views);
    const double voxel = voxelArg > 0 ? voxelArg : box.sizes().maxCoeff() / 200;
    QElapsedTimer carveTimer;
    carveTimer.start();
    colourfoot::HullData hull;
    hull.grid = colourfoot::carveVolume(views, box, voxel);
    hull.carve_s = carveTimer.elapsed() / 1000.0;
    const geometry::TriangleMesh voxels = colourfoot::voxelBoundaryMesh(hull.grid);
    for (std::size_t i = 0; i < views.size(); ++i) {
        hull.cameras.push_back(views[i].camera);
        hull.iou.push_back(colourfoot::maskIoU(colourfoot::projectMeshMask(voxels, views[i].M, masks[i].width, masks[i].height), masks[i]));
    }
    colourfoot::HoppeOptions ho;
    ho.sampleSpacing_mm = voxel;
    ho.clampToPlatform = false;
    std::vector<std::size_t> sizes;
    const std::vector<int> labels = colourfoot::labelComponents(hull.grid, &sizes);
    const geometry::TriangleMesh mesh = colourfoot::hoppeSurface(colourfoot::surfacePoints(hull.grid, &labels, 1), ho);
    io::writeMesh(mesh, out.filePath("hull.ply"));
    io::writeMesh(mesh, out.filePath("hull.stl"));
    io::writeMesh(voxels, out.filePath("hull_voxels.ply"));
    QJsonObject json = hull.toJson();
    json["eq3_max_relative_error"] = eq3Worst;
    json["images"] = p.value("images");
    json["silhouettes"] = threshold >= 0 ? QStringLiteral("grey level > %1, opening + reconstruction by dilation").arg(threshold)
                                         : QStringLiteral("HSI background segmentation");
    json["bounding_box"] = QJsonObject{{"min", QJsonArray{box.min().x(), box.min().y(), box.min().z()}},
                                       {"max", QJsonArray{box.max().x(), box.max().y(), box.max().z()}}};
    json["mesh_triangles"] = int(mesh.triangles.size());
    json["total_s"] = timer.elapsed() / 1000.0;
    const QByteArray bytes = QJsonDocument(json).toJson(QJsonDocument::Indented);
    writeFileAtomically(out.filePath("carve.json"), bytes);
    if (p.isSet("json")) {
        printLine(QString::fromUtf8(bytes).trimmed());
    } else {
        printLine(QStringLiteral("%1 views, %2 voxels of %3, IoU min %4, eq. 3 max relative error %5, carving %6 s; written to %7")
                      .arg(views.size())
                      .arg(hull.grid.count())
                      .arg(voxel, 0, 'g', 4)
                      .arg(json["iou_min"].toDouble(), 0, 'f', 4)
                      .arg(eq3Worst, 0, 'g', 3)
                      .arg(hull.carve_s, 0, 'f', 2)
                      .arg(p.value("out")));
    }
    return Success;
}

}  // namespace

QList<Command> colourFootCommands() {
    return {
        {QStringLiteral("carve"), QStringLiteral("Visual hull of a calibrated image set (Middlebury *_par.txt)"),
         QStringLiteral("--images DIR --par FILE_par.txt [--threshold T] [--voxel-size S] --out DIR [--json]"), cmdCarve},
    };
}

}  // namespace pedis::cli
