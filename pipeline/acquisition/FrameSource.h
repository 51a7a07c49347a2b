#pragma once
// Live frame sources: the interface that simulated rigs, recorded sessions and real devices
// implement, so that the GUI's live previews work the same on all of them.
//
//   SimulatedRgbdSource source;               // four SR300-like cameras, no hardware
//   connect(&source, &FrameSource::frameReady, preview, &Preview::show);  // queued
//   source.start();                           // frames arrive at ~30 fps per camera
//
// Frames are produced on the source's own thread and delivered through queued signals; they are
// immutable once emitted (std::shared_ptr<const Frame>).
#include <QHash>
#include <QMutex>
#include <QObject>
#include <QThread>
#include <atomic>
#include <memory>

#include "geometry/Camera.h"
#include "io/Images.h"

namespace pedis::acquisition {

struct Frame {
    QString camera;          ///< camera name, e.g. "camera_2"
    int cameraIndex = 0;
    qint64 sequence = 0;     ///< per camera, from 0
    qint64 timestamp_us = 0; ///< since the source started
    io::DepthImage depth;    ///< mm, empty for colour cameras
    io::GrayImage ir;        ///< empty for colour cameras
    io::RgbImage colour;     ///< empty for depth cameras
};
using FramePtr = std::shared_ptr<const Frame>;

enum class CameraState { Connecting, Streaming, Stopped, Disconnected, Failed };

class FrameSource : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;
    ~FrameSource() override = default;
    virtual QList<geometry::Camera> cameras() const = 0;
    virtual QString description() const = 0;
    virtual void start() = 0;
    virtual void stop() = 0;
    virtual bool isRunning() const = 0;

signals:
    void frameReady(pedis::acquisition::FramePtr frame);
    void cameraStateChanged(const QString& camera, pedis::acquisition::CameraState state,
                            const QString& message);
};

/// Base for sources that produce frames in a loop on their own thread at a fixed rate.
class ThreadedSource : public FrameSource {
    Q_OBJECT
public:
    explicit ThreadedSource(double framesPerSecondPerCamera, QObject* parent = nullptr);
    ~ThreadedSource() override;  ///< stops and joins the thread
    void start() override;
    void stop() override;
    bool isRunning() const override { return running_; }
    /// Fault injection (tests, demonstrations): camera `cameraIndex` stops delivering after
    /// `afterFrames` frames, as a device whose cable is pulled, and is reported Disconnected;
    /// the other cameras go on. Callable from any thread, before or while running.
    void simulateDisconnect(int cameraIndex, qint64 afterFrames);

protected:
    /// Produces frame `sequence` of camera `index`, on the source thread. Throwing reports the
    /// camera as failed and the source keeps going with the others.
    virtual Frame produce(int cameraIndex, qint64 sequence) = 0;

private:
    void loop();
    double fps_;
    QMutex faultMutex_;
    QHash<int, qint64> disconnectAfter_;
    std::atomic_bool running_{false}, stopRequested_{false};
    std::unique_ptr<QThread> thread_;
};

}  // namespace pedis::acquisition

Q_DECLARE_METATYPE(pedis::acquisition::FramePtr)
Q_DECLARE_METATYPE(pedis::acquisition::CameraState)
