#pragma once
// The result files of the wound workflow (pipeline "wound", built in workflows/Workflows.cpp):
//
//   calibration  calibration.chessboard    (session's calibration photos, or a camera file)
//   two_view     wound.two_view               <- calibration
//   scale        wound.marker_scale           <- two_view
//   mesh         wound.mesh                   <- scale
//   measure      wound.measure                <- scale, mesh
//
//   core::Pipeline p;  workflows::buildWorkflow("wound", p);
//   ... set every stage's "session" option to the session folder, run ...
//   writeWoundResults(p, "out/");  // out/wound.json, out/wound_mesh.ply, out/wound_cloud.ply
#include <QList>
#include <QPair>
#include <QStringList>

#include "core/Pipeline.h"

namespace pedis::wound {

/// Writes DIR/wound.json (measurements, or relative shape only), the mesh (wound_mesh.ply,
/// camera-1 frame, mm, coloured) and the points (wound_cloud.ply), from the stages that have a
/// result. Returns the files written. Throws pedis::Error when the folder cannot be written.
QStringList writeWoundResults(const core::Pipeline& pipeline, const QString& dir);

}  // namespace pedis::wound
