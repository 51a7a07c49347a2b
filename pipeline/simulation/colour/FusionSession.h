#pragma once
// A simulated session with both rigs looking at the same phantom feet in the same world frame
// (kind "foot-color"): the five colour cameras of ColourFeetSession.h, plus the four RGB-D
// cameras' clouds as the RGB-D pipeline makes them (frames averaged per pixel over the valid
// values, reflections removed, band-pass, back-projected with the exact calibration):
//
//   rgbd/camera_N.ply          one cloud per RGB-D camera, world frame, mm
//   ground_truth/left.ply ...  the exact foot surfaces (world, mm)
//   session.json "rgbd"        {"clouds": {camera: file}, "cameras": [...], "frames_averaged", ...}
//
// The same feet, options and seed give byte-identical files.
#include <QString>
#include <cstdint>

#include "simulation/FootPhantom.h"
#include "simulation/RgbdRig.h"
#include "simulation/colour/ColourSession.h"

namespace pedis::simulation::colour {

struct FusionSimOptions {
    int frames = 60;  ///< RGB-D frames averaged per camera (RGB-D document §4.1)
    simulation::RgbdNoiseModel noise;
};

/// Writes the colour session of `feet` into `dir` (see writeColourFeetSession) and adds the
/// RGB-D clouds. Throws pedis::Error (folder already holding a session, bad options).
simulation::colour::ColourSessionSummary writeColourRgbdSession(
    const QString& dir, const measurement::FootPair& feet,
    const simulation::colour::ColourSimOptions& colour, const FusionSimOptions& rgbd,
    std::uint64_t seed);

}  // namespace pedis::simulation::colour
