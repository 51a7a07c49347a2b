#include "ChessboardWizard.h"

#include <QApplication>
#include <QCheckBox>
#include <QDateTime>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QFutureWatcher>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPainter>
#include <QPromise>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QThreadPool>
#include <QVBoxLayout>
#include <cmath>

#include "CalibrationWizard.h"
#include "CameraPreviewGrid.h"
#include "ImageConvert.h"
#include "PredicatePage.h"
#include "core/Error.h"
#include "core/Pipeline.h"
#include "io/Images.h"

namespace pedis::widgets {

namespace {

/// Runs `work` on the pipeline's pool and `done` with its result on `context`'s thread; nothing
/// is called when `context` is gone by then. `work` must not touch `context`. Not on
/// QThreadPool::globalInstance(): Qt 6.4's raster painting waits on it, so a detection or a
/// calibration there would stall the GUI's repaints.
template <class R>
void runAsync(QObject* context, std::function<R()> work, std::function<void(const R&)> done) {
    auto* watcher = new QFutureWatcher<R>(context);
    auto promise = std::make_shared<QPromise<R>>();
    QObject::connect(watcher, &QFutureWatcherBase::finished, context, [watcher, done] {
        done(watcher->result());
        watcher->deleteLater();
    });
    watcher->setFuture(promise->future());
    promise->start();
    core::Pipeline::defaultPool()->start([promise, work] {
        promise->addResult(work());
        promise->finish();
    });
}

struct CalibrationJob {
    std::optional<wound::CameraCalibration> calibration;
    QString error;
};

QString patternKey(const calibration::ChessboardOptions& o) {
    return QStringLiteral("%1x%2/%3").arg(o.cols).arg(o.rows).arg(o.subpixWindow_px);
}

}  // namespace

ChessboardPicture::ChessboardPicture(QWidget* parent) : QWidget(parent) {
    setMinimumSize(360, 200);
}

void ChessboardPicture::setPattern(int cols, int rows, double square_mm) {
    cols_ = cols;
    rows_ = rows;
    square_ = square_mm;
    update();
}

void ChessboardPicture::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), QColor(245, 245, 240));
    // Left: the board, (cols + 1) x (rows + 1) squares, the inner corners marked.
    const int nx = cols_ + 1, ny = rows_ + 1;
    const double side = std::min((width() * 0.5 - 30) / nx, (height() - 60.0) / ny);
    const QPointF o(15, 25);
    p.setPen(Qt::NoPen);
    for (int r = 0; r < ny; ++r)
        for (int c = 0; c < nx; ++c)
            p.fillRect(QRectF(o.x() + c * side, o.y() + r * side, side, side),
                       (r + c) % 2 ? Qt::white : Qt::black);
    p.setPen(QPen(Qt::black, 1));
    p.setBrush(Qt::NoBrush);
    p.drawRect(QRectF(o, QSizeF(nx * side, ny * side)));
    p.setPen(QPen(QColor(230, 40, 40), 2));
    for (int r = 1; r < ny; ++r)
        for (int c = 1; c < nx; ++c) p.drawEllipse(o + QPointF(c * side, r * side), 2, 2);
    p.setPen(Qt::black);
    p.drawText(QRectF(o.x(), 4, nx * side, 18), Qt::AlignLeft,
               tr("%1 x %2 inner corners (red), squares %3 mm").arg(cols_).arg(rows_).arg(square_));
    // Right: the views, the board straight and tilted, anywhere in the frame.
    const QRectF frame(width() * 0.55, 30, width() * 0.42, height() - 70.0);
    p.setPen(QPen(QColor(60, 120, 200), 2));
    p.drawRect(frame);
    const double w = frame.width() * 0.3, h = frame.height() * 0.3;
    const QList<QPointF> centres{frame.center(), frame.topLeft() + QPointF(w * 0.7, h * 0.7),
                                 frame.topRight() + QPointF(-w * 0.7, h * 0.7),
                                 frame.bottomLeft() + QPointF(w * 0.7, -h * 0.7),
                                 frame.bottomRight() + QPointF(-w * 0.7, -h * 0.7)};
    const double tilts[] = {0, 0.35, -0.35, 0.25, -0.25};
    p.setPen(QPen(QColor(40, 40, 40), 1));
    for (int i = 0; i < centres.size(); ++i) {
        const double t = tilts[i];  // a trapezoid: the board tilted about a vertical axis
        const QPointF c = centres[i];
        QPolygonF quad{c + QPointF(-w / 2, -h / 2 * (1 - t)), c + QPointF(w / 2, -h / 2 * (1 + t)),
                       c + QPointF(w / 2, h / 2 * (1 + t)), c + QPointF(-w / 2, h / 2 * (1 - t))};
        p.setBrush(QColor(0, 0, 0, 40));
        p.drawPolygon(quad);
    }
    p.setPen(Qt::darkGray);
    p.drawText(QRectF(frame.left(), frame.bottom() + 4, frame.width(), 34),
               Qt::AlignLeft | Qt::TextWordWrap,
               tr("10-15 photos: straight and tilted 20-40 degrees, the board near every corner"));
}

