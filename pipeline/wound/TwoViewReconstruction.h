#pragma once
// Two-photo reconstruction of a skin ulcer (ulcer document §2.3-2.9):
//   undistort both photos (§2.3, eq. 2.5-2.6) -> Shi-Tomasi minimum-eigenvalue corners in the first
//   (§2.4, eq. 2.7-2.13) -> pyramidal KLT into the second with a forward-backward check (§2.5,
//   eq. 2.14-2.21) -> essential matrix with RANSAC (§2.6) -> pose by SVD with the cheirality test
//   (§2.7, eq. 2.38-2.43) -> densification: corners again with a lower eigenvalue threshold in a
//   ROI (§2.8) -> linear triangulation (§2.9, eq. 2.47-2.51) -> duplicates and outliers removed
//   (§2.10).
//
//   TwoViewOptions o;  // the defaults below
//   TwoViewReconstruction r = reconstructTwoView(calibration.intrinsics, photo1, photo2, outline1, o);
//   // r.points_camera1 in baseline units (|t2| = 1), camera-1 frame (WoundData.h)
//
// Essential matrix: "five_point" (default: cv::findEssentialMat, Nistér's solver in RANSAC) or
// "eight_point" (the document's: normalised 8-point F with RANSAC, rank 2 enforced (eq. 2.27-2.33),
// E = K^T F K (eq. 2.35)). Both refuse too few inliers and a pair without baseline (pure rotation).
#include <functional>

#include "core/Stage.h"
#include "wound/WoundData.h"

namespace pedis::wound {

struct TwoViewOptions {
    QString session;             ///< wound session folder: photos/photo_1, photo_2, masks/photo_1_outline
    QString photo1, photo2;      ///< override the session's photos
    bool allPhotos = true;       ///< also register the session's photos 3, 4, ... (none: the first pair only)
    QString outline;             ///< photo-1 wound mask (255 inside) for the ROI; "" = session's
    int workMaxSide_px = 1600;   ///< photos with a longer side: undistortion, corners, tracks on a level reduced by an integer factor
    // Sparse pass (pose)
    double qualityLevel = 0.001;  ///< §2.4 eq. 2.13: lambda threshold, fraction of the strongest corner
    int maxCorners = 8000;
    double minDistance_px = 6;
    int blockSize_px = 5;        ///< window w(x) of eq. 2.12
    int kltWindow_px = 31;       ///< §2.5: KLT window (skin has little texture: a large one)
    int kltLevels = 4;           ///< pyramid levels (large camera motion between the photos)
    double fbMax_px = 1.0;       ///< forward-backward check: max distance after tracking back
    double kltMinEigen = 1e-5;   ///< KLT refuses windows whose gradient matrix (eq. 2.21) is weaker
    QString essential = QStringLiteral("five_point");
    bool refinePose = true;      ///< refine (R, t) on every epipolar-consistent match (Sampson, Huber)
    double ransacThreshold_px = 1.0;
    double ransacConfidence = 0.999;
    int minInliers = 60;
    double minParallaxDeg = 1.0; ///< median triangulation angle below this: no baseline
    // Dense pass (§2.8)
    double denseQualityLevel = 0.00001;  ///< lower lambda threshold than the sparse pass
    double denseMinDistance_px = 2;
    int denseMaxCorners = 150000;
    QString roi = QStringLiteral("wound");  ///< "wound" (outline + margin) or "border" (image minus frame)
    double roiMarginPercent = 45;        ///< wound ROI: margin, % of the wound's equivalent diameter
    int border_px = 20;                  ///< §2.8: external pixel frame excluded
    double maxReprojection_px = 1.0;
    double duplicate_px = 0.5;           ///< points closer than this in photo 1 are duplicates
    int outlierNeighbours = 16;          ///< statistical outlier removal (§2.10)
    double outlierStdDev = 2.5;
    double minSharpness = 2;             ///< variance of the Laplacian below this: blurred photo
    static void describe(core::OptionBinder<TwoViewOptions>& b);
};

/// Reconstructs from the two photos (colour or grey, same size as the calibration). `outline`
/// may be empty (the ROI is then the image minus its border). Throws pedis::Error with what to
/// do: unreadable or differently sized photos, blurred photo, too few tracked points or inliers,
/// no baseline (pure rotation), wound touching the border.
TwoViewReconstruction reconstructTwoView(const geometry::Intrinsics& camera, const QString& photo1,
                                         const QString& photo2, const QString& outline,
                                         const TwoViewOptions& options,
                                         core::Progress& progress = core::Progress::none());

/// The same from two or more photos: the first pair as above, then photos 3, 4, ... registered
/// to it (PnP on the tracked points with known 3D) and refined together (each pose by LM, the
/// points seen by three or more photos triangulated again from all of them); per-photo
/// reprojection residuals in `viewResiduals`. Throws as above, naming the photo.
TwoViewReconstruction reconstructViews(const geometry::Intrinsics& camera, const QStringList& photos,
                                       const QString& outline, const TwoViewOptions& options,
                                       core::Progress& progress = core::Progress::none());

class TwoViewStage : public core::TypedStage<TwoViewStage, TwoViewOptions, TwoViewReconstruction> {
public:
    QString typeName() const override { return QStringLiteral("wound.two_view"); }
    QString title() const override;
    QString validate() const override;
    QList<core::InputPort> inputs() const override { return {core::port<CameraCalibration>("calibration")}; }
    std::shared_ptr<const TwoViewReconstruction> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::wound
