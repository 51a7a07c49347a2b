#include "ImageConvert.h"

#include <cstring>

namespace pedis::widgets {
namespace {

/// The QImage format holding `channels` 8-bit channels in io's order; Format_Invalid otherwise.
QImage::Format formatOf(int channels) {
    switch (channels) {
        case 1: return QImage::Format_Grayscale8;
        case 3: return QImage::Format_RGB888;
        case 4: return QImage::Format_RGBA8888;
        default: return QImage::Format_Invalid;
    }
}

}  // namespace

QImage toQImage(const io::Image<std::uint8_t>& image) {
    const QImage::Format format = formatOf(image.channels);
    if (format == QImage::Format_Invalid || image.empty() || image.width <= 0 || image.height <= 0)
        return {};
    const std::size_t row = std::size_t(image.width) * std::size_t(image.channels);
    if (image.pixels.size() < row * std::size_t(image.height)) return {};
    QImage out(image.width, image.height, format);
    if (out.isNull()) return {};  // no memory for it
    for (int y = 0; y < image.height; ++y)  // QImage rows are 32-bit aligned: copied row by row
        std::memcpy(out.scanLine(y), image.pixels.data() + row * std::size_t(y), row);
    return out;
}

io::Image<std::uint8_t> fromQImage(const QImage& image, int channels) {
    const QImage::Format format = formatOf(channels);
    if (format == QImage::Format_Invalid || image.isNull()) return {};
    const QImage converted = image.convertToFormat(format);
    io::Image<std::uint8_t> out;
    out.width = converted.width();
    out.height = converted.height();
    out.channels = channels;
    const std::size_t row = std::size_t(out.width) * std::size_t(channels);
    out.pixels.resize(row * std::size_t(out.height));
    for (int y = 0; y < out.height; ++y)
        std::memcpy(out.pixels.data() + row * std::size_t(y), converted.constScanLine(y), row);
    return out;
}

}  // namespace pedis::widgets