ChessboardWizard::ChessboardWizard(acquisition::FrameSource* camera, const QString& captureFolder,
                                   const QString& outputFile, QWidget* parent)
    : QWizard(parent), camera_(camera), captureFolder_(captureFolder) {
    setObjectName("chessboardWizard");
    setWindowTitle(tr("Calibrate the wound camera (chessboard)"));
    setWizardStyle(QWizard::ClassicStyle);
    setOption(QWizard::NoBackButtonOnLastPage, false);
    buildInstructionsPage();
    buildPhotosPage();
    buildResultsPage();
    output_->setText(outputFile);
    if (camera_)
        connect(camera_, &acquisition::FrameSource::frameReady, this,
                [this](const acquisition::FramePtr& f) {
                    if (!f || f->colour.empty() || f->cameraIndex != 0) return;
                    lastFrame_ = f;
                    if (preview_ && preview_->isVisible())
                        preview_->setPixmap(QPixmap::fromImage(toQImage(f->colour))
                                                .scaled(preview_->size(), Qt::KeepAspectRatio,
                                                        Qt::SmoothTransformation));
                });
    connect(this, &QWizard::currentIdChanged, this, [this](int id) {
        if (camera_ && id != InstructionsPage && !camera_->isRunning()) {
            camera_->start();
            cameraStarted_ = true;
        }
        if (camera_ && id == InstructionsPage &&
            cameraStarted_) {  // on for the photos and results (retry)
            camera_->stop();
            cameraStarted_ = false;
        }
        if (id == PhotosPage && detectedPattern_ != patternKey(options())) redetectAll();
        if (id == ResultsPage) {
            recalibrate();
            refreshResults();
        }
    });
}

ChessboardWizard::~ChessboardWizard() {
    if (camera_ && cameraStarted_) camera_->stop();
}

calibration::ChessboardOptions ChessboardWizard::options() const {
    calibration::ChessboardOptions o;
    o.cols = cols_->value();
    o.rows = rows_->value();
    o.square_mm = square_->value();
    o.k3 = k3_->isChecked();
    o.fixAspectRatio = fixAspect_->isChecked();
    return o;
}

void ChessboardWizard::setPattern(int cols, int rows, double square_mm) {
    cols_->setValue(cols);
    rows_->setValue(rows);
    square_->setValue(square_mm);
}

