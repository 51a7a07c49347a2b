#pragma once
// The learned wound segmentation network (issue #8 item 5, method "net" of segmentation.wound):
// a compact U-Net trained by tools/wound/train_unet.py on the FUSeg subset and shipped as
// resources/wound/fuseg_unet.onnx, run through OpenCV's dnn module (CPU).
//
// The input side comes from the network's sidecar, FILE.json beside FILE.onnx, written by
// tools/wound/train_segmenter.py (issue #21: format "pedis-wound-net", input_px, multiple_of, the
// flips to average, the ONNX's SHA-256: a sidecar of another network is refused). A network
// without sidecar (the 256 px U-Net of tools/wound/train_unet.py) is read as 256 px, all four
// flips.
//
// Pre-processing is the training scripts': the photo is scaled, keeping its aspect ratio, so that
// its longer side is inputPx (area averaging when shrinking, bilinear when enlarging), padded at
// the right and bottom to an inputPx x inputPx square by mirroring (cv::BORDER_REFLECT_101; a
// square photo such as FUSeg's 512 x 512 is not padded), fed as float RGB 0-255 in NCHW order (the
// normalisation is inside the network). The output, one sigmoid channel of the same size, is
// cropped to the scaled photo and resized back to the photo (bilinear).
#include <QString>
#include <memory>
#include <vector>

#include "io/Images.h"

namespace pedis::segmentation {

/// What the sidecar FILE.json says about the network FILE.onnx (defaults without sidecar).
struct WoundNetInfo {
    int inputPx = 256;       ///< side of the square input (px)
    int multipleOf = 8;      ///< a size the network accepts is a multiple of it (2^(levels-1))
    bool horizontalFlip = true, verticalFlip = true;  ///< flips averaged when flips are asked
    int members = 1;         ///< ensemble members averaged inside the graph
    QString sidecarPath;     ///< "" when the network has none
};

class WoundNet {
  public:
    /// Reads an ONNX file and its sidecar FILE.json when there is one. Throws pedis::Error naming
    /// the file when it is missing or is not an ONNX model OpenCV can read, and naming the sidecar
    /// when it is not a pedis-wound-net sidecar of version 1, its values are out of range, or its
    /// onnx_sha256 is not the ONNX file's (the sidecar belongs to another network).
    static std::shared_ptr<const WoundNet> load(const QString& path);
    ~WoundNet();

    /// Wound probability in [0, 1] per pixel of `photo` (RGB), row-major, photo width x height
    /// (the photo's own pixel frame). `inputPx`: the network's input side (px, a multiple of
    /// info().multipleOf); 0 = info().inputPx. `flips`: average over the photo and its flips
    /// (horizontal, vertical and double, or those the sidecar names). Throws pedis::Error when the
    /// network does not map the 1x3xSxS input to a 1x1xSxS map.
    /// Deterministic; safe to call from several threads (runs are serialised).
    std::vector<float> probability(const io::RgbImage& photo, int inputPx,
                                   bool flips = false) const;

    QString path() const;
    const WoundNetInfo& info() const;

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
