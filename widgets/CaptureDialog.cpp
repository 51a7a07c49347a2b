#include "CaptureDialog.h"

#include <QFormLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

#include "core/Error.h"

namespace pedis::widgets {

CaptureDialog::CaptureDialog(acquisition::FrameSource* source, const QString& sessionDir, int framesPerCamera,
                             QWidget* parent)
    : QDialog(parent), capture_(source, framesPerCamera), sessionDir_(sessionDir), rigDescription_(source->description()) {
    setObjectName("captureDialog");
    setWindowTitle(tr("Capture"));
    pool_.setMaxThreadCount(1);
    auto* layout = new QVBoxLayout(this);
    instruction_ = new QLabel(tr("Please stand still on the platform: the cameras capture one after another."), this);
    instruction_->setObjectName("instruction");
    instruction_->setWordWrap(true);
    QFont f = instruction_->font();
    f.setPointSizeF(f.pointSizeF() * 1.6);
    f.setBold(true);
    instruction_->setFont(f);
    layout->addWidget(instruction_);
    auto* form = new QFormLayout;
    const auto cams = capture_.cameras();
    for (int i = 0; i < cams.size(); ++i) {
        auto* bar = new QProgressBar(this);
        bar->setObjectName("progress_" + cams[i].name);
        bar->setRange(0, framesPerCamera);
        bar->setValue(0);
        bar->setFormat(tr("%v of %m frames"));
        form->addRow(cams[i].name, bar);
        bars_ << bar;
    }
    layout->addLayout(form);
    status_ = new QLabel(this);
    status_->setWordWrap(true);
    layout->addWidget(status_);
    cancel_ = new QPushButton(tr("Cancel"), this);
    layout->addWidget(cancel_, 0, Qt::AlignRight);
    connect(cancel_, &QPushButton::clicked, this, [this] {
        capture_.cancel();
        if (!writing_) reject();
    });

    connect(&capture_, &acquisition::SequentialCapture::progress, this,
            [this](int i, const QString& cam, int done, int total) {
                if (QProgressBar* b = bars_.value(i)) b->setValue(done);
                status_->setText(tr("%1: frame %2 of %3").arg(cam).arg(done).arg(total));
            });
    connect(&capture_, &acquisition::SequentialCapture::failed, this, [this](const QString& m) {
        instruction_->setText(tr("The capture stopped."));
        status_->setText(m);
        emit failed(m);
    });
    connect(&capture_, &acquisition::SequentialCapture::captured, this, [this] {
        taken_ = true;
        instruction_->setText(tr("You may step off the platform."));
        status_->setText(tr("All frames are taken; saving them and processing continue in the background."));
        emit stepOff();
        // The frames (shared, immutable) are written on a worker; the GUI stays responsive.
        writing_ = true;
        cancel_->setEnabled(false);
        std::vector<std::vector<acquisition::FramePtr>> frames;
        for (int i = 0; i < capture_.cameras().size(); ++i) frames.push_back(capture_.frames(i));
        pool_.start([this, frames = std::move(frames), cams = capture_.cameras(), dir = sessionDir_,
                     rig = rigDescription_] {
            QString error;
            try {
                // Colour cameras (the five-camera rig) have no depth: a colour session.
                const bool colour = !frames.empty() && !frames.front().empty() &&
                                    frames.front().front()->depth.empty();
                if (colour)
                    acquisition::writeColourCaptureSession(dir, rig, cams, frames);
                else
                    acquisition::writeRgbdCaptureSession(dir, rig, cams, frames);
            } catch (const Error& e) {
                error = e.message();
            }
            QMetaObject::invokeMethod(
                this,
                [this, error] {
                    writing_ = false;
                    cancel_->setEnabled(true);
                    cancel_->setText(tr("Close"));
                    if (!error.isEmpty()) {
                        status_->setText(tr("The frames could not be saved: %1").arg(error));
                        emit failed(error);
                        return;
                    }
                    status_->setText(tr("Saved in %1; processing runs on the workers.").arg(sessionDir_));
                    emit sessionWritten(sessionDir_);
                },
                Qt::QueuedConnection);
        });
    });
}

CaptureDialog::~CaptureDialog() { pool_.waitForDone(); }

void CaptureDialog::start() {
    taken_ = false;
    for (QProgressBar* b : bars_) b->setValue(0);
    capture_.start();
}

QString CaptureDialog::instruction() const { return instruction_->text(); }
QString CaptureDialog::statusText() const { return status_->text(); }

}  // namespace pedis::widgets
