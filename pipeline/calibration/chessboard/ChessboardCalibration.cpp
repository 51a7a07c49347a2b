#include "calibration/chessboard/ChessboardCalibration.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <algorithm>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/Error.h"
#include "io/Images.h"
#include "wound/TwoViewReconstruction.h"

namespace pedis::calibration {

QStringList chessboardPhotos(const QString& folder) {
    const QDir dir(folder);
    if (folder.isEmpty() || !dir.exists())
        throw Error(QStringLiteral("chessboard calibration: the folder '%1' does not exist; give the "
                                   "folder of the chessboard photos").arg(folder));
    QStringList out;
    for (const QString& f : dir.entryList({"*.png", "*.jpg", "*.jpeg", "*.bmp", "*.tif", "*.tiff",
                                           "*.PNG", "*.JPG", "*.JPEG"},
                                          QDir::Files, QDir::Name))
        out << dir.absoluteFilePath(f);
    if (out.isEmpty())
        throw Error(QStringLiteral("chessboard calibration: no PNG or JPEG photos in '%1'").arg(folder));
    return out;
}

namespace {

cv::Mat toGray(const io::RgbImage& image) {
    const cv::Mat rgb(image.height, image.width, image.channels == 3 ? CV_8UC3 : CV_8UC1,
                      const_cast<std::uint8_t*>(image.pixels.data()));
    if (image.channels != 3) return rgb.clone();
    cv::Mat gray;
    cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);
    return gray;
}

double varianceOfLaplacian(const cv::Mat& gray) {
    cv::Mat lap;
    cv::Laplacian(gray, lap, CV_64F);
    cv::Scalar mean, sd;
    cv::meanStdDev(lap, mean, sd);
    return sd[0] * sd[0];
}

ChessboardDetection detect(const cv::Mat& gray, const ChessboardOptions& o, const QString& photo) {
    ChessboardDetection d;
    d.photo = photo;
    d.width = gray.cols;
    d.height = gray.rows;
    // OpenCV's filters assert on images smaller than their kernels (a 1x1 photo, issue 18); a
    // board of (cols + 1) x (rows + 1) squares needs at least kMinSquare_px per square anyway.
    constexpr int kMinSquare_px = 4;
    const int needShort = kMinSquare_px * (std::min(o.cols, o.rows) + 1),
              needLong = kMinSquare_px * (std::max(o.cols, o.rows) + 1);
    if (std::min(gray.cols, gray.rows) < needShort || std::max(gray.cols, gray.rows) < needLong) {
        d.reason = QStringLiteral("the photo is %1 x %2 px, too small for a board of %3 x %4 inner corners "
                                  "(at least %5 x %6 px); take the photo at the camera's full resolution")
                       .arg(gray.cols)
                       .arg(gray.rows)
                       .arg(o.cols)
                       .arg(o.rows)
                       .arg(needLong)
                       .arg(needShort);
        return d;
    }
    d.sharpness = varianceOfLaplacian(gray);
    std::vector<cv::Point2f> corners;
    d.found =
        cv::findChessboardCorners(gray, cv::Size(o.cols, o.rows), corners,
                                  cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE);
    if (!d.found) {
        const double mean = cv::mean(gray)[0];
        if (d.sharpness < wound::TwoViewOptions{}.minSharpness)
            d.reason = QStringLiteral(
                           "the photo is blurred (variance of the Laplacian %1 < %2); hold the "
                           "camera still, focus on the board and take it again")
                           .arg(d.sharpness, 0, 'f', 2)
                           .arg(wound::TwoViewOptions{}.minSharpness);
        else if (mean < 40 || mean > 225)
            d.reason = QStringLiteral(
                           "the photo is too %1 (mean grey %2); light the board evenly, no flash "
                           "glare")
                           .arg(mean < 40 ? QStringLiteral("dark") : QStringLiteral("bright"))
                           .arg(mean, 0, 'f', 0);
        else
            d.reason = QStringLiteral(
                           "the %1 x %2 inner corners were not all found; the whole board must be "
                           "in the photo, flat and sharp, and the pattern size counts inner "
                           "corners, not squares")
                           .arg(o.cols)
                           .arg(o.rows);
        return d;
    }
    cv::cornerSubPix(gray, corners, cv::Size(o.subpixWindow_px, o.subpixWindow_px),
                     cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 1e-3));
    for (const auto& c : corners) d.corners_px.emplace_back(c.x, c.y);
    return d;
}

}  // namespace

