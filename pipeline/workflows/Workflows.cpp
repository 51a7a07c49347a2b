#include "workflows/Workflows.h"

#include "reconstruction/rgbd/DepthClouds.h"
#include "workflows/StageIds.h"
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

QStringList pipelineIds() {
    return {ids::kFootPipeline, ids::kCloudsPipeline, ids::kFootColorPipeline,
            ids::kFootMeshPipeline, ids::kMeshPipeline, ids::kWoundPipeline};
}

namespace {
/// A stage id as the QString Pipeline takes.
QString id(const char* stageId) { return QString::fromLatin1(stageId); }
}  // namespace

void addFootBranches(core::Pipeline& pipeline, const QStringList& feet) {
    // Each foot on its own branch after "register" (the branches run in parallel): hole
    // filling (§4.4), Poisson (§4.5), the eight measurements (§4.6).
    for (const QString& foot : feet) {
        pipeline.addStage(ids::footCloud(foot), createStage("reconstruction.select_foot"), {{"feet", id(ids::kRegister)}});
        pipeline.setOptions(ids::footCloud(foot), {{"foot", foot}});
        pipeline.addStage(ids::footFilled(foot), createStage("surface.fill_holes"), {{"cloud", ids::footCloud(foot)}});
        pipeline.addStage(ids::footMesh(foot), createStage("surface.poisson"), {{"cloud", ids::footFilled(foot)}});
        pipeline.addStage(ids::footMeasure(foot), createStage("measurement.foot"), {{"mesh", ids::footMesh(foot)}});
        pipeline.setOptions(ids::footMeasure(foot), {{"side", foot}});
    }
}

void buildWorkflow(const QString& pipelineId, core::Pipeline& pipeline) {
    if (pipelineId == QLatin1String(ids::kFootPipeline)) {
        // RGB-D document §3-4: the rig calibration (the wizard's saved one, else the tower block
        // on the session's tower frames), 60-frame averages, reflection removal, band-pass
        // clouds on the calibrated poses, registration, then each foot on its own branch (the
        // two run in parallel): hole filling, Poisson, the eight measurements.
        pipeline.addStage(id(ids::kCalibration), createStage("calibration.session_tower"));
        pipeline.addStage(id(ids::kCapture), createStage("acquisition.average_frames"));
        pipeline.addStage(id(ids::kCalibrated), createStage("calibration.apply"),
                          {{"capture", id(ids::kCapture)}, {"calibration", id(ids::kCalibration)}});
        pipeline.addStage(id(ids::kReflections), createStage("reconstruction.reflection_filter"),
                          {{"capture", id(ids::kCalibrated)}});
        pipeline.addStage(id(ids::kClouds), createStage("reconstruction.depth_to_clouds"),
                          {{"capture", id(ids::kReflections)}});
        pipeline.addStage(id(ids::kRegister), createStage("reconstruction.register_feet"), {{"clouds", id(ids::kClouds)}});
        // The tower calibration puts the platform at y = 0 and the IR mask removes it (#19).
        pipeline.setOptions(id(ids::kRegister), {{"floor", "nominal"}});
        addFootBranches(pipeline, ids::feet());
        return;
    }
    if (pipelineId == QLatin1String(ids::kCloudsPipeline)) {  // point clouds from another rig: registration to measurements
        pipeline.addStage(id(ids::kClouds), createStage("io.load_clouds"));
        pipeline.addStage(id(ids::kRegister), createStage("reconstruction.register_feet"), {{"clouds", id(ids::kClouds)}});
        // Another rig: rough poses, no rig convention for the sides (issue 19).
        pipeline.setOptions(id(ids::kRegister), {{"global", true}, {"side_by", "anatomy"}, {"floor", "fit"}});
        addFootBranches(pipeline, ids::feet());
        return;
    }
    if (pipelineId == QLatin1String(ids::kFootColorPipeline)) {
        // Line-grid document: line-grid calibration (§2.2), HSI segmentation on blue (§2.3, §3.2),
        // reconstruction by projection through all five cameras, the sole camera included
        // (§2.4.1), then per foot (in parallel): surface voxels, Hoppe surface (§2.4.3), the
        // RGB-D document's eight measurements.
        pipeline.addStage(id(ids::kCalibration), createStage("calibration.linegrid"));
        pipeline.addStage(id(ids::kSilhouettes), createStage("segmentation.hsi_background"));
        pipeline.addStage(id(ids::kHull), createStage("reconstruction.carve"),
                          {{"calibration", id(ids::kCalibration)}, {"silhouettes", id(ids::kSilhouettes)}});
        // §4 fusion: the session's RGB-D clouds (when it has any) registered onto each foot's
        // hull and merged with it, meshed by Poisson; without clouds the hull alone, by Hoppe.
        pipeline.addStage(id(ids::kRgbd), createStage("reconstruction.session_rgbd"));
        for (const QString& foot : ids::feet()) {
            pipeline.addStage(ids::footCloud(foot), createStage("reconstruction.hull_foot"), {{"hull", id(ids::kHull)}});
            pipeline.setOptions(ids::footCloud(foot), {{"foot", foot}});
            pipeline.addStage(ids::footFused(foot), createStage("reconstruction.fuse_rgbd"),
                              {{"hull", ids::footCloud(foot)}, {"rgbd", id(ids::kRgbd)}});
            pipeline.setOptions(ids::footFused(foot), {{"foot", foot}});
            pipeline.addStage(ids::footMesh(foot), createStage("reconstruction.fused_mesh"), {{"cloud", ids::footFused(foot)}});
            pipeline.addStage(ids::footMeasure(foot), createStage("measurement.foot"), {{"mesh", ids::footMesh(foot)}});
            pipeline.setOptions(ids::footMeasure(foot), {{"side", foot}});
        }
        pipeline.addStage(id(ids::kSurfaceIoU), createStage("reconstruction.surface_iou"),
                          {{"calibration", id(ids::kCalibration)}, {"silhouettes", id(ids::kSilhouettes)},
                           {"left", ids::footMesh(QStringLiteral("left"))}, {"right", ids::footMesh(QStringLiteral("right"))}});
        return;
    }
    if (pipelineId == QLatin1String(ids::kFootMeshPipeline)) {  // a foot mesh file: stand it on the platform and measure it
        pipeline.addStage(id(ids::kLoad), createStage("io.load_mesh"));
        pipeline.addStage(id(ids::kCheck), createStage("surface.mesh_check"), {{"mesh", id(ids::kLoad)}});
        pipeline.addStage(id(ids::kPlace), createStage("measurement.place_foot"), {{"mesh", id(ids::kLoad)}});
        pipeline.addStage(id(ids::kMeasure), createStage("measurement.foot"), {{"mesh", id(ids::kPlace)}});
        return;
    }
    if (pipelineId == QLatin1String(ids::kWoundPipeline)) {  // ulcer document ch. 2-3: calibration, two views, marker scale, mesh, measurements
        pipeline.addStage(id(ids::kCalibration), createStage("calibration.chessboard"));
        pipeline.addStage(id(ids::kTwoView), createStage("wound.two_view"), {{"calibration", id(ids::kCalibration)}});
        pipeline.addStage(id(ids::kScale), createStage("wound.marker_scale"), {{"reconstruction", id(ids::kTwoView)}});
        // Photos 3+: one bundle adjustment of every pose and sparse point, on the marker's scale.
        pipeline.addStage(id(ids::kBundle), createStage("wound.bundle_adjust"),
                          {{"reconstruction", id(ids::kScale)}});
        pipeline.addStage(id(ids::kDense), createStage("wound.dense_stereo"),
                          {{"reconstruction", id(ids::kBundle)}});
        pipeline.addStage(id(ids::kMesh), createStage("wound.mesh"), {{"reconstruction", id(ids::kDense)}});
        pipeline.addStage(id(ids::kMeasure), createStage("wound.measure"),
                          {{"reconstruction", id(ids::kDense)}, {"mesh", id(ids::kMesh)}});
        pipeline.addStage(id(ids::kTissue), createStage("wound.tissue"), {{"reconstruction", id(ids::kTwoView)}});
        return;
    }
    if (pipelineId == QLatin1String(ids::kMeshPipeline)) {
        pipeline.addStage(id(ids::kLoad), createStage("io.load_mesh"));
        pipeline.addStage(id(ids::kCheck), createStage("surface.mesh_check"), {{"mesh", id(ids::kLoad)}});
        return;
    }
    throw Error(QStringLiteral("unknown pipeline '%1'; choose one of: %2")
                    .arg(pipelineId, pipelineIds().join(", ")));
}

