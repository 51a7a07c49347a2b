#include "io/Images.h"

#include <QFileInfo>
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <utility>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/Limits.h"

namespace pedis::io {
namespace {

template <class T>
cv::Mat wrap(const Image<T>& img, int depth) {
    return cv::Mat(img.height, img.width, CV_MAKETYPE(depth, img.channels),
                   const_cast<T*>(img.pixels.data()));
}

QByteArray encode(const cv::Mat& m, const char* extension, const std::vector<int>& params,
                  const char* format) {
    std::vector<uchar> buf;
    if (!cv::imencode(extension, m, buf, params))
        throw Error(QStringLiteral("%1 encoding of a %2x%3 image failed")
                        .arg(QString::fromLatin1(format))
                        .arg(m.cols)
                        .arg(m.rows));
    return QByteArray(reinterpret_cast<const char*>(buf.data()), qsizetype(buf.size()));
}

template <class T>
void checkEncodable(const Image<T>& image, const char* format) {
    if (image.empty() || image.width <= 0 || image.height <= 0)
        throw Error(QStringLiteral("cannot encode an empty image as %1").arg(QString::fromLatin1(format)));
    if (image.channels < 1 ||
        image.pixels.size() != std::size_t(image.width) * std::size_t(image.height) * std::size_t(image.channels))
        throw Error(QStringLiteral("cannot encode a %1x%2 image of %3 channel(s) and %4 values as %5")
                        .arg(image.width)
                        .arg(image.height)
                        .arg(image.channels)
                        .arg(qulonglong(image.pixels.size()))
                        .arg(QString::fromLatin1(format)));
}

/// The 8-bit image in the codecs' channel order: grey, B G R, or B G R A when `alpha`.
cv::Mat codecOrder(const Image<std::uint8_t>& image, bool alpha, const char* format) {
    checkEncodable(image, format);
    const cv::Mat m = wrap(image, CV_8U);
    cv::Mat out;
    if (image.channels == 1) return m;
    if (image.channels == 3) {
        cv::cvtColor(m, out, cv::COLOR_RGB2BGR);
        return out;
    }
    if (image.channels == 4 && alpha) {
        cv::cvtColor(m, out, cv::COLOR_RGBA2BGRA);
        return out;
    }
    throw Error(QStringLiteral("cannot encode an 8-bit image of %1 channels as %2; it takes 1 "
                               "(grey), 3 (RGB)%3")
                    .arg(image.channels)
                    .arg(QString::fromLatin1(format), alpha ? QStringLiteral(" or 4 (RGBA)") : QString()));
}

/// Width and height a PNG or JPEG header announces, {0, 0} for another format (issue 18 part 5:
/// read before decoding, so that a 100 000 x 100 000 header costs nothing). PNG: the IHDR chunk
/// at byte 16 (big-endian width, height); JPEG: the first SOF0-SOF15 marker (not DHT C4, JPG C8,
/// DAC CC), whose segment holds precision, height, width.
std::pair<std::uint64_t, std::uint64_t> headerSize(const QByteArray& b) {
    const auto u8 = [&](qsizetype i) { return std::uint64_t(std::uint8_t(b[i])); };
    const auto be16 = [&](qsizetype i) { return (u8(i) << 8) | u8(i + 1); };
    const auto be32 = [&](qsizetype i) { return (be16(i) << 16) | be16(i + 2); };
    if (b.size() >= 24 && b.startsWith("\x89PNG\r\n\x1a\n") && b.mid(12, 4) == "IHDR") return {be32(16), be32(20)};
    if (b.size() >= 4 && u8(0) == 0xFF && u8(1) == 0xD8) {
        qsizetype i = 2;
        while (i + 4 <= b.size()) {
            if (u8(i) != 0xFF) return {0, 0};  // not a marker: let the decoder judge
            const std::uint64_t marker = u8(i + 1);
            if (marker == 0xFF) { ++i; continue; }  // fill byte
            if (marker == 0xD8 || marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) { i += 2; continue; }
            const qsizetype length = qsizetype(be16(i + 2));
            if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC)
                return i + 9 <= b.size() ? std::pair{be16(i + 7), be16(i + 5)} : std::pair<std::uint64_t, std::uint64_t>{0, 0};
            if (length < 2) return {0, 0};
            i += 2 + length;
        }
    }
    return {0, 0};
}

}  // namespace

