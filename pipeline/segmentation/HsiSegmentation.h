#pragma once
// Segmentation of the feet against the blue booth (line-grid document §2.3, §3.2): RGB -> HSI
// (the formulas of simulation/colour/Hsi.h, the one implementation), a pixel is background when
// its hue lies within hue_window_deg of the background hue AND its saturation reaches
// min_saturation (the document: "perfect uniformity [of hue] with a sufficiently high
// saturation"); the foot mask is then cleaned by the two morphological operators of [MLRF03]:
// an opening (removes specks) followed by a geodesic dilation iterated to stability, i.e. the
// reconstruction by dilation of the opened mask under the raw mask (restores the exact outline
// of every part that survived the opening). The same is done on the background (holes).
//
//   SilhouetteOptions o;                       // documented defaults
//   double hue = 0;
//   io::GrayImage mask = segmentHsi(image, o, "colour_1", &hue);   // 255 = foot
//
// Pixels (u, v), row 0 at the top. Throws pedis::Error: background not blue (says the hue
// found), a silhouette touching the image border (foot outside the field of view), no foot.
#include <QString>
#include <vector>

#include "core/Stage.h"
#include "io/Images.h"

namespace pedis::segmentation {

struct SilhouetteOptions {
    double backgroundHue_deg = -1;  ///< -1: measured on the image border
    double hueWindow_deg = 25;      ///< background: hue within this of the background hue
    /// and saturation at least this (HSI S in [0, 1]). The booth blue has S = 0.36, skin's hue is
    /// far from it; what the threshold decides is the outline's mixed pixels, whose chromaticity
    /// is weighted by intensity: half dark skin / half blue still looks blue but less saturated,
    /// half light skin / half blue is nearly grey. 0.20 (0.55 of the booth's S) is where the
    /// simulated light, medium and dark (Monk 2, 5, 9) silhouettes all reach IoU >= 0.995 (0.15:
    /// dark 0.988; 0.25: light 0.994).
    double minSaturation = 0.20;
    double blueHueMin_deg = 180;    ///< the measured background hue must be blue:
    double blueHueMax_deg = 260;    ///<   within [min, max]
    int openingRadius_px = 2;       ///< structuring element (disc) of the opening
    int minArea_px = 200;           ///< foot parts smaller than this are dropped
    bool rejectBorderTouch = true;  ///< a foot touching the image border is an error
    int borderMargin_px = 2;

    template <class O>
    static void describe(core::OptionBinder<O>& b) {
        b.real("background_hue_deg", &SilhouetteOptions::backgroundHue_deg, "deg", -1, 360,
               "Hue of the booth background (-1: measured on the image border; §3.2 Pantone 542 U)");
        b.real("hue_window_deg", &SilhouetteOptions::hueWindow_deg, "deg", 1, 90,
               "Background pixels have a hue within this angle of the background hue (§3.2)");
        b.real("min_saturation", &SilhouetteOptions::minSaturation, "", 0, 1,
               "Background pixels have at least this HSI saturation (§3.2: sufficiently high)");
        b.real("blue_hue_min_deg", &SilhouetteOptions::blueHueMin_deg, "deg", 0, 360,
               "Smallest hue accepted as the blue background");
        b.real("blue_hue_max_deg", &SilhouetteOptions::blueHueMax_deg, "deg", 0, 360,
               "Largest hue accepted as the blue background");
        b.integer("opening_radius_px", &SilhouetteOptions::openingRadius_px, "px", 0, 20,
                  "Radius of the opening before the geodesic dilation ([MLRF03])");
        b.integer("min_area_px", &SilhouetteOptions::minArea_px, "px", 0, 1000000,
                  "Foot parts (and background holes) smaller than this are removed");
        b.flag("reject_border_touch", &SilhouetteOptions::rejectBorderTouch,
               "Refuse a silhouette touching the image border (the foot is outside the field of view)");
    }
};

/// 255 = foot (not background). `backgroundHue` receives the hue used. Throws pedis::Error.
io::GrayImage segmentHsi(const io::RgbImage& image, const SilhouetteOptions& options, const QString& camera,
                         double* backgroundHue = nullptr);
/// 255 where the grey level ((R + G + B) / 3, in [0, 1]) exceeds `threshold` (a bright object
/// on a dark background), cleaned like segmentHsi's mask.
io::GrayImage segmentBrightness(const io::RgbImage& image, double threshold, const SilhouetteOptions& options,
                                const QString& camera);
/// Opening then reconstruction by dilation, on the mask and on its complement; parts smaller
/// than minArea_px removed. Throws pedis::Error for a border-touching result when asked.
io::GrayImage cleanMask(const io::GrayImage& raw, const SilhouetteOptions& options, const QString& camera);
/// The image with the background darkened and the silhouette outline in yellow (RGB).
io::RgbImage silhouetteOverlay(const io::RgbImage& image, const io::GrayImage& mask);
/// Intersection over union of two masks of the same size (non-zero = inside).
double maskIoU(const io::GrayImage& a, const io::GrayImage& b);

struct ViewSilhouette {
    QString camera;
    io::GrayImage mask;     ///< 255 = foot
    io::RgbImage overlay;   ///< the foot image, background darkened, outline in yellow
    double backgroundHue_deg = 0;
};
struct SilhouetteSet : core::Data {
    QString session;
    std::vector<ViewSilhouette> views;
    QString summary() const override;
};

struct SilhouetteStageOptions : SilhouetteOptions {
    QString session;
    static void describe(core::OptionBinder<SilhouetteStageOptions>& b) {
        b.text("session", &SilhouetteStageOptions::session, "Colour session folder (frames/<camera>.png)");
        SilhouetteOptions::describe(b);
    }
};

class HsiSegmentationStage
    : public core::TypedStage<HsiSegmentationStage, SilhouetteStageOptions, SilhouetteSet> {
public:
    QString typeName() const override { return QStringLiteral("segmentation.hsi_background"); }
    QString title() const override;
    QString validate() const override;
    std::shared_ptr<const SilhouetteSet> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::segmentation
