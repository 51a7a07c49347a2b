#pragma once
// 2D wound segmentation of one photo (ulcer document §1.4.1; issue #8 item 5).
//
// Methods (option "method"):
// - knowledge: the colour-knowledge cellular network of eq. 1.1,
//       O(i,j) = h( [ sum over the N x N neighbourhood of h(g(I) - theta) ] - rho ),
//   g(I) the wound membership of the pixel's colour learned from labelled photos
//   (WoundKnowledge.h), h the Heaviside step, theta the cell threshold, rho the automaton
//   threshold (a pixel count, below N^2).
// - gradient: the document's gradient method: vertical and horizontal gradients of the blue and
//   green channels, normalised to [0, 1] by the photo's strongest gradient; seeds where the
//   gradient exceeds 0.75; the seeds weighted over a 5 x 5 neighbourhood with the matrix C of
//   eq. 1.2 (weights growing with the distance from the centre: 0 / 0.5 / 1); then an average
//   over a larger window, thresholded, and the enclosed regions filled.
// - combined: the knowledge mask grown by the gradient mask where the two touch (the gradient
//   finds the edge zone where the colour is less typical).
// - forest: a random forest (OpenCV ml RTrees) on colour (CIELAB, HSV) and texture features at
//   several scales plus the colour membership g, learned by `pedis-cli wound train`.
// - net (default): a U-Net (WoundNet.h) trained by tools/wound/train_unet.py (256 px) or its
//   successor tools/wound/train_segmenter.py (512 px ensemble, issue #21; the input size from the
//   network's sidecar FILE.json), shipped as resources/wound/fuseg_unet.onnx and run through
//   OpenCV dnn; probability > net_threshold.
//   The document's colour knowledge alone scores far below the target on full-foot photos
//   (README, resources/wound/ATTRIBUTION.md).
// Every method ends with the same morphological clean-up (OpenCV): opening, closing, holes
// filled, components smaller than min_area_percent of the photo removed (net_min_area_percent
// for the net, whose small components are mostly real small wounds).
//
// The output mask is 8-bit, 255 inside the wound, in the photo's pixel frame (same width and
// height as the input photo): the wound measurement stages take it as the 2D outline.
#include <QString>
#include <QStringList>
#include <memory>

#include "core/Stage.h"
#include "io/Images.h"
#include "io/LoadWoundPhoto.h"
#include "segmentation/wound/WoundKnowledge.h"

namespace pedis::segmentation {

struct SegmentOptions {
    QString method = QStringLiteral("net");  ///< net, forest, knowledge, gradient or combined
    QString knowledgeFile;      ///< "" = the shipped resources/wound/fuseg_knowledge.json
    QString netFile;            ///< net: ONNX file; "" = the shipped resources/wound/fuseg_unet.onnx
    int netInputPx = 0;         ///< net: input side (px, multiple of 8); 0 = the network's sidecar, else 256
    double netThreshold = 0.5;  ///< net: wound where the probability exceeds it
    bool netFlips = true;       ///< net: average the photo's flips (four, or the sidecar's)
    double netMinAreaPercent = 0.02;  ///< net: clean-up drops smaller components (% of the photo)
    int neighbourhoodN = 5;     ///< eq. 1.1 N (odd); the document gives no value
    double theta = 0.5;         ///< eq. 1.1 cell threshold on g (membership in [0, 1])
    int rho = 12;               ///< eq. 1.1 automaton threshold, pixels of the N x N window
    double gradientThreshold = 0.75;  ///< §1.4.1: seeds where the normalised gradient exceeds it
    int averageWindowPx = 15;   ///< gradient method: averaging window after the 5 x 5 weights
    double averageThreshold = 0.1;    ///< gradient method: averaged weighted seeds kept above it
    double forestThreshold = -1;      ///< forest vote share; < 0 = the value in the knowledge file
    int openRadiusPx = 2;       ///< clean-up: opening radius (removes specks)
    int closeRadiusPx = 3;      ///< clean-up: closing radius (bridges small gaps)
    bool fillHoles = true;      ///< clean-up: fill regions enclosed by the wound
    double minAreaPercent = 0.15;  ///< clean-up: smaller components are dropped (% of the photo)