void checkImageHeader(const QByteArray& bytes, const QString& what) {
    const auto [w, h] = headerSize(bytes);
    if (w * h > limits::kMaxImagePixels || w > std::uint64_t(limits::kMaxImageSide_px) ||
        h > std::uint64_t(limits::kMaxImageSide_px))
        throw Error(QStringLiteral("'%1' is a %2 x %3 image (%4 MP), over the limit of %5 MP and %6 px per side; "
                                   "scale it down before loading it")
                        .arg(what)
                        .arg(w)
                        .arg(h)
                        .arg(double(w) * double(h) / 1e6, 0, 'f', 0)
                        .arg(limits::kMaxImagePixels / 1'000'000)
                        .arg(limits::kMaxImageSide_px));
}

namespace {

cv::Mat readAny(const QString& path, int flags) {
    if (!QFileInfo::exists(path)) throw Error(QStringLiteral("image '%1' does not exist").arg(path));
    const QByteArray bytes = readWholeFile(path);
    checkImageHeader(bytes, path);
    cv::Mat m = bytes.isEmpty() ? cv::Mat()
                                : cv::imdecode(cv::Mat(1, int(bytes.size()), CV_8U, const_cast<char*>(bytes.data())), flags);
    if (m.empty()) throw Error(QStringLiteral("'%1' is not a readable image").arg(path));
    return m;
}

template <class T>
Image<T> fromMat(const cv::Mat& m) {
    Image<T> img;
    img.width = m.cols;
    img.height = m.rows;
    img.channels = m.channels();
    img.pixels.resize(std::size_t(m.total()) * m.channels());
    const cv::Mat c = m.isContinuous() ? m : m.clone();
    std::memcpy(img.pixels.data(), c.data, img.pixels.size() * sizeof(T));
    return img;
}

/// A decoded image (IMREAD_UNCHANGED: grey, BGR or BGRA, 8 or 16 bits) as 8-bit R G B A.
cv::Mat toRgba(const cv::Mat& decoded, const QString& what) {
    cv::Mat m8;
    if (decoded.depth() == CV_8U) m8 = decoded;
    else decoded.convertTo(m8, CV_8U, decoded.depth() == CV_16U ? 1.0 / 257.0 : 1.0);
    cv::Mat out;
    switch (m8.channels()) {
        case 1: cv::cvtColor(m8, out, cv::COLOR_GRAY2RGBA); break;
        case 3: cv::cvtColor(m8, out, cv::COLOR_BGR2RGBA); break;
        case 4: cv::cvtColor(m8, out, cv::COLOR_BGRA2RGBA); break;
        default:
            throw Error(QStringLiteral("'%1' has %2 channels; an RGBA image needs 1, 3 or 4")
                            .arg(what)
                            .arg(m8.channels()));
    }
    return out;
}

}  // namespace

QByteArray encodePng(const DepthImage& image) {
    checkEncodable(image, "PNG");
    return encode(wrap(image, CV_16U), ".png", {cv::IMWRITE_PNG_COMPRESSION, 1}, "PNG");
}

QByteArray encodePng(const Image<std::uint8_t>& image) {
    return encode(codecOrder(image, /*alpha=*/true, "PNG"), ".png", {cv::IMWRITE_PNG_COMPRESSION, 1}, "PNG");
}

QByteArray encodeJpeg(const Image<std::uint8_t>& image, int quality) {
    return encode(codecOrder(image, /*alpha=*/false, "JPEG"), ".jpg",
                  {cv::IMWRITE_JPEG_QUALITY, quality, cv::IMWRITE_JPEG_OPTIMIZE, 0}, "JPEG");
}

