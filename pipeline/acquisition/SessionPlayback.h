#pragma once
// Playback of a recorded session (simulated or real) in a loop, as a frame source with no
// hardware.
#include "acquisition/FrameSource.h"

namespace pedis::acquisition {

/// Plays the RGB-D frames of a session folder (frames/<camera>/depth_<k>.png, ir_<k>.png) in a
/// loop at 30 fps per camera. A camera whose files are missing or unreadable is reported as
/// failed; the others go on.
class SessionPlaybackSource : public ThreadedSource {
    Q_OBJECT
public:
    /// Throws pedis::Error when `sessionDir` is not a session with RGB-D frames.
    explicit SessionPlaybackSource(const QString& sessionDir, QObject* parent = nullptr);
    ~SessionPlaybackSource() override;
    QList<geometry::Camera> cameras() const override { return cameras_; }
    QString description() const override;
    int framesPerCamera() const { return frames_; }

protected:
    Frame produce(int cameraIndex, qint64 sequence) override;

private:
    QString dir_;
    QList<geometry::Camera> cameras_;
    int frames_ = 0;
};

}  // namespace pedis::acquisition
