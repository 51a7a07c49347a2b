// pedis-cli commands of the wound's 3D reconstruction and measurement (ulcer document ch. 2-3):
//   pedis-cli calibrate chessboard --images DIR [--squares-mm 10] [--cols 9 --rows 6] --out camera.json
//   pedis-cli measure-wound --session DIR [--camera camera.json] --out DIR [--set stage.key=value]... [--json]
// Listed by woundCommands() (WoundCommands.cpp).
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <optional>

#include "CliCommands.h"
#include "OutputFolder.h"
#include "core/Error.h"
#include "core/Pipeline.h"
#include "calibration/chessboard/ChessboardCalibration.h"
#include "wound/WoundData.h"
#include "workflows/StageIds.h"
#include "workflows/Results.h"
#include "workflows/Workflows.h"

namespace pedis::cli {
namespace {

QString json(const QJsonObject& o) { return QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Indented)).trimmed(); }

int cmdCalibrate(const QStringList& args) {
    QCommandLineParser p;
    p.addPositionalArgument("pattern", "chessboard");
    p.addOption({"images", "Folder of chessboard photos (PNG/JPEG).", "dir"});
    p.addOption({"squares-mm", "Side of a square.", "mm", "10"});
    p.addOption({"cols", "Inner corners along a row.", "n", "9"});
    p.addOption({"rows", "Inner corners along a column.", "n", "6"});
    p.addOption({"k3", "Also estimate the third radial coefficient k3."});
    p.addOption({"fix-aspect-ratio", "Keep fx = fy."});
    p.addOption({"out", "Camera file to write (JSON).", "camera.json"});
    p.addOption({"json", "Print the camera file."});
    parseOrThrow(p, "calibrate", args);
    if (p.positionalArguments() != QStringList{"chessboard"})
        throw UsageError_{QStringLiteral("calibrate: the only pattern is 'chessboard' (pedis-cli calibrate chessboard --images DIR --out camera.json)")};
    if (!p.isSet("images") || !p.isSet("out"))
        throw UsageError_{QStringLiteral("calibrate chessboard: give --images DIR and --out camera.json")};
    checkOutputFile(p.value("out"));  // before any work (issue 18)
    calibration::ChessboardOptions o;
    QVariantMap values{{"images", p.value("images")}, {"square_mm", p.value("squares-mm")},
                       {"cols", p.value("cols")}, {"rows", p.value("rows")},
                       {"k3", p.isSet("k3")}, {"fix_aspect_ratio", p.isSet("fix-aspect-ratio")}};
    if (const QString err = core::applyVariantMap(o, values); !err.isEmpty())
        throw UsageError_{QStringLiteral("calibrate chessboard: ") + err};
    // Photo by photo as the GUI's chessboard wizard: the board found or why not, then each
    // used photo's reprojection error.
    std::vector<calibration::ChessboardDetection> detections;
    for (const QString& photo : calibration::chessboardPhotos(o.images)) {
        calibration::ChessboardDetection d = calibration::detectChessboard(photo, o);
        if (d.width == 0) throw Error(QStringLiteral("calibrate chessboard: ") + d.reason);
        d.photo = photo;
        detections.push_back(std::move(d));
    }
    const wound::CameraCalibration c = calibration::calibrateFromDetections(detections, o);
    wound::writeCameraFile(c, p.value("out"));
    if (p.isSet("json")) {
        printLine(json(wound::toJson(c)));
    } else {
        const auto& k = c.intrinsics;
        printLine(QStringLiteral("%1 of %2 photos used; rms %3 px; fx %4 fy %5 cx %6 cy %7 px; k1 %8 k2 %9 p1 %10 p2 %11 k3 %12")
                      .arg(c.images.size()).arg(c.images.size() + c.rejected.size()).arg(c.rms_px, 0, 'f', 4)
                      .arg(k.fx, 0, 'f', 2).arg(k.fy, 0, 'f', 2).arg(k.cx, 0, 'f', 2).arg(k.cy, 0, 'f', 2)
                      .arg(k.k1, 0, 'g', 5).arg(k.k2, 0, 'g', 5).arg(k.p1, 0, 'g', 5).arg(k.p2, 0, 'g', 5)
                      .arg(k.k3, 0, 'g', 5));
        int used = 0;
        for (const auto& d : detections) {
            const QString name = QFileInfo(d.photo).fileName();
            if (d.found && used < int(c.perViewRms_px.size()))
                printLine(QStringLiteral("  %1: %2 corners, reprojection error %3 px")
                              .arg(name).arg(d.corners_px.size()).arg(c.perViewRms_px[std::size_t(used++)], 0, 'f', 3));
            else
                printLine(QStringLiteral("  %1: board not found: %2").arg(name, d.reason));
        }
        printLine(QStringLiteral("rms %1 px: %2 (threshold %3 px)")
                      .arg(c.rms_px, 0, 'f', 4)
                      .arg(c.rms_px <= calibration::kChessboardPassRms_px ? QStringLiteral("pass") : QStringLiteral("above the threshold"))
                      .arg(calibration::kChessboardPassRms_px));
        printLine(QStringLiteral("camera file written to %1").arg(p.value("out")));
    }
    return Success;
}

