#include "wound/WoundCv.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>
#include <deque>
#include <limits>
#include <mutex>

#include <QDateTime>
#include <QFile>
#include <QFileInfo>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/Error.h"
#include "io/Images.h"

namespace pedis::wound {

cv::Mat cameraMatrix(const geometry::Intrinsics& c) {
    cv::Mat K = cv::Mat::eye(3, 3, CV_64F);
    K.at<double>(0, 0) = c.fx;
    K.at<double>(1, 1) = c.fy;
    K.at<double>(0, 2) = c.cx;
    K.at<double>(1, 2) = c.cy;
    return K;
}

cv::Mat distortion(const geometry::Intrinsics& c) {
    return (cv::Mat_<double>(1, 5) << c.k1, c.k2, c.p1, c.p2, c.k3);
}

namespace {

/// The image file decoded with `flags` (empty when it is not an image): its bytes read through
/// QFile (a non-UTF-8 name is found, unlike imread(path.toStdString())), the header's size
/// checked against the limits before decoding (issue 18).
cv::Mat decodeFile(const QString& path, int flags) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    const QByteArray bytes = f.readAll();
    io::checkImageHeader(bytes, path);
    if (bytes.isEmpty() || bytes.size() > std::numeric_limits<int>::max()) return {};
    return cv::imdecode(cv::Mat(1, int(bytes.size()), CV_8UC1, const_cast<char*>(bytes.constData())), flags);
}

}  // namespace

cv::Mat readPhoto(const QString& path) {
    const QFileInfo info(path);
    if (!info.exists())
        throw Error(QStringLiteral("the photo '%1' does not exist; check the session folder").arg(path));
    struct Entry {
        QString path;
        qint64 bytes, modified;
        cv::Mat image;
    };
    static std::mutex lock;
    static std::deque<Entry> cache;  // most recent first
    const QString key = info.absoluteFilePath();
    const qint64 bytes = info.size(), modified = info.lastModified().toMSecsSinceEpoch();
    {
        std::lock_guard<std::mutex> g(lock);
        for (const Entry& e : cache)
            if (e.path == key && e.bytes == bytes && e.modified == modified) return e.image.clone();
    }
    cv::Mat img = decodeFile(path, cv::IMREAD_COLOR);
    if (img.empty()) throw Error(QStringLiteral("the photo '%1' is not a readable image (JPEG or PNG)").arg(path));
    std::lock_guard<std::mutex> g(lock);
    cache.push_front({key, bytes, modified, img.clone()});
    if (cache.size() > 3) cache.pop_back();
    return img;
}

int workingFactor(int width, int height, int maxSide_px) {
    return std::max(1, int(std::ceil(double(std::max(width, height)) / std::max(1, maxSide_px) - 1e-9)));
}

geometry::Intrinsics reducedCamera(const geometry::Intrinsics& c, int f) {
    if (f <= 1) return c;
    geometry::Intrinsics r = c;
    r.width = c.width / f;
    r.height = c.height / f;
    r.fx = c.fx / f;
    r.fy = c.fy / f;
    r.cx = (c.cx + 0.5) / f - 0.5;
    r.cy = (c.cy + 0.5) / f - 0.5;
    return r;
}

cv::Mat reduceImage(const cv::Mat& img, int f) {
    if (f <= 1) return img;
    cv::Mat out;
    const cv::Size s(img.cols / f, img.rows / f);
    cv::resize(img(cv::Rect(0, 0, s.width * f, s.height * f)), out, s, 0, 0, cv::INTER_AREA);
    return out;
}

cv::Mat growMask(const cv::Mat& mask, int radius_px) {
    cv::Mat outside = mask == 0, dist, grown;
    cv::distanceTransform(outside, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
    return dist <= float(radius_px) + 1e-3f;
}

cv::Mat reduceMask(const cv::Mat& mask, int f) {
    if (f <= 1) return mask;
    cv::Mat m = reduceImage(mask, f);
    cv::threshold(m, m, 127, 255, cv::THRESH_BINARY);
    return m;
}

cv::Mat readMask(const QString& path, const cv::Size& size) {
    if (!QFileInfo::exists(path))
        throw Error(QStringLiteral("the wound outline '%1' does not exist; segment photo 1 first").arg(path));
    cv::Mat m = decodeFile(path, cv::IMREAD_GRAYSCALE);
    if (m.empty()) throw Error(QStringLiteral("the wound outline '%1' is not a readable image").arg(path));
    if (m.size() != size)
        throw Error(QStringLiteral("the wound outline '%1' is %2x%3 px, photo 1 is %4x%5 px; use the mask of photo 1")
                        .arg(path).arg(m.cols).arg(m.rows).arg(size.width).arg(size.height));
    cv::threshold(m, m, 127, 255, cv::THRESH_BINARY);
    if (cv::countNonZero(m) < 20)
        throw Error(QStringLiteral("the wound outline '%1' is empty; draw or segment the wound edge first").arg(path));
    return m;
}

void checkNotTouchingBorder(const cv::Mat& m, const QString& path) {
    const int b = 2;
    const bool touches = cv::countNonZero(m.rowRange(0, b)) || cv::countNonZero(m.rowRange(m.rows - b, m.rows)) ||
                         cv::countNonZero(m.colRange(0, b)) || cv::countNonZero(m.colRange(m.cols - b, m.cols));
    if (touches)
        throw Error(QStringLiteral("the wound touches the photo border in '%1': part of it is outside the photo; "
                                   "take the photo again with the whole wound and some skin round it in view")
                        .arg(path));
}

bool triangulateLinear(const Eigen::Matrix<double, 3, 4>& P1, const Eigen::Matrix<double, 3, 4>& P2,
                       const Eigen::Vector2d& x1, const Eigen::Vector2d& x2, Eigen::Vector3d& point) {
    Eigen::Matrix4d A;
    A.row(0) = x1.x() * P1.row(2) - P1.row(0);
    A.row(1) = x1.y() * P1.row(2) - P1.row(1);
    A.row(2) = x2.x() * P2.row(2) - P2.row(0);
    A.row(3) = x2.y() * P2.row(2) - P2.row(1);
    const Eigen::Vector4d X = Eigen::JacobiSVD<Eigen::Matrix4d>(A, Eigen::ComputeFullV).matrixV().col(3);
    if (std::abs(X(3)) < 1e-12) return false;
    point = X.hnormalized();
    return true;
}

bool triangulateViews(const std::vector<Eigen::Matrix<double, 3, 4>>& P, const std::vector<Eigen::Vector2d>& x,
                      Eigen::Vector3d& point) {
    if (P.size() < 2 || P.size() != x.size()) return false;
    if (P.size() == 2) return triangulateLinear(P[0], P[1], x[0], x[1], point);
    Eigen::MatrixXd A(2 * P.size(), 4);
    for (std::size_t j = 0; j < P.size(); ++j) {
        const Eigen::RowVector4d a = x[j].x() * P[j].row(2) - P[j].row(0);
        const Eigen::RowVector4d b = x[j].y() * P[j].row(2) - P[j].row(1);
        A.row(Eigen::Index(2 * j)) = a / std::max(1e-300, a.norm());
        A.row(Eigen::Index(2 * j + 1)) = b / std::max(1e-300, b.norm());
    }
    const Eigen::Vector4d X = Eigen::JacobiSVD<Eigen::MatrixXd>(A, Eigen::ComputeFullV).matrixV().col(3);
    if (std::abs(X(3)) < 1e-12) return false;
    point = X.hnormalized();
    return true;
}

}  // namespace pedis::wound
