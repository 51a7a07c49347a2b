#include "workflows/Workflows.h"

#include "reconstruction/rgbd/DepthClouds.h"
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

QStringList pipelineIds() { return {"foot", "clouds", "foot-color", "foot-mesh", "mesh", "wound"}; }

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
        // RGB-D document §3-4: the rig calibration (the wizard's saved one, else the tower block
        // on the session's tower frames), 60-frame averages, reflection removal, band-pass
        // clouds on the calibrated poses, registration, then each foot on its own branch (the
        // two run in parallel): hole filling, Poisson, the eight measurements.
        pipeline.addStage("calibration", createStage("calibration.session_tower"));
        pipeline.addStage("capture", createStage("acquisition.average_frames"));
        pipeline.addStage("calibrated", createStage("calibration.apply"),
                          {{"capture", "capture"}, {"calibration", "calibration"}});
        pipeline.addStage("reflections", createStage("reconstruction.reflection_filter"),
                          {{"capture", "calibrated"}});
        pipeline.addStage("clouds", createStage("reconstruction.depth_to_clouds"),
                          {{"capture", "reflections"}});
        pipeline.addStage("register", createStage("reconstruction.register_feet"), {{"clouds", "clouds"}});
        // The tower calibration puts the platform at y = 0 and the IR mask removes it (#19).
        pipeline.setOptions("register", {{"floor", "nominal"}});
        addFootBranches(pipeline, {QStringLiteral("left"), QStringLiteral("right")});
        return;
    }
    if (id == "clouds") {  // point clouds from another rig: registration to measurements
        pipeline.addStage("clouds", createStage("io.load_clouds"));
        pipeline.addStage("register", createStage("reconstruction.register_feet"), {{"clouds", "clouds"}});
        pipeline.setOptions("register", {{"side_by", "anatomy"}});  // no rig convention (#19)
        addFootBranches(pipeline, {QStringLiteral("left"), QStringLiteral("right")});
        return;
    }
    if (id == "foot-color") {
        // Line-grid document: line-grid calibration (§2.2), HSI segmentation on blue (§2.3, §3.2),
        // reconstruction by projection through all five cameras, the sole camera included
        // (§2.4.1), then per foot (in parallel): surface voxels, Hoppe surface (§2.4.3), the
        // RGB-D document's eight measurements.
        pipeline.addStage("calibration", createStage("calibration.linegrid"));
        pipeline.addStage("silhouettes", createStage("segmentation.hsi_background"));
        pipeline.addStage("hull", createStage("reconstruction.carve"),
                          {{"calibration", "calibration"}, {"silhouettes", "silhouettes"}});
        // §4 fusion: the session's RGB-D clouds (when it has any) registered onto each foot's
        // hull and merged with it, meshed by Poisson; without clouds the hull alone, by Hoppe.
        pipeline.addStage("rgbd", createStage("reconstruction.session_rgbd"));
        for (const QString foot : {QStringLiteral("left"), QStringLiteral("right")}) {
            pipeline.addStage(foot, createStage("reconstruction.hull_foot"), {{"hull", "hull"}});
            pipeline.setOptions(foot, {{"foot", foot}});
            pipeline.addStage(foot + "_fused", createStage("reconstruction.fuse_rgbd"), {{"hull", foot}, {"rgbd", "rgbd"}});
            pipeline.setOptions(foot + "_fused", {{"foot", foot}});
            pipeline.addStage(foot + "_mesh", createStage("reconstruction.fused_mesh"), {{"cloud", foot + "_fused"}});
            pipeline.addStage(foot + "_measure", createStage("measurement.foot"), {{"mesh", foot + "_mesh"}});
            pipeline.setOptions(foot + "_measure", {{"side", foot}});
        }
        pipeline.addStage("surface_iou", createStage("reconstruction.surface_iou"),
                          {{"calibration", "calibration"}, {"silhouettes", "silhouettes"}, {"left", "left_mesh"},
                           {"right", "right_mesh"}});
        return;
    }
    if (id == "foot-mesh") {  // a foot mesh file: stand it on the platform and measure it
        pipeline.addStage("load", createStage("io.load_mesh"));
        pipeline.addStage("check", createStage("surface.mesh_check"), {{"mesh", "load"}});
        pipeline.addStage("place", createStage("measurement.place_foot"), {{"mesh", "load"}});
        pipeline.addStage("measure", createStage("measurement.foot"), {{"mesh", "place"}});
        return;
    }
    if (id == "wound") {  // ulcer document ch. 2-3: calibration, two views, marker scale, mesh, measurements
        pipeline.addStage("calibration", createStage("calibration.chessboard"));
        pipeline.addStage("two_view", createStage("wound.two_view"), {{"calibration", "calibration"}});
        pipeline.addStage("scale", createStage("wound.marker_scale"), {{"reconstruction", "two_view"}});
        // Photos 3+: one bundle adjustment of every pose and sparse point, on the marker's scale.
        pipeline.addStage("bundle", createStage("wound.bundle_adjust"),
                          {{"reconstruction", "scale"}});
        pipeline.addStage("dense", createStage("wound.dense_stereo"),
                          {{"reconstruction", "bundle"}});
        pipeline.addStage("mesh", createStage("wound.mesh"), {{"reconstruction", "dense"}});
        pipeline.addStage("measure", createStage("wound.measure"), {{"reconstruction", "dense"}, {"mesh", "mesh"}});
        pipeline.addStage("tissue", createStage("wound.tissue"), {{"reconstruction", "two_view"}});
        return;
    }
    if (id == "mesh") {
        pipeline.addStage("load", createStage("io.load_mesh"));
        pipeline.addStage("check", createStage("surface.mesh_check"), {{"mesh", "load"}});
        return;
    }
    throw Error(QStringLiteral("unknown pipeline '%1'; choose one of: %2")
                    .arg(id, pipelineIds().join(", ")));
}

