#include "WoundImportDialog.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QStandardPaths>
#include <QVBoxLayout>
#include <functional>

#include "ChessboardWizard.h"
#include "WoundCaptureDialog.h"
#include "core/Error.h"
#include "calibration/chessboard/ChessboardCalibration.h"
#include "wound/TwoViewReconstruction.h"
#include "wound/WoundData.h"

namespace pedis::widgets {

namespace {
QWidget* withBrowse(QWidget* parent, QLineEdit* edit, const std::function<QString()>& browse) {
    auto* w = new QWidget(parent);
    auto* h = new QHBoxLayout(w);
    h->setContentsMargins(0, 0, 0, 0);
    h->addWidget(edit, 1);
    auto* b = new QPushButton(
        QCoreApplication::translate("pedis::widgets::WoundImportDialog", "Browse..."), w);
    h->addWidget(b);
    QObject::connect(b, &QPushButton::clicked, edit, [edit, browse] {
        const QString s = browse();
        if (!s.isEmpty()) edit->setText(s);
    });
    return w;
}
}  // namespace

WoundImportDialog::WoundImportDialog(QWidget* parent)
    : QDialog(parent), minSharpness_(wound::TwoViewOptions{}.minSharpness) {
    setWindowTitle(tr("Import wound photos"));
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    photos_ = new QListWidget(this);
    photos_->setToolTip(
        tr("Two or more photos of the wound, 10-20 degrees apart; the first is the one reviewed."));
    auto* add = new QPushButton(tr("Add photos..."), this);
    connect(add, &QPushButton::clicked, this, [this] {
        const QStringList files = QFileDialog::getOpenFileNames(this, tr("Wound photos"), {},
                                                                tr("Images (*.jpg *.jpeg *.png)"));
        photos_->addItems(files);
    });
    capture_ = new QPushButton(tr("Capture from camera..."), this);
    capture_->setObjectName("captureWoundPhotos");
    capture_->setToolTip(
        tr("Take photo 1 and photo 2 with a connected camera, with a framing guide "
           "and a sharpness check"));
    capture_->setEnabled(false);
    connect(capture_, &QPushButton::clicked, this, [this] { openCapture(); });
    auto* photoBox = new QWidget(this);
    auto* pv = new QVBoxLayout(photoBox);
    pv->setContentsMargins(0, 0, 0, 0);
    pv->addWidget(photos_);
    auto* photoButtons = new QHBoxLayout;
    photoButtons->addWidget(add);
    photoButtons->addWidget(capture_);
    pv->addLayout(photoButtons);
    form->addRow(tr("Photos"), photoBox);

    useFile_ = new QRadioButton(tr("Camera file"), this);
    useBoard_ = new QRadioButton(tr("Chessboard photos (calibrated when the pipeline runs)"), this);
    useBoard_->setChecked(true);
    cameraFile_ = new QLineEdit(this);
    boardFolder_ = new QLineEdit(this);
    auto* fileRow = withBrowse(this, cameraFile_, [this] {
        return QFileDialog::getOpenFileName(this, tr("Camera file"), {}, tr("Camera (*.json)"));
    });
    makeCalibration_ = new QPushButton(tr("Make calibration..."), fileRow);
    makeCalibration_->setObjectName("makeCalibration");
    makeCalibration_->setToolTip(
        tr("Calibrate the camera with the chessboard wizard and use the "
           "camera file it saves"));
    fileRow->layout()->addWidget(makeCalibration_);
    connect(makeCalibration_, &QPushButton::clicked, this, [this] { openCalibrationWizard(); });
    form->addRow(useFile_, fileRow);
    calibrationInfo_ = new QLabel(this);
    calibrationInfo_->setObjectName("calibrationInfo");
    calibrationInfo_->setWordWrap(true);
    form->addRow(QString(), calibrationInfo_);
    connect(cameraFile_, &QLineEdit::textChanged, this, [this] { showCalibrationInfo(); });
    form->addRow(useBoard_, withBrowse(this, boardFolder_, [this] {
                     return QFileDialog::getExistingDirectory(this,
                                                              tr("Folder of chessboard photos"));
                 }));
    cols_ = new QSpinBox(this);
    cols_->setRange(3, 50);
    cols_->setValue(9);
    rows_ = new QSpinBox(this);
    rows_->setRange(3, 50);
    rows_->setValue(6);
    square_ = new QDoubleSpinBox(this);
    square_->setRange(0.5, 200);
    square_->setValue(10);
    square_->setSuffix(tr(" mm"));
    auto* pattern = new QWidget(this);
    auto* ph = new QHBoxLayout(pattern);
    ph->setContentsMargins(0, 0, 0, 0);
    ph->addWidget(cols_);
    ph->addWidget(rows_);
    ph->addWidget(square_);
    pattern->setToolTip(tr("Inner corners along a row and a column, and the side of a square"));
    form->addRow(tr("Chessboard pattern"), pattern);
    marker_ = new QDoubleSpinBox(this);
    marker_->setRange(0, 200);
    marker_->setValue(20);
    marker_->setSuffix(tr(" mm"));
    marker_->setToolTip(
        tr("Printed side of the ArUco marker (DICT_4X4_50, id 0) beside the wound; 0: no marker, "
           "the measurements are then relative only."));
    form->addRow(tr("Marker side"), marker_);
    session_ = new QLineEdit(this);
    form->addRow(tr("New session folder"), withBrowse(this, session_, [this] {
                     return QFileDialog::getExistingDirectory(this, tr("New session folder"));
                 }));
    layout->addLayout(form);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(buttons, &QDialogButtonBox::accepted, this, [this] {
        QString missing;
        if (photos_->count() < 2)
            missing = tr("Add two or more photos of the wound.");
        else if ((useFile_->isChecked() ? cameraFile_ : boardFolder_)->text().isEmpty())
            missing = tr("Choose the camera file or the folder of chessboard photos.");
        else if (session_->text().isEmpty())
            missing = tr("Choose an empty folder for the new session.");
        if (!missing.isEmpty())
            QMessageBox::warning(this, windowTitle(), missing);
        else
            accept();
    });
    layout->addWidget(buttons);
}

void WoundImportDialog::setCameraFactory(CameraFactory factory) {
    factory_ = std::move(factory);
    capture_->setEnabled(bool(factory_));
}

void WoundImportDialog::addPhotos(const QStringList& files) {
    for (const QString& f : files)
        if (!f.isEmpty()) photos_->addItem(f);
}

void WoundImportDialog::setCameraFile(const QString& path) {
    useFile_->setChecked(true);
    cameraFile_->setText(path);
    showCalibrationInfo();
}

void WoundImportDialog::showCalibrationInfo() {
    const QString path = cameraFile_->text();
    if (path.isEmpty()) {
        calibrationInfo_->clear();
        return;
    }
    try {
        const wound::CameraCalibration c = wound::readCameraFile(path);
        const QDateTime when = QDateTime::fromString(c.calibratedUtc, Qt::ISODate);
        const QString date = when.isValid() ? when.toUTC().toString("yyyy-MM-dd HH:mm 'UTC'")
                                            : tr("date not recorded");
        const bool pass = c.rms_px > 0 && c.rms_px <= calibration::kChessboardPassRms_px;
        calibrationInfo_->setText(
            tr("Calibrated %1, RMS %2 px (%3), %4 x %5 px, %6 photos")
                .arg(date)
                .arg(c.rms_px, 0, 'f', 3)
                .arg(c.rms_px <= 0 ? tr("not recorded")
                     : pass        ? tr("pass")
                                   : tr("above %1 px").arg(calibration::kChessboardPassRms_px))
                .arg(c.intrinsics.width)
                .arg(c.intrinsics.height)
                .arg(c.images.size()));
        calibrationInfo_->setStyleSheet(pass ? "color: #008c00" : "color: #c80000");
    } catch (const Error& e) {
        calibrationInfo_->setText(e.message());
        calibrationInfo_->setStyleSheet("color: #c80000");
    }
}

QString WoundImportDialog::newCaptureFolder(const QString& what) const {
    const QString base =
        captureFolder_.isEmpty()
            ? QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/captures"
            : captureFolder_;
    const QString stamp = QDateTime::currentDateTimeUtc().toString("yyyyMMdd-HHmmss");
    QString folder = QDir(base).filePath(what + "-" + stamp);
    for (int k = 2; QFileInfo::exists(folder); ++k)
        folder = QDir(base).filePath(QStringLiteral("%1-%2-%3").arg(what, stamp).arg(k));
    return folder;
}

WoundCaptureDialog* WoundImportDialog::openCapture() {
    if (!factory_) return nullptr;
    std::unique_ptr<acquisition::FrameSource> source;
    try {
        source = factory_(false);
    } catch (const Error& e) {
        QMessageBox::warning(this, windowTitle(), e.message());
        return nullptr;
    }
    if (!source) return nullptr;
    auto* dialog = new WoundCaptureDialog(source.get(), newCaptureFolder("wound"), this);
    dialog->setThreshold(minSharpness_);
    source.release()->setParent(dialog);  // lives as long as the dialog
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::accepted, this, [this, dialog] { addPhotos(dialog->photos()); });
    dialog->open();
    return dialog;
}

