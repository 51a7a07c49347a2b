#pragma once
// Bundle adjustment of a wound reconstruction with three or more photos (issue 8 §2: "registered
// to the first pair and refined together"): every photo's pose but photo 1's (the model frame)
// and every sparse point, minimising the reprojection error of all their observations in the
// undistorted photos (pinhole, the calibrated K fixed) under a robust loss (Huber or Cauchy).
// The metric scale set by the marker stays. pair "marker" (default): photo 2 is held at the marker
// stage's pose (the marker's PnP, more accurate than the matches can give on a shallow scene);
// pair "baseline": photo 2 is free but for its baseline length |t2| (its direction is free). Either
// way the gauge is fully fixed (photo 1: 6 dof, |t2|: scale).
// Solver: Ceres (Levenberg-Marquardt, Schur complement on the points), one thread so that the
// result is the same run to run.
//
//   BundleAdjustmentOptions o;                 // Huber, 1 px
//   TwoViewReconstruction ba = bundleAdjust(scaled, o);   // same frame and units (mm)
//
// Afterwards observations of photos 3+ reprojecting farther than max_reprojection_px are dropped,
// and points whose photo-1 or photo-2 residual exceeds it are removed.
#include "core/Stage.h"
#include "wound/WoundData.h"

namespace pedis::wound {

struct BundleAdjustmentOptions {
    bool enabled = true;  ///< off: the reconstruction passes through
    int minPhotos = 3;    ///< fewer photos: passed through (the marker pair stands)
    QString pair =
        QStringLiteral("marker");            ///< photo 2: "marker" (held) or "baseline" (|t2| held)
    QString loss = QStringLiteral("huber");  ///< "huber", "cauchy" or "none" (plain least squares)
    double lossScale_px = 1.0;        ///< residual (px) where the robust loss departs from squares
    int maxIterations = 100;          ///< Levenberg-Marquardt iterations at most
    double maxReprojection_px = 1.5;  ///< after the adjustment: farther observations dropped
    static void describe(core::OptionBinder<BundleAdjustmentOptions>& b);
};

/// Adjusts `r` (any units; photo 2's baseline length is kept). Fills r.bundle. Throws
/// pedis::Error when the solver fails or too few points survive. Cancel: polled after every
/// solver iteration (a ceres::IterationCallback that aborts the solve), then CancelledError.
TwoViewReconstruction bundleAdjust(const TwoViewReconstruction& r,
                                   const BundleAdjustmentOptions& options,
                                   core::Progress& progress = core::Progress::none());

class BundleAdjustmentStage
    : public core::TypedStage<BundleAdjustmentStage, BundleAdjustmentOptions,
                              TwoViewReconstruction> {
  public:
    QString typeName() const override { return QStringLiteral("wound.bundle_adjust"); }
    QString title() const override;
    QString validate() const override;
    QList<core::InputPort> inputs() const override {
        return {core::port<TwoViewReconstruction>("reconstruction")};
    }
    std::shared_ptr<const TwoViewReconstruction> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::wound