QStringList displayStages(const QString& id) {
    if (id == "foot" || id == "clouds") return {"clouds", "register", "left_mesh", "right_mesh"};
    if (id == "foot-color") return {"left_fused", "right_fused", "left_mesh", "right_mesh"};
    if (id == "foot-mesh") return {"place"};
    if (id == "wound") return {"mesh"};
    return {"load"};
}

QList<QPair<QString, QString>> inputOptions(const QString& id) {
    if (id == "foot") return {{"calibration", "session"}, {"capture", "session"}};
    if (id == "foot-color") return {{"calibration", "session"}, {"silhouettes", "session"}, {"rgbd", "session"}};
    if (id == "wound")
        return {{"calibration", "session"}, {"two_view", "session"}, {"scale", "session"}, {"measure", "session"}};
    if (id == "clouds") return {{"clouds", "files"}};
    return {{"load", "path"}};
}

QString pipelineForSessionKind(const QString& kind) {
    if (kind == "foot-rgbd") return QStringLiteral("foot");
    if (kind == "foot-color") return QStringLiteral("foot-color");
    if (pipelineIds().contains(kind)) return kind;  // sessions saved from a pipeline
    return QStringLiteral("mesh");
}

std::vector<reconstruction::IrMaskOverlay> irMaskOverlays(const core::Pipeline& pipeline) {
    if (!pipeline.hasStage("reflections") || !pipeline.hasStage("clouds")) return {};
    auto filtered = std::dynamic_pointer_cast<const reconstruction::ReflectionFilteredCapture>(
        pipeline.result("reflections"));
    if (!filtered) return {};
    reconstruction::DepthCloudOptions band;
    core::applyVariantMap(band, pipeline.stage("clouds").options());
    return reconstruction::irMaskOverlays(*filtered, band.zMin_mm, band.zMax_mm);
}

}  // namespace pedis::workflows
