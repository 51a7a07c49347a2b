#pragma once
// Chessboard calibration wizard of the wound camera (issue #6, wound workflow part 1; Calibrate >
// Wound camera, and "Make calibration..." in the import dialog). Pages: instructions with a
// picture (board size, square side, how many views and angles) and the pass threshold; photos
// added from files or captured from a camera source, each with its detection overlay (the inner
// corners found, numbered, or "not found" with the reason); results: each photo's reprojection
// error and the RMS against the threshold, drop or retry one photo; Finish saves camera.json
// (atomic, dated; an existing file is replaced only when the user says so). Detection and
// calibration are calibration::detectChessboard / calibrateFromDetections, run on the thread pool.
#include <QWizard>
#include <functional>
#include <optional>
#include <vector>

#include "acquisition/FrameSource.h"
#include "calibration/chessboard/ChessboardCalibration.h"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace pedis::widgets {

class DetectionOverlay;

/// The instructions' picture: the board with its inner corners and square side, and the views
/// (straight, tilted left, right, up, down; near the corners of the frame), drawn with QPainter.
class ChessboardPicture : public QWidget {
    Q_OBJECT
  public:
    explicit ChessboardPicture(QWidget* parent = nullptr);
    void setPattern(int cols, int rows, double square_mm);
    QSize sizeHint() const override { return {420, 240}; }

  protected:
    void paintEvent(QPaintEvent*) override;

  private:
    int cols_ = 9, rows_ = 6;
    double square_ = 10;
};

class ChessboardWizard : public QWizard {
    Q_OBJECT
  public:
    enum Page { InstructionsPage, PhotosPage, ResultsPage };
    /// `camera` (not owned, may be null: photos from files only) is started while the photos page
    /// shows and stopped after. Captured frames are written as PNG into `captureFolder`; the
    /// camera file goes to `outputFile` (editable on the last page).
    ChessboardWizard(acquisition::FrameSource* camera, const QString& captureFolder,
                     const QString& outputFile, QWidget* parent = nullptr);
    ~ChessboardWizard() override;

    calibration::ChessboardOptions options() const;  ///< pattern and lens model of the first page
    void setPattern(int cols, int rows, double square_mm);
    QDoubleSpinBox* thresholdBox() const { return threshold_; }

    /// Adds photo files; each is detected on a worker.
    void addPhotos(const QStringList& files);
    /// Writes the camera's latest frame into the capture folder and adds it. False (and why in
    /// the status line) when no frame has arrived yet.
    bool captureFrame();
    /// Removes photo `index`; the calibration is recomputed.
    void dropPhoto(int index);
    /// Replaces photo `index` by a new capture (with a camera) or a file the user chooses.
    void retryPhoto(int index);
    void selectPhoto(int index);

    int photoCount() const { return int(photos_.size()); }
    QString photo(int index) const { return photos_.at(std::size_t(index)).path; }
    /// Detection of photo `index` (nullopt while it runs).
    std::optional<calibration::ChessboardDetection> detection(int index) const;
    bool isBusy() const;  ///< a detection or the calibration is running
    /// The calibration of the photos whose board was found (nullopt before, or with error()).
    const std::optional<wound::CameraCalibration>& calibration() const { return calibration_; }
    QString calibrationError() const { return calibrationError_; }
    /// Reprojection error (px) of photo `index` in the calibration; < 0 when not in it.
    double viewError(int index) const;
    bool passes() const;  ///< calibrated, RMS at most the threshold

    QTableWidget* photoTable() const { return photoTable_; }
    QTableWidget* resultsTable() const { return resultsTable_; }
    DetectionOverlay* overlay() const { return overlay_; }
    QLabel* detectionLabel() const { return detectionLabel_; }
    QLabel* verdictLabel() const { return verdict_; }
    QLineEdit* outputEdit() const { return output_; }
    QPushButton* captureButton() const { return capture_; }
    QString savedFile() const { return savedFile_; }

    /// Asked before replacing an existing camera file (default: a message box).
    void setOverwritePrompt(std::function<bool(const QString& path)> prompt) {
        overwrite_ = std::move(prompt);
    }
    /// Replaces the file chooser of "Add photos..." and "Retry" without a camera (tests).
    void setFileChooser(std::function<QStringList()> chooser) { chooser_ = std::move(chooser); }

    void accept() override;  ///< saves; stays open with the reason when saving fails or is declined
    void done(int result) override;  ///< stops the camera it started

  signals:
    void saved(const QString& path);
    void photosChanged();  ///< a photo added, dropped, replaced or detected
    void calibrated();     ///< a new calibration (or its failure) is shown

  private:
    struct Photo {
        int id = 0;
        QString path;
        std::optional<calibration::ChessboardDetection> detection;
    };
    void buildInstructionsPage();
    void buildPhotosPage();
    void buildResultsPage();
    void detect(Photo& p);
    void redetectAll();
    void recalibrate();
    void refreshPhotos();
    void refreshResults();
    void refreshPages();
    int indexOf(int id) const;
    QString nextCaptureName() const;

    acquisition::FrameSource* camera_;
    QString captureFolder_, savedFile_;
    std::vector<Photo> photos_;
    int nextId_ = 1, running_ = 0;
    quint64 calibrationGeneration_ = 0;
    bool calibrating_ = false;
    std::optional<wound::CameraCalibration> calibration_;
    std::vector<int> calibratedIds_;  // photo ids of calibration_.perViewRms_px, in order
    QString calibrationError_;
    QString detectedPattern_;  // cols x rows of the detections shown
    acquisition::FramePtr lastFrame_;
    std::function<bool(const QString&)> overwrite_;
    std::function<QStringList()> chooser_;
    bool cameraStarted_ = false;

    QSpinBox *cols_ = nullptr, *rows_ = nullptr;
    QDoubleSpinBox *square_ = nullptr, *threshold_ = nullptr;
    QCheckBox *k3_ = nullptr, *fixAspect_ = nullptr;
    ChessboardPicture* picture_ = nullptr;
    QTableWidget *photoTable_ = nullptr, *resultsTable_ = nullptr;
    DetectionOverlay* overlay_ = nullptr;
    QLabel *detectionLabel_ = nullptr, *preview_ = nullptr, *status_ = nullptr, *verdict_ = nullptr;
    QPushButton* capture_ = nullptr;
    QLineEdit* output_ = nullptr;
};

}  // namespace pedis::widgets
