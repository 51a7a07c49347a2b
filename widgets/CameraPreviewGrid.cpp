#include "CameraPreviewGrid.h"

#include <QGridLayout>
#include <QPainter>
#include <algorithm>
#include <cmath>

#include "ImageConvert.h"

namespace pedis::widgets {

namespace {
constexpr int kLegendWidthPx = 54;  ///< the depth legend beside the images
}  // namespace

namespace {
constexpr int kDisplayRateHz = 10;
constexpr qint64 kSilentMs = 2000;  // a streaming camera silent this long is shown as such

QString stateName(acquisition::CameraState s) {
    switch (s) {
        case acquisition::CameraState::Connecting: return CameraPreviewGrid::tr("connecting");
        case acquisition::CameraState::Streaming: return CameraPreviewGrid::tr("streaming");
        case acquisition::CameraState::Stopped: return CameraPreviewGrid::tr("stopped");
        case acquisition::CameraState::Disconnected: return CameraPreviewGrid::tr("disconnected");
        case acquisition::CameraState::Failed: return CameraPreviewGrid::tr("failed");
    }
    return {};
}
}  // namespace

QColor depthColour(double z, double lo, double hi) {
    // Hue from red (near) to blue (far), full saturation.
    const double t = std::clamp((z - lo) / std::max(1e-9, hi - lo), 0.0, 1.0);
    return QColor::fromHsvF(float(t * 240.0 / 360.0), 1.0f, 1.0f);
}

QImage depthToImage(const io::DepthImage& d, double lo, double hi) {
    if (d.empty()) return {};
    QRgb lut[256];
    for (int i = 0; i < 256; ++i) lut[i] = depthColour(lo + (hi - lo) * i / 255.0, lo, hi).rgb();
    QImage img(d.width, d.height, QImage::Format_RGB32);
    const double scale = 255.0 / std::max(1e-9, hi - lo);
    for (int v = 0; v < d.height; ++v) {
        auto* line = reinterpret_cast<QRgb*>(img.scanLine(v));
        const std::uint16_t* z = d.pixels.data() + std::size_t(v) * d.width;
        for (int u = 0; u < d.width; ++u) {
            if (z[u] == 0) {
                line[u] = qRgb(0, 0, 0);
                continue;
            }
            line[u] = lut[int(std::clamp((z[u] - lo) * scale, 0.0, 255.0))];
        }
    }
    return img;
}

CameraPreviewGrid::CameraPreviewGrid(QWidget* parent) : QWidget(parent) {
    setObjectName("cameraPreviewGrid");
    layout_ = new QGridLayout(this);
    layout_->setContentsMargins(4, 4, 4, 4);
    layout_->setSpacing(4);
    clock_.start();
    refreshTimer_.setInterval(1000 / kDisplayRateHz);
    connect(&refreshTimer_, &QTimer::timeout, this, &CameraPreviewGrid::refresh);
    refreshTimer_.start();
}

CameraPreviewGrid::~CameraPreviewGrid() { setSource(nullptr); }

void CameraPreviewGrid::setSource(acquisition::FrameSource* source) {
    for (const auto& c : connections_) disconnect(c);
    connections_.clear();
    for (CameraPreviewTile* t : tiles_) delete t;
    tiles_.clear();
    cams_.clear();
    source_ = source;
    if (!source) return;
    const auto cameras = source->cameras();
    const int columns = std::max(1, int(std::ceil(std::sqrt(double(cameras.size())))));
    for (int i = 0; i < cameras.size(); ++i) {
        const QString name = cameras[i].name;
        auto* tile = new CameraPreviewTile(name, this);
        tile->setObjectName("preview_" + name);
        tile->setLegend(depthMin_, depthMax_);
        layout_->addWidget(tile, i / columns, i % columns);
        tiles_.insert(name, tile);
        cams_.insert(name, Camera{});
        if (source->isRunning()) cams_[name].state = acquisition::CameraState::Streaming;
    }
    // Queued: frames and states come from the source's thread.
    connections_ << connect(source, &acquisition::FrameSource::frameReady, this, &CameraPreviewGrid::onFrame,
                            Qt::QueuedConnection);
    connections_ << connect(source, &acquisition::FrameSource::cameraStateChanged, this,
                            &CameraPreviewGrid::onState, Qt::QueuedConnection);
    refresh();
}

void CameraPreviewGrid::setDepthRange(double min_mm, double max_mm) {
    if (!(max_mm > min_mm)) return;
    depthMin_ = min_mm;
    depthMax_ = max_mm;
    for (auto it = cams_.begin(); it != cams_.end(); ++it) it->fresh = it->latest != nullptr;
    for (CameraPreviewTile* t : tiles_) t->setLegend(min_mm, max_mm);
    refresh();
}

QStringList CameraPreviewGrid::cameras() const {
    QStringList names;
    if (source_)
        for (const auto& c : source_->cameras()) names << c.name;
    return names;
}

void CameraPreviewGrid::onFrame(const acquisition::FramePtr& frame) {
    auto it = cams_.find(frame->camera);
    if (it == cams_.end()) return;
    const qint64 now = clock_.elapsed();
    it->latest = frame;
    it->fresh = true;
    it->last_ms = now;
    it->arrivals_ms.push_back(now);
    while (!it->arrivals_ms.empty() && it->arrivals_ms.front() < now - 2000) it->arrivals_ms.pop_front();
    if (it->state == acquisition::CameraState::Connecting || it->state == acquisition::CameraState::Stopped)
        it->state = acquisition::CameraState::Streaming;
}

void CameraPreviewGrid::onState(const QString& camera, acquisition::CameraState state, const QString& message) {
    auto it = cams_.find(camera);
    if (it == cams_.end()) return;
    it->state = state;
    it->message = message;
    refresh();
}

double CameraPreviewGrid::frameRate(const QString& camera) const {
    const auto it = cams_.constFind(camera);
    if (it == cams_.constEnd() || it->arrivals_ms.size() < 2) return 0;
    const qint64 now = clock_.elapsed();
    if (now - it->arrivals_ms.back() > kSilentMs) return 0;
    const double span = double(it->arrivals_ms.back() - it->arrivals_ms.front()) / 1000.0;
    return span > 0 ? double(it->arrivals_ms.size() - 1) / span : 0;
}

acquisition::CameraState CameraPreviewGrid::state(const QString& camera) const {
    return cams_.value(camera).state;
}

QString CameraPreviewGrid::statusText(const QString& camera) const {
    const CameraPreviewTile* t = tiles_.value(camera);
    return t ? t->status() : QString();
}

QImage CameraPreviewGrid::image(const QString& camera, const QString& channel) const {
    const CameraPreviewTile* t = tiles_.value(camera);
    if (!t) return {};
    if (channel == QLatin1String("depth")) return t->depth();
    if (channel == QLatin1String("ir")) return t->ir();
    return t->colour();
}

QString CameraPreviewGrid::computeStatus(const QString& name) const {
    const Camera& c = cams_[name];
    using S = acquisition::CameraState;
    if (c.state == S::Disconnected || c.state == S::Failed)
        return c.message.isEmpty() ? stateName(c.state) : stateName(c.state) + ": " + c.message;
    if (c.state == S::Streaming && c.last_ms >= 0 && clock_.elapsed() - c.last_ms > kSilentMs)
        return tr("no frames for %1 s (disconnected?)").arg((clock_.elapsed() - c.last_ms) / 1000);
    if (c.state == S::Streaming)
        return tr("%1 fps, %2").arg(frameRate(name), 0, 'f', 1).arg(stateName(c.state));
    return stateName(c.state);
}

void CameraPreviewGrid::refresh() {
    using S = acquisition::CameraState;
    for (auto it = cams_.begin(); it != cams_.end(); ++it) {
        CameraPreviewTile* tile = tiles_.value(it.key());
        if (!tile) continue;
        if (it->fresh && it->latest) {
            const acquisition::Frame& f = *it->latest;
            tile->setImages(depthToImage(f.depth, depthMin_, depthMax_), toQImage(f.ir), toQImage(f.colour));
            it->fresh = false;
        }
        const QString text = computeStatus(it.key());
        const bool bad = it->state == S::Disconnected || it->state == S::Failed ||
                         (it->state == S::Streaming && it->last_ms >= 0 && clock_.elapsed() - it->last_ms > kSilentMs);
        if (text != tile->status()) {
            tile->setStatus(text, bad);
            emit statusChanged(it.key(), text);
        }
    }
}

CameraPreviewTile::CameraPreviewTile(const QString& camera, QWidget* parent) : QWidget(parent), camera_(camera) {
    setMinimumSize(200, 140);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void CameraPreviewTile::setImages(const QImage& depth, const QImage& ir, const QImage& colour) {
    depth_ = depth;
    ir_ = ir;
    colour_ = colour;
    update();
}

void CameraPreviewTile::setLegend(double min_mm, double max_mm) {
    min_ = min_mm;
    max_ = max_mm;
    update();
}

void CameraPreviewTile::setStatus(const QString& text, bool bad) {
    status_ = text;
    bad_ = bad;
    setToolTip(camera_ + ": " + text);
    update();
}

QRect CameraPreviewTile::legendBar() const {
    if (depth_.isNull()) return {};
    const int titleH = fontMetrics().height() + 6;
    return {width() - kLegendWidthPx + 2, titleH + 4, 12, height() - titleH - 4 - 8};
}

void CameraPreviewTile::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), QColor(30, 30, 34));
    const int titleH = fontMetrics().height() + 6;
    p.setPen(Qt::white);
    p.drawText(QRect(6, 0, width() - 12, titleH), Qt::AlignVCenter | Qt::AlignLeft, camera_);
    p.setPen(bad_ ? QColor(255, 90, 80) : QColor(160, 220, 160));
    p.drawText(QRect(6, 0, width() - 12, titleH), Qt::AlignVCenter | Qt::AlignRight,
               fontMetrics().elidedText(status_, Qt::ElideRight, width() * 2 / 3));

    QList<QImage> images;
    if (!depth_.isNull()) images << depth_;
    if (!ir_.isNull()) images << ir_;
    if (!colour_.isNull()) images << colour_;
    const bool legend = !depth_.isNull();
    const int legendW = legend ? kLegendWidthPx : 0;
    const QRect area(4, titleH, width() - 8 - legendW, height() - titleH - 4);
    if (images.isEmpty()) {
        p.setPen(Qt::gray);
        p.drawText(area, Qt::AlignCenter, bad_ ? status_ : tr("waiting for frames..."));
        return;
    }
    const int cellW = area.width() / int(images.size());
    for (int i = 0; i < images.size(); ++i) {
        const QRect cell(area.x() + i * cellW, area.y(), cellW - 2, area.height());
        const QSize s = images[i].size().scaled(cell.size(), Qt::KeepAspectRatio);
        const QRect target(cell.x() + (cell.width() - s.width()) / 2, cell.y() + (cell.height() - s.height()) / 2,
                           s.width(), s.height());
        p.drawImage(target, images[i]);
        if (bad_) p.fillRect(target, QColor(0, 0, 0, 140));
    }
    if (legend) {
        // Range legend of the depth colour map, near at the top.
        const QRect bar = legendBar();
        for (int y = 0; y < bar.height(); ++y)
            p.fillRect(bar.x(), bar.y() + y, bar.width(), 1,
                       depthColour(min_ + (max_ - min_) * y / std::max(1, bar.height() - 1), min_, max_));
        p.setPen(Qt::white);
        const QRect labels(bar.right() + 3, bar.y() - 6, legendW - 16, bar.height() + 12);
        p.drawText(labels, Qt::AlignTop | Qt::AlignLeft, QString::number(min_, 'f', 0));
        p.drawText(labels, Qt::AlignBottom | Qt::AlignLeft, QString::number(max_, 'f', 0));
        p.drawText(labels, Qt::AlignVCenter | Qt::AlignLeft, tr("mm"));
    }
    if (bad_) {
        p.setPen(QColor(255, 90, 80));
        QFont f = font();
        f.setBold(true);
        f.setPointSizeF(f.pointSizeF() * 1.4);
        p.setFont(f);
        p.drawText(area, Qt::AlignCenter, tr("disconnected"));
    }
}

}  // namespace pedis::widgets
