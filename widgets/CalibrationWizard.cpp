#include "CalibrationWizard.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>
#include <functional>

#include "CameraPreviewGrid.h"
#include "ImageConvert.h"
#include "PredicatePage.h"

namespace pedis::widgets {

using calibration::RigCalibrationMethod;

namespace {

}  // namespace

DetectionOverlay::DetectionOverlay(QWidget* parent) : QWidget(parent) {
    setMinimumSize(320, 240);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void DetectionOverlay::setDetection(const QImage& image, const std::vector<Eigen::Vector2d>& points,
                                    const std::vector<int>& numbers,
                                    const std::vector<Eigen::Vector3d>& lines) {
    image_ = image;
    points_ = points;
    numbers_ = numbers;
    lines_ = lines;
    update();
}

void DetectionOverlay::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), QColor(30, 30, 34));
    if (image_.isNull()) {
        p.setPen(Qt::gray);
        p.drawText(rect(), Qt::AlignCenter, tr("no image"));
        return;
    }
    const QSize s = image_.size().scaled(size(), Qt::KeepAspectRatio);
    const QRectF target((width() - s.width()) / 2.0, (height() - s.height()) / 2.0, s.width(), s.height());
    p.drawImage(target, image_);
    const double k = target.width() / image_.width();
    // Pixel (u, v) has its centre at (u + 0.5, v + 0.5) of the image rectangle.
    const auto map = [&](double u, double v) { return QPointF(target.x() + (u + 0.5) * k, target.y() + (v + 0.5) * k); };
    p.setRenderHint(QPainter::Antialiasing);
    p.setClipRect(target);
    p.setPen(QPen(QColor(0, 200, 255, 150), 1));
    for (const Eigen::Vector3d& l : lines_) {
        // a u + b v + c = 0 across the image.
        const double W = image_.width(), H = image_.height();
        QPointF a, b;
        if (std::abs(l.y()) > std::abs(l.x())) {
            a = map(0, -(l.z()) / l.y());
            b = map(W, -(l.z() + l.x() * W) / l.y());
        } else {
            a = map(-(l.z()) / l.x(), 0);
            b = map(-(l.z() + l.y() * H) / l.x(), H);
        }
        p.drawLine(a, b);
    }
    QFont f = font();
    f.setBold(true);
    p.setFont(f);
    for (std::size_t i = 0; i < points_.size(); ++i) {
        const QPointF c = map(points_[i].x(), points_[i].y());
        p.setPen(QPen(QColor(255, 60, 60), 2));
        p.drawEllipse(c, 5, 5);
        p.setPen(QColor(255, 230, 60));
        p.drawText(c + QPointF(6, -6), QString::number(i < numbers_.size() ? numbers_[i] : int(i) + 1));
    }
}

PlacementPicture::PlacementPicture(RigCalibrationMethod method, int cameras, QWidget* parent)
    : QWidget(parent), method_(method), cameras_(cameras) {
    setMinimumSize(300, 220);
}

