#pragma once
// Capture of the wound photos from a connected camera (issue #6, wound workflow part 1): the
// live preview with a framing guide (the wound in the centre rectangle, the marker card in the
// box beside it, towards the ankle) and a live sharpness indicator (the variance of the
// Laplacian against the wound pipeline's "blurred photo" threshold, TwoViewOptions::minSharpness);
// photo 1, then a hint to move the camera sideways, photo 2. The photos are written as PNG into
// the capture folder (never over an existing file) and handed to the import (photos()).
#include <QDialog>
#include <QElapsedTimer>
#include <QImage>

#include "acquisition/FrameSource.h"

class QLabel;
class QPushButton;

namespace pedis::widgets {

/// The live frame with the framing guide and the sharpness bar drawn over it.
class FramingGuideView : public QWidget {
    Q_OBJECT
  public:
    explicit FramingGuideView(QWidget* parent = nullptr);
    void setFrame(const QImage& frame);
    /// `sharpness` and `threshold` in grey levels^2 (variance of the Laplacian).
    void setSharpness(double sharpness, double threshold);
    QImage frame() const { return frame_; }
    /// The guide's rectangles as fractions of the frame (x, y, width, height in 0-1).
    static QRectF woundBox();
    static QRectF markerBox();
    QSize sizeHint() const override { return {640, 480}; }

  protected:
    void paintEvent(QPaintEvent*) override;

  private:
    QImage frame_;
    double sharpness_ = 0, threshold_ = 0;
};

class WoundCaptureDialog : public QDialog {
    Q_OBJECT
  public:
    /// `source` (not owned) streams the camera; its first colour camera is shown. It is started
    /// when the dialog opens (unless running) and stopped when it closes if the dialog started it.
    WoundCaptureDialog(acquisition::FrameSource* source, const QString& captureFolder,
                       QWidget* parent = nullptr);
    ~WoundCaptureDialog() override;

    QStringList photos() const { return photos_; }   ///< absolute paths, photo 1 first
    double sharpness() const { return sharpness_; }  ///< of the latest frame
    double threshold() const { return threshold_; }
    /// The blurred-photo threshold (grey levels^2, variance of the Laplacian): the value of
    /// two_view.min_sharpness the wound pipeline will apply (default TwoViewOptions's).
    void setThreshold(double minSharpness);
    bool isBlurred() const { return hasFrame_ && sharpness_ < threshold_; }
    bool hasFrame() const { return hasFrame_; }
    /// Takes the next photo (1, then 2) from the latest frame. False, with the reason in the
    /// hint line, when there is no frame or it is blurred.
    bool takePhoto();
    /// Forgets the photos taken (the files stay) and starts again from photo 1.
    void retake();

    FramingGuideView* guide() const { return guide_; }
    QPushButton* takeButton() const { return take_; }
    QPushButton* okButton() const { return ok_; }
    QLabel* hintLabel() const { return hint_; }
    QLabel* sharpnessLabel() const { return sharpnessLabel_; }

  signals:
    void photoTaken(int number, const QString& path);

  protected:
    void showEvent(QShowEvent* e) override;
    void done(int r) override;

  private:
    void onFrame(const acquisition::FramePtr& frame);
    void refresh();

    acquisition::FrameSource* source_;
    QString folder_;
    QStringList photos_;
    acquisition::FramePtr last_;
    double sharpness_ = 0, threshold_;
    bool hasFrame_ = false, started_ = false;
    QElapsedTimer shown_;  // since the last preview update
    FramingGuideView* guide_;
    QLabel *hint_, *sharpnessLabel_;
    QPushButton *take_, *retake_, *ok_;
};

}  // namespace pedis::widgets
