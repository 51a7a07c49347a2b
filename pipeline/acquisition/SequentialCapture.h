#pragma once
// Capture of N frames per camera, cameras one after another (the RGB-D rig's projectors would
// interfere; RGB-D document §4.1: 60 frames each), from any live FrameSource. The frames are
// only collected here (queued from the source's thread); writing and averaging run on workers.
//
//   SequentialCapture cap(&source, 60);
//   connect(&cap, &SequentialCapture::progress, ...);   // per camera
//   connect(&cap, &SequentialCapture::captured, ...);   // "you may step off"
//   cap.start();
#include <QObject>
#include <QTimer>
#include <vector>

#include "acquisition/FrameSource.h"

namespace pedis::acquisition {

class SequentialCapture : public QObject {
    Q_OBJECT
public:
    /// `source` is not owned. `framesPerCamera` >= 1.
    SequentialCapture(FrameSource* source, int framesPerCamera, QObject* parent = nullptr);
    /// Captures the cameras with these indices in order (empty: every camera), replacing their
    /// earlier frames. Starts the source when it is not running.
    void start(const QList<int>& cameraIndices = {});
    void cancel();
    bool isRunning() const { return current_ >= 0; }
    int framesPerCamera() const { return perCamera_; }
    QList<geometry::Camera> cameras() const { return cameras_; }
    const std::vector<FramePtr>& frames(int cameraIndex) const { return frames_.at(std::size_t(cameraIndex)); }
    /// Milliseconds a camera may stay silent before the capture fails (default 3000).
    void setSilenceTimeout(int ms) { silence_.setInterval(ms); }

signals:
    void progress(int cameraIndex, const QString& camera, int done, int total);
    void cameraCaptured(int cameraIndex, const QString& camera);
    /// Every requested frame is taken: the subject may step off.
    void captured();
    /// The capture stopped: what went wrong and what to do.
    void failed(const QString& message);

private:
    void onFrame(const FramePtr& frame);
    void onState(const QString& camera, CameraState state, const QString& message);
    void next();
    void fail(const QString& message);

    FrameSource* source_;
    int perCamera_;
    QList<geometry::Camera> cameras_;
    std::vector<std::vector<FramePtr>> frames_;
    QList<int> queue_;
    int current_ = -1;
    QTimer silence_;
};

/// Writes one camera's frames as <dir>/<capture>/<camera>/depth_<kkk>.png (16-bit mm) and
/// ir_<kkk>.png, the layout averageCapture() and SessionPlaybackSource read. Frames of a
/// previous capture there are moved to <capture>.previous-<yyyyMMdd-hhmmss>/ first, never
/// deleted. Throws pedis::Error naming the file.
void writeRgbdFrames(const QString& dir, const QString& capture, const QList<geometry::Camera>& cameras,
                     const std::vector<std::vector<FramePtr>>& frames);
/// A foot capture as a session: the frames under <dir>/frames (writeRgbdFrames) and
/// session.json (kind foot-rgbd, the rig's cameras, frames per camera). A session.json already
/// in `dir` (e.g. the visit's calibration) is kept as <dir>/session.json.previous-<timestamp>
/// and updated. Throws pedis::Error.
void writeRgbdCaptureSession(const QString& dir, const QString& rigDescription,
                             const QList<geometry::Camera>& cameras,
                             const std::vector<std::vector<FramePtr>>& frames);
/// A colour-rig capture as a session (kind foot-color, line-grid document): each camera's
/// frames averaged per pixel into <dir>/frames/<camera>.png (a previous frames/ is kept as
/// frames.previous-<timestamp>), session.json with the rig's cameras (nominal poses) and the
/// file names the colour pipeline reads. Throws pedis::Error naming the camera or file.
void writeColourCaptureSession(const QString& dir, const QString& rigDescription,
                               const QList<geometry::Camera>& cameras,
                               const std::vector<std::vector<FramePtr>>& frames);
/// Moves <dir>/<relative> aside to <relative>.previous-<timestamp> when it exists (a file or a
/// folder); returns the new name or "" when there was nothing. Throws pedis::Error.
QString keepPrevious(const QString& dir, const QString& relative);

}  // namespace pedis::acquisition
