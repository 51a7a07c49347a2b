#pragma once
// A simulated capture of the colour rig written as a session folder (kind "foot-color"):
//
//   session.json                          rig (every camera, nominal poses: see
//                                         ColourSimOptions::rigPoseError_mm), capture settings,
//                                         file list
//   frames/colour_N.png                   8-bit sRGB images of the feet, N = 1..5
//   calibration/linegrid_colour_N.png     the line-grid pattern seen by each camera
//   calibration/linegrid_points.json      pattern faces, 3D intersections (world mm) and, per
//                                         camera, the pixels of the visible ones (ground truth)
//   ground_truth/silhouette_colour_N.png  exact foot masks (8-bit, 255 = foot)
//   ground_truth/projection_matrices.json per camera P = K [R | t], K, R, t, T_world_camera
//
// Every file is written atomically; session.json is written last, so a folder holding a
// session.json is complete. The same feet, options and seed give byte-identical files,
// session.json included (its id is "sim-foot-color-<seed>", no time stamps).
#include <QString>
#include <cstdint>
#include <vector>

#include "simulation/colour/ColourRig.h"
#include "geometry/Mesh.h"

namespace pedis::simulation::colour {

struct ColourSessionSummary {
    QString folder;
    int cameraCount = 0;
    int linegridPointCount = 0;
    std::vector<int> visiblePointsPerCamera;
};

/// Renders and writes the capture into `dir` (created if needed). Refuses (pedis::Error) a
/// folder that already holds a session.json, an empty mesh or one not in the world frame, and
/// invalid options.
ColourSessionSummary writeColourSession(const QString& dir, const geometry::TriangleMesh& feet_world,
                                        const ColourSimOptions& options, std::uint64_t seed);

}  // namespace pedis::simulation::colour
