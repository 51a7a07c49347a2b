#include "acquisition/SessionPlayback.h"
#include "core/SessionFiles.h"

#include <QDir>
#include <QJsonArray>

#include "core/Error.h"
#include "core/Session.h"
#include "io/Images.h"

namespace pedis::acquisition {

SessionPlaybackSource::SessionPlaybackSource(const QString& sessionDir, QObject* parent)
    : ThreadedSource(30.0, parent), dir_(sessionDir) {
    const core::Session s = core::Session::load(sessionDir);
    for (const auto& v : s.json().value("rig").toObject().value("cameras").toArray())
        cameras_.append(geometry::cameraFromJson(v.toObject()));
    if (cameras_.isEmpty())
        throw Error(QStringLiteral("session '%1' lists no cameras in its rig").arg(sessionDir));
    frames_ = s.json().value("capture").toObject().value("frames_per_camera").toInt();
    if (frames_ <= 0)
        throw Error(QStringLiteral("session '%1' has no RGB-D frames to play").arg(sessionDir));
}

SessionPlaybackSource::~SessionPlaybackSource() { stop(); }

QString SessionPlaybackSource::description() const {
    return tr("Recorded session %1 (%2 frames per camera, looped)").arg(QDir(dir_).dirName()).arg(frames_);
}

Frame SessionPlaybackSource::produce(int cameraIndex, qint64 sequence) {
    const QString cam = cameras_[cameraIndex].name;
    const QString n = QStringLiteral("%1").arg(sequence % frames_, 3, 10, QLatin1Char('0'));
    const QDir d(QDir(dir_).filePath(QString::fromLatin1(core::files::kFramesFolder) + QLatin1Char('/') + cam));
    Frame f;
    f.depth = io::readDepthPng(d.filePath("depth_" + n + ".png"));
    f.ir = io::readGrayImage(d.filePath("ir_" + n + ".png"));
    return f;
}

}  // namespace pedis::acquisition
