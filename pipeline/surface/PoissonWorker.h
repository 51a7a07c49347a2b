#pragma once
// PCL's Poisson reconstruction (Kazhdan's code) keeps static state (its octree allocator), so
// two reconstructions in one process must take turns. To mesh both feet at once (RGB-D document
// §4.5), a second reconstruction runs in a worker process, a fork of this one (it inherits the
// input; no executable to start again): it runs the same reconstruction and sends the mesh back
// through a pipe. Same code, same input, same output as in-process: the result does not depend
// on which path ran.
//
// Cancel (core/Progress.h): PCL's reconstruction cannot be interrupted, so a caller that can
// cancel (any Progress but Progress::none()) always gets the worker process, which the parent
// waits for polling the cancel every 20 ms and kills (SIGKILL) on cancel, then throws
// CancelledError. Only when the worker cannot be started does it run in this process, checked
// before and after (the one uninterruptible PCL call of core/Progress.h).
#include <array>
#include <optional>
#include <vector>

#include "core/Progress.h"

namespace pedis::surface {

struct PoissonInput {
    std::vector<std::array<float, 6>> points;  ///< x, y, z (mm), unit normal
    int depth = 8;
    float samplesPerNode = 2;
};

struct PoissonOutput {
    std::vector<std::array<float, 3>> vertices;  ///< mm
    std::vector<std::array<int, 3>> triangles;
};

/// Runs PCL's Poisson in this process, taking turns with other threads of the process (the wait
/// for the turn polls the cancel; the reconstruction itself is one uninterruptible call).
PoissonOutput poissonInProcess(const PoissonInput& input,
                               core::Progress& progress = core::Progress::none());

/// Runs it in a worker process when another reconstruction holds this process's turn or the
/// caller can cancel, else in this process. Falls back to waiting for the turn when the worker
/// cannot be started or fails. Throws CancelledError on cancel (the worker killed).
PoissonOutput poissonAnywhere(const PoissonInput& input,
                              core::Progress& progress = core::Progress::none());

}  // namespace pedis::surface
