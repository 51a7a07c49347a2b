#pragma once
// File > Import wound photos: the photos, the camera calibration (a camera file, or a folder of
// chessboard photos with its pattern), the marker's printed side and the new session's folder.
// Collects the choices only; the caller creates the session (wound::createWoundSession).
#include <QDialog>
#include <QStringList>

class QDoubleSpinBox;
class QLineEdit;
class QListWidget;
class QRadioButton;
class QSpinBox;

namespace pedis::widgets {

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

  private:
    QListWidget* photos_;
    QRadioButton *useFile_, *useBoard_;
    QLineEdit *cameraFile_, *boardFolder_, *session_;
    QSpinBox *cols_, *rows_;
    QDoubleSpinBox *square_, *marker_;
};

}  // namespace pedis::widgets
