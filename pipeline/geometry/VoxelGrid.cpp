#include "geometry/VoxelGrid.h"

#include <algorithm>

namespace pedis::geometry {

std::size_t VoxelGrid::count() const { return std::size_t(std::count(filled.begin(), filled.end(), std::uint8_t(1))); }

}  // namespace pedis::geometry
