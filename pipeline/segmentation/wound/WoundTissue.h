#pragma once
// Tissue classes of the wound bed (ulcer document §1.4.1: "four main colors ... black
// corresponding to necrosis, red to granulation, yellow to fibrin and white to infection. Each
// colour has a degree of tolerance"), their fractions, the Wound Bed Preparation tissue score
// and the clinician's exudate score (domain.md "Wound assessment"; issue #8 item 6).
//
// Each wound pixel is converted to CIELAB (OpenCV, sRGB D65, L* 0-100) and compared with four
// prototype colours; its class is the nearest prototype by the distance
//     dE = sqrt((dL / kL)^2 + da^2 + db^2)
// (CIE76 with a lightness weight kL, as CIE94/CIEDE2000 use). A pixel farther than its class's
// tolerance from every prototype is still given the nearest class (the document classifies all
// wound pixels into the four groups) and counted as "unmatched" so that the review can flag an
// unusual photo.
//
// Prototypes (sRGB, converted to CIELAB at run time): granulation (176, 60, 54), slough
// (205, 172, 105), necrosis (55, 38, 35), other/white (220, 208, 196). The tolerances and the
// lightness weight are options. A 3 x 3 majority filter of the labels inside the wound removes
// isolated pixels (option majority_filter).
//
// Label values (8-bit, same frame as the photo): 0 outside the wound, 1 granulation, 2 slough,
// 3 necrosis, 4 other (white: maceration/infection), the Tissue values of the wound simulator.
//
// The one table of the classes (tissueClasses()): key, display name and colour, read by the
// review's overlay and legend, the PDF report's map and legend and wound_tissue.png.
#include <QString>
#include <cstdint>
#include <span>

#include "core/Stage.h"
#include "io/Images.h"
#include "segmentation/wound/WoundSegmentation.h"

namespace pedis::segmentation {

enum class TissueClass : std::uint8_t { None = 0, Granulation = 1, Slough = 2, Necrosis = 3, Other = 4 };

/// One tissue class: its key (JSON, CSV, option names), its English display name (translated
/// with QCoreApplication::translate(kTissueTranslationContext, name)) and the colour of the
/// tissue maps and legends (sRGB).
struct TissueClassInfo {
    TissueClass cls;
    const char* key;   ///< "granulation", "slough", "necrosis", "other"
    const char* name;  ///< "Granulation", "Slough (fibrin)", "Necrosis", "Other (white)"
    std::uint8_t r, g, b;
};
/// The translation context of TissueClassInfo::name.
inline constexpr const char* kTissueTranslationContext = "Tissue";
/// The four classes in label order (granulation red, slough yellow, necrosis black, other white).
std::span<const TissueClassInfo> tissueClasses();
/// The row of `c`; nullptr for None.
const TissueClassInfo* tissueClassInfo(TissueClass c);
QString tissueClassName(TissueClass c);  ///< the key; "none" for None
/// The labels in the classes' colours (RGBA, channels = 4), transparent where the label is 0
/// (outside the wound); a label above Other is drawn as Other.
io::RgbaImage tissueColourMap(const io::GrayImage& labels);

struct TissueOptions {
    double lightnessWeight = 2.0;    ///< kL: lightness differences count 1/kL (flash, shading)
    double granulationToleranceDe = 35;  ///< dE radius of the red class
    double sloughToleranceDe = 30;       ///< dE radius of the yellow class
    double necrosisToleranceDe = 25;     ///< dE radius of the black class
    double otherToleranceDe = 25;        ///< dE radius of the white class
    bool majorityFilter = true;        ///< 3 x 3 majority of the labels inside the wound
    double necrosisPresentPercent = 1.0;  ///< WBP D when necrosis covers more than this
    double granulationFullPercent = 95;   ///< WBP A when granulation covers at least this
    int exudateScore = 0;            ///< entered by the clinician: 1-3, 0 = not assessed

    static void describe(core::OptionBinder<TissueOptions>& b);
    QString validate() const;
};

struct TissueResult {
    io::GrayImage labels;   ///< TissueClass values, 0 outside the mask
    double granulation = 0, slough = 0, necrosis = 0, other = 0;  ///< shares of the wound, sum 1
    double unmatched = 0;   ///< share of wound pixels outside every tolerance
    std::uint64_t woundPixels = 0;
    QString wbp;            ///< "A".."D", "" when the mask is empty
    double share(TissueClass c) const;  ///< the class's share of the wound; 0 for None
};

/// Classifies the pixels of `photo` where `mask` is non-zero. Throws pedis::Error when the sizes
/// differ or the options are invalid. An empty mask gives zero fractions and no score.
TissueResult classifyTissue(const io::RgbImage& photo, const io::GrayImage& mask,
                            const TissueOptions& options);

/// Wound Bed Preparation tissue score (domain.md): D when necrosis is present (share above
/// necrosisPresent), A at (essentially) 100 % granulation (>= granulationFull), B for 50-100 %
/// granulation with fibrin, C below 50 %. Shares in [0, 1].
QString wbpTissueScore(double granulation, double necrosis, double necrosisPresent = 0.01,
                       double granulationFull = 0.95);
/// "under control", "partially controlled", "out of control" for 1-3; "not assessed" for 0.
QString exudateScoreText(int score);

struct WoundTissueData : core::Data {
    TissueResult result;
    int exudateScore = 0;  ///< as entered (0 = not assessed)
    QString summary() const override;
};

class WoundTissueStage : public core::TypedStage<WoundTissueStage, TissueOptions, WoundTissueData> {
public:
    QString typeName() const override { return QStringLiteral("segmentation.tissue"); }
    QString title() const override;
    QString validate() const override { return options_.validate(); }
    QList<core::InputPort> inputs() const override {
        return {core::port<io::WoundPhotoData>("photo"), core::port<WoundMaskData>("mask")};
    }
    std::shared_ptr<const WoundTissueData> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::segmentation
