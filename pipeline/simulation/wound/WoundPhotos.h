#pragma once
// Simulated phone photos of the wound phantom and of the calibration chessboard (ulcer document
// ch. 2.2-2.3 and 3.1): rendered with the CPU rasterizer through an exact pinhole (in tiles, on
// up to 4 threads), shaded in linear light with a flash beside the lens, ambient and ceiling
// light and vignetting, encoded to sRGB, blurred slightly, distorted with the lens model
// (cv::remap; for every output pixel the ideal pixel comes from cv::undistortPoints, computed once
// per camera and kept for the next photo) and given sensor noise (read + shot noise).
// Printed targets (marker, chessboard) are anti-aliased exactly (4 x 4 rays per edge pixel).
// Deterministic: the same inputs and seeds give the same pixels, whatever the thread count.
// A 4000 x 3000 photo takes about 2-3 s on 2 cores (plus ~1.5 s once for the lens maps).
//
//   WoundPhantom phantom(options, seed);
//   auto cams = woundPhotoCameras(phantom, seed);            // two photos, 10-20 degrees apart
//   WoundPhoto photo = renderWoundPhoto(phantom, cams[0], /*noiseSeed*/ 11);
//   QByteArray jpeg = io::encodeJpeg(photo.rgb, options.jpegQuality);
//   for (const auto& cam : chessboardCameras(options, seed))
//       io::RgbImage board = renderChessboardPhoto(options, cam, 12);
//
// Pixel coordinates follow geometry::Camera (and OpenCV): (0, 0) is the centre of the top-left
// pixel. The photos' cameras carry the distortion of the options; projectWorld() gives where a
// point appears in the (distorted) photo.
#include <array>
#include <cstdint>
#include <vector>

#include "geometry/Camera.h"
#include "io/Images.h"
#include "simulation/wound/WoundOptions.h"
#include "simulation/wound/WoundPhantom.h"

namespace pedis::simulation::wound {

/// The simulated phone: intrinsics from the options (principal point: see WoundSimOptions),
/// name "phone", serial "sim-phone-1", pose identity.
geometry::Camera phoneCamera(const WoundSimOptions& options);

/// Poses of the two wound photos: both aimed at the wound (within a few mm), optical axes
/// options.photoAngleDeg apart about a seeded axis in the skin's tangent plane, distances
/// photoDistanceMm +- 6 % (kept within 150-300 mm), image right roughly along the leg (distal),
/// a common roll of up to
/// 4 degrees (+- 1 between the photos, so the relative rotation stays close to the axis angle).
/// Throws pedis::Error if the wound or the marker would leave a photo.
std::array<geometry::Camera, 2> woundPhotoCameras(const WoundPhantom& phantom, std::uint64_t seed);
/// `count` (>= 2) photos: the first two as above, each further one tilted about the axis across
/// the pair's (+1/2, -1/2, +1, -1 x photoAngleDeg), with its own seeded distance, aim and roll.
std::vector<geometry::Camera> woundPhotoCameras(const WoundPhantom& phantom, std::uint64_t seed, int count);

struct WoundPhoto {
    geometry::Camera camera;
    io::RgbImage rgb;            ///< what the phone records (distorted, noisy), channels = 3
    io::GrayImage outlineMask;   ///< 1 channel, 255 where the wound (inside its edge) is seen
    io::GrayImage tissueLabels;  ///< 1 channel, Tissue values (0 outside the wound)
    double seconds = 0;   ///< wall-clock time of the rendering
};

/// Renders one photo of the phantom (its drape, leg, wound and marker card) seen by `camera`.
WoundPhoto renderWoundPhoto(const WoundPhantom& phantom, const geometry::Camera& camera,
                            std::uint64_t noiseSeed);

/// The printed calibration target: inner corners 9 x 6, squares 10 mm, 10 mm white margin. It
/// lies on a table in the world plane Y = 0, centred at the origin, columns along +X, rows
/// along +Z.
struct ChessboardTarget {
    int innerColumns = 9, innerRows = 6;
    double square_mm = 10, margin_mm = 10;
    /// World position of inner corner (column c, row r), c < innerColumns, r < innerRows.
    Eigen::Vector3d corner(int c, int r) const;
    /// Corners of the paper sheet (world).
    std::array<Eigen::Vector3d, 4> paperCorners() const;
    bool isBlackAt(double x_mm, double z_mm) const;
};

/// `options.chessboardPhotos` varied poses (tilt 0-40 degrees, 200-320 mm, any roll, the board
/// anywhere in the frame), each with the whole sheet inside the photo.
std::vector<geometry::Camera> chessboardCameras(const WoundSimOptions& options, std::uint64_t seed);

/// Renders one calibration photo (RGB, channels = 3, distorted, noisy).
io::RgbImage renderChessboardPhoto(const WoundSimOptions& options, const geometry::Camera& camera,
                                   std::uint64_t noiseSeed, double* seconds = nullptr);

}  // namespace pedis::simulation::wound
