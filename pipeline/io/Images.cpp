#include "io/Images.h"

#include <QFile>
#include <cstring>
#include <QFileInfo>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/AtomicFile.h"
#include "core/Error.h"

namespace pedis::io {
namespace {

template <class T>
cv::Mat wrap(const Image<T>& img, int depth) {
    return cv::Mat(img.height, img.width, CV_MAKETYPE(depth, img.channels),
                   const_cast<T*>(img.pixels.data()));
}

QByteArray encode(const cv::Mat& m) {
    std::vector<uchar> buf;
    if (!cv::imencode(".png", m, buf, {cv::IMWRITE_PNG_COMPRESSION, 1}))
        throw Error(QStringLiteral("PNG encoding failed"));
    return QByteArray(reinterpret_cast<const char*>(buf.data()), qsizetype(buf.size()));
}

cv::Mat readAny(const QString& path, int flags) {
    if (!QFileInfo::exists(path)) throw Error(QStringLiteral("image '%1' does not exist").arg(path));
    const QByteArray bytes = readWholeFile(path);
    cv::Mat m = cv::imdecode(cv::Mat(1, int(bytes.size()), CV_8U, const_cast<char*>(bytes.data())), flags);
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

}  // namespace

QByteArray encodePng(const DepthImage& image) { return encode(wrap(image, CV_16U)); }

QByteArray encodePng(const GrayImage& image) {
    if (image.channels == 3) {
        cv::Mat bgr;
        cv::cvtColor(wrap(image, CV_8U), bgr, cv::COLOR_RGB2BGR);
        return encode(bgr);
    }
    return encode(wrap(image, CV_8U));
}

void writePng(const QString& path, const DepthImage& image) { writeFileAtomically(path, encodePng(image)); }
void writePng(const QString& path, const GrayImage& image) { writeFileAtomically(path, encodePng(image)); }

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

}  // namespace pedis::io
