#pragma once
// The learned wound segmentation network (issue #8 item 5, method "net" of segmentation.wound):
// a compact U-Net trained by tools/wound/train_unet.py on the FUSeg subset and shipped as
// resources/wound/fuseg_unet.onnx, run through OpenCV's dnn module (CPU).
//
// Pre-processing is the training script's: the photo is resized to inputPx x inputPx (area
// averaging when shrinking, a plain resize: the aspect ratio is not kept), fed as float RGB 0-255
// in NCHW order (the normalisation is inside the network); the output is one sigmoid channel of
// the same size, the wound probability, resized back to the photo (bilinear).
#include <QString>
#include <memory>
#include <vector>

#include "io/Images.h"

namespace pedis::segmentation {

class WoundNet {
  public:
    /// Reads an ONNX file. Throws pedis::Error naming the file when it is missing, is not an ONNX
    /// model OpenCV can read, or does not map a 1x3xHxW image to a 1x1xHxW map.
    static std::shared_ptr<const WoundNet> load(const QString& path);
    ~WoundNet();

    /// Wound probability in [0, 1] per pixel of `photo` (RGB), row-major, photo width x height
    /// (the photo's own pixel frame). `inputPx`: the network's input side (px, multiple of 8).
    /// `flips`: average over the photo and its horizontal, vertical and double flips.
    /// Deterministic; safe to call from several threads (runs are serialised).
    std::vector<float> probability(const io::RgbImage& photo, int inputPx,
                                   bool flips = false) const;

    QString path() const;

    struct Impl;

  private:
    explicit WoundNet(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

/// Loads once per (path, modification time) and shares the network between stages and threads.
std::shared_ptr<const WoundNet> loadWoundNetCached(const QString& path);

/// The shipped network (resources/wound/fuseg_unet.onnx), searched where defaultKnowledgePath()
/// searches. Returns "" when none is found.
QString defaultWoundNetPath();
/// `path`, or defaultWoundNetPath() when empty; throws pedis::Error saying where it looked.
QString resolveWoundNetPath(const QString& path);

}  // namespace pedis::segmentation