    static void describe(core::OptionBinder<SegmentOptions>& b);
    QString validate() const;
};

/// Per-photo confusion counts against a reference mask.
struct MaskScores {
    std::uint64_t tp = 0, fp = 0, fn = 0, tn = 0;
    /// Dice 2TP/(2TP+FP+FN); an empty prediction on an empty reference counts 1 (FUSeg).
    double dice() const;
    double iou() const;  ///< TP/(TP+FP+FN), 1 for empty on empty
};
/// Compares two masks (non-zero = wound) of the same size; throws pedis::Error otherwise.
MaskScores compareMasks(const io::GrayImage& predicted, const io::GrayImage& reference);

/// Scores over a set of photos, as `pedis-cli wound eval` prints them (issue #21 adds the small
/// wounds and the photos without wound).
struct EvaluationSummary {
    /// A photo's wound is small when its reference covers more than 0 and under this share of the
    /// photo (%; issue #21: "most FUSeg wounds cover under 1 % of the photo").
    double smallBelowPercent = 1.0;
    /// On a photo whose reference has no wound, the prediction is a false positive when it covers
    /// more than this share of the photo (%; 0 = any wound pixel).
    double falsePositiveMinPercent = 0.0;

    int images = 0;
    double diceMean = 0, iouMean = 0;       ///< means over photos
    double dicePooled = 0, precision = 0, recall = 0;  ///< from the summed counts
    int smallImages = 0;                    ///< photos with a small reference wound
    double smallDiceMean = 0, smallDicePooled = 0;     ///< Dice over those photos (0 when none)
    int emptyImages = 0;                    ///< photos whose reference has no wound
    double emptyFalsePositiveRate = 0;      ///< share of those with a false positive (0 when none)
    double emptyMeanPredictedPercent = 0;   ///< mean predicted wound area there (% of the photo)
    double secondsPerImage = 0;
    void add(const MaskScores& s);
    void finish();
private:
    MaskScores sum_, smallSum_;
    double diceSum_ = 0, iouSum_ = 0, smallDiceSum_ = 0, emptyPredictedSum_ = 0;
    int emptyPositives_ = 0;
};

/// Keeps the pairs whose photo file name (without folder, e.g. "0630.png") is in `names`, in the
/// order of `names`. Throws pedis::Error naming `origin` and the first name without a pair.
void selectPairsByName(QStringList* images, QStringList* masks, const QStringList& names,
                       const QString& origin);
/// The names of a name-list file (one per line; blank lines and lines from '#' ignored), e.g.
/// tools/wound/fuseg_report_split.txt. Throws pedis::Error when it is missing or lists nothing.
QStringList readNameList(const QString& path);

/// True when `method` needs the knowledge file (every method but net).
bool methodUsesKnowledge(const QString& method);

/// Segments `photo` (RGB). Throws pedis::Error for an empty photo, invalid options, a knowledge
/// file without the forest model when method = forest, or a missing or unreadable network file
/// when method = net (`knowledge` is not used then and may be empty).
io::GrayImage segmentWound(const io::RgbImage& photo, const WoundKnowledge& knowledge,
                           const SegmentOptions& options);

/// The intermediate maps of the document's methods, for review overlays and tests (255 = set).
struct SegmentationMaps {
    io::GrayImage membership;  ///< g(I) * 255
    io::GrayImage cells;       ///< h(g - theta)
    io::GrayImage knowledge;   ///< eq. 1.1 output before clean-up
    io::GrayImage seeds;       ///< gradient > threshold
    io::GrayImage gradient;    ///< gradient method output before clean-up
};
SegmentationMaps documentMaps(const io::RgbImage& photo, const WoundKnowledge& knowledge,
                              const SegmentOptions& options);

// --- Stage data -------------------------------------------------------------------------------

/// The wound outline of one photo: 8-bit, 255 inside, same size as the photo.
struct WoundMaskData : core::Data {
    io::GrayImage mask;
    QString method, photoPath;
    QString knowledgeFile;  ///< the knowledge file used, or the network file for method net
    std::uint64_t woundPixels = 0;
    double woundShare() const;  ///< of the photo's pixels
    QString summary() const override;
};

class SegmentWoundStage : public core::TypedStage<SegmentWoundStage, SegmentOptions, WoundMaskData> {
public:
    QString typeName() const override { return QStringLiteral("segmentation.wound"); }
    QString title() const override;
    QString validate() const override { return options_.validate(); }
    QList<core::InputPort> inputs() const override { return {core::port<io::WoundPhotoData>("photo")}; }
    std::shared_ptr<const WoundMaskData> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::segmentation
