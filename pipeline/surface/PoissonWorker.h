#pragma once
// PCL's Poisson reconstruction (Kazhdan's code) keeps static state (its octree allocator), so
// two reconstructions in one process must take turns. To mesh both feet at once (RGB-D document
// §4.5), a second reconstruction runs in a worker process, a fork of this one (it inherits the
// input; no executable to start again): it runs the same reconstruction and sends the mesh back
// through a pipe. Same code, same input, same output as in-process: the result does not depend
// on which path ran.
#include <array>
#include <optional>
#include <vector>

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

/// Runs PCL's Poisson in this process, taking turns with other threads of the process.
PoissonOutput poissonInProcess(const PoissonInput& input);

/// Runs it in a worker process when another reconstruction holds this process's turn, else in
/// this process. Falls back to waiting for the turn when the worker cannot be started or fails.
PoissonOutput poissonAnywhere(const PoissonInput& input);

}  // namespace pedis::surface
