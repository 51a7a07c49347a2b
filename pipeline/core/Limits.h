#pragma once
// Resource limits (issue 18 part 5): inputs beyond these are refused before any work starts,
// with a message giving the limit and what to do. One place, so that the CLI, the GUI, the
// loaders and the tests agree.
#include <cstdint>

namespace pedis::limits {

/// Points in one cloud file (the loaders refuse a header announcing more).
inline constexpr std::uint64_t kMaxPoints = 50'000'000;
/// Pixels of one image (PNG/JPEG header dimensions, checked before decoding), 100 MP.
inline constexpr std::uint64_t kMaxImagePixels = 100'000'000;
/// Pixels along one side of an image or a camera (OpenCV's codecs allow more; no sensor has).
inline constexpr int kMaxImageSide_px = 16384;
/// Views (cameras, clouds, images) of one reconstruction.
inline constexpr int kMaxViews = 64;
/// Cells of one voxel grid (2 G = 2^31): a bit per cell would already be 256 MB.
inline constexpr std::uint64_t kMaxVoxelCells = std::uint64_t(1) << 31;

}  // namespace pedis::limits
