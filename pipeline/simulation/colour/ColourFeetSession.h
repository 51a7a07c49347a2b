#pragma once
// A simulated colour-rig capture of a foot pair, with the feet's ground truth: the colour
// session of ColourSession.h plus ground_truth.json in the schema of measurements.json.
#include "simulation/FootPhantom.h"
#include "simulation/colour/ColourSession.h"

namespace pedis::simulation::colour {

/// Writes the colour session of `feet` (world mm) into `dir` and its ground_truth.json (left
/// and right landmarks and measurements from the exact surfaces). Throws pedis::Error.
ColourSessionSummary writeColourFeetSession(const QString& dir, const measurement::FootPair& feet,
                                            const ColourSimOptions& options, std::uint64_t seed);

}  // namespace pedis::simulation::colour
