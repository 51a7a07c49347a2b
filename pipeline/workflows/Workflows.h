#pragma once
// The workflows' pipelines, built in one place for the GUI and `pedis-cli run`.
//
//   foot   the RGB-D foot scan: average the capture's frames, band-pass, clouds in the world
//          frame (the registration, meshing and measurement stages follow them)
//   foot-mesh  a foot mesh file: load, check, stand it on the platform, measure it (P1-P8 and
//          the eight measurements)
//   mesh   review of a mesh file: load, check (watertight, area, volume)
//   wound  wound review of a mesh file (the two-photo reconstruction stages come in front)
#include <QStringList>

#include "core/Pipeline.h"
#include "reconstruction/rgbd/ReflectionFilter.h"

namespace pedis::workflows {

struct WorkflowInfo {
    QString id;     ///< "foot", "wound" (CLI and session.json)
    QString title;  ///< translated
    QString description;
};

/// The workflows a clinician chooses between (GUI menu).
QList<WorkflowInfo> workflows();
/// Pipeline ids: "foot" (RGB-D capture), "clouds" (point clouds from another rig), "foot-color"
/// (colour-camera capture), "foot-mesh", "mesh", "wound" (photos of an ulcer).
QStringList pipelineIds();
/// Adds the stages of pipeline `id` to an empty pipeline. Throws pedis::Error for an unknown id.
void buildWorkflow(const QString& id, core::Pipeline& pipeline);

/// The per-foot branches of the RGB-D foot pipeline after a stage "register"
/// (reconstruction.register_feet): <foot>, <foot>_filled, <foot>_mesh, <foot>_measure.
void addFootBranches(core::Pipeline& pipeline, const QStringList& feet);
/// The stages whose results are shown in the 3D view, in the order they become available.
QStringList displayStages(const QString& id);
/// The stage options that name the pipeline's input: {stage, key}; for "foot" the session folder
/// of the capture (its tower and foot captures), for the mesh pipelines the mesh file.
QList<QPair<QString, QString>> inputOptions(const QString& id);
/// The pipeline that processes a session of `kind` ("foot-rgbd" -> "foot", "mesh" -> "mesh"...).
QString pipelineForSessionKind(const QString& kind);

/// The RGB-D foot pipeline's IR masks: stage "reflections" with the band-pass of stage
/// "clouds". Empty for other pipelines and before the reflection filter has a result.
std::vector<reconstruction::IrMaskOverlay> irMaskOverlays(const core::Pipeline& pipeline);

}  // namespace pedis::workflows