ChessboardWizard* WoundImportDialog::openCalibrationWizard() {
    std::unique_ptr<acquisition::FrameSource> source;
    if (factory_) {
        try {
            source = factory_(true);
        } catch (const Error& e) {
            QMessageBox::warning(this, windowTitle(), e.message());
        }
    }
    const QString folder = newCaptureFolder("chessboard");
    auto* wizard =
        new ChessboardWizard(source.get(), folder, QDir(folder).filePath("camera.json"), this);
    if (source) source.release()->setParent(wizard);
    wizard->setPattern(cols_->value(), rows_->value(), square_->value());
    wizard->setAttribute(Qt::WA_DeleteOnClose);
    connect(wizard, &ChessboardWizard::saved, this,
            [this](const QString& path) { setCameraFile(path); });
    wizard->open();
    return wizard;
}

QStringList WoundImportDialog::photos() const {
    QStringList out;
    for (int i = 0; i < photos_->count(); ++i) out << photos_->item(i)->text();
    return out;
}
QString WoundImportDialog::cameraFile() const {
    return useFile_->isChecked() ? cameraFile_->text() : QString();
}
QString WoundImportDialog::chessboardFolder() const {
    return useBoard_->isChecked() ? boardFolder_->text() : QString();
}
int WoundImportDialog::cols() const {
    return cols_->value();
}
int WoundImportDialog::rows() const {
    return rows_->value();
}
double WoundImportDialog::squareMm() const {
    return square_->value();
}
double WoundImportDialog::markerSideMm() const {
    return marker_->value();
}
QString WoundImportDialog::sessionFolder() const {
    return session_->text();
}

}  // namespace pedis::widgets
