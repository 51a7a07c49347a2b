#include "WebcamSource.h"

#include <QCamera>
#include <QCameraDevice>
#include <QElapsedTimer>
#include <QImage>
#include <QMediaCaptureSession>
#include <QMediaDevices>
#include <QVideoFrame>
#include <QVideoSink>
#include <memory>

#include "ImageConvert.h"

namespace pedis::app {

WebcamSource::WebcamSource(QObject* parent) : FrameSource(parent) {
    qRegisterMetaType<pedis::acquisition::FramePtr>();
    qRegisterMetaType<pedis::acquisition::CameraState>();
    const auto inputs = QMediaDevices::videoInputs();
    for (int i = 0; i < inputs.size(); ++i) {
        geometry::Camera c;
        c.name = QStringLiteral("webcam_%1").arg(i + 1);
        c.serial = QString::fromUtf8(inputs[i].id());
        const QSize size = inputs[i].videoFormats().isEmpty() ? QSize(640, 480)
                                                              : inputs[i].videoFormats().first().resolution();
        // No calibration yet: a 60-degree horizontal field of view until the chessboard wizard runs.
        c.intrinsics = geometry::Intrinsics::fromFov(size.width(), size.height(), 60.0,
                                                     60.0 * size.height() / std::max(1, size.width()));
        cameras_ << c;
        ids_ << inputs[i].id();
    }
    thread_.setObjectName(QStringLiteral("webcams"));
}

WebcamSource::~WebcamSource() { stop(); }

int WebcamSource::available() { return int(QMediaDevices::videoInputs().size()); }

QString WebcamSource::description() const {
    return tr("Webcams through Qt Multimedia (%1 connected)").arg(cameras_.size());
}

void WebcamSource::start() {
    if (running_ || cameras_.isEmpty()) return;
    running_ = true;
    worker_ = new QObject;
    worker_->moveToThread(&thread_);
    thread_.start();
    QMetaObject::invokeMethod(worker_, [this] {
        auto clock = std::make_shared<QElapsedTimer>();
        clock->start();
        const auto inputs = QMediaDevices::videoInputs();
        for (int i = 0; i < cameras_.size(); ++i) {
            const QString name = cameras_[i].name;
            QCameraDevice device;
            for (const auto& d : inputs)
                if (d.id() == ids_[i]) device = d;
            if (device.isNull()) {
                emit cameraStateChanged(name, acquisition::CameraState::Disconnected,
                                        tr("%1 is no longer connected; plug it in and restart the previews").arg(name));
                continue;
            }
            auto* camera = new QCamera(device, worker_);
            auto* session = new QMediaCaptureSession(worker_);
            auto* sink = new QVideoSink(worker_);
            session->setCamera(camera);
            session->setVideoSink(sink);
            auto sequence = std::make_shared<qint64>(0);
            connect(sink, &QVideoSink::videoFrameChanged, worker_, [this, i, name, sequence, clock](const QVideoFrame& vf) {
                io::RgbImage colour = widgets::fromQImage(vf.toImage(), 3);
                if (colour.empty()) return;
                auto f = std::make_shared<acquisition::Frame>();
                f->camera = name;
                f->cameraIndex = i;
                f->sequence = (*sequence)++;
                f->timestamp_us = clock->nsecsElapsed() / 1000;
                f->colour = std::move(colour);
                emit frameReady(std::move(f));
            });
            connect(camera, &QCamera::errorOccurred, worker_, [this, name](QCamera::Error, const QString& text) {
                emit cameraStateChanged(name, acquisition::CameraState::Failed, text);
            });
            camera->start();
            emit cameraStateChanged(name, acquisition::CameraState::Streaming, {});
        }
        // A webcam unplugged while streaming disappears from the list of inputs.
        auto* devices = new QMediaDevices(worker_);
        connect(devices, &QMediaDevices::videoInputsChanged, worker_, [this] {
            const auto now = QMediaDevices::videoInputs();
            for (int i = 0; i < cameras_.size(); ++i) {
                bool present = false;
                for (const auto& d : now) present = present || d.id() == ids_[i];
                if (!present)
                    emit cameraStateChanged(cameras_[i].name, acquisition::CameraState::Disconnected,
                                            tr("%1 was unplugged").arg(cameras_[i].name));
            }
        });
    });
}

void WebcamSource::stop() {
    if (!running_) return;
    QMetaObject::invokeMethod(worker_, [this] { delete worker_; }, Qt::BlockingQueuedConnection);
    worker_ = nullptr;
    thread_.quit();
    thread_.wait();
    running_ = false;
    for (const auto& c : cameras_) emit cameraStateChanged(c.name, acquisition::CameraState::Stopped, {});
}

}  // namespace pedis::app