void ChessboardWizard::buildInstructionsPage() {
    auto* pg = new PredicatePage;
    pg->setTitle(tr("The chessboard"));
    auto* layout = new QVBoxLayout(pg);
    auto* text = new QLabel(
        tr("Print the chessboard flat (no scaling), measure a square with a ruler and enter the "
           "pattern below. Take 10 to 15 photos with the camera and zoom used for the wounds: the "
           "whole board in every photo, in focus, seen straight on and tilted 20 to 40 degrees to "
           "each side, near the middle and near each corner of the frame. At least %1 photos "
           "must show the whole board.")
            .arg(calibration::kChessboardMinViews),
        pg);
    text->setWordWrap(true);
    layout->addWidget(text);
    picture_ = new ChessboardPicture(pg);
    layout->addWidget(picture_, 1);
    auto* form = new QFormLayout;
    cols_ = new QSpinBox(pg);
    cols_->setObjectName("cols");
    cols_->setRange(3, 50);
    cols_->setValue(9);
    cols_->setToolTip(tr("Inner corners along a row: the squares of a row minus one"));
    rows_ = new QSpinBox(pg);
    rows_->setObjectName("rows");
    rows_->setRange(3, 50);
    rows_->setValue(6);
    rows_->setToolTip(tr("Inner corners along a column: the squares of a column minus one"));
    square_ = new QDoubleSpinBox(pg);
    square_->setObjectName("squareMm");
    square_->setRange(0.5, 200);
    square_->setValue(10);
    square_->setSuffix(tr(" mm"));
    square_->setToolTip(tr("Side of one printed square, measured on the print"));
    auto* pattern = new QWidget(pg);
    auto* ph = new QHBoxLayout(pattern);
    ph->setContentsMargins(0, 0, 0, 0);
    ph->addWidget(cols_);
    ph->addWidget(new QLabel(QStringLiteral("x"), pattern));
    ph->addWidget(rows_);
    ph->addWidget(square_);
    form->addRow(tr("Inner corners, square side"), pattern);
    threshold_ = new QDoubleSpinBox(pg);
    threshold_->setObjectName("threshold");
    threshold_->setRange(0.01, 10);
    threshold_->setDecimals(2);
    threshold_->setValue(calibration::kChessboardPassRms_px);
    threshold_->setSuffix(tr(" px"));
    threshold_->setToolTip(
        tr("The calibration passes when its RMS reprojection error over every "
           "corner is at most this (good photos give 0.2-0.5 px)"));
    form->addRow(tr("Pass threshold (RMS)"), threshold_);
    k3_ = new QCheckBox(tr("Wide-angle lens (third radial coefficient k3)"), pg);
    k3_->setObjectName("k3");
    fixAspect_ = new QCheckBox(tr("Square pixels (fx = fy)"), pg);
    fixAspect_->setObjectName("fixAspectRatio");
    form->addRow(tr("Lens model"), k3_);
    form->addRow(QString(), fixAspect_);
    layout->addLayout(form);
    connect(threshold_, &QDoubleSpinBox::valueChanged, this, [this] { refreshResults(); });
    const auto update = [this] {
        picture_->setPattern(cols_->value(), rows_->value(), square_->value());
    };
    connect(cols_, &QSpinBox::valueChanged, this, update);
    connect(rows_, &QSpinBox::valueChanged, this, update);
    connect(square_, &QDoubleSpinBox::valueChanged, this, update);
    setPage(InstructionsPage, pg);
}

