#pragma once
// The colour map of per-vertex values in the 3D views (the wound's depth below the skin): 256
// steps from blue (low) through cyan, green and yellow to red (high), HSV hue 0.667 -> 0 at full
// saturation and value, as VTK's vtkLookupTable with SetHueRange(0.667, 0). The scalar bar beside
// the view draws with the same table (widgets/ScalarBar fills its lookup table from table()), so
// the mesh and the bar agree. Pure and thread-safe: workers colour meshes with it.
//
//   const render::ColourMap map{0.0, maxDepth_mm};
//   mesh.colors = map.colours(vertexDepth_mm);  // one colour per value
#include <array>
#include <vector>

#include "geometry/Mesh.h"

namespace pedis::render {

struct ColourMap {
    static constexpr int kSteps = 256;
    double lo = 0;  ///< values at or below get the first (blue) colour
    double hi = 1;  ///< values at or above get the last (red) colour; hi <= lo: lo + 1

    /// The step of `value`: [lo, hi] split into kSteps equal bins; NaN gives step 0.
    int step(double value) const;
    geometry::Rgb8 colour(double value) const { return table()[std::size_t(step(value))]; }
    std::vector<geometry::Rgb8> colours(const std::vector<float>& values) const;
    /// The kSteps colours, blue first.
    static const std::array<geometry::Rgb8, kSteps>& table();
};

}  // namespace pedis::render
