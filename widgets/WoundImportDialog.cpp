#include "WoundImportDialog.h"

#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <functional>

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

WoundImportDialog::WoundImportDialog(QWidget* parent) : QDialog(parent) {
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
    auto* photoBox = new QWidget(this);
    auto* pv = new QVBoxLayout(photoBox);
    pv->setContentsMargins(0, 0, 0, 0);
    pv->addWidget(photos_);
    pv->addWidget(add);
    form->addRow(tr("Photos"), photoBox);

    useFile_ = new QRadioButton(tr("Camera file"), this);
    useBoard_ = new QRadioButton(tr("Chessboard photos (calibrated when the pipeline runs)"), this);
    useBoard_->setChecked(true);
    cameraFile_ = new QLineEdit(this);
    boardFolder_ = new QLineEdit(this);
    form->addRow(useFile_, withBrowse(this, cameraFile_, [this] {
                     return QFileDialog::getOpenFileName(this, tr("Camera file"), {},
                                                         tr("Camera (*.json)"));
                 }));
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