int cmdMeasureWound(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({"session", "Wound session folder (session.json kind wound).", "dir"});
    p.addOption({"camera", "Reuse this camera file instead of the session's chessboard photos.", "camera.json"});
    p.addOption({"set", "Stage option, e.g. scale.source=none or two_view.essential=eight_point.", "stage.key=value"});
    p.addOption({"out", "Folder for wound.json, wound_mesh.ply and wound_cloud.ply.", "dir"});
    p.addOption({"json", "Print wound.json."});
    parseOrThrow(p, "measure-wound", args);
    if (!p.isSet("session"))
        throw UsageError_{QStringLiteral("measure-wound: give --session DIR (a wound session folder)")};
    // --out checked before any work; the results staged and moved into place (issue 18).
    std::optional<OutputFolder> outFolder;
    if (p.isSet("out")) outFolder.emplace(p.value("out"));
    core::Pipeline pipeline;
    workflows::buildWorkflow(QStringLiteral("wound"), pipeline);
    const QString session = QFileInfo(p.value("session")).absoluteFilePath();
    for (const auto& [stage, key] : workflows::inputOptions(QStringLiteral("wound")))
        pipeline.setOptions(stage, {{key, session}});
    if (p.isSet("camera")) pipeline.setOptions(workflows::ids::kCalibration, {{"camera_file", p.value("camera")}});
    applyStageAssignments(pipeline, p.values("set"), QStringLiteral("measure-wound"));
    pipeline.run();
    pipeline.waitForFinished();
    throwOnUnfinishedStage(pipeline);
    if (!p.isSet("json"))
        for (const QString& id : pipeline.stageIds())
            printLine(QStringLiteral("%1: %2 (%3 ms)")
                          .arg(id, pipeline.state(id).message)
                          .arg(pipeline.state(id).durationMs));
    // A failed run writes nothing: the results of an earlier good run stay as they were.
    if (outFolder) {
        workflows::writeWoundResults(pipeline, outFolder->path());
        outFolder->commit();
    }
    const auto m = std::dynamic_pointer_cast<const wound::WoundMeasurements>(pipeline.result(workflows::ids::kMeasure));
    if (p.isSet("json")) {
        printLine(json(m->toJson()));
    } else if (!m->metric) {
        printLine(QStringLiteral("relative shape only (no cm2, mm or cm3): ") + m->message);
        printLine(QStringLiteral("length / width %1, depth / length %2").arg(m->lengthToWidth, 0, 'f', 3).arg(m->depthToLength, 0, 'f', 3));
    } else {
        printLine(QStringLiteral("area %1 cm2, perimeter %2 mm, length %3 mm, width %4 mm, max depth %5 mm, volume %6 cm3, "
                                 "L x W %7 cm2, Kundin %8 cm2")
                      .arg(m->area_cm2, 0, 'f', 2).arg(m->perimeter_mm, 0, 'f', 1).arg(m->length_mm, 0, 'f', 1)
                      .arg(m->width_mm, 0, 'f', 1).arg(m->maxDepth_mm, 0, 'f', 2).arg(m->volume_cm3, 0, 'f', 3)
                      .arg(m->lw_cm2, 0, 'f', 2).arg(m->kundin_cm2, 0, 'f', 2));
    }
    return Success;
}

}  // namespace

QList<Command> woundReconstructionCommands() {
    return {
        {"calibrate", "Calibrate a camera from chessboard photos (K, k1 k2 p1 p2 [k3], rms) into a camera file.",
         "chessboard --images DIR [--squares-mm 10] [--cols 9 --rows 6] [--k3] [--fix-aspect-ratio] --out camera.json [--json]",
         cmdCalibrate},
        {"measure-wound", "Wound 3D: calibration, two-view reconstruction, marker scale, mesh, area/depth/volume.",
         "--session DIR [--camera camera.json] [--set stage.key=value]... [--out DIR] [--json]", cmdMeasureWound},
    };
}

}  // namespace pedis::cli