QStringList displayStages(const QString& pipelineId) {
    const auto is = [&](const char* p) { return pipelineId == QLatin1String(p); };
    if (is(ids::kFootPipeline) || is(ids::kCloudsPipeline))
        return {id(ids::kClouds), id(ids::kRegister), ids::footMesh("left"), ids::footMesh("right")};
    if (is(ids::kFootColorPipeline))
        return {ids::footFused("left"), ids::footFused("right"), ids::footMesh("left"), ids::footMesh("right")};
    if (is(ids::kFootMeshPipeline)) return {id(ids::kPlace)};
    if (is(ids::kWoundPipeline)) return {id(ids::kMesh)};
    return {id(ids::kLoad)};
}

QList<QPair<QString, QString>> inputOptions(const QString& pipelineId) {
    const auto is = [&](const char* p) { return pipelineId == QLatin1String(p); };
    const QString session = QStringLiteral("session");
    if (is(ids::kFootPipeline)) return {{id(ids::kCalibration), session}, {id(ids::kCapture), session}};
    if (is(ids::kFootColorPipeline))
        return {{id(ids::kCalibration), session}, {id(ids::kSilhouettes), session}, {id(ids::kRgbd), session}};
    if (is(ids::kWoundPipeline))
        return {{id(ids::kCalibration), session}, {id(ids::kTwoView), session}, {id(ids::kScale), session},
                {id(ids::kMeasure), session}};
    if (is(ids::kCloudsPipeline)) return {{id(ids::kClouds), QStringLiteral("files")}};
    return {{id(ids::kLoad), QStringLiteral("path")}};
}

QString pipelineForSessionKind(const QString& kind) {
    if (kind == QLatin1String("foot-rgbd")) return id(ids::kFootPipeline);
    if (kind == QLatin1String("foot-color")) return id(ids::kFootColorPipeline);
    if (pipelineIds().contains(kind)) return kind;  // sessions saved from a pipeline
    return id(ids::kMeshPipeline);
}

std::vector<reconstruction::IrMaskOverlay> irMaskOverlays(const core::Pipeline& pipeline) {
    if (!pipeline.hasStage(id(ids::kReflections)) || !pipeline.hasStage(id(ids::kClouds))) return {};
    auto filtered = std::dynamic_pointer_cast<const reconstruction::ReflectionFilteredCapture>(
        pipeline.result(id(ids::kReflections)));
    if (!filtered) return {};
    reconstruction::DepthCloudOptions band;
    core::applyVariantMap(band, pipeline.stage(id(ids::kClouds)).options());
    return reconstruction::irMaskOverlays(*filtered, band.zMin_mm, band.zMax_mm);
}

}  // namespace pedis::workflows
