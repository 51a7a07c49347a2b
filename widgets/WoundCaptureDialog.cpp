#include "WoundCaptureDialog.h"

#include <QDialogButtonBox>
#include <QDir>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "CameraPreviewGrid.h"
#include "ImageConvert.h"
#include "core/Error.h"
#include "io/Images.h"
#include "calibration/chessboard/ChessboardCalibration.h"
#include "wound/TwoViewReconstruction.h"

namespace pedis::widgets {

FramingGuideView::FramingGuideView(QWidget* parent) : QWidget(parent) {
    setMinimumSize(400, 300);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void FramingGuideView::setFrame(const QImage& frame) {
    frame_ = frame;
    update();
}

void FramingGuideView::setSharpness(double sharpness, double threshold) {
    sharpness_ = sharpness;
    threshold_ = threshold;
    update();
}

QRectF FramingGuideView::woundBox() {
    return {0.30, 0.28, 0.36, 0.44};
}
QRectF FramingGuideView::markerBox() {
    return {0.70, 0.38, 0.17, 0.24};
}

void FramingGuideView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), QColor(30, 30, 34));
    if (frame_.isNull()) {
        p.setPen(Qt::gray);
        p.drawText(rect(), Qt::AlignCenter, tr("waiting for the camera..."));
        return;
    }
    const QSize s = frame_.size().scaled(size() - QSize(0, 28), Qt::KeepAspectRatio);
    const QRectF target((width() - s.width()) / 2.0, 0, s.width(), s.height());
    p.drawImage(target, frame_);
    p.setRenderHint(QPainter::Antialiasing);
    const auto box = [&](const QRectF& f) {
        return QRectF(target.x() + f.x() * target.width(), target.y() + f.y() * target.height(),
                      f.width() * target.width(), f.height() * target.height());
    };
    QFont font = p.font();
    font.setBold(true);
    p.setFont(font);
    p.setPen(QPen(QColor(255, 255, 255, 220), 2, Qt::DashLine));
    const QRectF wound = box(woundBox());
    p.drawRect(wound);
    p.drawText(wound.adjusted(4, 2, 0, 0), Qt::AlignTop | Qt::AlignLeft, tr("wound"));
    p.setPen(QPen(QColor(255, 220, 60, 220), 2, Qt::DashLine));
    const QRectF marker = box(markerBox());
    p.drawRect(marker);
    p.drawText(marker.adjusted(4, 2, 0, 0), Qt::AlignTop | Qt::AlignLeft, tr("marker"));
    // Sharpness bar: log scale from threshold / 10 to threshold x 100, the threshold marked.
    const QRectF bar(target.x(), height() - 22, target.width(), 16);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(70, 70, 74));
    p.drawRect(bar);
    if (threshold_ > 0) {
        const auto pos = [&](double v) {
            const double t = (std::log10(std::max(v, 1e-9)) - std::log10(threshold_ / 10)) / 3.0;
            return bar.x() + std::clamp(t, 0.0, 1.0) * bar.width();
        };
        const bool sharp = sharpness_ >= threshold_;
        p.setBrush(sharp ? QColor(40, 170, 60) : QColor(210, 50, 40));
        p.drawRect(QRectF(bar.x(), bar.y(), pos(sharpness_) - bar.x(), bar.height()));
        p.setPen(QPen(Qt::white, 2));
        p.drawLine(QPointF(pos(threshold_), bar.top() - 2),
                   QPointF(pos(threshold_), bar.bottom() + 2));
        p.drawText(bar.adjusted(6, 0, -6, 0), Qt::AlignVCenter | Qt::AlignLeft,
                   sharp ? tr("sharp (%1)").arg(sharpness_, 0, 'f', 1)
                         : tr("blurred (%1 < %2)").arg(sharpness_, 0, 'f', 1).arg(threshold_));
    }
}

WoundCaptureDialog::WoundCaptureDialog(acquisition::FrameSource* source,
                                       const QString& captureFolder, QWidget* parent)
    : QDialog(parent),
      source_(source),
      folder_(captureFolder),
      threshold_(wound::TwoViewOptions{}.minSharpness) {
    setObjectName("woundCaptureDialog");
    setWindowTitle(tr("Capture wound photos"));
    auto* layout = new QVBoxLayout(this);
    guide_ = new FramingGuideView(this);
    guide_->setObjectName("framingGuide");
    guide_->setToolTip(
        tr("Put the wound inside the white rectangle and the printed marker inside "
           "the yellow box, on the skin beside the wound, 15-30 cm from the lens."));
    layout->addWidget(guide_, 1);
    sharpnessLabel_ = new QLabel(this);
    sharpnessLabel_->setObjectName("sharpness");
    layout->addWidget(sharpnessLabel_);
    hint_ = new QLabel(this);
    hint_->setObjectName("captureHint");
    hint_->setWordWrap(true);
    layout->addWidget(hint_);
    auto* row = new QHBoxLayout;
    take_ = new QPushButton(this);
    take_->setObjectName("takePhoto");
    take_->setShortcut(Qt::Key_Space);
    row->addWidget(take_);
    retake_ = new QPushButton(tr("Start again"), this);
    retake_->setObjectName("retakePhotos");
    retake_->setToolTip(tr("Forget the photos taken and take photo 1 again"));
    row->addWidget(retake_);
    row->addStretch(1);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    ok_ = buttons->button(QDialogButtonBox::Ok);
    ok_->setText(tr("Use these photos"));
    row->addWidget(buttons);
    layout->addLayout(row);
    connect(take_, &QPushButton::clicked, this, [this] { takePhoto(); });
    connect(retake_, &QPushButton::clicked, this, [this] { retake(); });
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    if (source_)
        connect(source_, &acquisition::FrameSource::frameReady, this, &WoundCaptureDialog::onFrame);
    refresh();
}

