#pragma once
// Writes a complete simulated RGB-D foot capture as a session folder (architecture.md
// "Sessions"): session.json, the tower-block calibration capture, the foot capture (cameras one
// after another, N frames each), and ground_truth.json.
//
//   frames/camera_<i>/depth_<k>.png   16-bit depth, whole mm, 0 = invalid
//   frames/camera_<i>/ir_<k>.png      8-bit IR
//   calibration/tower/camera_<i>/...  the same for the tower block
//   ground_truth.json                 exact camera poses, tower marks, feet landmarks and the
//                                     eight measurements (schema of measurements.json), and
//                                     with realism on, "realism": the faults' actual values
#include <QJsonObject>
#include <QString>
#include <cstdint>
#include <functional>

#include "core/Progress.h"
#include "simulation/FootPhantom.h"
#include "simulation/RgbdRealism.h"
#include "simulation/RgbdRig.h"

namespace pedis::simulation {

struct RgbdSimOptions {
    int frames = 60;            ///< frames per camera (the document averages 60, §4.1)
    QString phantomMesh;        ///< a foot mesh file to use instead of the parametric foot
    QString phantomPose;        ///< optional 4x4 T_world_file (mm) for it; empty: found by itself
    FootPhantomParams phantom;  ///< the parametric foot
    RgbdNoiseModel noise;
    /// A real rig's and sensor's faults (issue 19 part 5); all off by default (today's session,
    /// byte for byte). When any is on, ground_truth.json gets "realism" (RgbdRealism.h).
    RgbdRealism realism;
    /// When set, also write per view the cloud of its averaged depth frame as another rig exports
    /// it: view_<k>.ply (Open3D-style binary PLY, doubles, metres, the view's camera frame) and
    /// view_<k>.pose.txt (the NOMINAL T_world_view, 4x4 row-major, translation in metres).
    QString exportCloudsDir;
};

/// Writes the session into `dir` (created; must not already hold a session). Throws pedis::Error.
/// The same options and seed give byte-identical files. Progress is reported from the
/// simulator's frame threads too (Progress::report is thread-safe); the cancel is polled after
/// every frame (CancelledError).
void writeRgbdSession(const QString& dir, const RgbdSimOptions& options, std::uint64_t seed,
                      core::Progress& progress = core::Progress::none());

/// Ground truth of a foot pair: per foot the landmarks and the eight measurements computed on
/// the exact surface (schema of measurements.json: "left", "right", "units").
QJsonObject feetGroundTruth(const measurement::FootPair& feet);

}  // namespace pedis::simulation