void ChessboardWizard::buildPhotosPage() {
    auto* pg = new PredicatePage;
    pg->setTitle(tr("Chessboard photos"));
    pg->complete = [this] {
        if (running_ > 0) return false;
        int found = 0;
        for (const Photo& p : photos_) found += p.detection && p.detection->found;
        return found >= calibration::kChessboardMinViews;
    };
    auto* layout = new QVBoxLayout(pg);
    auto* row = new QHBoxLayout;
    auto* left = new QVBoxLayout;
    photoTable_ = new QTableWidget(0, 3, pg);
    photoTable_->setObjectName("chessboardPhotos");
    photoTable_->setHorizontalHeaderLabels({tr("Photo"), tr("Board"), tr("Corners")});
    photoTable_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    photoTable_->setSelectionBehavior(QAbstractItemView::SelectRows);
    photoTable_->setSelectionMode(QAbstractItemView::SingleSelection);
    photoTable_->verticalHeader()->hide();
    photoTable_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    left->addWidget(photoTable_, 1);
    auto* buttons = new QHBoxLayout;
    auto* add = new QPushButton(tr("Add photos..."), pg);
    add->setObjectName("addPhotos");
    buttons->addWidget(add);
    capture_ = new QPushButton(tr("Capture"), pg);
    capture_->setObjectName("captureChessboard");
    capture_->setToolTip(tr("Take the camera's current frame as a calibration photo"));
    capture_->setEnabled(camera_ != nullptr);
    buttons->addWidget(capture_);
    auto* drop = new QPushButton(tr("Drop"), pg);
    drop->setObjectName("dropPhoto");
    drop->setToolTip(tr("Leave the selected photo out"));
    buttons->addWidget(drop);
    left->addLayout(buttons);
    if (camera_) {
        preview_ = new QLabel(pg);
        preview_->setObjectName("chessboardPreview");
        preview_->setMinimumSize(240, 180);
        preview_->setAlignment(Qt::AlignCenter);
        preview_->setToolTip(tr("Live view of %1").arg(camera_->description()));
        left->addWidget(preview_);
    }
    row->addLayout(left, 2);
    auto* right = new QVBoxLayout;
    overlay_ = new DetectionOverlay(pg);
    overlay_->setObjectName("chessboardOverlay");
    right->addWidget(overlay_, 1);
    detectionLabel_ = new QLabel(pg);
    detectionLabel_->setObjectName("detectionResult");
    detectionLabel_->setWordWrap(true);
    right->addWidget(detectionLabel_);
    row->addLayout(right, 3);
    layout->addLayout(row, 1);
    status_ = new QLabel(pg);
    status_->setWordWrap(true);
    layout->addWidget(status_);
    connect(add, &QPushButton::clicked, this, [this] {
        const QStringList files = chooser_
                                      ? chooser_()
                                      : QFileDialog::getOpenFileNames(
                                            this, tr("Chessboard photos"), {},
                                            tr("Images (*.png *.jpg *.jpeg *.bmp *.tif *.tiff)"));
        addPhotos(files);
    });
    connect(capture_, &QPushButton::clicked, this, [this] { captureFrame(); });
    connect(drop, &QPushButton::clicked, this, [this] { dropPhoto(photoTable_->currentRow()); });
    connect(photoTable_, &QTableWidget::currentCellChanged, this,
            [this](int r, int, int, int) { selectPhoto(r); });
    setPage(PhotosPage, pg);
}