WoundCaptureDialog::~WoundCaptureDialog() {
    if (source_ && started_) source_->stop();
}

void WoundCaptureDialog::showEvent(QShowEvent* e) {
    QDialog::showEvent(e);
    if (source_ && !source_->isRunning()) {
        source_->start();
        started_ = true;
    }
}

void WoundCaptureDialog::done(int r) {
    if (source_ && started_) {
        source_->stop();
        started_ = false;
    }
    QDialog::done(r);
}

void WoundCaptureDialog::onFrame(const acquisition::FramePtr& frame) {
    if (!frame || frame->colour.empty() || frame->cameraIndex != 0) return;
    last_ = frame;
    hasFrame_ = true;
    // The preview and the sharpness at most 15 times a second (a webcam's full frames would
    // otherwise take the GUI thread's time); a photo is checked on its own frame.
    if (shown_.isValid() && shown_.elapsed() < 66) return;
    shown_.start();
    sharpness_ = calibration::laplacianVariance(frame->colour);
    guide_->setFrame(toQImage(frame->colour));
    guide_->setSharpness(sharpness_, threshold_);
    refresh();
}

void WoundCaptureDialog::setThreshold(double minSharpness) {
    threshold_ = minSharpness;
    guide_->setSharpness(sharpness_, threshold_);
    refresh();
}

bool WoundCaptureDialog::takePhoto() {
    if (photos_.size() >= 2) return false;
    if (!hasFrame_) {
        hint_->setText(tr("No frame from the camera yet; check that it is connected."));
        return false;
    }
    sharpness_ = calibration::laplacianVariance(last_->colour);  // of the frame taken
    guide_->setFrame(toQImage(last_->colour));
    guide_->setSharpness(sharpness_, threshold_);
    if (isBlurred()) {
        refresh();
        hint_->setText(tr("The frame is blurred (sharpness %1 < %2): hold the camera still and let "
                          "it focus, then take the photo.")
                           .arg(sharpness_, 0, 'f', 1)
                           .arg(threshold_));
        return false;
    }
    if (!QDir().mkpath(folder_)) {
        hint_->setText(tr("Cannot create %1; choose a folder you may write to.")
                           .arg(QDir::toNativeSeparators(folder_)));
        return false;
    }
    const int number = int(photos_.size()) + 1;
    QString path = QDir(folder_).filePath(QStringLiteral("photo_%1.png").arg(number));
    for (int k = 2; QFileInfo::exists(path); ++k)  // never over an earlier photo
        path = QDir(folder_).filePath(QStringLiteral("photo_%1_%2.png").arg(number).arg(k));
    try {
        io::writePng(path, last_->colour);
    } catch (const Error& e) {
        hint_->setText(e.message());
        return false;
    }
    photos_ << QFileInfo(path).absoluteFilePath();
    emit photoTaken(number, photos_.last());
    refresh();
    return true;
}

void WoundCaptureDialog::retake() {
    photos_.clear();
    refresh();
}

void WoundCaptureDialog::refresh() {
    const int n = int(photos_.size());
    take_->setText(n == 0 ? tr("Take photo 1") : tr("Take photo 2"));
    take_->setEnabled(n < 2 && hasFrame_ && !isBlurred());
    retake_->setEnabled(n > 0);
    ok_->setEnabled(n == 2);
    sharpnessLabel_->setText(
        !hasFrame_ ? tr("Sharpness: no frame yet")
        : isBlurred()
            ? tr("Sharpness %1: blurred (below %2); hold still, let the camera focus")
                  .arg(sharpness_, 0, 'f', 1)
                  .arg(threshold_)
            : tr("Sharpness %1: sharp (threshold %2)").arg(sharpness_, 0, 'f', 1).arg(threshold_));
    sharpnessLabel_->setStyleSheet(hasFrame_ && !isBlurred() ? "color: #008c00" : "color: #c80000");
    if (n == 0)
        hint_->setText(
            tr("Frame the wound in the rectangle and the marker in the box, hold still, "
               "then take photo 1."));
    else if (n == 1)
        hint_->setText(
            tr("Photo 1 taken. Now move the camera 3-5 cm sideways (10-20 degrees around "
               "the wound), keep the wound in the rectangle, and take photo 2."));
    else
        hint_->setText(tr("Both photos taken: use them, or start again."));
}

}  // namespace pedis::widgets
