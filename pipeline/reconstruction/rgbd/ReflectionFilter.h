#pragma once
// Removal of the platform's "inverted image" of the feet (RGB-D document §4.2, Fig. 11): per
// camera an Otsu threshold of the IR image, a morphological opening of the binary image, and the
// result used as an index map on the depth pixels (depth zeroed outside the mask) before the
// back-projection of depth_to_clouds.
#include <vector>

#include "acquisition/RgbdCapture.h"

namespace pedis::reconstruction {

struct ReflectionFilterOptions {
    int openingKernel_px = 5;      ///< side of the elliptic structuring element (odd)
    bool histogramOfValidDepth = true;  ///< Otsu over pixels with a depth return only
    double minThreshold = 0;       ///< lower bound on the IR threshold (grey levels)

    static void describe(core::OptionBinder<ReflectionFilterOptions>& b) {
        b.integer("opening_kernel_px", &ReflectionFilterOptions::openingKernel_px, "px", 1, 51,
                  "Side of the structuring element of the morphological opening that removes "
                  "isolated mask pixels (RGB-D document §4.2 c; the document gives no size)");
        b.flag("histogram_of_valid_depth", &ReflectionFilterOptions::histogramOfValidDepth,
               "Compute the Otsu threshold over the pixels that have a depth value only "
               "(the dark room would otherwise dominate the histogram); off: the whole IR image "
               "as in the document");
        b.real("min_threshold", &ReflectionFilterOptions::minThreshold, "grey levels", 0, 255,
               "The IR threshold is never below this value (0: pure Otsu)");
    }
};

/// What the filter did to one camera.
struct ReflectionFilterStats {
    QString camera;
    double threshold = 0;          ///< Otsu IR threshold used (grey levels)
    std::size_t validBefore = 0;   ///< pixels with depth before the filter
    std::size_t removed = 0;       ///< of them, zeroed by the mask
};

/// The filtered capture (depth zeroed, and validFrames 0, outside the mask), with what the mask
/// removed per view (the stage's output; the overlays read `removed`).
struct ReflectionFilteredCapture : acquisition::AveragedCapture {
    std::vector<ReflectionFilterStats> stats;  ///< one per view
    std::vector<io::GrayImage> removed;        ///< one per view: 255 = depth pixel the mask zeroed
    /// "camera_1: 1234 of 56789 depth pixels removed (IR threshold 81), ..."
    QString report() const;
};

/// Filters every view. Views without an IR image (or of a wrong size) throw pedis::Error naming
/// the camera. The mask keeps pixels whose IR is above the threshold after the opening.
ReflectionFilteredCapture filterReflections(const acquisition::AveragedCapture& capture,
                                            const ReflectionFilterOptions& options);

/// The IR mask of one camera for review (issue #6): the IR image in grey, the depth pixels the
/// mask removed (reflections) in red, those it kept but the band-pass rejects in blue.
struct IrMaskOverlay {
    QString camera;
    io::RgbImage overlay;
    std::size_t depthPixels = 0;         ///< pixels with depth before the filter
    std::size_t removedPixels = 0;       ///< of them, removed by the mask (red)
    std::size_t bandRejectedPixels = 0;  ///< kept by the mask, outside [z_min, z_max] (blue)
    double removedFraction = 0;          ///< removedPixels / depthPixels
    double bandRejectedFraction = 0;     ///< bandRejectedPixels / depthPixels
};
inline constexpr std::uint8_t kIrRemovedRgb[3] = {230, 40, 30};
inline constexpr std::uint8_t kIrBandRejectedRgb[3] = {40, 130, 255};
/// One overlay per view; `zMin_mm`, `zMax_mm` the band-pass of reconstruction.depth_to_clouds
/// (camera depth, mm).
std::vector<IrMaskOverlay> irMaskOverlays(const ReflectionFilteredCapture& filtered, double zMin_mm,
                                          double zMax_mm);

/// Stage "reconstruction.reflection_filter": input "capture" (AveragedCapture), output the
/// filtered capture as a ReflectionFilteredCapture (an AveragedCapture: feed it to
/// reconstruction.depth_to_clouds). The per-camera removed pixel counts go to the progress
/// message (and the log).
class ReflectionFilterStage
    : public core::TypedStage<ReflectionFilterStage, ReflectionFilterOptions, acquisition::AveragedCapture> {
public:
    QString typeName() const override { return QStringLiteral("reconstruction.reflection_filter"); }
    QString title() const override;
    QString validate() const override;
    QList<core::InputPort> inputs() const override {
        return {core::port<acquisition::AveragedCapture>("capture")};
    }
    std::shared_ptr<const acquisition::AveragedCapture> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::reconstruction