Image<std::uint8_t> decodePng(const QByteArray& bytes, int channels, const QString& what) {
    checkImageHeader(bytes, what);
    const auto decode = [&](int flags) {
        cv::Mat m = bytes.isEmpty()
                        ? cv::Mat()
                        : cv::imdecode(cv::Mat(1, int(bytes.size()), CV_8UC1, const_cast<char*>(bytes.constData())), flags);
        if (m.empty()) throw Error(QStringLiteral("'%1' is not a readable PNG image").arg(what));
        return m;
    };
    cv::Mat out;
    switch (channels) {
        case 1: return fromMat<std::uint8_t>(decode(cv::IMREAD_GRAYSCALE));
        case 3: cv::cvtColor(decode(cv::IMREAD_COLOR), out, cv::COLOR_BGR2RGB); return fromMat<std::uint8_t>(out);
        case 4: return fromMat<std::uint8_t>(toRgba(decode(cv::IMREAD_UNCHANGED), what));
        default:
            throw Error(QStringLiteral("cannot decode '%1' to %2 channels; give 1 (grey), 3 (RGB) or 4 (RGBA)")
                            .arg(what)
                            .arg(channels));
    }
}

void writePng(const QString& path, const DepthImage& image) {
    if (image.empty()) throw Error(QStringLiteral("cannot write '%1': the image is empty").arg(path));
    writeFileAtomically(path, encodePng(image));
}

void writePng(const QString& path, const Image<std::uint8_t>& image) {
    if (image.empty()) throw Error(QStringLiteral("cannot write '%1': the image is empty").arg(path));
    writeFileAtomically(path, encodePng(image));
}

DepthImage readDepthPng(const QString& path) {
    const cv::Mat m = readAny(path, cv::IMREAD_UNCHANGED);
    if (m.type() != CV_16UC1)
        throw Error(QStringLiteral("'%1' is not a 16-bit single-channel depth image (it has %2 "
                                   "channel(s) of %3 bits); depth frames must be 16-bit PNG in mm")
                        .arg(path)
                        .arg(m.channels())
                        .arg(m.depth() == CV_8U ? 8 : 16));
    return fromMat<std::uint16_t>(m);
}

GrayImage readGrayImage(const QString& path) {
    return fromMat<std::uint8_t>(readAny(path, cv::IMREAD_GRAYSCALE));
}

RgbImage readRgbImage(const QString& path) {
    cv::Mat rgb;
    cv::cvtColor(readAny(path, cv::IMREAD_COLOR), rgb, cv::COLOR_BGR2RGB);
    return fromMat<std::uint8_t>(rgb);
}

RgbaImage readRgbaImage(const QString& path) {
    return fromMat<std::uint8_t>(toRgba(readAny(path, cv::IMREAD_UNCHANGED), path));
}

ImageDifference compareImages(const Image<std::uint8_t>& a, const Image<std::uint8_t>& b, int pixelThreshold) {
    ImageDifference d;
    d.sameSize = a.width == b.width && a.height == b.height && a.channels == b.channels && !a.empty() &&
                 a.pixels.size() == b.pixels.size();
    if (!d.sameSize) {
        d.meanAbsDiff = 255;
        d.fractionDifferent = 1;
        return d;
    }
    const std::size_t n = std::size_t(a.width) * a.height;
    const std::size_t stride = std::size_t(a.channels);
    const int compared = std::min(a.channels, 3);
    double sum = 0;
    std::size_t different = 0;
    for (std::size_t i = 0; i < n; ++i) {
        int worst = 0;
        for (int c = 0; c < compared; ++c) {
            const int diff = std::abs(int(a.pixels[i * stride + c]) - int(b.pixels[i * stride + c]));
            sum += diff;
            worst = std::max(worst, diff);
        }
        if (worst > pixelThreshold) ++different;
    }
    d.meanAbsDiff = sum / (double(compared) * n);
    d.fractionDifferent = double(different) / n;
    return d;
}

}  // namespace pedis::io