void ChessboardWizard::buildResultsPage() {
    auto* pg = new PredicatePage;
    pg->setTitle(tr("Calibration result"));
    pg->setFinalPage(true);
    pg->complete = [this] { return !isBusy() && passes() && !output_->text().isEmpty(); };
    auto* layout = new QVBoxLayout(pg);
    resultsTable_ = new QTableWidget(0, 3, pg);
    resultsTable_->setObjectName("chessboardResults");
    resultsTable_->setHorizontalHeaderLabels({tr("Photo"), tr("Reprojection error"), tr("Result")});
    resultsTable_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    resultsTable_->setSelectionBehavior(QAbstractItemView::SelectRows);
    resultsTable_->setSelectionMode(QAbstractItemView::SingleSelection);
    resultsTable_->verticalHeader()->hide();
    resultsTable_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    layout->addWidget(resultsTable_, 1);
    auto* buttons = new QHBoxLayout;
    auto* drop = new QPushButton(tr("Drop this photo"), pg);
    drop->setObjectName("dropResult");
    drop->setToolTip(tr("Leave the selected photo out and calibrate again"));
    buttons->addWidget(drop);
    auto* retry = new QPushButton(tr("Retry this photo"), pg);
    retry->setObjectName("retryResult");
    retry->setToolTip(
        tr("Replace the selected photo by a new capture (or another file) and "
           "calibrate again"));
    buttons->addWidget(retry);
    buttons->addStretch(1);
    layout->addLayout(buttons);
    verdict_ = new QLabel(pg);
    verdict_->setObjectName("calibrationVerdict");
    verdict_->setWordWrap(true);
    layout->addWidget(verdict_);
    auto* form = new QFormLayout;
    output_ = new QLineEdit(pg);
    output_->setObjectName("cameraFile");
    auto* outRow = new QWidget(pg);
    auto* oh = new QHBoxLayout(outRow);
    oh->setContentsMargins(0, 0, 0, 0);
    oh->addWidget(output_, 1);
    auto* browse = new QPushButton(tr("Browse..."), outRow);
    oh->addWidget(browse);
    form->addRow(tr("Save camera file as"), outRow);
    layout->addLayout(form);
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString f = QFileDialog::getSaveFileName(this, tr("Camera file"), output_->text(),
                                                       tr("Camera (*.json)"), nullptr,
                                                       QFileDialog::DontConfirmOverwrite);
        if (!f.isEmpty()) output_->setText(f);
    });
    connect(output_, &QLineEdit::textChanged, this, [this] { refreshPages(); });
    const auto rowPhoto = [this] {
        const int r = resultsTable_->currentRow();
        return r >= 0 && r < int(photos_.size()) ? r : -1;
    };
    connect(drop, &QPushButton::clicked, this, [this, rowPhoto] {
        if (rowPhoto() >= 0) dropPhoto(rowPhoto());
    });
    connect(retry, &QPushButton::clicked, this, [this, rowPhoto] {
        if (rowPhoto() >= 0) retryPhoto(rowPhoto());
    });
    connect(resultsTable_, &QTableWidget::currentCellChanged, this,
            [this](int r, int, int, int) { selectPhoto(r); });
    setPage(ResultsPage, pg);
}

int ChessboardWizard::indexOf(int id) const {
    for (std::size_t i = 0; i < photos_.size(); ++i)
        if (photos_[i].id == id) return int(i);
    return -1;
}

void ChessboardWizard::detect(Photo& p) {
    p.detection.reset();
    ++running_;
    const calibration::ChessboardOptions o = options();
    const QString path = p.path;
    runAsync<calibration::ChessboardDetection>(
        this, [path, o] { return calibration::detectChessboard(path, o); },
        [this, id = p.id, key = patternKey(o)](const calibration::ChessboardDetection& d) {
            --running_;
            const int i = indexOf(id);
            if (i >= 0 && key == patternKey(options())) photos_[std::size_t(i)].detection = d;
            refreshPhotos();
            if (currentId() == ResultsPage) recalibrate();
            emit photosChanged();
        });
}

void ChessboardWizard::redetectAll() {
    detectedPattern_ = patternKey(options());
    for (Photo& p : photos_) detect(p);
    refreshPhotos();
}

void ChessboardWizard::addPhotos(const QStringList& files) {
    detectedPattern_ = patternKey(options());
    for (const QString& f : files) {
        if (f.isEmpty()) continue;
        photos_.push_back(Photo{nextId_++, QFileInfo(f).absoluteFilePath(), std::nullopt});
        detect(photos_.back());
    }
    refreshPhotos();
    if (!photos_.empty()) selectPhoto(int(photos_.size()) - 1);
    emit photosChanged();
}

QString ChessboardWizard::nextCaptureName() const {
    const QDir dir(captureFolder_);
    for (int k = 1;; ++k) {  // never over an earlier capture
        const QString f =
            dir.filePath(QStringLiteral("chessboard_%1.png").arg(k, 2, 10, QChar('0')));
        if (!QFileInfo::exists(f)) return f;
    }
}