ChessboardDetection detectChessboard(const QString& photo, const ChessboardOptions& o) {
    const QString path = photo.isEmpty() ? photo : QFileInfo(photo).absoluteFilePath();
    // io::readGrayImage: the file name through QFile (not toStdString: a non-UTF-8 name is
    // found) and the image size limits checked on the header before decoding (issue 18).
    io::GrayImage image;
    try {
        image = io::readGrayImage(photo);
    } catch (const Error& e) {
        ChessboardDetection d;
        d.photo = path;
        d.reason = e.message() + QStringLiteral("; choose a PNG or JPEG photo");
        return d;
    }
    const cv::Mat gray(image.height, image.width, CV_8UC1, image.pixels.data());
    return detect(gray, o, path);
}

ChessboardDetection detectChessboard(const io::RgbImage& image, const ChessboardOptions& o) {
    if (image.empty()) {
        ChessboardDetection d;
        d.reason = QStringLiteral("the image is empty; take the photo again");
        return d;
    }
    return detect(toGray(image), o, {});
}

double laplacianVariance(const io::RgbImage& image) {
    return image.empty() ? 0.0 : varianceOfLaplacian(toGray(image));
}

wound::CameraCalibration calibrateFromDetections(const std::vector<ChessboardDetection>& detections,
                                          const ChessboardOptions& o) {
    std::vector<cv::Point3f> board;  // board frame: z = 0, mm
    for (int r = 0; r < o.rows; ++r)
        for (int c = 0; c < o.cols; ++c)
            board.emplace_back(float(c * o.square_mm), float(r * o.square_mm), 0.f);
    std::vector<std::vector<cv::Point3f>> objectPoints;
    std::vector<std::vector<cv::Point2f>> imagePoints;
    wound::CameraCalibration result;
    result.cols = o.cols;
    result.rows = o.rows;
    result.square_mm = o.square_mm;
    cv::Size size;
    for (const ChessboardDetection& d : detections) {
        if (d.width > 0 && size.area() == 0) size = cv::Size(d.width, d.height);
        if (d.width > 0 && cv::Size(d.width, d.height) != size)
            throw Error(QStringLiteral(
                            "chessboard calibration: '%1' is %2x%3 px, the first photo %4x%5 px; "
                            "all photos must come from the same camera at the same resolution")
                            .arg(d.photo)
                            .arg(d.width)
                            .arg(d.height)
                            .arg(size.width)
                            .arg(size.height));
        if (!d.found || d.corners_px.size() != board.size()) {
            result.rejected << d.photo;
            continue;
        }
        std::vector<cv::Point2f> corners;
        for (const auto& c : d.corners_px) corners.emplace_back(float(c.x()), float(c.y()));
        imagePoints.push_back(std::move(corners));
        objectPoints.push_back(board);
        result.images << d.photo;
    }
    if (int(imagePoints.size()) < kChessboardMinViews) {
        // The first rejected photo's reason, when it is not the board search's (a photo too
        // small for the board, issue 18): otherwise the advice below would mislead.
        QString why;
        for (const ChessboardDetection& d : detections)
            if (!d.found && !d.reason.isEmpty() && d.sharpness == 0) {
                why = QStringLiteral(" ('%1': %2)").arg(QFileInfo(d.photo).fileName(), d.reason);
                break;
            }
        throw Error(QStringLiteral(
                        "chessboard calibration: the %1x%2 inner corners were found in %3 of %4 "
                        "photos%6; at least %5 are needed. Check --cols/--rows (inner corners, not "
                        "squares) and take photos that show the whole board, in focus")
                        .arg(o.cols)
                        .arg(o.rows)
                        .arg(imagePoints.size())
                        .arg(detections.size())
                        .arg(kChessboardMinViews)
                        .arg(why));
    }
    cv::Mat K = cv::Mat::eye(3, 3, CV_64F), D, perView;
    std::vector<cv::Mat> rvecs, tvecs;
    int flags = 0;
    if (!o.k3) flags |= cv::CALIB_FIX_K3;
    if (o.fixAspectRatio) flags |= cv::CALIB_FIX_ASPECT_RATIO;  // ratio of the initial K: 1
    cv::Mat stdIn, stdEx;
    result.rms_px = cv::calibrateCamera(objectPoints, imagePoints, size, K, D, rvecs, tvecs, stdIn, stdEx,
                                        perView, flags,
                                        cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-12));
    for (int i = 0; i < perView.rows; ++i) result.perViewRms_px.push_back(perView.at<double>(i));
    geometry::Intrinsics& in = result.intrinsics;
    in.width = size.width;
    in.height = size.height;
    in.fx = K.at<double>(0, 0);
    in.fy = K.at<double>(1, 1);
    in.cx = K.at<double>(0, 2);
    in.cy = K.at<double>(1, 2);
    const auto d = [&](int i) { return i < int(D.total()) ? D.at<double>(i) : 0.0; };
    in.k1 = d(0);
    in.k2 = d(1);
    in.p1 = d(2);
    in.p2 = d(3);
    in.k3 = d(4);
    return result;
}

