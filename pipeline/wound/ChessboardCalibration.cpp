#include "ChessboardCalibration.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/Error.h"

namespace pedis::wound {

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

CameraCalibration calibrateChessboard(const QStringList& photos, const ChessboardOptions& o,
                                      const std::function<void(double, const QString&)>& progress,
                                      const std::function<void()>& checkCancel) {
    const cv::Size pattern(o.cols, o.rows);
    std::vector<cv::Point3f> board;  // board frame: z = 0, mm
    for (int r = 0; r < o.rows; ++r)
        for (int c = 0; c < o.cols; ++c)
            board.emplace_back(float(c * o.square_mm), float(r * o.square_mm), 0.f);
    std::vector<std::vector<cv::Point3f>> objectPoints;
    std::vector<std::vector<cv::Point2f>> imagePoints;
    CameraCalibration result;
    result.cols = o.cols;
    result.rows = o.rows;
    result.square_mm = o.square_mm;
    cv::Size size;
    for (int i = 0; i < photos.size(); ++i) {
        if (checkCancel) checkCancel();
        const cv::Mat gray = cv::imread(photos[i].toStdString(), cv::IMREAD_GRAYSCALE);
        if (gray.empty())
            throw Error(QStringLiteral("chessboard calibration: '%1' is not a readable image").arg(photos[i]));
        if (size.area() == 0) size = gray.size();
        if (gray.size() != size)
            throw Error(QStringLiteral("chessboard calibration: '%1' is %2x%3 px, the first photo %4x%5 px; "
                                       "all photos must come from the same camera at the same resolution")
                            .arg(photos[i]).arg(gray.cols).arg(gray.rows).arg(size.width).arg(size.height));
        std::vector<cv::Point2f> corners;
        const bool found = cv::findChessboardCorners(
            gray, pattern, corners, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE);
        if (!found) {
            result.rejected << photos[i];
        } else {
            cv::cornerSubPix(gray, corners, cv::Size(o.subpixWindow_px, o.subpixWindow_px), cv::Size(-1, -1),
                             cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 1e-3));
            imagePoints.push_back(corners);
            objectPoints.push_back(board);
            result.images << photos[i];
        }
        if (progress)
            progress(0.8 * (i + 1) / photos.size(),
                     QStringLiteral("%1 of %2 photos: board %3").arg(i + 1).arg(photos.size())
                         .arg(found ? QStringLiteral("found") : QStringLiteral("not found")));
    }
    if (imagePoints.size() < 3)
        throw Error(QStringLiteral("chessboard calibration: the %1x%2 inner corners were found in %3 of %4 "
                                   "photos; at least 3 are needed. Check --cols/--rows (inner corners, not "
                                   "squares) and take photos that show the whole board, in focus")
                        .arg(o.cols).arg(o.rows).arg(imagePoints.size()).arg(photos.size()));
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
    if (progress) progress(1.0, result.summary());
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

std::shared_ptr<const CameraCalibration> ChessboardCalibrationStage::compute(core::StageContext& ctx) const {
    if (!options_.cameraFile.isEmpty()) {
        auto c = std::make_shared<CameraCalibration>(readCameraFile(options_.cameraFile));
        ctx.progress(1.0, QStringLiteral("camera file %1: %2").arg(options_.cameraFile, c->summary()));
        return c;
    }
    ChessboardOptions o = options_;
    QString folder = o.images;
    if (folder.isEmpty()) {
        const WoundSessionFiles s = readWoundSession(o.session);
        if (s.calibrationFolder.isEmpty())
            throw Error(QStringLiteral("wound session '%1' has no calibration photos; set camera_file to the "
                                       "phone's camera file").arg(o.session));
        folder = s.calibrationFolder;
        o.cols = s.cols;
        o.rows = s.rows;
        o.square_mm = s.square_mm;
    }
    auto c = std::make_shared<CameraCalibration>(calibrateChessboard(
        chessboardPhotos(folder), o, [&](double f, const QString& m) { ctx.progress(f, m); },
        [&] { ctx.throwIfCancelled(); }));
    c->source = QFileInfo(folder).absoluteFilePath();
    return c;
}

}  // namespace pedis::wound
