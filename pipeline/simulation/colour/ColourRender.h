#pragma once
// Image formation of the simulated colour rig: the CPU rasterizer's z-buffer shaded under the
// booth's controlled lighting, in front of the blue booth, then optics and sensor.
//
//   linear RGB = albedo (sRGB decoded) x shading, with
//     shading = ambient + sum over lamps of intensity x max(0, (n.l + w) / (1 + w))
//   (Lambert with a small wrap w for soft shading; six lamps: four above at the booth corners,
//   two below the glass for the soles; seed-dependent jitter of each lamp), then lens
//   vignetting and blur, sRGB encoding, Gaussian sensor noise, 8-bit quantisation.
// A surface facing the lamps squarely is recorded at its documented sRGB value. The glass
// platform is invisible; every ray that hits no object ends on the booth's blue walls (pit
// floor under the glass, ceiling above the sole camera), softly shaded, so the background
// behind the feet is blue in every view. No cast shadows.
//
// Deterministic: the same inputs and seed give the same bytes (noise and texture come from a
// counter-based hash of the seed, the camera and the pixel, not from a global generator).
// Images are io::RgbImage (channels = 3) and io::GrayImage masks (255 inside, 0 outside); encode
// them with io::encodePng.
#include <cstdint>
#include <vector>

#include "simulation/colour/ColourRig.h"
#include "simulation/colour/LineGrid.h"
#include "geometry/Mesh.h"
#include "io/Images.h"
#include "render/Rasterizer.h"

namespace pedis::simulation::colour {

struct Lamp {
    Eigen::Vector3d towards{0, 1, 0};  ///< unit, from the scene towards the lamp (world)
    double intensity = 0;
};
struct BoothLighting {
    double ambient = 0.35;
    double wrap = 0.3;
    std::vector<Lamp> lamps;
    /// Shading factor of a surface with unit world normal n.
    double shade(const Eigen::Vector3d& n) const;
};
/// The booth's lamps for a capture with `seed` (jitter options.lightJitter).
BoothLighting boothLighting(const ColourSimOptions& options, std::uint64_t seed);

/// Linear-light value of an sRGB component (0-1) and back (IEC 61966-2-1).
double srgbToLinear(double c);
double linearToSrgb(double l);

struct FeetView {
    io::RgbImage image;       ///< channels = 3
    io::GrayImage silhouette;  ///< exact: the rasterizer's coverage of the feet mesh (255 = feet)
};

/// The feet (world mm, any per-vertex normals are used for smooth shading) seen by `camera`
/// (index `cameraIndex` in the rig, it selects the noise stream).
FeetView renderFeetView(const geometry::TriangleMesh& feet, const geometry::Camera& camera,
                        const ColourSimOptions& options, std::uint64_t seed, int cameraIndex);

/// The line-grid pattern seen by `camera`; `frame` = rasterize(pattern.mesh, camera), computed
/// when null.
io::RgbImage renderLineGridView(const LineGridPattern& pattern, const geometry::Camera& camera,
                                const ColourSimOptions& options, std::uint64_t seed, int cameraIndex,
                                const render::RasterFrame* frame = nullptr);

/// 255 where the z-buffer holds a triangle, 0 elsewhere (one channel).
io::GrayImage coverageMask(const render::RasterFrame& frame);

}  // namespace pedis::simulation::colour