bool ChessboardWizard::captureFrame() {
    if (!camera_ || !lastFrame_) {
        status_->setText(tr("No frame from the camera yet; wait for the live view, then capture."));
        return false;
    }
    if (!QDir().mkpath(captureFolder_)) {
        status_->setText(tr("Cannot create %1; choose a folder you may write to.")
                             .arg(QDir::toNativeSeparators(captureFolder_)));
        return false;
    }
    const QString path = nextCaptureName();
    try {
        io::writePng(path, lastFrame_->colour);
    } catch (const Error& e) {
        status_->setText(e.message());
        return false;
    }
    status_->setText(tr("Captured %1").arg(QDir::toNativeSeparators(path)));
    addPhotos({path});
    return true;
}

void ChessboardWizard::dropPhoto(int index) {
    if (index < 0 || index >= int(photos_.size())) return;
    photos_.erase(photos_.begin() + index);
    refreshPhotos();
    if (currentId() == ResultsPage) recalibrate();
    refreshResults();
    emit photosChanged();
}

void ChessboardWizard::retryPhoto(int index) {
    if (index < 0 || index >= int(photos_.size())) return;
    QString path;
    if (camera_ && lastFrame_ && QDir().mkpath(captureFolder_)) {
        path = nextCaptureName();
        try {
            io::writePng(path, lastFrame_->colour);
        } catch (const Error& e) {
            verdict_->setText(e.message());
            return;
        }
    } else {
        const QStringList files = chooser_
                                      ? chooser_()
                                      : QStringList{QFileDialog::getOpenFileName(
                                            this, tr("Replace the photo"), {},
                                            tr("Images (*.png *.jpg *.jpeg *.bmp *.tif *.tiff)"))};
        if (files.isEmpty() || files.first().isEmpty()) return;
        path = files.first();
    }
    Photo& p = photos_[std::size_t(index)];
    p.id = nextId_++;
    p.path = QFileInfo(path).absoluteFilePath();
    detect(p);
    refreshPhotos();
    recalibrate();
    refreshResults();
    emit photosChanged();
}

std::optional<calibration::ChessboardDetection> ChessboardWizard::detection(int index) const {
    if (index < 0 || index >= int(photos_.size())) return std::nullopt;
    return photos_[std::size_t(index)].detection;
}

bool ChessboardWizard::isBusy() const {
    return running_ > 0 || calibrating_;
}

double ChessboardWizard::viewError(int index) const {
    if (!calibration_ || index < 0 || index >= int(photos_.size())) return -1;
    const int id = photos_[std::size_t(index)].id;
    for (std::size_t k = 0; k < calibratedIds_.size(); ++k)
        if (calibratedIds_[k] == id && k < calibration_->perViewRms_px.size())
            return calibration_->perViewRms_px[k];
    return -1;
}

bool ChessboardWizard::passes() const {
    return calibration_ && calibration_->rms_px <= threshold_->value();
}

void ChessboardWizard::recalibrate() {
    const quint64 generation = ++calibrationGeneration_;
    calibration_.reset();
    calibratedIds_.clear();
    calibrationError_.clear();
    if (running_ > 0) {  // recalibrated when the last detection arrives
        refreshResults();
        return;
    }
    std::vector<calibration::ChessboardDetection> detections;
    std::vector<int> ids;
    for (const Photo& p : photos_)
        if (p.detection) {
            detections.push_back(*p.detection);
            if (p.detection->found) ids.push_back(p.id);
        }
    calibrating_ = true;
    refreshResults();
    const calibration::ChessboardOptions o = options();
    runAsync<CalibrationJob>(
        this,
        [detections, o] {
            CalibrationJob job;
            try {
                job.calibration = calibration::calibrateFromDetections(detections, o);
            } catch (const Error& e) {
                job.error = e.message();
            }
            return job;
        },
        [this, generation, ids](const CalibrationJob& job) {
            if (generation != calibrationGeneration_) return;  // photos changed meanwhile
            calibrating_ = false;
            calibration_ = job.calibration;
            calibrationError_ = job.error;
            calibratedIds_ = ids;
            refreshResults();
            emit calibrated();
        });
}

