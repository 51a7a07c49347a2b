#include "CliCommands.h"
#include "OutputFolder.h"

#include <vtkRenderer.h>

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>
#include <cstdio>
#include <unistd.h>
#include <limits>
#include <optional>

#include "core/Pipeline.h"
#include "core/Session.h"
#include "workflows/StageIds.h"
#include "workflows/StageRegistry.h"
#include "core/Versions.h"
#include "io/CloudFiles.h"
#include "io/CloudIO.h"
#include "io/Images.h"
#include "io/MeshIO.h"
#include "render/OffscreenRenderer.h"
#include "render/VtkConvert.h"
#include "calibration/tower/TowerCalibration.h"
#include "reconstruction/colour/Fusion.h"
#include "simulation/colour/FusionSession.h"
#include "segmentation/HsiSegmentation.h"
#include "calibration/linegrid/LineGridCalibration.h"
#include "reconstruction/colour/SurfaceIoU.h"
#include "reconstruction/colour/VisualHull.h"
#include "core/AtomicFile.h"
#include "measurement/FootReview.h"
#include "measurement/MeasureFootStage.h"
#include "reconstruction/rgbd/DepthClouds.h"
#include "reconstruction/rgbd/FeetRegistration.h"
#include "simulation/RgbdSession.h"
#include "simulation/colour/ColourFeetSession.h"
#include "simulation/wound/WoundSession.h"
#include "surface/MeshStages.h"
#include "workflows/Workflows.h"
#include "workflows/Results.h"
#include "workflows/FootQualityChecks.h"
#include "core/SessionFiles.h"
#include "core/Limits.h"

