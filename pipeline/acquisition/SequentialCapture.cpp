#include "acquisition/SequentialCapture.h"
#include "core/SessionFiles.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>

#include "core/Error.h"
#include "core/Session.h"

#include <QJsonArray>

namespace pedis::acquisition {

SequentialCapture::SequentialCapture(FrameSource* source, int framesPerCamera, QObject* parent)
    : QObject(parent), source_(source), perCamera_(std::max(1, framesPerCamera)), cameras_(source->cameras()) {
    frames_.resize(std::size_t(cameras_.size()));
    silence_.setSingleShot(true);
    silence_.setInterval(3000);
    connect(&silence_, &QTimer::timeout, this, [this] {
        if (current_ >= 0)
            fail(tr("%1 sent no frame for %2 s; check its cable and power, then capture again")
                     .arg(cameras_[current_].name)
                     .arg(silence_.interval() / 1000.0));
    });
    connect(source_, &FrameSource::frameReady, this, &SequentialCapture::onFrame, Qt::QueuedConnection);
    connect(source_, &FrameSource::cameraStateChanged, this, &SequentialCapture::onState, Qt::QueuedConnection);
}

void SequentialCapture::start(const QList<int>& cameraIndices) {
    queue_.clear();
    if (cameraIndices.isEmpty())
        for (int i = 0; i < cameras_.size(); ++i) queue_ << i;
    else
        queue_ = cameraIndices;
    for (int i : queue_) frames_.at(std::size_t(i)).clear();
    current_ = -1;
    if (!source_->isRunning()) source_->start();
    next();
}

void SequentialCapture::cancel() {
    current_ = -1;
    queue_.clear();
    silence_.stop();
}

void SequentialCapture::next() {
    if (queue_.isEmpty()) {
        current_ = -1;
        silence_.stop();
        emit captured();
        return;
    }
    current_ = queue_.takeFirst();
    emit progress(current_, cameras_[current_].name, 0, perCamera_);
    silence_.start();
}

void SequentialCapture::fail(const QString& message) {
    cancel();
    emit failed(message);
}

void SequentialCapture::onFrame(const FramePtr& frame) {
    if (current_ < 0 || frame->cameraIndex != current_) return;  // one camera at a time
    auto& f = frames_[std::size_t(current_)];
    f.push_back(frame);
    silence_.start();
    emit progress(current_, frame->camera, int(f.size()), perCamera_);
    if (int(f.size()) >= perCamera_) {
        const int done = current_;
        emit cameraCaptured(done, cameras_[done].name);
        next();
    }
}

void SequentialCapture::onState(const QString& camera, CameraState state, const QString& message) {
    if (current_ < 0 || camera != cameras_[current_].name) return;
    if (state == CameraState::Disconnected || state == CameraState::Failed)
        fail(message.isEmpty() ? tr("%1 disconnected during the capture; reconnect it and capture again").arg(camera)
                               : message);
}

QString keepPrevious(const QString& dir, const QString& relative) {
    const QString path = QDir(dir).filePath(relative);
    if (!QFileInfo::exists(path)) return {};
    const QString stamp = QDateTime::currentDateTime().toString("yyyyMMdd-hhmmss");
    QString target = path + ".previous-" + stamp;
    for (int k = 2; QFileInfo::exists(target); ++k) target = path + ".previous-" + stamp + "-" + QString::number(k);
    if (!QDir().rename(path, target))
        throw Error(QStringLiteral("cannot move '%1' aside to '%2'; check that the session folder is writable")
                        .arg(path, target));
    return target;
}

void writeRgbdFrames(const QString& dir, const QString& capture, const QList<geometry::Camera>& cameras,
                     const std::vector<std::vector<FramePtr>>& frames) {
    // Written next to the old capture, then swapped in: a failed write leaves the old one.
    const QString partial = capture + ".partial";
    QDir(QDir(dir).filePath(partial)).removeRecursively();
    for (int c = 0; c < cameras.size(); ++c) {
        const QDir camDir(QDir(dir).filePath(partial + "/" + cameras[c].name));
        if (!QDir().mkpath(camDir.path()))
            throw Error(QStringLiteral("cannot create '%1'; check that the session folder is writable").arg(camDir.path()));
        const auto& list = frames.at(std::size_t(c));
        for (std::size_t k = 0; k < list.size(); ++k) {
            const QString n = QStringLiteral("%1").arg(k, 3, 10, QLatin1Char('0'));
            if (list[k]->depth.empty())
                throw Error(QStringLiteral("%1: frame %2 has no depth image; this is not an RGB-D camera")
                                .arg(cameras[c].name).arg(k));
            io::writePng(camDir.filePath("depth_" + n + ".png"), list[k]->depth);
            if (!list[k]->ir.empty()) io::writePng(camDir.filePath("ir_" + n + ".png"), list[k]->ir);
        }
    }
    keepPrevious(dir, capture);
    if (!QDir().rename(QDir(dir).filePath(partial), QDir(dir).filePath(capture)))
        throw Error(QStringLiteral("cannot rename '%1' to '%2'").arg(QDir(dir).filePath(partial), capture));
}

void writeRgbdCaptureSession(const QString& dir, const QString& rigDescription,
                             const QList<geometry::Camera>& cameras,
                             const std::vector<std::vector<FramePtr>>& frames) {
    if (!QDir().mkpath(dir))
        throw Error(QStringLiteral("cannot create the folder '%1'; check the path and your rights").arg(dir));
    const bool existing = QFileInfo::exists(QDir(dir).filePath(core::Session::kFileName));
    core::Session s = existing ? core::Session::load(dir) : core::Session::create("foot-rgbd");
    writeRgbdFrames(dir, core::files::kFramesFolder, cameras, frames);
    QJsonArray rig;
    for (const auto& c : cameras) rig.append(geometry::toJson(c));
    s.json()["kind"] = "foot-rgbd";
    s.json()["rig"] = QJsonObject{{"type", rigDescription}, {"cameras", rig}};
    int perCamera = 0;
    for (const auto& f : frames) perCamera = perCamera == 0 ? int(f.size()) : std::min(perCamera, int(f.size()));
    s.json()["capture"] = QJsonObject{{"frames_per_camera", perCamera},
                                      {"order", "sequential"},
                                      {"depth_unit", "mm"},
                                      {"date", QDateTime::currentDateTimeUtc().toString(Qt::ISODate)}};
    QJsonObject files = s.json().value("files").toObject();
    files["frames"] = "frames/<camera>/depth_<k>.png, ir_<k>.png";
    files["calibration"] = "calibration/tower/<camera>/...";
    s.json()["files"] = files;
    if (existing) {  // a copy: session.json stays in place until the new one replaces it
        const QString path = QDir(dir).filePath(core::Session::kFileName);
        QFile::copy(path, path + ".previous-" + QDateTime::currentDateTime().toString("yyyyMMdd-hhmmss"));
    }
    s.save(dir, core::Session::Overwrite::Allow);
}

void writeColourCaptureSession(const QString& dir, const QString& rigDescription,
                               const QList<geometry::Camera>& cameras,
                               const std::vector<std::vector<FramePtr>>& frames) {
    if (!QDir().mkpath(dir))
        throw Error(QStringLiteral("cannot create the folder '%1'; check the path and your rights")
                        .arg(dir));
    const QString partial = QStringLiteral("frames.partial");
    QDir(QDir(dir).filePath(partial)).removeRecursively();
    if (!QDir().mkpath(QDir(dir).filePath(partial)))
        throw Error(QStringLiteral("cannot create '%1'; check that the session folder is writable")
                        .arg(QDir(dir).filePath(partial)));
    QJsonObject frameFiles, calibrationFiles;
    QJsonArray rig;
    int perCamera = 0;
    for (int c = 0; c < cameras.size(); ++c) {
        const auto& list = frames.at(std::size_t(c));
        if (list.empty() || list.front()->colour.empty())
            throw Error(QStringLiteral("%1: no colour frame was captured; check that the camera is "
                                       "connected and capture again")
                            .arg(cameras[c].name));
        // Per-pixel mean of the frames (sensor noise), rounded: deterministic for given frames.
        const io::RgbImage& first = list.front()->colour;
        std::vector<std::uint32_t> sum(first.pixels.size(), 0);
        for (const FramePtr& f : list) {
            if (f->colour.width != first.width || f->colour.height != first.height ||
                f->colour.channels != first.channels)
                throw Error(
                    QStringLiteral("%1: the frames change size during the capture; capture again")
                        .arg(cameras[c].name));
            for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += f->colour.pixels[i];
        }
        io::RgbImage mean = first;
        const auto n = std::uint32_t(list.size());
        for (std::size_t i = 0; i < sum.size(); ++i)
            mean.pixels[i] = std::uint8_t((sum[i] + n / 2) / n);
        const QString name = cameras[c].name + ".png";
        io::writePng(QDir(dir).filePath(partial + "/" + name), mean);
        frameFiles[cameras[c].name] = QString::fromLatin1(core::files::kFramesFolder) + QLatin1Char('/') + name;
        calibrationFiles[cameras[c].name] =
            QStringLiteral("calibration/linegrid_%1.png").arg(cameras[c].name);
        rig.append(geometry::toJson(cameras[c]));
        perCamera = perCamera == 0 ? int(list.size()) : std::min(perCamera, int(list.size()));
    }
    const bool existing = QFileInfo::exists(QDir(dir).filePath(core::Session::kFileName));
    core::Session s = existing ? core::Session::load(dir) : core::Session::create("foot-color");
    keepPrevious(dir, core::files::kFramesFolder);
    if (!QDir().rename(QDir(dir).filePath(partial), QDir(dir).filePath(core::files::kFramesFolder)))
        throw Error(
            QStringLiteral("cannot rename '%1' to 'frames'").arg(QDir(dir).filePath(partial)));
    s.json()["kind"] = "foot-color";
    s.json()["rig"] = QJsonObject{{"type", rigDescription}, {"cameras", rig}};
    s.json()["capture"] =
        QJsonObject{{"frames_per_camera", perCamera},
                    {"order", "sequential"},
                    {"averaged", "per-pixel mean of the frames"},
                    {"date", QDateTime::currentDateTimeUtc().toString(Qt::ISODate)}};
    QJsonObject files = s.json().value("files").toObject();
    files["frames"] = frameFiles;
    files["calibration"] = calibrationFiles;
    files["linegrid_points"] = core::files::kLineGridPoints;
    s.json()["files"] = files;
    if (existing) {
        const QString path = QDir(dir).filePath(core::Session::kFileName);
        QFile::copy(path,
                    path + ".previous-" + QDateTime::currentDateTime().toString("yyyyMMdd-hhmmss"));
    }
    s.save(dir, core::Session::Overwrite::Allow);
}

}  // namespace pedis::acquisition