void ChessboardWizard::selectPhoto(int index) {
    if (index < 0 || index >= int(photos_.size())) {
        overlay_->setDetection({}, {}, {}, {});
        detectionLabel_->clear();
        return;
    }
    if (photoTable_->currentRow() != index) photoTable_->setCurrentCell(index, 0);
    if (resultsTable_->currentRow() != index && resultsTable_->rowCount() > index)
        resultsTable_->setCurrentCell(index, 0);
    const Photo& p = photos_[std::size_t(index)];
    const QImage image(p.path);
    if (!p.detection) {
        overlay_->setDetection(image, {}, {}, {});
        detectionLabel_->setText(tr("Looking for the board..."));
        return;
    }
    const calibration::ChessboardDetection& d = *p.detection;
    std::vector<int> numbers(d.corners_px.size());
    for (std::size_t i = 0; i < numbers.size(); ++i) numbers[i] = int(i) + 1;
    overlay_->setDetection(image, d.corners_px, numbers, {});
    detectionLabel_->setText(
        d.found ? tr("%1: all %2 inner corners found (sharpness %3)")
                      .arg(QFileInfo(p.path).fileName())
                      .arg(d.corners_px.size())
                      .arg(d.sharpness, 0, 'f', 1)
                : tr("%1: board not found: %2").arg(QFileInfo(p.path).fileName(), d.reason));
}

void ChessboardWizard::refreshPhotos() {
    const int current = photoTable_->currentRow();
    photoTable_->setRowCount(int(photos_.size()));
    int found = 0;
    for (int i = 0; i < int(photos_.size()); ++i) {
        const Photo& p = photos_[std::size_t(i)];
        const auto set = [&](int col, const QString& text, const QString& tip = {}) {
            auto* item = new QTableWidgetItem(text);
            if (!tip.isEmpty()) item->setToolTip(tip);
            photoTable_->setItem(i, col, item);
        };
        set(0, QFileInfo(p.path).fileName(), QDir::toNativeSeparators(p.path));
        if (!p.detection) {
            set(1, tr("detecting..."));
            set(2, QString());
            continue;
        }
        found += p.detection->found;
        set(1, p.detection->found ? tr("found") : tr("not found"), p.detection->reason);
        photoTable_->item(i, 1)->setForeground(p.detection->found ? QColor(0, 140, 0)
                                                                  : QColor(200, 0, 0));
        set(2, p.detection->found ? QString::number(p.detection->corners_px.size())
                                  : QStringLiteral("-"));
    }
    if (status_)
        status_->setText(running_ > 0 ? tr("Looking for the board in %1 photos...").arg(running_)
                         : found >= calibration::kChessboardMinViews
                             ? tr("Board found in %1 of %2 photos: press Next to calibrate.")
                                   .arg(found)
                                   .arg(photos_.size())
                             : tr("Board found in %1 of %2 photos; at least %3 are needed "
                                  "(10-15 advised).")
                                   .arg(found)
                                   .arg(photos_.size())
                                   .arg(calibration::kChessboardMinViews));
    const int sel =
        current >= 0 && current < int(photos_.size()) ? current : int(photos_.size()) - 1;
    if (sel >= 0) selectPhoto(sel);
    refreshPages();
}

