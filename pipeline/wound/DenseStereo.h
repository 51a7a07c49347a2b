#pragma once
// Dense matching along the epipolar lines once the pose is known: a second densification (after
// the document's KLT densification, §2.8) for the wound's smooth, weakly textured parts (necrosis,
// peri-wound skin) where corners are too few. Both photos are rectified with the pose
// (cv::stereoRectify), matched by semi-global matching (cv::StereoSGBM: a smoothness prior
// carries the match across low texture), and each pixel of the wound ROI is triangulated (§2.9).
//
//   DenseStereoOptions o;                            // every 2nd pixel of the ROI
//   TwoViewReconstruction dense = denseStereo(scaled, o);   // points replaced, same frame/units
//
// With further photos (3, 4, ...) and all_pairs (off by default), photo 1 is matched with each of
// them too, and the points put on one grid of photo-1 pixels. fusion "holes": the further pairs
// fill only the cells photos 1-2 left empty; "median": every pair's points fused per cell (median
// depth, outliers dropped, averaged). On the simulated captures (test_wound_multiview, after the
// bundle adjustment, with the high-pass matching) "holes" made the volume worse (3.2 % / 3.4 % off
// with 3 / 4 photos against 2.9 % from photos 1-2), so photos 1-2 alone make the surface.
//
// Method "none" passes the reconstruction through (the KLT points only).
#include "core/Stage.h"
#include "wound/WoundData.h"

namespace pedis::wound {

struct DenseStereoOptions {
    QString method = QStringLiteral("sgbm");  ///< "sgbm" or "none"
    int step_px = 2;               ///< one point every step pixels of the ROI (of the matching level)
    int blockSize_px = 5;          ///< SGBM matching window
    int uniqueness = 5;            ///< SGBM uniqueness ratio (%)
    double roiMarginPercent = 45;  ///< ROI: outline + this % of the wound's equivalent diameter
    double disparityMargin = 0.25; ///< disparity search: the KLT points' range widened by this fraction
    bool keepKlt = false;          ///< also keep the KLT points
    int matchMaxSide_px = 2000;    ///< photos with a longer side are matched at 1/2, 1/3 ... of their size
    /// photos 3+: also match photo 1 with each and fuse (off: photos 1-2 only)
    bool allPairs = false;
    /// all_pairs: "median" of every pair per cell, or "holes" (pair 1-2 first)
    QString fusion = QStringLiteral("holes");
    double equalizeClip = 0;       ///< CLAHE clip limit before matching (0: off)
    /// both crops minus their local mean (Gaussian sigma, px) before matching (0: off)
    double highpass_px = 16;
    /// SGBM penalties of a 1 px / larger disparity change, per pixel of the matching window
    double p1 = 8, p2 = 16;
    static void describe(core::OptionBinder<DenseStereoOptions>& b) {
        using O = DenseStereoOptions;
        b.choice("method", &O::method, {QStringLiteral("sgbm"), QStringLiteral("none")},
                 "sgbm: semi-global matching of the rectified photos in the ROI; none: keep the KLT points (§2.8)");
        b.integer("step_px", &O::step_px, "px", 1, 16, "One triangulated point every step pixels of the ROI");
        b.integer("block_size_px", &O::blockSize_px, "px", 3, 21, "Side of the SGBM matching window (odd)");
        b.integer("uniqueness", &O::uniqueness, "%", 0, 50, "SGBM: the best match must beat the second by this margin");
        b.real("roi_margin_percent", &O::roiMarginPercent, "%", 5, 400,
               "ROI: the outline plus this % of the wound's equivalent diameter (§2.8)");
        b.real("disparity_margin", &O::disparityMargin, "", 0, 5,
               "Disparity search range: the KLT points' range widened by this fraction on each side");
        b.flag("keep_klt", &O::keepKlt, "Keep the KLT points beside the dense ones");
        b.integer("match_max_side_px", &O::matchMaxSide_px, "px", 400, 20000,
                  "Photos whose longer side exceeds this are rectified and matched on a level reduced by the smallest "
                  "integer factor that fits (12 MP skin photos have too little texture per pixel for the matching "
                  "window)");
        b.real("equalize_clip", &O::equalizeClip, "", 0, 40,
               "Local contrast equalisation (CLAHE clip limit, 8 x 8 tiles) of both rectified "
               "photos before matching; "
               "0: off (highpass_px does what it did for dark skin, without raising the noise in "
               "the wound bed)");
        b.real("highpass_px", &O::highpass_px, "px", 0, 64,
               "Both rectified crops minus their local mean (a Gaussian of this sigma) before "
               "matching: the shading of "
               "the skin differs between the photos (the flash moves with the phone), and on faint "
               "(dark) skin texture "
               "it pulled the matches several mm off; 0: off");
        b.real("p1", &O::p1, "", 0, 200,
               "SGBM penalty of a 1 px disparity change, per pixel of the matching window");
        b.real("p2", &O::p2, "", 0, 800,
               "SGBM penalty of a larger disparity change, per pixel of the matching window "
               "(OpenCV suggests 32; "
               "larger smooths the wound's steep walls into the skin ring on faint texture)");
        b.choice("fusion", &O::fusion, {QStringLiteral("median"), QStringLiteral("holes")},
                 "all_pairs: median = every pair's points fused per photo-1 cell; holes = the "
                 "other pairs fill only the cells photos 1-2 left empty");
        b.flag("all_pairs", &O::allPairs,
               "With photos 3+: also match photo 1 with every further photo and fuse the points on "
               "photo 1's pixel grid (off: photos 1-2 only; on the simulated captures the "
               "further pairs made the volume less exact)");
    }
};

/// Throws pedis::Error without an outline (the ROI) or when the rectified search fails. The
/// triangulation runs in chunks of rows on progress.pool() (core::parallelFor; joined in row
/// order); cancel is polled between the steps and the chunks. cv::StereoSGBM::compute is one
/// uninterruptible call (checked right before and after).
TwoViewReconstruction denseStereo(const TwoViewReconstruction& r, const DenseStereoOptions& options,
                                  core::Progress& progress = core::Progress::none());

class DenseStereoStage : public core::TypedStage<DenseStereoStage, DenseStereoOptions, TwoViewReconstruction> {
public:
    QString typeName() const override { return QStringLiteral("wound.dense_stereo"); }
    QString title() const override;
    QList<core::InputPort> inputs() const override { return {core::port<TwoViewReconstruction>("reconstruction")}; }
    std::shared_ptr<const TwoViewReconstruction> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::wound
