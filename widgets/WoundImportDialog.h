#pragma once
// File > Import wound photos: the photos (files, or captured from a camera with the framing
// guide: WoundCaptureDialog), the camera calibration (a camera file, made here with the
// chessboard wizard, or a folder of chessboard photos with its pattern), the marker's printed
// side and the new session's folder. The picked camera file's date and RMS are shown. Collects
// the choices only; the caller creates the session (wound::createWoundSession).
#include <QDialog>
#include <QStringList>
#include <functional>
#include <memory>

#include "acquisition/FrameSource.h"

class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QListWidget;
class QRadioButton;
class QSpinBox;

namespace pedis::widgets {

class ChessboardWizard;
class WoundCaptureDialog;

class WoundImportDialog : public QDialog {
    Q_OBJECT
  public:
    explicit WoundImportDialog(QWidget* parent = nullptr);
    QStringList photos() const;
    QString cameraFile() const;        ///< "" when a chessboard folder is chosen
    QString chessboardFolder() const;  ///< "" when a camera file is chosen
    int cols() const;
    int rows() const;
    double squareMm() const;
    double markerSideMm() const;  ///< 0: no marker
    QString sessionFolder() const;

    /// The camera to capture from: `chessboard` true for the calibration wizard (a simulated
    /// camera then looks at a chessboard), false for the wound. Without one, the capture button
    /// is disabled and the wizard takes photo files only.
    using CameraFactory = std::function<std::unique_ptr<acquisition::FrameSource>(bool chessboard)>;
    void setCameraFactory(CameraFactory factory);
    /// Where captured photos and chessboard frames are written (a new subfolder per capture).
    void setCaptureFolder(const QString& folder) { captureFolder_ = folder; }
    /// The blurred-photo threshold the capture dialog checks against: two_view.min_sharpness as
    /// the wound pipeline will apply it (grey levels^2; default TwoViewOptions's).
    void setMinSharpness(double minSharpness) { minSharpness_ = minSharpness; }
    double minSharpness() const { return minSharpness_; }
    void addPhotos(const QStringList& files);
    /// Picks a camera file (the "Camera file" choice) and shows its date and RMS.
    void setCameraFile(const QString& path);
    /// Opens the capture dialog / the chessboard wizard (window-modal, deleted on close); the
    /// photos taken are added, the saved camera file picked. Return the dialog (tests drive it).
    WoundCaptureDialog* openCapture();
    ChessboardWizard* openCalibrationWizard();

    QPushButton* captureButton() const { return capture_; }
    QPushButton* makeCalibrationButton() const { return makeCalibration_; }
    QLabel* calibrationInfo() const { return calibrationInfo_; }
    QListWidget* photoList() const { return photos_; }

  private:
    void showCalibrationInfo();
    QString newCaptureFolder(const QString& what) const;
    CameraFactory factory_;
    QString captureFolder_;
    double minSharpness_;
    QPushButton *capture_, *makeCalibration_;
    QLabel* calibrationInfo_;
    QListWidget* photos_;
    QRadioButton *useFile_, *useBoard_;
    QLineEdit *cameraFile_, *boardFolder_, *session_;
    QSpinBox *cols_, *rows_;
    QDoubleSpinBox *square_, *marker_;
};

}  // namespace pedis::widgets