void ChessboardWizard::refreshResults() {
    const int current = resultsTable_->currentRow();
    resultsTable_->setRowCount(int(photos_.size()));
    const double threshold = threshold_->value();
    for (int i = 0; i < int(photos_.size()); ++i) {
        const Photo& p = photos_[std::size_t(i)];
        const double e = viewError(i);
        const auto set = [&](int col, const QString& text) {
            auto* item = new QTableWidgetItem(text);
            if (p.detection && !p.detection->reason.isEmpty())
                item->setToolTip(p.detection->reason);
            resultsTable_->setItem(i, col, item);
        };
        set(0, QFileInfo(p.path).fileName());
        set(1, e >= 0 ? QStringLiteral("%1 px").arg(e, 0, 'f', 3) : QStringLiteral("-"));
        const QString result = !p.detection          ? tr("detecting...")
                               : !p.detection->found ? tr("not used: board not found")
                               : e < 0               ? (isBusy() ? tr("calibrating...") : QString())
                               : e <= threshold      ? tr("ok")
                                                     : tr("above the threshold: drop or retry");
        set(2, result);
        resultsTable_->item(i, 2)->setForeground(e >= 0 && e <= threshold ? QColor(0, 140, 0)
                                                                          : QColor(200, 0, 0));
    }
    if (current >= 0 && current < resultsTable_->rowCount())
        resultsTable_->setCurrentCell(current, 0);
    if (isBusy())
        verdict_->setText(tr("Calibrating..."));
    else if (!calibration_)
        verdict_->setText(calibrationError_.isEmpty()
                              ? QString()
                              : tr("Not calibrated: %1").arg(calibrationError_));
    else {
        const auto& in = calibration_->intrinsics;
        const QString model = tr("fx %1 px, fy %2 px, centre (%3, %4) px, k1 %5, k2 %6")
                                  .arg(in.fx, 0, 'f', 1)
                                  .arg(in.fy, 0, 'f', 1)
                                  .arg(in.cx, 0, 'f', 1)
                                  .arg(in.cy, 0, 'f', 1)
                                  .arg(in.k1, 0, 'f', 4)
                                  .arg(in.k2, 0, 'f', 4);
        verdict_->setText(
            passes()
                ? tr("RMS %1 px from %2 photos: pass (threshold %3 px). %4. Press Finish to save.")
                      .arg(calibration_->rms_px, 0, 'f', 3)
                      .arg(calibration_->images.size())
                      .arg(threshold)
                      .arg(model)
                : tr("RMS %1 px from %2 photos: above the threshold %3 px. Drop or retry the "
                     "photos with the largest errors.")
                      .arg(calibration_->rms_px, 0, 'f', 3)
                      .arg(calibration_->images.size())
                      .arg(threshold));
        verdict_->setStyleSheet(passes() ? "color: #008c00" : "color: #c80000");
    }
    refreshPages();
}

void ChessboardWizard::refreshPages() {
    for (int id : {PhotosPage, ResultsPage})
        if (auto* p = static_cast<PredicatePage*>(page(id))) p->refresh();
}

void ChessboardWizard::done(int result) {
    if (camera_ && cameraStarted_) {
        camera_->stop();
        cameraStarted_ = false;
    }
    QWizard::done(result);
}

void ChessboardWizard::accept() {
    if (!passes()) return;
    const QString path = output_->text();
    if (QFileInfo::exists(path)) {
        const bool replace =
            overwrite_ ? overwrite_(path)
                       : QMessageBox::question(this, windowTitle(),
                                               tr("%1 already exists. Replace this camera file?")
                                                   .arg(QDir::toNativeSeparators(path)),
                                               QMessageBox::Yes | QMessageBox::Cancel,
                                               QMessageBox::Cancel) == QMessageBox::Yes;
        if (!replace) {
            verdict_->setText(tr("Not saved: %1 is kept. Choose another file name.")
                                  .arg(QDir::toNativeSeparators(path)));
            return;
        }
    }
    wound::CameraCalibration c = *calibration_;
    c.calibratedUtc = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
    c.source = captureFolder_;
    if (camera_ && !camera_->cameras().isEmpty() && !camera_->cameras().first().name.isEmpty())
        c.camera = camera_->cameras().first().name;
    try {
        const QString dir = QFileInfo(path).absolutePath();
        if (!QDir().mkpath(dir))
            throw Error(tr("cannot create %1; choose a folder you may write to").arg(dir));
        wound::writeCameraFile(c, path);
    } catch (const Error& e) {
        QMessageBox::warning(this, windowTitle(), e.message());
        return;
    }
    savedFile_ = QFileInfo(path).absoluteFilePath();
    emit saved(savedFile_);
    QWizard::accept();
}

}  // namespace pedis::widgets