void PlacementPicture::paintEvent(QPaintEvent*) {
    // Top view: the platform, the object in its middle, the cameras around it looking at it.
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), QColor(245, 245, 240));
    const QPointF c(width() / 2.0, height() / 2.0);
    const double r = std::min(width(), height()) * 0.38;
    p.setPen(QPen(QColor(120, 120, 120), 1, Qt::DashLine));
    p.drawEllipse(c, r * 0.75, r * 0.75);  // the platform
    if (method_ == RigCalibrationMethod::Tower) {
        // The tower block: a square turned 45 degrees, one side with five marks per camera.
        const double s = r * 0.35;
        QPolygonF block;
        for (int k = 0; k < 4; ++k)
            block << c + QPointF(s * std::cos(M_PI / 4 + k * M_PI / 2), s * std::sin(M_PI / 4 + k * M_PI / 2));
        p.setPen(QPen(Qt::black, 2));
        p.setBrush(Qt::white);
        p.drawPolygon(block);
        p.setBrush(Qt::black);
        for (int k = 0; k < 4; ++k) {
            const QPointF mid = (block[k] + block[(k + 1) % 4]) / 2;
            p.drawEllipse(mid + (mid - c) * 0.12, 3, 3);
        }
    } else {
        // The line-grid pattern: a box with a grid of dark lines on its faces.
        const QRectF box(c.x() - r * 0.4, c.y() - r * 0.3, r * 0.8, r * 0.6);
        p.setPen(QPen(Qt::black, 2));
        p.setBrush(Qt::white);
        p.drawRect(box);
        p.setPen(QPen(Qt::black, 1));
        for (int i = 1; i < 6; ++i) {
            p.drawLine(QPointF(box.left() + box.width() * i / 6, box.top()), QPointF(box.left() + box.width() * i / 6, box.bottom()));
            if (i < 4) p.drawLine(QPointF(box.left(), box.top() + box.height() * i / 4), QPointF(box.right(), box.top() + box.height() * i / 4));
        }
    }
    p.setBrush(QColor(60, 120, 200));
    for (int i = 0; i < cameras_; ++i) {
        const double a = -M_PI / 2 + (2 * M_PI * (i + 0.5)) / cameras_;
        const QPointF cam = c + QPointF(r * std::cos(a), r * std::sin(a));
        p.setPen(QPen(QColor(60, 120, 200), 1, Qt::DotLine));
        p.drawLine(cam, c);
        p.setPen(Qt::NoPen);
        p.drawRect(QRectF(cam.x() - 8, cam.y() - 6, 16, 12));
        p.setPen(Qt::black);
        p.drawText(QRectF(cam.x() - 30, cam.y() + 7, 60, 16), Qt::AlignCenter, QString::number(i + 1));
    }
    p.setPen(Qt::darkGray);
    p.drawText(rect().adjusted(6, 4, -6, -4), Qt::AlignBottom | Qt::AlignLeft, tr("Top view"));
}

CalibrationWizard::CalibrationWizard(RigCalibrationMethod method, acquisition::FrameSource* source,
                                     const QString& sessionDir, int framesPerCamera, QWidget* parent)
    : QWizard(parent), run_(new calibration::CalibrationRun(method, source, framesPerCamera, this)), sessionDir_(sessionDir) {
    setObjectName(method == RigCalibrationMethod::Tower ? "towerWizard" : "lineGridWizard");
    setWindowTitle(method == RigCalibrationMethod::Tower ? tr("Calibrate the RGB-D rig (tower block)")
                                                         : tr("Calibrate the colour rig (line-grid pattern)"));
    setWizardStyle(QWizard::ClassicStyle);
    setOption(QWizard::NoBackButtonOnLastPage, true);
    buildPlacementPage();
    buildCapturePage();
    buildResultsPage();
    // A new threshold (Back to the placement page) judges the cameras again at once.
    connect(threshold_, &QDoubleSpinBox::valueChanged, this, [this](double value) {
        if (run_->isBusy()) return;  // the capture takes the threshold when it ends
        run_->setThreshold(value);
        refreshResults();
        static_cast<PredicatePage*>(page(ResultsPage))->refresh();
    });
    connect(this, &QWizard::currentIdChanged, this, [this](int id) {
        if (id == CapturePage && !run_->isBusy()) {
            run_->setThreshold(threshold_->value());
            for (QProgressBar* b : bars_) b->setValue(0);
            captureStatus_->setText(tr("Capturing, one camera after another..."));
            run_->captureAll();
        }
        if (id == ResultsPage) {
            refreshResults();
            selectCamera(0);
        }
    });
    connect(run_, &calibration::CalibrationRun::progress, this, [this](int i, const QString& cam, int done, int total) {
        if (QProgressBar* b = bars_.value(i)) {
            b->setMaximum(total);
            b->setValue(done);
        }
        captureStatus_->setText(tr("%1: frame %2 of %3").arg(cam).arg(done).arg(total));
    });
    connect(run_, &calibration::CalibrationRun::cameraChecked, this, [this](int) {
        refreshResults();
        static_cast<PredicatePage*>(page(CapturePage))->refresh();
        static_cast<PredicatePage*>(page(ResultsPage))->refresh();
    });
    connect(run_, &calibration::CalibrationRun::finished, this, [this] {
        captureStatus_->setText(tr("Every camera is captured and checked: press Next for the results."));
        refreshResults();
        static_cast<PredicatePage*>(page(CapturePage))->refresh();
        static_cast<PredicatePage*>(page(ResultsPage))->refresh();
    });
    connect(run_, &calibration::CalibrationRun::failed, this, [this](const QString& m) {
        captureStatus_->setText(tr("Capture stopped: %1").arg(m));
        if (verdict_) verdict_->setText(tr("Capture stopped: %1").arg(m));
        static_cast<PredicatePage*>(page(CapturePage))->refresh();
        static_cast<PredicatePage*>(page(ResultsPage))->refresh();
    });
}

