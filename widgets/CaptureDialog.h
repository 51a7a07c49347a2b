#pragma once
// The foot capture (issue #6, foot workflow part 4): progress per camera, cameras one after
// another (RGB-D: 60 frames each, RGB-D document §4.1; colour rig: a few frames averaged), a
// clear "you may step off" once the frames are taken; writing the session (foot-rgbd or
// foot-color, from the frames' kind) then runs on a worker and sessionWritten() hands the
// folder to the processing (the pipeline's workers).
#include <QDialog>
#include <QThreadPool>

#include "acquisition/SequentialCapture.h"

class QLabel;
class QProgressBar;
class QPushButton;

namespace pedis::widgets {

class CaptureDialog : public QDialog {
    Q_OBJECT
  public:
    /// `source` streams the rig with the patient standing on it (not owned).
    CaptureDialog(acquisition::FrameSource* source, const QString& sessionDir, int framesPerCamera,
                  QWidget* parent = nullptr);
    ~CaptureDialog() override;  ///< waits for the session writer

    void start();
    /// Milliseconds a camera may stay silent before the capture fails (default 3000; the
    /// simulated rigs render their first frames slowly).
    void setSilenceTimeout(int ms) { capture_.setSilenceTimeout(ms); }
    QProgressBar* cameraProgress(int index) const { return bars_.value(index); }
    /// The large instruction: "Please stand still...", then "You may step off the platform."
    QString instruction() const;
    QString statusText() const;
    bool framesTaken() const { return taken_; }
    bool isWriting() const { return writing_; }

  signals:
    void stepOff();
    void sessionWritten(const QString& folder);
    void failed(const QString& message);

  private:
    acquisition::SequentialCapture capture_;
    QString sessionDir_, rigDescription_;
    QList<QProgressBar*> bars_;
    QLabel* instruction_;
    QLabel* status_;
    QPushButton* cancel_;
    QThreadPool pool_;
    bool taken_ = false, writing_ = false;
};

}  // namespace pedis::widgets
