#include "Workflows.h"

#include "workflows/StageRegistry.h"

namespace pedis::workflows {

QList<WorkflowInfo> workflows() {
    return {
        {QStringLiteral("foot"), QCoreApplication::translate("Workflows", "Foot scan"),
         QCoreApplication::translate(
             "Workflows", "Scan both feet, review the mesh, landmarks and girths, export them.")},
        {QStringLiteral("wound"), QCoreApplication::translate("Workflows", "Wound review"),
         QCoreApplication::translate(
             "Workflows", "Review a skin ulcer in 3D and follow its area, depth and volume.")},
    };
}

QStringList pipelineIds() { return {"foot", "clouds", "foot-mesh", "mesh", "wound"}; }

void addFootBranches(core::Pipeline& pipeline, const QStringList& feet) {
    // Each foot on its own branch after "register" (the branches run in parallel): hole
    // filling (§4.4), Poisson (§4.5), the eight measurements (§4.6).
    for (const QString& foot : feet) {
        pipeline.addStage(foot, createStage("reconstruction.select_foot"), {{"feet", "register"}});
        pipeline.setOptions(foot, {{"foot", foot}});
        pipeline.addStage(foot + "_filled", createStage("surface.fill_holes"), {{"cloud", foot}});
        pipeline.addStage(foot + "_mesh", createStage("surface.poisson"), {{"cloud", foot + "_filled"}});
        pipeline.addStage(foot + "_measure", createStage("measurement.foot"), {{"mesh", foot + "_mesh"}});
        pipeline.setOptions(foot + "_measure", {{"side", foot}});
    }
}

void buildWorkflow(const QString& id, core::Pipeline& pipeline) {
    if (id == "foot") {
        // RGB-D document §3-4: tower calibration, 60-frame averages, reflection removal,
        // band-pass clouds on the calibrated poses, registration, then each foot on its own
        // branch (the two run in parallel): hole filling, Poisson, the eight measurements.
        pipeline.addStage("tower", createStage("acquisition.average_frames"));
        pipeline.setOptions("tower", {{"capture", "calibration/tower"}});
        pipeline.addStage("calibration", createStage("calibration.tower"), {{"capture", "tower"}});
        pipeline.addStage("capture", createStage("acquisition.average_frames"));
        pipeline.addStage("calibrated", createStage("calibration.apply"),
                          {{"capture", "capture"}, {"calibration", "calibration"}});
        pipeline.addStage("reflections", createStage("reconstruction.reflection_filter"),
                          {{"capture", "calibrated"}});
        pipeline.addStage("clouds", createStage("reconstruction.depth_to_clouds"),
                          {{"capture", "reflections"}});
        pipeline.addStage("register", createStage("reconstruction.register_feet"), {{"clouds", "clouds"}});
        addFootBranches(pipeline, {QStringLiteral("left"), QStringLiteral("right")});
        return;
    }
    if (id == "clouds") {  // point clouds from another rig: registration to measurements
        pipeline.addStage("clouds", createStage("io.load_clouds"));
        pipeline.addStage("register", createStage("reconstruction.register_feet"), {{"clouds", "clouds"}});
        addFootBranches(pipeline, {QStringLiteral("left"), QStringLiteral("right")});
        return;
    }
    if (id == "foot-mesh") {  // a foot mesh file: stand it on the platform and measure it
        pipeline.addStage("load", createStage("io.load_mesh"));
        pipeline.addStage("check", createStage("surface.mesh_check"), {{"mesh", "load"}});
        pipeline.addStage("place", createStage("geometry.place_foot"), {{"mesh", "load"}});
        pipeline.addStage("measure", createStage("measurement.foot"), {{"mesh", "place"}});
        return;
    }
    if (id == "mesh" || id == "wound") {
        pipeline.addStage("load", createStage("io.load_mesh"));
        pipeline.addStage("check", createStage("surface.mesh_check"), {{"mesh", "load"}});
        return;
    }
    throw Error(QStringLiteral("unknown pipeline '%1'; choose one of: %2")
                    .arg(id, pipelineIds().join(", ")));
}

QStringList displayStages(const QString& id) {
    if (id == "foot" || id == "clouds") return {"clouds", "left_mesh", "right_mesh"};
    if (id == "foot-mesh") return {"place"};
    return {"load"};
}

QList<QPair<QString, QString>> inputOptions(const QString& id) {
    if (id == "foot") return {{"tower", "session"}, {"capture", "session"}};
    if (id == "clouds") return {{"clouds", "files"}};
    return {{"load", "path"}};
}

QString pipelineForSessionKind(const QString& kind) {
    if (kind == "foot-rgbd") return QStringLiteral("foot");
    if (pipelineIds().contains(kind)) return kind;  // sessions saved from a pipeline
    return QStringLiteral("mesh");
}

}  // namespace pedis::workflows
