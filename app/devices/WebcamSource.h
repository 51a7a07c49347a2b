#pragma once
// Webcams through Qt Multimedia (QMediaDevices, QCamera, QVideoSink) behind the
// acquisition::FrameSource interface. Qt Multimedia links QtGui (QVideoFrame::toImage), which
// pipeline/ must not, so the adapter lives here in app/devices (library pedis_webcam, built
// only when CMake finds Qt6::Multimedia; it links no QtWidgets). The cameras and their sinks
// live on the source's own thread: frames are converted there, never on the GUI thread.
#include <QThread>

#include "acquisition/FrameSource.h"

namespace pedis::app {

class WebcamSource : public acquisition::FrameSource {
    Q_OBJECT
public:
    /// Every video input Qt Multimedia lists (none: cameras() is empty).
    explicit WebcamSource(QObject* parent = nullptr);
    ~WebcamSource() override;
    static int available();  ///< video inputs connected now
    QList<geometry::Camera> cameras() const override { return cameras_; }
    QString description() const override;
    void start() override;
    void stop() override;
    bool isRunning() const override { return running_; }

private:
    QList<geometry::Camera> cameras_;
    QList<QByteArray> ids_;
    QThread thread_;
    QObject* worker_ = nullptr;
    bool running_ = false;
};

}  // namespace pedis::app
