#pragma once
// Raw frames and pictures on disk: 16-bit PNG depth in mm, 8-bit PNG IR and masks, 8-bit RGB
// colour images, 8-bit RGBA renderings. The one codec of the program (OpenCV): PNG and JPEG.
#include <QByteArray>
#include <QString>
#include <cstdint>
#include <vector>

namespace pedis::io {

/// A plain image buffer (row-major, top row first, interleaved channels).
template <class T>
struct Image {
    int width = 0, height = 0, channels = 1;
    std::vector<T> pixels;
    bool empty() const { return pixels.empty(); }
    T& at(int u, int v, int c = 0) { return pixels[(std::size_t(v) * width + u) * channels + c]; }
    T at(int u, int v, int c = 0) const { return pixels[(std::size_t(v) * width + u) * channels + c]; }
};
using DepthImage = Image<std::uint16_t>;  ///< mm, 0 = invalid
using GrayImage = Image<std::uint8_t>;    ///< channels = 1
using RgbImage = Image<std::uint8_t>;     ///< channels = 3, R G B order
using RgbaImage = Image<std::uint8_t>;    ///< channels = 4, R G B A order

/// Encodes to PNG in memory (deterministic bytes; compression level 1, fast). An 8-bit image has
/// 1 (grey), 3 (R G B) or 4 (R G B A) channels. Throws pedis::Error for an empty image or
/// another channel count.
QByteArray encodePng(const DepthImage& image);
QByteArray encodePng(const Image<std::uint8_t>& image);
/// Encodes an 8-bit grey or RGB image to JPEG with `quality` (0-100), without optimised Huffman
/// tables: equal images give equal bytes. Throws pedis::Error.
QByteArray encodeJpeg(const Image<std::uint8_t>& image, int quality);
/// Decodes PNG (or JPEG) bytes to an 8-bit image of `channels`: 1 grey, 3 R G B, 4 R G B A (grey
/// and RGB files get alpha 255). Throws pedis::Error naming `what` when the bytes are not an image.
Image<std::uint8_t> decodePng(const QByteArray& bytes, int channels, const QString& what);

/// Writes atomically; throws pedis::Error naming the path.
void writePng(const QString& path, const DepthImage& image);
void writePng(const QString& path, const Image<std::uint8_t>& image);  ///< 1, 3 or 4 channels

/// Refuses (pedis::Error naming `what`, the size and the limit) a PNG or JPEG whose header
/// announces more than limits::kMaxImagePixels or a side over limits::kMaxImageSide_px, before
/// any pixel is decoded (issue 18 part 5). decodePng and every read* function call it; other
/// formats pass (the decoder judges them).
void checkImageHeader(const QByteArray& bytes, const QString& what);

/// Reads a 16-bit single-channel PNG (depth in mm). Throws pedis::Error when the file is missing,
/// not a PNG, or not 16-bit single-channel (says what it found).
DepthImage readDepthPng(const QString& path);
/// Reads an 8-bit image as grey (IR, masks). Throws pedis::Error.
GrayImage readGrayImage(const QString& path);
/// Reads a colour image (PNG/JPEG) as RGB. Throws pedis::Error.
RgbImage readRgbImage(const QString& path);
/// Reads an image (any channel count; 16-bit scaled to 8-bit) as RGBA: grey and RGB files get
/// alpha 255. Throws pedis::Error.
RgbaImage readRgbaImage(const QString& path);

struct ImageDifference {
    double meanAbsDiff = 0.0;        ///< mean |a - b| over the R G B channels, 0-255
    double fractionDifferent = 0.0;  ///< share of pixels whose largest channel diff > threshold
    bool sameSize = false;           ///< same width, height and channel count, not empty
};
/// Compares two 8-bit images of equal size and channel count (grey: its one channel; RGB and
/// RGBA: R G B, alpha ignored). Images that differ in size are as different as can be.
ImageDifference compareImages(const Image<std::uint8_t>& a, const Image<std::uint8_t>& b,
                              int pixelThreshold = 16);

}  // namespace pedis::io
