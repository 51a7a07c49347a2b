// pedis-cli commands of the colour-camera foot rig (line-grid document).
//
//   pedis-cli carve --images DIR --par FILE_par.txt [--threshold T] [--voxel-size S] --out DIR
//     visual hull of a calibrated image set (Middlebury format): silhouettes by the HSI
//     segmentation (blue background) or, with --threshold, pixels brighter than T in [0, 1] on a
//     dark background, cleaned by the same morphology; carving through every view (full
//     perspective); Hoppe surface. Writes hull.ply, hull.stl, silhouettes/<image>.png,
//     overlays/<image>.png, reprojection/<image>.png (grey: silhouette and hull; red: silhouette
//     only; blue: hull only) and carve.json {"views", "iou", "iou_min", "voxels", ...}.
#include "CliCommands.h"
#include "OutputFolder.h"

#include <QCommandLineParser>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include "surface/HoppeSurface.h"
#include "segmentation/HsiSegmentation.h"
#include "io/Middlebury.h"
#include "geometry/ProjectionMatrix.h"
#include "reconstruction/colour/VisualHull.h"
#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/Pipeline.h"
#include "core/Progress.h"
#include "io/Images.h"
#include "io/MeshIO.h"

namespace pedis::cli {
namespace {

// The carving mask of a grey-threshold view: the silhouette plus the undecided pixels (grey
// level above `below`, outside the silhouette), which must not carve.
io::GrayImage withUndecided(const io::GrayImage& silhouette, const io::RgbImage& img, double below) {
    io::GrayImage m = silhouette;
    for (int v = 0; v < img.height; ++v)
        for (int u = 0; u < img.width; ++u) {
            const double g = img.channels == 3 ? (img.at(u, v, 0) + img.at(u, v, 1) + img.at(u, v, 2)) / (3 * 255.0)
                                               : img.at(u, v, 0) / 255.0;
            if (g > below) m.pixels[std::size_t(v) * img.width + u] = 255;
        }
    return m;
}

constexpr int kMinView_px = 16;  // smaller images carve nothing meaningful (issue 18: 1x1 photos)

int cmdCarve(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({"images", "Folder holding the set's images.", "dir"});
    p.addOption({"par", "The set's camera file (Middlebury *_par.txt: name K R t per image).", "file"});
    p.addOption({"threshold", "Silhouettes: grey level above T in [0, 1] is the object (dark background); "
                              "without it the HSI segmentation on a blue background.", "T"});
    p.addOption({"voxel-size", "Voxel edge in the set's unit (default: 1/200 of the bounding box).", "S"});
    p.addOption({"background-below", "With --threshold: pixels darker than B are background; those between B and T "
                                     "outside the silhouette (shadowed object, lit cloth) are undecided: they carve "
                                     "nothing and count in no IoU (default T/2).", "B"});
    p.addOption({"tolerance", "Views that may see a kept voxel outside their silhouette (default 0).", "K"});
    p.addOption({"out", "Output folder.", "dir"});
    p.addOption({"json", "Print carve.json."});
    parseOrThrow(p, "carve", args);
    if (!p.isSet("images") || !p.isSet("par") || !p.isSet("out"))
        throw UsageError_{QStringLiteral("carve: give --images DIR, --par FILE_par.txt and --out DIR")};
    bool ok = true;
    const double threshold = p.isSet("threshold") ? p.value("threshold").toDouble(&ok) : -1;
    if (!ok || (p.isSet("threshold") && (threshold < 0 || threshold > 1)))
        throw UsageError_{QStringLiteral("carve: --threshold must be a grey level in [0, 1]")};
    const double voxelArg = p.isSet("voxel-size") ? p.value("voxel-size").toDouble(&ok) : 0;
    if (!ok || (p.isSet("voxel-size") && !(voxelArg > 0)))
        throw UsageError_{QStringLiteral("carve: --voxel-size must be a positive number")};

    const double backgroundBelow = p.isSet("background-below") ? p.value("background-below").toDouble(&ok) : threshold / 2;
    if (!ok || (p.isSet("background-below") && (threshold < 0 || backgroundBelow < 0 || backgroundBelow > threshold)))
        throw UsageError_{QStringLiteral("carve: --background-below goes with --threshold T and must lie in [0, T]")};
    const int tolerance = p.isSet("tolerance") ? p.value("tolerance").toInt(&ok) : 0;
    if (!ok || tolerance < 0) throw UsageError_{QStringLiteral("carve: --tolerance must be a whole number of views, 0 or more")};
    // --out checked before any work; every file staged and moved into place only when the
    // whole carve succeeded: a failed carve writes nothing (issue 18).
    OutputFolder outFolder(p.value("out"));
    QElapsedTimer timer;
    timer.start();
    const std::vector<io::ParCamera> cams = io::readMiddleburyPar(p.value("par"));
    const QDir images(p.value("images")), out(outFolder.path());
    if (!QDir().mkpath(out.filePath("silhouettes")) || !QDir().mkpath(out.filePath("overlays")))
        throw Error(QStringLiteral("cannot create the output folder '%1'; check the path and that you may write there")
                        .arg(p.value("out")));
    segmentation::SilhouetteOptions so;
    so.rejectBorderTouch = false;  // imported sets may crop their object (the temple's base) at the border
    std::vector<io::GrayImage> masks, carveMasks;
    masks.reserve(cams.size());
    carveMasks.reserve(cams.size());
    std::vector<reconstruction::CarveView> views;
    double eq3Worst = 0;
    for (const io::ParCamera& c : cams) {
        const QString path = images.filePath(c.image);
        if (!QFileInfo::exists(path))
            throw Error(QStringLiteral("camera %1: the image '%2' listed in '%3' is missing").arg(c.image, path, p.value("par")));
        const io::RgbImage img = io::readRgbImage(path);
        if (img.width < kMinView_px || img.height < kMinView_px)
            throw Error(QStringLiteral("camera %1: the image '%2' is %3 x %4 px; a view needs at least %5 x %5 px")
                            .arg(c.image, path)
                            .arg(img.width)
                            .arg(img.height)
                            .arg(kMinView_px));
        masks.push_back(threshold >= 0 ? segmentation::segmentBrightness(img, threshold, so, c.image)
                                       : segmentation::segmentHsi(img, so, c.image));
        carveMasks.push_back(threshold >= 0 ? withUndecided(masks.back(), img, backgroundBelow) : masks.back());
        const QString base = QFileInfo(c.image).completeBaseName() + ".png";
        io::writePng(out.filePath("silhouettes/" + base), masks.back());
        io::writePng(out.filePath("overlays/" + base), segmentation::silhouetteOverlay(img, masks.back()));
        // Eq. 3 on P = K [R | t] must give K, R and t back.
        const geometry::DecomposedProjection d = geometry::decomposeProjection(c.P());
        eq3Worst = std::max({eq3Worst, (d.K - c.K).norm() / c.K.norm(), (d.R_camera_world - c.R_camera_world).norm(),
                             (d.t_camera_world_mm - c.t_camera_world).norm() / std::max(1e-12, c.t_camera_world.norm())});
    }
    for (std::size_t i = 0; i < cams.size(); ++i) views.push_back({cams[i].image, cams[i].P(), &carveMasks[i]});
    // The carve and the surface borrow the stages' pool's threads (as the stages do).
    core::CallbackProgress onPool({}, {}, core::Pipeline::defaultPool());
    const Eigen::AlignedBox3d box = reconstruction::silhouetteBoundingVolume(views, 2, onPool);
    const double voxel = voxelArg > 0 ? voxelArg : box.sizes().maxCoeff() / 200;
    QElapsedTimer carveTimer;
    carveTimer.start();
    reconstruction::HullData hull;
    hull.grid = reconstruction::carveVolume(views, box, voxel, std::numeric_limits<double>::quiet_NaN(), tolerance,
                                            onPool);
    hull.carve_s = carveTimer.elapsed() / 1000.0;
    const geometry::TriangleMesh voxels = reconstruction::voxelBoundaryMesh(hull.grid);
    // The hull's surface: the occupancy contoured halfway between kept and carved voxel centres.
    const geometry::TriangleMesh surface = surface::occupancySurface(hull.grid);
    QJsonArray strictIou;
    if (!QDir().mkpath(out.filePath("reprojection")))
        throw Error(QStringLiteral("cannot create '%1/reprojection'; check that you may write there").arg(p.value("out")));
    for (std::size_t i = 0; i < views.size(); ++i) {
        hull.cameras.push_back(views[i].camera);
        const io::GrayImage hullMask = reconstruction::projectMeshMask(surface, views[i].M, masks[i].width, masks[i].height);
        // IoU over the pixels the view decides: undecided ones (neither silhouette nor
        // background) count for neither.
        std::size_t inter = 0, uni = 0;
        for (std::size_t k = 0; k < masks[i].pixels.size(); ++k) {
            const bool a = masks[i].pixels[k] != 0, b = hullMask.pixels[k] != 0;
            if (!a && carveMasks[i].pixels[k]) continue;
            inter += a && b;
            uni += a || b;
        }
        hull.iou.push_back(uni ? double(inter) / double(uni) : 1.0);
        strictIou.append(segmentation::maskIoU(hullMask, masks[i]));
        // Grey: both; red: silhouette only (carved away by another view); blue: hull only.
        io::RgbImage diff;
        diff.width = masks[i].width;
        diff.height = masks[i].height;
        diff.channels = 3;
        diff.pixels.assign(std::size_t(diff.width) * diff.height * 3, 0);
        for (std::size_t k = 0; k < masks[i].pixels.size(); ++k) {
            const bool a = masks[i].pixels[k] != 0, b = hullMask.pixels[k] != 0;
            if (a && b) diff.pixels[3 * k] = diff.pixels[3 * k + 1] = diff.pixels[3 * k + 2] = 160;
            else if (a) diff.pixels[3 * k] = 255;
            else if (b) diff.pixels[3 * k + 2] = 255;
        }
        io::writePng(out.filePath("reprojection/" + QFileInfo(views[i].camera).completeBaseName() + ".png"), diff);
    }
    surface::HoppeOptions ho;
    ho.sampleSpacing_mm = voxel;
    ho.clampToPlatform = false;
    std::vector<std::size_t> sizes;
    const std::vector<int> labels = reconstruction::labelComponents(hull.grid, &sizes);
    const geometry::TriangleMesh mesh =
        surface::hoppeSurface(reconstruction::surfacePoints(hull.grid, &labels, 1), ho, onPool);
    io::writeMesh(mesh, out.filePath("hull.ply"));
    io::writeMesh(mesh, out.filePath("hull.stl"));
    io::writeMesh(voxels, out.filePath("hull_voxels.ply"));
    QJsonObject json = hull.toJson();
    json["eq3_max_relative_error"] = eq3Worst;
    json["iou_against_silhouette"] = strictIou;  // undecided pixels counted as background
    json["iou_surface"] = QStringLiteral("occupancy contour at 0.5 (halfway between kept and carved voxel centres)");
    if (threshold >= 0) json["background_below"] = backgroundBelow;
    json["tolerance"] = tolerance;
    json["images"] = p.value("images");
    json["silhouettes"] = threshold >= 0 ? QStringLiteral("grey level > %1, opening + reconstruction by dilation").arg(threshold)
                                         : QStringLiteral("HSI background segmentation");
    json["bounding_box"] = QJsonObject{{"min", QJsonArray{box.min().x(), box.min().y(), box.min().z()}},
                                       {"max", QJsonArray{box.max().x(), box.max().y(), box.max().z()}}};
    json["mesh_triangles"] = int(mesh.triangles.size());
    json["total_s"] = timer.elapsed() / 1000.0;
    const QByteArray bytes = QJsonDocument(json).toJson(QJsonDocument::Indented);
    writeFileAtomically(out.filePath("carve.json"), bytes);
    outFolder.commit();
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
