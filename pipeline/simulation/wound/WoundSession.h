#pragma once
// A simulated wound capture on disk, as the wound workflow reads it (architecture.md
// "Sessions"; ulcer document ch. 2-3): two (photo_count) phone photos of the leg phantom, the chessboard
// calibration photos of the same phone, and the exact ground truth.
//
//   WoundSimOptions o;                                     // defaults: 4000x3000 photos
//   WoundSessionResult r = writeWoundSession("/tmp/wound-1", o, /*seed*/ 42);
//   // /tmp/wound-1/session.json            kind "wound", rig (phone intrinsics), capture, files
//   //              photos/photo_1.jpg, photo_2.jpg            (JPEG, options.jpegQuality)
//   //              calibration/chessboard_01.png ...          (9x6 inner corners, 10 mm squares)
//   //              masks/photo_1_outline.png ...              (255 inside the wound edge)
//   //              masks/photo_1_tissue.png ...               (Tissue values 0-4 per pixel)
//   //              ground_truth.json                          (schema of wound.json, below)
//
// ground_truth.json: {"scale_source":"marker", "area_cm2", "perimeter_mm", "length_mm",
// "width_mm", "max_depth_mm", "volume_cm3", "kundin_area_cm2", "tissue":{"granulation",
// "slough", "necrosis", "other"}, "wbp_tissue":"A|B|C|D", "marker":{"dictionary":"DICT_4X4_50",
// "id", "side_mm", "corners_world_mm", ...}, "cameras":[geometry::toJson of each photo's camera
// plus "photo", "outline_mask", "tissue_mask"], "calibration":{"target", "cameras":[true poses
// of the chessboard photos]}, ...} and further fields documented in "definitions" inside the
// file.
//
// Deterministic: the same options and seed give byte-identical photos, masks, calibration
// images and ground_truth.json; session.json differs only in session_id and its timestamps.
// Every file is written atomically; session.json is written last, so a folder without it is
// not a session. A folder that already holds a session.json is refused.
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <array>
#include <cstdint>
#include <vector>

#include "geometry/Camera.h"
#include "simulation/wound/WoundOptions.h"
#include "simulation/wound/WoundPhantom.h"

namespace pedis::simulation::wound {

struct WoundSessionResult {
    QString folder;           ///< absolute path
    WoundGroundTruth truth;
    QStringList files;        ///< relative paths, in the order written (session.json last)
    double seconds = 0;       ///< wall-clock time
};

/// Writes the session. Throws pedis::Error for invalid options (the message names the option),
/// a folder that already holds a session.json, or a failed write.
WoundSessionResult writeWoundSession(const QString& dir, const WoundSimOptions& options, std::uint64_t seed);

/// The ground_truth.json document for `phantom` photographed by `cameras`; `chessboardCameras`
/// (the calibration photos' true poses, board in the plane Y = 0) go to "calibration".
QJsonObject groundTruthJson(const WoundPhantom& phantom, const std::array<geometry::Camera, 2>& cameras,
                            std::uint64_t seed,
                            const std::vector<geometry::Camera>& chessboardCameras = {});

/// The same for any number of photos (photos/photo_N.jpg, masks/photo_N_*.png).
QJsonObject groundTruthJson(const WoundPhantom& phantom, const std::vector<geometry::Camera>& cameras,
                            std::uint64_t seed, const std::vector<geometry::Camera>& chessboardCameras = {});

/// Angle (degrees) between two cameras' optical axes, and of their relative rotation.
double opticalAxisAngleDeg(const geometry::Camera& a, const geometry::Camera& b);
double relativeRotationDeg(const geometry::Camera& a, const geometry::Camera& b);

}  // namespace pedis::simulation::wound
