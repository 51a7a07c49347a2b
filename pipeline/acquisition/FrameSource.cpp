#include "acquisition/FrameSource.h"

#include <QElapsedTimer>

namespace pedis::acquisition {

ThreadedSource::ThreadedSource(double fps, QObject* parent) : FrameSource(parent), fps_(fps) {
    qRegisterMetaType<pedis::acquisition::FramePtr>();
    qRegisterMetaType<pedis::acquisition::CameraState>();
}

ThreadedSource::~ThreadedSource() {
    // Derived classes must call stop() in their destructors (produce() is theirs); this is the
    // last line of defence.
    stopRequested_ = true;
    if (thread_) thread_->wait();
}

void ThreadedSource::start() {
    if (running_) return;
    stopRequested_ = false;
    running_ = true;
    thread_.reset(QThread::create([this] { loop(); }));
    thread_->setObjectName(QStringLiteral("frame source"));
    thread_->start();
}

void ThreadedSource::stop() {
    stopRequested_ = true;
    if (thread_) thread_->wait();
    thread_.reset();
    running_ = false;
}

void ThreadedSource::simulateDisconnect(int cameraIndex, qint64 afterFrames) {
    QMutexLocker lock(&faultMutex_);
    disconnectAfter_[cameraIndex] = afterFrames;
}

void ThreadedSource::loop() {
    const auto cams = cameras();
    for (const auto& c : cams) emit cameraStateChanged(c.name, CameraState::Streaming, {});
    QElapsedTimer clock;
    clock.start();
    // Cameras one after another (as the RGB-D rig projects), each at fps_: one round of all
    // cameras every 1 / fps_ seconds.
    const qint64 periodUs = qint64(1e6 / fps_);
    std::vector<bool> failed(std::size_t(cams.size()), false);
    for (qint64 seq = 0; !stopRequested_; ++seq) {
        for (int c = 0; c < cams.size() && !stopRequested_; ++c) {
            if (failed[std::size_t(c)]) continue;
            {
                QMutexLocker lock(&faultMutex_);
                const auto it = disconnectAfter_.constFind(c);
                if (it != disconnectAfter_.constEnd() && seq >= it.value()) {
                    failed[std::size_t(c)] = true;
                    emit cameraStateChanged(
                        cams[c].name, CameraState::Disconnected,
                        tr("%1: the device stopped responding (cable or power?); reconnect it and "
                           "restart the previews")
                            .arg(cams[c].name));
                    continue;
                }
            }
            try {
                auto f = std::make_shared<Frame>(produce(c, seq));
                f->camera = cams[c].name;
                f->cameraIndex = c;
                f->sequence = seq;
                f->timestamp_us = clock.nsecsElapsed() / 1000;
                emit frameReady(std::move(f));
            } catch (const std::exception& e) {
                failed[std::size_t(c)] = true;
                emit cameraStateChanged(cams[c].name, CameraState::Failed, QString::fromUtf8(e.what()));
            }
        }
        const qint64 next = (seq + 1) * periodUs;
        while (!stopRequested_ && clock.nsecsElapsed() / 1000 < next) QThread::usleep(2000);
    }
    for (int c = 0; c < cams.size(); ++c)  // failed and disconnected cameras keep their state
        if (!failed[std::size_t(c)]) emit cameraStateChanged(cams[c].name, CameraState::Stopped, {});
}

}  // namespace pedis::acquisition