CalibrationWizard::~CalibrationWizard() = default;

void CalibrationWizard::buildPlacementPage() {
    auto* pg = new PredicatePage;
    const bool tower = run_->method() == RigCalibrationMethod::Tower;
    pg->setTitle(tower ? tr("Place the tower block") : tr("Place the line-grid pattern"));
    auto* layout = new QVBoxLayout(pg);
    auto* text = new QLabel(tower ? tr("Stand the tower block in the middle of the platform, one side turned "
                                       "towards each camera, so that every camera sees the five marks of its "
                                       "side. Nobody on the platform; keep the block still during the capture.")
                                  : tr("Put the line-grid pattern in the middle of the booth floor, its faces "
                                       "turned towards the cameras as on the picture. Keep the booth lit as for "
                                       "a scan and the pattern still during the capture."));
    text->setWordWrap(true);
    layout->addWidget(text);
    layout->addWidget(new PlacementPicture(run_->method(), int(run_->cameras().size()), pg), 1);
    auto* form = new QFormLayout;
    threshold_ = new QDoubleSpinBox(pg);
    threshold_->setObjectName("threshold");
    threshold_->setRange(0.01, 100);
    threshold_->setDecimals(2);
    threshold_->setValue(run_->threshold());
    threshold_->setSuffix(" " + run_->unit());
    threshold_->setToolTip(tower ? tr("A camera passes when the mean distance of its five marks from the block "
                                      "drawing is at most this (RGB-D document §5.1 reports 0.95 mm)")
                                 : tr("A camera passes when its reprojection RMS over the matched intersections "
                                      "is at most this"));
    form->addRow(tr("Pass threshold"), threshold_);
    layout->addLayout(form);
    setPage(PlacementPage, pg);
}

void CalibrationWizard::buildCapturePage() {
    auto* pg = new PredicatePage;
    pg->setTitle(tr("Capture"));
    pg->complete = [this] {
        if (run_->isBusy()) return false;
        for (const auto& c : run_->checks())
            if (!c) return false;
        return true;
    };
    auto* layout = new QFormLayout(pg);
    const auto cams = run_->cameras();
    for (int i = 0; i < cams.size(); ++i) {
        auto* bar = new QProgressBar(pg);
        bar->setObjectName("progress_" + cams[i].name);
        bar->setRange(0, run_->capture().framesPerCamera());
        bar->setFormat(tr("%v of %m frames"));
        layout->addRow(cams[i].name, bar);
        bars_ << bar;
    }
    captureStatus_ = new QLabel(pg);
    captureStatus_->setWordWrap(true);
    layout->addRow(captureStatus_);
    setPage(CapturePage, pg);
}