wound::CameraCalibration calibrateChessboard(const QStringList& photos, const ChessboardOptions& o,
                                      core::Progress& progress) {
    std::vector<ChessboardDetection> detections;
    for (int i = 0; i < photos.size(); ++i) {
        progress.throwIfCancelled();
        ChessboardDetection d = detectChessboard(photos[i], o);
        if (d.width == 0) throw Error(QStringLiteral("chessboard calibration: ") + d.reason);
        d.photo = photos[i];
        progress.report(0.8 * (i + 1) / photos.size(),
                        QStringLiteral("%1 of %2 photos: board %3")
                            .arg(i + 1)
                            .arg(photos.size())
                            .arg(d.found ? QStringLiteral("found") : QStringLiteral("not found")));
        detections.push_back(std::move(d));
    }
    progress.throwIfCancelled();
    wound::CameraCalibration result = calibrateFromDetections(detections, o);
    progress.report(1.0, result.summary());
    return result;
}

QString ChessboardCalibrationStage::title() const {
    return QCoreApplication::translate("Stages", "Calibrate the camera (chessboard)");
}

QString ChessboardCalibrationStage::validate() const {
    if (options_.cameraFile.isEmpty() && options_.images.isEmpty() && options_.session.isEmpty())
        return QStringLiteral("set 'images' (chessboard photos), 'session' (a wound session) or 'camera_file'");
    return {};
}

std::shared_ptr<const wound::CameraCalibration> ChessboardCalibrationStage::compute(core::StageContext& ctx) const {
    if (!options_.cameraFile.isEmpty()) {
        auto c = std::make_shared<wound::CameraCalibration>(wound::readCameraFile(options_.cameraFile));
        ctx.report(1.0, QStringLiteral("camera file %1: %2").arg(options_.cameraFile, c->summary()));
        return c;
    }
    ChessboardOptions o = options_;
    QString folder = o.images;
    if (folder.isEmpty()) {
        const wound::WoundSessionFiles s = wound::readWoundSession(o.session);
        if (s.calibrationFolder.isEmpty())
            throw Error(QStringLiteral("wound session '%1' has no calibration photos; set camera_file to the "
                                       "phone's camera file").arg(o.session));
        folder = s.calibrationFolder;
        o.cols = s.cols;
        o.rows = s.rows;
        o.square_mm = s.square_mm;
    }
    auto c = std::make_shared<wound::CameraCalibration>(calibrateChessboard(
        chessboardPhotos(folder), o, ctx));
    c->source = QFileInfo(folder).absoluteFilePath();
    return c;
}

}  // namespace pedis::calibration