namespace pedis::cli {
void applyStageAssignments(core::Pipeline& pipeline, const QStringList& assignments, const QString& command) {
    for (const QString& a : assignments) {
        const int dot = int(a.indexOf('.')), eq = int(a.indexOf('='));
        if (dot <= 0 || eq < dot)
            throw UsageError_{QStringLiteral("%1: --set '%2' must look like stage.key=value").arg(command, a)};
        const QString stageId = a.left(dot);
        if (!pipeline.hasStage(stageId))
            throw UsageError_{QStringLiteral("%1: no stage '%2' (stages: %3)")
                                  .arg(command, stageId, pipeline.stageIds().join(", "))};
        if (const QString err = pipeline.setOptions(stageId, {{a.mid(dot + 1, eq - dot - 1), a.mid(eq + 1)}});
            !err.isEmpty())
            throw UsageError_{command + QStringLiteral(": ") + err};
    }
}

void throwOnUnfinishedStage(const core::Pipeline& pipeline) {
    for (const QString& id : pipeline.stageIds()) {
        const core::StageState st = pipeline.state(id);
        if (st.status != core::StageStatus::Done)
            throw Error(QStringLiteral("stage '%1' %2: %3").arg(id, core::statusName(st.status), st.message));
    }
}

void parseOrThrow(QCommandLineParser& parser, const QString& name, const QStringList& args) {
    QStringList full = args;
    full.prepend(QStringLiteral("pedis-cli ") + name);
    if (!parser.parse(full))
        throw UsageError_{QStringLiteral("%1: %2 (see 'pedis-cli %1 --help')")
                              .arg(name, parser.errorText())};
}

namespace {

void out(const QString& text) {
    QTextStream(stdout) << text << Qt::endl;
}

QString jsonText(const QJsonValue& v) {
    return v.isObject() ? QString::fromUtf8(QJsonDocument(v.toObject()).toJson(QJsonDocument::Indented))
                        : QString::fromUtf8(QJsonDocument(v.toArray()).toJson(QJsonDocument::Indented));
}

/// The plausibility flags of a foot result (issue 19 part 6), one warning line each on stderr:
/// the result is written all the same, never silently.
void warnQuality(const measurement::QualityReport& quality) {
    for (const measurement::QualityFlag& f : quality.flags)
        QTextStream(stderr) << QStringLiteral("quality warning: %1 [%2; %3]").arg(f.message, f.code, f.figures())
                            << Qt::endl;
}

/// Sends the process's stdout to stderr while alive (when `active`).
class StdoutToStderr {
public:
    explicit StdoutToStderr(bool active) : saved_(active ? ::dup(1) : -1) {
        if (saved_ >= 0) {
            std::fflush(stdout);
            ::dup2(2, 1);
        }
    }
    ~StdoutToStderr() {
        if (saved_ < 0) return;
        std::fflush(stdout);
        ::dup2(saved_, 1);
        ::close(saved_);
    }
    StdoutToStderr(const StdoutToStderr&) = delete;
    StdoutToStderr& operator=(const StdoutToStderr&) = delete;

private:
    int saved_;
};

int cmdVersion(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({"json", "Print JSON."});
    parseOrThrow(p, "version", args);
    const LibraryVersions v = libraryVersions();
    if (p.isSet("json")) {
        out(jsonText(QJsonObject{{"pedis", v.pedis}, {"qt", v.qt}, {"vtk", v.vtk}, {"pcl", v.pcl},
                                 {"opencv", v.opencv}, {"eigen", v.eigen}}));
        return Success;
    }
    out(QStringLiteral("pedis %1 (Qt %2, VTK %3, PCL %4, OpenCV %5, Eigen %6)")
            .arg(v.pedis, v.qt, v.vtk, v.pcl, v.opencv, v.eigen));
    return Success;
}

QJsonObject specJson(const core::OptionSpec& s) {
    QJsonObject o{{"key", s.key},
                  {"default", QJsonValue::fromVariant(s.defaultValue)},
                  {"unit", s.unit},
                  {"range", core::describeRange(s)},
                  {"doc", s.doc}};
    return o;
}

int cmdStages(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({"json", "Print JSON."});
    parseOrThrow(p, "stages", args);
    QJsonArray all;
    for (const QString& name : workflows::stageTypeNames()) {
        auto stage = workflows::createStage(name);
        QJsonArray options;
        for (const auto& s : stage->optionSchema()) options.append(specJson(s));
        all.append(QJsonObject{{"type", name}, {"title", stage->title()}, {"options", options}});
    }
    if (p.isSet("json")) {
        out(jsonText(all));
        return Success;
    }
    for (const auto& v : all) {
        const QJsonObject o = v.toObject();
        out(QStringLiteral("%1  (%2)").arg(o["type"].toString(), o["title"].toString()));
        for (const auto& ov : o["options"].toArray()) {
            const QJsonObject s = ov.toObject();
            out(QStringLiteral("    %1 = %2   %3   %4")
                    .arg(s["key"].toString(), s["default"].toVariant().toString(),
                         s["range"].toString(), s["doc"].toString()));
        }
    }
    return Success;
}

int cmdWorkflows(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({"json", "Print JSON."});
    parseOrThrow(p, "workflows", args);
    QJsonArray all;
    for (const QString& id : workflows::pipelineIds()) {
        core::Pipeline pipeline;
        workflows::buildWorkflow(id, pipeline);
        all.append(QJsonObject{{"pipeline", id}, {"stages", QJsonArray::fromStringList(pipeline.stageIds())}});
        if (!p.isSet("json")) out(QStringLiteral("%1: %2").arg(id, pipeline.stageIds().join(" -> ")));
    }
    if (p.isSet("json")) out(jsonText(all));
    return Success;
}

/// Renders meshes and clouds (one colour per cloud) headless to `path` (PNG), seen from the
/// front and above, framed to fit.
void snapshot(const std::vector<geometry::TriangleMesh>& meshes,
              const std::vector<geometry::PointCloud>& clouds, const QString& path, int w, int h) {
    render::OffscreenRenderer r(w, h);
    r.renderer()->SetBackground(0.16, 0.18, 0.22);
    for (const auto& m : meshes) r.renderer()->AddActor(render::makeMeshActor(m));
    for (std::size_t i = 0; i < clouds.size(); ++i)
        r.renderer()->AddActor(render::makeCloudActor(clouds[i], render::categoryColor(int(i))));
    r.renderer()->ResetCamera();
    io::writePng(path, r.render());
}

/// Writes every point cloud the stages produced into `dir`/clouds as PLY (with normals): a
/// stage's single cloud as <stage>.ply, per-camera clouds as <stage>_<camera>.ply, the
/// registered feet as <stage>_left.ply and <stage>_right.ply.
void writeClouds(const core::Pipeline& pipeline, const QString& dir) {
    const QString folder = QDir(dir).filePath("clouds");
    if (!QDir().mkpath(folder)) throw Error(QStringLiteral("cannot create the folder '%1'; check the path and that you may write there").arg(folder));
    const auto file = [&](const QString& name) { return QDir(folder).filePath(name + ".ply"); };
    for (const QString& id : pipeline.stageIds()) {
        const auto r = pipeline.result(id);
        if (auto c = std::dynamic_pointer_cast<const geometry::CloudData>(r)) io::writeCloud(c->cloud, file(id));
        if (auto c = std::dynamic_pointer_cast<const geometry::CameraClouds>(r))
            for (std::size_t i = 0; i < c->clouds.size(); ++i) io::writeCloud(c->clouds[i], file(id + "_" + c->cameras[i]));
        if (auto f = std::dynamic_pointer_cast<const reconstruction::FeetClouds>(r)) {
            io::writeCloud(f->left, file(id + "_left"));
            io::writeCloud(f->right, file(id + "_right"));
        }
    }
}

int runPipeline(const QCommandLineParser& p, const QString& workflow, const QString& sessionDir,
                const std::function<void(core::Pipeline&)>& build);

int cmdRun(const QStringList& args) {
    QCommandLineParser p;
    p.addPositionalArgument("pipeline|session", "foot (RGB-D capture), mesh or wound; or a session folder "
                            "(its kind chooses the pipeline unless --pipeline is given)");
    p.addOption({"pipeline", "The pipeline, when the argument is a session folder (foot-rgbd = foot).", "id"});
    p.addOption({"set", "Set a stage option (repeatable), e.g. load.path=foot.stl.", "stage.key=value"});
    p.addOption({"session", "Read stage options from a session folder and save them back.", "dir"});
    p.addOption({"snapshot", "Render the displayed mesh to a PNG with no display.", "png"});
    p.addOption({"json", "Print the stage table as JSON."});
    p.addOption({"out", "Write the results: <foot>.ply and .stl meshes, measurements.json.", "dir"});
    p.addOption({"clouds", "With --out: also every stage's point clouds as DIR/clouds/<stage>.ply."});
    parseOrThrow(p, "run", args);
    if (p.positionalArguments().size() != 1)
        throw UsageError_{QStringLiteral("run: name one pipeline (%1)").arg(workflows::pipelineIds().join(", "))};
    QString workflow = p.positionalArguments().first(), sessionDir = p.value("session");
    if (QFileInfo::exists(QDir(workflow).filePath(core::Session::kFileName))) {
        // `run SESSION [--pipeline ID]`, the form of the foot issue.
        if (p.isSet("session"))
            throw UsageError_{QStringLiteral("run: give the session either as the argument or with --session")};
        sessionDir = workflow;
        workflow = p.isSet("pipeline") ? p.value("pipeline")
                                       : workflows::pipelineForSessionKind(core::Session::load(sessionDir).kind());
    } else if (p.isSet("pipeline")) {
        throw UsageError_{QStringLiteral("run: --pipeline goes with a session folder as the argument ('%1' is not one)")
                              .arg(workflow)};
    }
    if (workflow == QLatin1String("foot-rgbd")) workflow = QStringLiteral("foot");  // the name
    return runPipeline(p, workflow, sessionDir, [&](core::Pipeline& pipeline) {
        try {
            workflows::buildWorkflow(workflow, pipeline);
        } catch (const Error& e) {
            throw UsageError_{QStringLiteral("run: ") + e.message()};
        }
    });
}

/// Builds a pipeline with `build`, applies the session's and --set options, runs it and
/// reports as `run` does (--json, --out, --clouds, --snapshot, --session).
int runPipeline(const QCommandLineParser& p, const QString& workflow, const QString& sessionDir,
                const std::function<void(core::Pipeline&)>& build) {
    // Outputs checked before any work; results staged and moved into place at the end (issue 18).
    std::optional<OutputFolder> outFolder;
    if (p.isSet("out")) outFolder.emplace(p.value("out"));
    if (p.isSet("snapshot")) checkOutputFile(p.value("snapshot"), QStringLiteral("--snapshot"));
    core::Pipeline pipeline;
    build(pipeline);
    std::optional<core::Session> session;
    if (!sessionDir.isEmpty()) {
        const QString dir = sessionDir;
        session = QFileInfo::exists(QDir(dir).filePath(core::Session::kFileName))
                      ? core::Session::load(dir)
                      : core::Session::create(workflow);
        for (const QString& id : pipeline.stageIds()) {
            const QString err = pipeline.setOptions(id, session->stageOptions(id));
            if (!err.isEmpty()) throw Error(QStringLiteral("session '%1': %2").arg(dir, err));
        }
        // A capture session is its own input.
        for (const auto& [stage, key] : workflows::inputOptions(workflow))
            // (always this folder: a copied or moved session must not read its original).
            if (key == "session")
                pipeline.setOptions(stage, {{key, QFileInfo(dir).absoluteFilePath()}});
    }
    applyStageAssignments(pipeline, p.values("set"), QStringLiteral("run"));
    QObject::connect(&pipeline, &core::Pipeline::logMessage,
                     [&](const QString& m) { if (!p.isSet("json")) out(m); });
    {
        // With --json, stdout carries only the JSON: what libraries print while the stages run
        // (PCL's Poisson does) goes to stderr.
        const StdoutToStderr guard(p.isSet("json"));
        pipeline.run();
        pipeline.waitForFinished();
    }

    QJsonArray rows;
    QString firstFailure;
    qint64 firstStart = std::numeric_limits<qint64>::max();
    for (const QString& id : pipeline.stageIds())
        if (pipeline.state(id).startedAtMs >= 0) firstStart = std::min(firstStart, pipeline.state(id).startedAtMs);
    for (const QString& id : pipeline.stageIds()) {
        const core::StageState st = pipeline.state(id);
        QJsonObject row{{"stage", id},
                        {"type", pipeline.stage(id).typeName()},
                        {"status", core::statusName(st.status)},
                        {"duration_ms", st.durationMs},
                        {"message", st.message}};
        if (st.startedAtMs >= 0) {  // relative to the first stage's start: the critical path
            row["started_ms"] = st.startedAtMs - firstStart;
            row["finished_ms"] = st.finishedAtMs - firstStart;
        }
        rows.append(row);
        if (st.status != core::StageStatus::Done && firstFailure.isEmpty())
            firstFailure = QStringLiteral("stage '%1' %2: %3")
                               .arg(id, core::statusName(st.status), st.message);
    }
    // The foot pipelines' plausibility checks; --json carries them, stderr warns of each flag.
    std::optional<measurement::QualityReport> quality;
    if (firstFailure.isEmpty() && workflow != QLatin1String(workflows::ids::kWoundPipeline))
        if (measurement::QualityReport q = workflows::footQuality(pipeline); !q.feet.isEmpty()) quality = q;
    if (p.isSet("json")) {
        QJsonObject json{{"workflow", workflow}, {"stages", rows}};
        if (quality) json["quality"] = measurement::toJson(*quality);
        out(jsonText(json));
    }
    if (session) {
        for (const QString& id : pipeline.stageIds())
            session->setStageOptions(id, pipeline.stage(id).options());
        session->save(sessionDir);
        // The session keeps the options its results came from, as the GUI's "Apply and
        // re-run" does: say so, since later runs of this session start from them.
        if (!p.values("set").isEmpty() && !p.isSet("json"))
            out(QStringLiteral(
                    "session: the options set here (%1) are saved in %2 and apply to its "
                    "next runs; use --set again or the GUI's Defaults to change them")
                    .arg(p.values("set").join(QLatin1Char(' ')),
                         QDir(sessionDir).filePath(core::Session::kFileName)));
    }
    // A failed run writes nothing: the results of an earlier good run stay as they were.
    if (!firstFailure.isEmpty()) throw Error(firstFailure);
    // measurements.json and the feet's meshes, or wound.json and the wound's mesh and cloud.
    if (outFolder) workflows::writeResults(workflow, pipeline, outFolder->path());
    if (outFolder && p.isSet("clouds")) writeClouds(pipeline, outFolder->path());
    if (quality) warnQuality(*quality);
    if (p.isSet("snapshot")) {
        // Meshes when the pipeline made them, otherwise the clouds.
        std::vector<geometry::TriangleMesh> meshes;
        std::vector<geometry::PointCloud> clouds;
        for (const QString& id : workflows::displayStages(workflow)) {
            const auto shown = pipeline.result(id);
            if (auto mesh = std::dynamic_pointer_cast<const geometry::MeshData>(shown)) meshes.push_back(mesh->mesh);
            else if (auto c = std::dynamic_pointer_cast<const geometry::CameraClouds>(shown)) clouds = c->clouds;
        }
        if (!meshes.empty()) clouds.clear();
        snapshot(meshes, clouds, p.value("snapshot"), 800, 600);
        if (!p.isSet("json")) out(QStringLiteral("snapshot written to %1").arg(p.value("snapshot")));
    }
    if (outFolder) outFolder->commit();
    return Success;
}

/// The views of `reconstruct` in io::LoadCloudsOptions::files syntax, in the order of `args`:
/// "--cloud FILE --pose POSE" (the file taken as it is: it may hold commas), or "--cloud
/// FILE[,POSE]" (issue 18). Throws UsageError_ for a --pose without its --cloud.
QStringList cloudViews(const QStringList& args) {
    QStringList views;
    bool posed = false;  // the last view has its --pose
    for (int i = 0; i < args.size(); ++i) {
        const QString& a = args[i];
        const auto value = [&](const QString& name) -> std::optional<QString> {
            if (a == "--" + name) {
                if (i + 1 >= args.size()) return std::nullopt;  // the parser said so already
                return args[++i];
            }
            if (a.startsWith("--" + name + "=")) return a.mid(name.size() + 3);
            return std::nullopt;
        };
        if (const auto cloud = value(QStringLiteral("cloud"))) {
            // A following --pose makes it a plain path; else FILE[,POSE]. ';' separates views.
            const bool plain = i + 1 < args.size() && (args[i + 1] == "--pose" || args[i + 1].startsWith("--pose="));
            views << (plain ? io::escapeViewFile(*cloud) : QString(*cloud).replace(';', "\\;"));
            posed = false;
        } else if (const auto pose = value(QStringLiteral("pose"))) {
            if (views.isEmpty() || posed)
                throw UsageError_{QStringLiteral("reconstruct: --pose '%1' must follow its --cloud FILE (one pose per cloud)")
                                      .arg(*pose)};
            views.last() += ',' + io::escapeViewFile(*pose);
            posed = true;
        }
    }
    return views;
}

int cmdReconstruct(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({"cloud", "A view: a PLY or PCD cloud, optionally ',POSE' (4x4 T_world_view file). Repeat per view.",
                 "file[,pose]"});
    p.addOption({"pose", "The 4x4 pose file T_world_view of the --cloud before it (a file name may then hold commas).",
                 "file"});
    p.addOption({"units", "Units of the cloud and pose files: auto (default: inferred from the clouds' extent), mm or m.",
                 "auto|mm|m", "auto"});
    p.addOption({"foot", "Which feet the clouds hold: both (split at x = 0, the left foot on +X), left or right.",
                 "both|left|right", "both"});
    p.addOption({"set", "Set a stage option (repeatable), e.g. register.voxel_mm=3.", "stage.key=value"});
    p.addOption({"json", "Print the stage table as JSON."});
    p.addOption({"out", "Write <foot>.ply and .stl meshes and measurements.json here.", "dir"});
    p.addOption({"clouds", "With --out: also every stage's point clouds as DIR/clouds/<stage>.ply."});
    p.addOption({"snapshot", "Render the meshes to a PNG with no display.", "png"});
    p.addOption({"session", "Read stage options from a session folder and save them back.", "dir"});
    parseOrThrow(p, "reconstruct", args);
    if (!p.isSet("cloud") || !p.isSet("out"))
        throw UsageError_{QStringLiteral("reconstruct: give one --cloud FILE[,POSE] per view and --out DIR")};
    const QStringList views = cloudViews(args);
    if (views.size() > limits::kMaxViews)  // before any work (issue 18 part 5)
        throw Error(QStringLiteral("%1 views given, over the limit of %2; merge or leave out views")
                        .arg(views.size())
                        .arg(limits::kMaxViews));
    const QString feet = p.value("foot"), units = p.value("units");
    if (!QStringList{"both", "left", "right"}.contains(feet))
        throw UsageError_{QStringLiteral("reconstruct: --foot must be both, left or right")};
    if (units != "auto" && units != "mm" && units != "m")
        throw UsageError_{QStringLiteral("reconstruct: --units must be auto, mm or m")};
    return runPipeline(p, QStringLiteral("clouds"), p.value("session"), [&](core::Pipeline& pipeline) {
        // The foot issue's stages 5-8 on clouds from another rig ("clouds" workflow; one branch
        // when the clouds hold one foot).
        pipeline.addStage(workflows::ids::kClouds, workflows::createStage("io.load_clouds"));
        pipeline.setOptions(workflows::ids::kClouds, {{"files", views.join(';')}, {"units", units}});
        pipeline.addStage(workflows::ids::kRegister, workflows::createStage("reconstruction.register_feet"), {{"clouds", "clouds"}});
        pipeline.setOptions(workflows::ids::kRegister, {{"feet", feet}, {"global", true}, {"side_by", "anatomy"}, {"floor", "fit"}});  // rough poses, no rig convention, the floor in the data (#19)
        workflows::addFootBranches(pipeline, feet == "both" ? QStringList{"left", "right"} : QStringList{feet});
    });
}

int cmdMeasure(const QStringList& args) {
    QCommandLineParser p;
    p.addPositionalArgument("mesh", "one foot mesh (STL, PLY or OBJ)");
    p.addOption({"foot", "Which foot: left, right or auto.", "side", "auto"});
    p.addOption({"scale-to-mm", "Factor from the file's unit to mm (1000 for metres); wins over --units.", "factor", "1"});
    p.addOption({"units", "Units of the mesh file: auto (default: inferred from its extent), mm or m.", "auto|mm|m", "auto"});
    p.addOption({"place", "auto: stand the mesh on the platform first; none: already in the world frame.",
                 "mode", "auto"});
    p.addOption({"set", "Landmark or measurement option, e.g. instep_fraction=0.55.", "key=value"});
    p.addOption({"json", "Print measurements.json for this foot."});
    p.addOption({"review", "Apply the landmarks moved and values typed in the GUI, from this session "
                 "folder's landmarks.json and measurements.json (use --place none with a mesh "
                 "exported from that session).", "dir"});
    parseOrThrow(p, "measure", args);
    if (p.positionalArguments().size() != 1)
        throw UsageError_{QStringLiteral("measure: give one foot mesh file")};
    core::Pipeline pipeline;
    workflows::buildWorkflow("foot-mesh", pipeline);
    const auto set = [&](const QString& stage, const QVariantMap& values) {
        const QString err = pipeline.setOptions(stage, values);
        if (!err.isEmpty()) throw UsageError_{QStringLiteral("measure: ") + err};
    };
    // An explicit --scale-to-mm wins over --units (issue 19 part 1).
    set("load", {{"path", p.positionalArguments().first()}, {"scale_to_mm", p.value("scale-to-mm")},
                 {"units", p.isSet("scale-to-mm") ? QStringLiteral("mm") : p.value("units")}});
    set("place", {{"mode", p.value("place")}});
    set("measure", {{"side", p.value("foot")}});
    for (const QString& a : p.values("set")) {
        const int eq = int(a.indexOf('='));
        if (eq <= 0) throw UsageError_{QStringLiteral("measure: --set '%1' must look like key=value").arg(a)};
        set("measure", {{a.left(eq), a.mid(eq + 1)}});
    }
    {
        const StdoutToStderr guard(p.isSet("json"));
        pipeline.run();
        pipeline.waitForFinished();
    }
    throwOnUnfinishedStage(pipeline);
    const auto m = std::dynamic_pointer_cast<const measurement::FootMeasurementData>(pipeline.result(workflows::ids::kMeasure));
    if (p.isSet("review")) {  // the orthotist's edits, recomputed on this mesh
        const QString side = measurement::footSideName(m->measurements.landmarks.side);
        // The session's (or results folder's) review, as the GUI saved it.
        const QDir dir(core::files::resultsFolderOf(p.value("review")));
        const workflows::FootReviewFiles saved = workflows::readFootReviewFiles(dir.path());
        const QJsonObject& l = saved.landmarks;
        const QJsonObject& r = saved.measurements;
        if (!l.contains(side) && !r.value(side).toObject().contains("overrides"))
            throw Error(QStringLiteral("measure: %1 has no review of the %2 foot (landmarks.json or "
                                       "measurements.json with overrides)").arg(dir.path(), side));
        measurement::MeasureFootOptions options;
        core::applyVariantMap(options, pipeline.stage(workflows::ids::kMeasure).options());
        auto mesh = std::dynamic_pointer_cast<const geometry::MeshData>(pipeline.result(workflows::ids::kPlace));
        measurement::FootReview review = measurement::FootReview::fromAutomatic(m->measurements);
        measurement::applySavedReview(review, mesh->mesh, l.value(side).toObject(),
                                      r.value(side).toObject(), options);
        const workflows::FootReviews reviews{{side, review}};
        const measurement::QualityReport quality = workflows::footQuality(pipeline, &reviews);
        if (p.isSet("json")) {
            QJsonObject json = QJsonDocument::fromJson(measurement::reviewMeasurementsJson(reviews)).object();
            QJsonObject foot = json.value(side).toObject();
            foot["quality"] = measurement::toJson(quality.flagsOf(side));
            json[side] = foot;
            json["quality"] = measurement::toJson(quality);
            out(jsonText(json));
        } else {
            for (const auto& d : measurement::footMeasurementDefinitions())
                out(QStringLiteral("%1 %2: %3 mm%4").arg(side, d.key).arg(review.value(d.key), 0, 'f', 1)
                        .arg(review.isOverridden(d.key) ? " (edited)" : review.isRecomputed(d.key) ? " (recomputed)" : ""));
        }
        warnQuality(quality);
        return Success;
    }
    const measurement::QualityReport quality = workflows::footQuality(pipeline);
    if (p.isSet("json")) {
        const QString side = measurement::footSideName(m->measurements.landmarks.side);
        QJsonObject foot = measurement::toJson(m->measurements);
        foot["quality"] = measurement::toJson(quality.flagsOf(side));
        QJsonObject json{{"units", "mm"}, {side, foot}, {"quality", measurement::toJson(quality)}};
        if (auto load = std::dynamic_pointer_cast<const geometry::MeshData>(pipeline.result(workflows::ids::kLoad)))
            json["input_units"] = QJsonObject{{"units", load->inputUnits}, {"inferred", load->unitsInferred}};
        out(jsonText(json));
    } else {
        out(m->summary());
        out(m->sideReason);
    }
    warnQuality(quality);
    return Success;
}

int cmdSnapshot(const QStringList& args) {
    QCommandLineParser p;
    p.addPositionalArgument("mesh", "STL, PLY or OBJ file in mm");
    p.addOption({"out", "PNG file to write.", "png"});
    p.addOption({"width", "Image width in px.", "px", "800"});
    p.addOption({"height", "Image height in px.", "px", "600"});
    parseOrThrow(p, "snapshot", args);
    if (p.positionalArguments().size() != 1 || !p.isSet("out"))
        throw UsageError_{QStringLiteral("snapshot: give one mesh file and --out FILE.png")};
    bool okW = false, okH = false;
    const int w = p.value("width").toInt(&okW), h = p.value("height").toInt(&okH);
    if (!okW || !okH || w < 16 || h < 16 || w > 8192 || h > 8192)
        throw UsageError_{QStringLiteral("snapshot: --width and --height must be 16-8192 px")};
    checkOutputFile(p.value("out"));
    snapshot({io::readMesh(p.positionalArguments().first())}, {}, p.value("out"), w, h);
    out(QStringLiteral("snapshot written to %1").arg(p.value("out")));
    return Success;
}

/// Applies "key=value" assignments to an options struct through its schema; throws UsageError_.
template <class O>
void applySets(O& options, const QStringList& assignments, const QString& prefix, QStringList* unused) {
    QVariantMap values;
    for (const QString& a : assignments) {
        const int eq = int(a.indexOf('='));
        if (eq <= 0) throw UsageError_{QStringLiteral("--set '%1' must look like key=value").arg(a)};
        const QString key = a.left(eq);
        bool known = false;
        for (const auto& spec : core::schemaOf<O>()) known = known || prefix + spec.key == key;
        if (known) values.insert(key.mid(prefix.size()), a.mid(eq + 1));
        else if (unused) unused->append(a);
    }
    const QString err = core::applyVariantMap(options, values);
    if (!err.isEmpty()) throw UsageError_{QStringLiteral("simulate: ") + err};
}

int cmdSimulate(const QStringList& args) {
    QCommandLineParser p;
    p.addPositionalArgument("kind", "foot-rgbd, foot-color, foot-color-rgbd (both rigs) or wound");
    p.addOption({"out", "Session folder to write (must not hold a session).", "dir"});
    p.addOption({"seed", "Random seed: the same seed gives byte-identical files.", "n", "1"});
    p.addOption({"frames", "Frames per RGB-D camera (foot-rgbd, foot-color-rgbd).", "n", "60"});
    p.addOption({"phantom", "A foot mesh (STL/PLY/OBJ, mm) instead of the parametric foot.", "mesh"});
    p.addOption({"phantom-pose", "4x4 pose T_world_file (mm) for --phantom instead of finding it.", "file"});
    p.addOption({"foot-length-mm", "Length of the parametric foot.", "mm"});
    p.addOption({"set", "Phantom, noise or realism option, e.g. foot_width_mm=98 (see --help).", "key=value"});
    p.addOption({"realism", "foot-rgbd: none (default, today's simulator) or d435 (a D435 turntable rig "
                            "with all of a real capture's faults); --set overrides each fault.", "preset", "none"});
    p.addOption({"export-clouds", "foot-rgbd: also write per view an Open3D-style PLY (m) and its nominal pose.", "dir"});
    parseOrThrow(p, "simulate", args);
    if (p.positionalArguments().size() != 1 || !p.isSet("out"))
        throw UsageError_{QStringLiteral("simulate: give the kind (foot-rgbd, foot-color, wound) and --out DIR")};
    const QString kind = p.positionalArguments().first();
    bool ok = false;
    const std::uint64_t seed = p.value("seed").toULongLong(&ok);
    if (!ok) throw UsageError_{QStringLiteral("simulate: --seed must be a whole number")};
    const int frames = p.value("frames").toInt(&ok);
    if (!ok || frames < 1 || frames > 600)
        throw UsageError_{QStringLiteral("simulate: --frames must be 1-600")};
    // The folder checked before any work; the session staged beside it and moved into place.
    if (QFileInfo::exists(QDir(p.value("out")).filePath(core::Session::kFileName)))
        throw Error(QStringLiteral("'%1' already holds a session; choose an empty folder").arg(p.value("out")));
    OutputFolder outFolder(p.value("out"));
    QElapsedTimer timer;
    timer.start();
    core::CallbackProgress progress([](double f, const QString& m) {
        QTextStream err(stderr);
        err << QStringLiteral("\r%1 % %2").arg(int(f * 100), 3).arg(m, -40) << Qt::flush;
    });
    if (kind == "foot-rgbd") {
        simulation::RgbdSimOptions o;
        o.frames = frames;
        o.phantomMesh = p.value("phantom");
        o.phantomPose = p.value("phantom-pose");
        if (!o.phantomPose.isEmpty() && o.phantomMesh.isEmpty())
            throw UsageError_{QStringLiteral("simulate: --phantom-pose goes with --phantom MESH")};
        if (p.isSet("foot-length-mm")) {
            const QString err = core::applyVariantMap(o.phantom, {{"foot_length_mm", p.value("foot-length-mm")}});
            if (!err.isEmpty()) throw UsageError_{QStringLiteral("simulate: ") + err};
        }
        try {
            simulation::applyRealismPreset(p.value("realism"), o.realism, o.noise);
        } catch (const Error& e) {
            throw UsageError_{QStringLiteral("simulate: --realism: ") + e.message()};
        }
        o.exportCloudsDir = p.value("export-clouds");
        QStringList rest, rest2, rest3;
        applySets(o.phantom, p.values("set"), "", &rest);
        applySets(o.noise, rest, "", &rest2);
        applySets(o.realism, rest2, "", &rest3);
        QStringList unknown;
        applySets(o.realism.sensor, rest3, "", &unknown);
        if (!unknown.isEmpty())
            throw UsageError_{QStringLiteral("simulate: unknown option(s) %1; see 'pedis-cli stages' "
                                             "and the phantom/noise options in the README")
                                  .arg(unknown.join(", "))};
        simulation::writeRgbdSession(outFolder.path(), o, seed, progress);
    } else if (kind == "foot-color" || kind == "foot-color-rgbd") {
        simulation::FootPhantomParams phantom;
        if (p.isSet("foot-length-mm")) phantom.footLength_mm = p.value("foot-length-mm").toDouble();
        QStringList rest;
        applySets(phantom, p.values("set"), "", &rest);
        simulation::colour::ColourSimOptions o;
        QStringList unknown, rgbdRest;
        applySets(o, rest, "", kind == "foot-color" ? &unknown : &rgbdRest);
        simulation::colour::FusionSimOptions fusion;  // foot-color-rgbd: also the four RGB-D cameras' clouds
        fusion.frames = frames;
        applySets(fusion.noise, rgbdRest, "", &unknown);
        if (!unknown.isEmpty())
            throw UsageError_{QStringLiteral("simulate: unknown option(s) %1").arg(unknown.join(", "))};
        progress.report(0.0, QStringLiteral("building the phantom"));
        const measurement::FootPair feet =
            !p.isSet("phantom")     ? simulation::makeFootPair(phantom)
            : p.isSet("phantom-pose") ? measurement::placeFootMesh(io::readMesh(p.value("phantom")), p.value("phantom"),
                                                                  io::readPose4x4(p.value("phantom-pose")))
                                      : measurement::placeFootMesh(io::readMesh(p.value("phantom")), p.value("phantom"),
                                                                  phantom.feetGap_mm);
        progress.report(0.3, QStringLiteral("rendering five colour cameras"));
        if (kind == "foot-color-rgbd") simulation::colour::writeColourRgbdSession(outFolder.path(), feet, o, fusion, seed);
        else simulation::colour::writeColourFeetSession(outFolder.path(), feet, o, seed);
        progress.report(1.0, QStringLiteral("done"));
    } else if (kind == "wound") {
        simulation::wound::WoundSimOptions o;
        QStringList unknown;
        applySets(o, p.values("set"), "", &unknown);
        if (!unknown.isEmpty())
            throw UsageError_{QStringLiteral("simulate: unknown option(s) %1").arg(unknown.join(", "))};
        progress.report(0.0, QStringLiteral("rendering the wound photos and the chessboard"));
        simulation::wound::writeWoundSession(outFolder.path(), o, seed);
        progress.report(1.0, QStringLiteral("done"));
    } else {
        throw UsageError_{QStringLiteral("simulate: unknown kind '%1'; choose foot-rgbd, foot-color, foot-color-rgbd or wound").arg(kind)};
    }
    outFolder.commit();
    QTextStream err(stderr);
    err << Qt::endl;
    out(QStringLiteral("%1 session written to %2 in %3 s")
            .arg(kind, p.value("out"))
            .arg(timer.elapsed() / 1000.0, 0, 'f', 1));
    return Success;
}

}  // namespace

void printLine(const QString& text) { out(text); }

const QList<Command>& commands() {
    static const QList<Command> list = QList<Command>{
        {"version", "Print the versions of Pedis and its libraries.", "[--json]", cmdVersion},
        {"workflows", "List the pipelines (foot, mesh, wound) and their stages.", "[--json]", cmdWorkflows},
        {"stages", "List every stage type with its options (defaults, units, ranges).",
         "[--json]", cmdStages},
        {"run", "Run a pipeline (foot, mesh, wound) headless, as the GUI does.",
         "PIPELINE [--set stage.key=value]... [--session DIR] [--out DIR] [--snapshot PNG] [--json]", cmdRun},
        {"reconstruct", "Register, close, mesh and measure foot point clouds from another rig.",
         "--cloud FILE[,POSE] | --cloud FILE --pose POSE [--cloud ...] [--units auto|mm|m] [--foot both|left|right] --out DIR [--set stage.key=value]... [--json]",
         cmdReconstruct},
        {"simulate", "Write a simulated capture (phantom, rig, noise, ground truth) as a session.",
         "foot-rgbd|foot-color|wound --out DIR [--seed N] [--frames N] [--phantom MESH [--phantom-pose 4x4]] "
         "[--foot-length-mm L] [--realism none|d435] [--export-clouds DIR] [--set key=value]...",
         cmdSimulate},
        {"measure", "Landmarks P1-P8 and the eight foot measurements of one foot mesh.",
         "MESH [--foot left|right|auto] [--units auto|mm|m] [--scale-to-mm F] [--place auto|none] [--set key=value]... [--json]",
         cmdMeasure},
        {"snapshot", "Render a mesh to a PNG with no display.",
         "MESH --out PNG [--width PX] [--height PX]", cmdSnapshot},
    } + colourFootCommands() + woundCommands() + reportCommands() + recordsCommands();
    return list;
}

QString helpText() {
    QString text = QStringLiteral(
        "Usage: pedis-cli [--version] [--help] COMMAND [ARGS]\n"
        "Pedis headless: every stage of the workstation, reproducible from the command line.\n\n"
        "Commands:\n");
    for (const Command& c : commands())
        text += QStringLiteral("  %1 %2\n      %3\n").arg(c.name, -10).arg(c.usage, c.summary);
    text += QStringLiteral("\n'pedis-cli COMMAND --help' describes a command's options.\n"
                           "Exit status: 0 success, 1 failure (reason on stderr), 2 usage error.");
    return text;
}

}  // namespace pedis::cli