void CalibrationWizard::buildResultsPage() {
    auto* pg = new PredicatePage;
    pg->setTitle(tr("Results per camera"));
    pg->setFinalPage(true);
    pg->complete = [this] { return !run_->isBusy() && run_->allPass(); };
    auto* layout = new QVBoxLayout(pg);
    auto* row = new QHBoxLayout;
    table_ = new QTableWidget(0, 5, pg);
    table_->setObjectName("calibrationResults");
    table_->setHorizontalHeaderLabels({tr("Camera"), tr("Found"), tr("Residual"), tr("Max"), tr("Result")});
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    row->addWidget(table_, 2);
    overlay_ = new DetectionOverlay(pg);
    overlay_->setObjectName("detectionOverlay");
    row->addWidget(overlay_, 3);
    layout->addLayout(row, 1);
    auto* buttons = new QHBoxLayout;
    retry_ = new QPushButton(tr("Retry this camera"), pg);
    retry_->setObjectName("retryCamera");
    retry_->setToolTip(tr("Capture and check the selected camera again; the others are kept"));
    buttons->addWidget(retry_);
    verdict_ = new QLabel(pg);
    verdict_->setWordWrap(true);
    buttons->addWidget(verdict_, 1);
    layout->addLayout(buttons);
    connect(table_, &QTableWidget::currentCellChanged, this, [this](int r, int, int, int) { selectCamera(r); });
    connect(retry_, &QPushButton::clicked, this, [this] {
        const int r = table_->currentRow();
        if (r < 0 || run_->isBusy()) return;
        run_->setThreshold(threshold_->value());
        run_->retry(r);
        refreshResults();
        static_cast<PredicatePage*>(page(ResultsPage))->refresh();
    });
    setPage(ResultsPage, pg);
}

void CalibrationWizard::selectCamera(int index) {
    const auto& checks = run_->checks();
    if (index < 0 || index >= int(checks.size())) return;
    if (table_->currentRow() != index) table_->setCurrentCell(index, 0);
    if (!checks[std::size_t(index)]) {
        overlay_->setDetection({}, {}, {}, {});
        return;
    }
    const calibration::CameraCheck& c = *checks[std::size_t(index)];
    overlay_->setDetection(toQImage(c.image), c.points_px, c.pointIds, c.lines);
}

void CalibrationWizard::refreshResults() {
    const auto cams = run_->cameras();
    const auto& checks = run_->checks();
    table_->setRowCount(int(cams.size()));
    const double threshold = run_->threshold();
    int passed = 0;
    for (int i = 0; i < cams.size(); ++i) {
        const auto& c = checks[std::size_t(i)];
        const auto set = [&](int col, const QString& text) {
            auto* item = new QTableWidgetItem(text);
            if (c && !c->error.isEmpty()) item->setToolTip(c->error);
            table_->setItem(i, col, item);
        };
        set(0, cams[i].name);
        if (!c) {
            set(1, "");
            set(2, "");
            set(3, "");
            set(4, run_->isBusy() ? tr("capturing...") : tr("not captured"));
            continue;
        }
        const int decimals = c->unit == "px" ? 3 : 2;
        set(1, c->solved ? QString::number(c->points_px.size()) : "-");
        set(2, c->solved ? QStringLiteral("%1 %2").arg(c->residual, 0, 'f', decimals).arg(c->unit) : "-");
        set(3, c->solved ? QStringLiteral("%1 %2").arg(c->maxResidual, 0, 'f', decimals).arg(c->unit) : "-");
        const bool ok = c->passes(threshold);
        passed += ok;
        set(4, !c->solved ? tr("failed: %1").arg(c->error) : ok ? tr("pass") : tr("above the threshold"));
        table_->item(i, 4)->setForeground(ok ? QColor(0, 140, 0) : QColor(200, 0, 0));
    }
    if (verdict_)
        verdict_->setText(run_->isBusy() ? tr("Capturing...")
                          : passed == cams.size()
                              ? tr("All %1 cameras pass (threshold %2 %3): press Finish to save.")
                                    .arg(cams.size()).arg(threshold).arg(run_->unit())
                              : tr("%1 of %2 cameras pass; retry the others (select one, Retry).")
                                    .arg(passed).arg(cams.size()));
    const int r = table_->currentRow();
    if (r >= 0) selectCamera(r);
}

void CalibrationWizard::accept() {
    run_->setThreshold(threshold_->value());
    const QString error = run_->save(sessionDir_);
    if (!error.isEmpty()) {
        QMessageBox::warning(this, windowTitle(), error);
        return;
    }
    const auto last = calibration::lastCalibration(sessionDir_);
    savedSummary_ = last ? last->summary() : QString();
    emit saved(savedSummary_);
    QWizard::accept();
}

}  // namespace pedis::widgets
