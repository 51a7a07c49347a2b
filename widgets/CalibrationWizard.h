#pragma once
// Calibration wizards (issue #6, foot workflow part 3): tower block (RGB-D rig) and line-grid
// pattern (colour rig). Pages: placement instructions with a picture and the pass/fail
// threshold, capture with progress per camera, per-camera results with the detection overlay
// (numbered marks or line intersections) and residuals against the threshold, retry of one
// camera; Finish saves into the session folder (calibration::CalibrationRun::save).
#include <QWizard>
#include <QWizardPage>

#include "calibration/RigCalibration.h"

class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace pedis::widgets {

/// An image with numbered points and lines drawn over it (image pixel coordinates).
class DetectionOverlay : public QWidget {
    Q_OBJECT
  public:
    explicit DetectionOverlay(QWidget* parent = nullptr);
    void setDetection(const QImage& image, const std::vector<Eigen::Vector2d>& points_px,
                      const std::vector<int>& numbers, const std::vector<Eigen::Vector3d>& lines);
    int pointCount() const { return int(points_.size()); }
    QImage image() const { return image_; }
    QSize sizeHint() const override { return {480, 360}; }

  protected:
    void paintEvent(QPaintEvent*) override;

  private:
    QImage image_;
    std::vector<Eigen::Vector2d> points_;
    std::vector<int> numbers_;
    std::vector<Eigen::Vector3d> lines_;
};

/// The placement picture, drawn with QPainter: the block or pattern among the rig's cameras.
class PlacementPicture : public QWidget {
    Q_OBJECT
  public:
    PlacementPicture(calibration::RigCalibrationMethod method, int cameras, QWidget* parent = nullptr);
    QSize sizeHint() const override { return {360, 260}; }

  protected:
    void paintEvent(QPaintEvent*) override;

  private:
    calibration::RigCalibrationMethod method_;
    int cameras_;
};

class CalibrationWizard : public QWizard {
    Q_OBJECT
  public:
    enum Page { PlacementPage, CapturePage, ResultsPage };
    /// `source` streams the rig looking at its calibration object (not owned); the result is
    /// saved into `sessionDir` on Finish.
    CalibrationWizard(calibration::RigCalibrationMethod method, acquisition::FrameSource* source,
                      const QString& sessionDir, int framesPerCamera, QWidget* parent = nullptr);
    ~CalibrationWizard() override;

    calibration::CalibrationRun* run() const { return run_; }
    QDoubleSpinBox* thresholdBox() const { return threshold_; }
    QTableWidget* resultsTable() const { return table_; }
    DetectionOverlay* overlay() const { return overlay_; }
    QPushButton* retryButton() const { return retry_; }
    QProgressBar* cameraProgress(int index) const { return bars_.value(index); }
    QString savedSummary() const { return savedSummary_; }
    /// Shows camera `index` in the overlay and selects it for a retry.
    void selectCamera(int index);

    void accept() override;  ///< saves; stays open with the reason when saving fails

  signals:
    /// Saved; `summary` as calibration::LastCalibration::summary().
    void saved(const QString& summary);

  private:
    void buildPlacementPage();
    void buildCapturePage();
    void buildResultsPage();
    void refreshResults();

    calibration::CalibrationRun* run_;
    QString sessionDir_, savedSummary_;
    QDoubleSpinBox* threshold_ = nullptr;
    QList<QProgressBar*> bars_;
    QLabel* captureStatus_ = nullptr;
    QTableWidget* table_ = nullptr;
    DetectionOverlay* overlay_ = nullptr;
    QPushButton* retry_ = nullptr;
    QLabel* verdict_ = nullptr;
};

}  // namespace pedis::widgets
