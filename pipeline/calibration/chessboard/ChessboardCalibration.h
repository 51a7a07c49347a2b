#pragma once
// Chessboard calibration of the wound camera (ulcer document §2.2, §3.1): the intrinsic matrix K
// (eq. 2.3), radial k1, k2 (k3 optional, eq. 2.5) and tangential p1, p2 (eq. 2.6) distortion,
// with the RMS reprojection error. Done once per phone and reused for every visit (camera file).
//
//   ChessboardOptions o;                      // 9 x 6 inner corners, 10 mm squares (§3.1)
//   CameraCalibration c = calibrateChessboard(chessboardPhotos("/session/calibration"), o);
//   writeCameraFile(c, "camera.json");
//
// Corners: cv::findChessboardCorners then cv::cornerSubPix; model: cv::calibrateCamera (Zhang).
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "core/Stage.h"
#include "io/Images.h"
#include "wound/WoundData.h"

namespace pedis::calibration {

struct ChessboardOptions {
    QString session;             ///< wound session folder: its calibration photos and pattern
    QString images;              ///< folder of chessboard photos (overrides the session's)
    QString cameraFile;          ///< a camera file to reuse instead of calibrating
    int cols = 9;                ///< inner corners along a row
    int rows = 6;                ///< inner corners along a column
    double square_mm = 10;       ///< §3.1: 1 cm squares
    bool k3 = false;             ///< §2.3: two radial coefficients usually suffice
    bool fixAspectRatio = false; ///< fx / fy fixed at 1 (OpenCV's sample calibrations do this)
    int subpixWindow_px = 5;     ///< half side of cornerSubPix's search window
    static void describe(core::OptionBinder<ChessboardOptions>& b) {
        b.text("session", &ChessboardOptions::session,
               "Wound session folder: its calibration photos and pattern (session.json capture.calibration)");
        b.text("images", &ChessboardOptions::images, "Folder of chessboard photos (PNG/JPEG); overrides the session");
        b.text("camera_file", &ChessboardOptions::cameraFile,
               "Reuse this camera file (pedis-cli calibrate chessboard) instead of calibrating (§3.1: once per phone)");
        b.integer("cols", &ChessboardOptions::cols, "corners", 3, 50, "Inner corners along a chessboard row (§3.1)");
        b.integer("rows", &ChessboardOptions::rows, "corners", 3, 50, "Inner corners along a chessboard column");
        b.real("square_mm", &ChessboardOptions::square_mm, "mm", 0.5, 200,
               "Side of a chessboard square (§3.1: 1 cm)");
        b.flag("k3", &ChessboardOptions::k3, "Estimate the third radial coefficient k3 (§2.3 eq. 2.5: wide-angle lenses)");
        b.flag("fix_aspect_ratio", &ChessboardOptions::fixAspectRatio, "Keep fx = fy (square pixels, skew 0 as in §3.1)");
        b.integer("subpix_window_px", &ChessboardOptions::subpixWindow_px, "px", 2, 30,
                  "Half side of the sub-pixel corner search window (cv::cornerSubPix)");
    }
};

/// A calibration passes when its RMS reprojection error is at most this (px). OpenCV's samples
/// reach 0.2-0.5 px on good photos; above 1 px the corners or the lens model are wrong.
inline constexpr double kChessboardPassRms_px = 1.0;
/// Calibration needs the whole board in at least this many photos; 10-15 views are advised.
inline constexpr int kChessboardMinViews = 3;

/// The board found (or not) in one photo. Pixel coordinates as geometry::Camera: (0, 0) is the
/// centre of the top-left pixel.
struct ChessboardDetection {
    QString photo;                            ///< absolute path ("" for an image in memory)
    int width = 0, height = 0;                ///< px
    bool found = false;                       ///< every cols x rows inner corner found
    std::vector<Eigen::Vector2d> corners_px;  ///< sub-pixel, row by row as the board frame (px)
    QString reason;                           ///< why the board was not found, what to do
    double sharpness = 0;                     ///< variance of the Laplacian (grey levels^2)
};

/// Finds the cols x rows inner corners (findChessboardCorners, cornerSubPix). Never throws: an
/// unreadable photo or a board not found gives found = false with the reason.
ChessboardDetection detectChessboard(const QString& photo, const ChessboardOptions& options);
ChessboardDetection detectChessboard(const io::RgbImage& image, const ChessboardOptions& options);

/// Calibrates from detections: the found ones, in order (result.images and perViewRms_px follow
/// them; photos not found go to result.rejected). Throws pedis::Error when sizes differ or fewer
/// than kChessboardMinViews boards were found.
wound::CameraCalibration calibrateFromDetections(const std::vector<ChessboardDetection>& detections,
                                          const ChessboardOptions& options);

/// Variance of the Laplacian of the grey image: the sharpness measure of the wound pipeline
/// (TwoViewOptions::minSharpness; below it a photo is refused as blurred).
double laplacianVariance(const io::RgbImage& image);

/// The chessboard photos of a folder (*.png, *.jpg, *.jpeg, *.bmp, *.tif), sorted by name.
/// Throws pedis::Error for a missing or empty folder.
QStringList chessboardPhotos(const QString& folder);

/// Calibrates from `photos`; progress per photo, the cancel polled before each (one board search
/// and cv::calibrateCamera are single uninterruptible calls). Throws pedis::Error when photos
/// differ in size or fewer than 3 show the whole board.
wound::CameraCalibration calibrateChessboard(const QStringList& photos, const ChessboardOptions& options,
                                      core::Progress& progress = core::Progress::none());

class ChessboardCalibrationStage
    : public core::TypedStage<ChessboardCalibrationStage, ChessboardOptions, wound::CameraCalibration> {
public:
    QString typeName() const override { return QStringLiteral("calibration.chessboard"); }
    QString title() const override;
    QString validate() const override;
    std::shared_ptr<const wound::CameraCalibration> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::calibration
