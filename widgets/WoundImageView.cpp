#include "WoundImageView.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>

namespace pedis::widgets {

WoundImageView::WoundImageView(QWidget* parent) : QWidget(parent) {
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(200, 150);
}

void WoundImageView::setPhoto(const QImage& photo) {
    photo_ = photo.convertToFormat(QImage::Format_RGB32);
    polygon_.clear();
    update();
}

void WoundImageView::setMask(const QImage& mask) {
    mask_ = mask.convertToFormat(QImage::Format_Grayscale8);
    for (int y = 0; y < mask_.height(); ++y) {
        uchar* row = mask_.scanLine(y);
        for (int x = 0; x < mask_.width(); ++x) row[x] = row[x] ? 255 : 0;
    }
    rebuildOverlay();
    update();
}

void WoundImageView::setTissueMap(const QImage& rgba) {
    tissue_ = rgba.isNull() ? QImage() : rgba.convertToFormat(QImage::Format_ARGB32);
    update();
}

void WoundImageView::setLegend(const QList<LegendEntry>& entries) {
    legend_ = entries;
    update();
}

void WoundImageView::setOutlineVisible(bool visible) {
    showOutline_ = visible;
    update();
}

void WoundImageView::setTissueVisible(bool visible) {
    showTissue_ = visible;
    update();
}

void WoundImageView::setTool(Tool tool) {
    tool_ = tool;
    polygon_.clear();
    setCursor(tool == Tool::None ? Qt::ArrowCursor : Qt::CrossCursor);
    update();
}

void WoundImageView::setBrushRadius(int radiusPx) {
    brushRadius_ = std::clamp(radiusPx, 1, 200);
    update();
}

QRectF WoundImageView::imageRect() const {
    if (photo_.isNull()) return {};
    const QSizeF s = QSizeF(photo_.size()).scaled(QSizeF(size()), Qt::KeepAspectRatio);
    return {QPointF((width() - s.width()) / 2, (height() - s.height()) / 2), s};
}

QPointF WoundImageView::toImage(QPointF p) const {
    const QRectF r = imageRect();
    if (r.isEmpty()) return {};
    return {(p.x() - r.x()) * photo_.width() / r.width(),
            (p.y() - r.y()) * photo_.height() / r.height()};
}

QPointF WoundImageView::toWidget(QPointF p) const {
    const QRectF r = imageRect();
    if (r.isEmpty()) return {};
    return {r.x() + p.x() * r.width() / photo_.width(),
            r.y() + p.y() * r.height() / photo_.height()};
}

void WoundImageView::rebuildOverlay() {
    // Translucent inside, opaque edge pixels (a wound pixel with a 4-neighbour outside).
    overlay_ = QImage(mask_.size(), QImage::Format_ARGB32);
    overlay_.fill(Qt::transparent);
    const int w = mask_.width(), h = mask_.height();
    for (int y = 0; y < h; ++y) {
        const uchar* row = mask_.constScanLine(y);
        const uchar* up = y > 0 ? mask_.constScanLine(y - 1) : nullptr;
        const uchar* down = y + 1 < h ? mask_.constScanLine(y + 1) : nullptr;
        QRgb* out = reinterpret_cast<QRgb*>(overlay_.scanLine(y));
        for (int x = 0; x < w; ++x) {
            if (!row[x]) continue;
            const bool edge = !up || !down || x == 0 || x + 1 == w || !up[x] || !down[x] ||
                              !row[x - 1] || !row[x + 1];
            out[x] = edge ? qRgba(255, 230, 0, 255) : qRgba(0, 200, 255, 60);
        }
    }
}

void WoundImageView::resizeEvent(QResizeEvent*) {
    update();
}

void WoundImageView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), QColor(40, 40, 40));
    const QRectF r = imageRect();
    if (r.isEmpty()) return;
    p.setRenderHint(QPainter::SmoothPixmapTransform, true);
    p.drawImage(r, photo_);
    if (showTissue_ && !tissue_.isNull()) {
        p.setOpacity(0.75);
        p.drawImage(r, tissue_);
        p.setOpacity(1);
    }
    if (showOutline_ && !overlay_.isNull()) {
        p.setRenderHint(QPainter::SmoothPixmapTransform, false);
        p.drawImage(r, overlay_);
    }
    const double s = r.width() / photo_.width();
    if (!polygon_.isEmpty()) {
        p.setPen(QPen(tool_ == Tool::PolygonSubtract ? Qt::red : Qt::green, 2));
        QPolygonF w;
        for (const QPointF& q : polygon_) w << toWidget(q);
        p.drawPolyline(w);
        p.setPen(QPen(Qt::white, 1, Qt::DashLine));
        p.drawLine(w.last(), hover_);
        p.setBrush(Qt::white);
        for (const QPointF& q : w) p.drawEllipse(q, 3, 3);
        p.setBrush(Qt::NoBrush);
    }
    if ((tool_ == Tool::BrushAdd || tool_ == Tool::BrushErase) &&
        rect().contains(hover_.toPoint())) {
        p.setPen(QPen(tool_ == Tool::BrushAdd ? Qt::green : Qt::red, 1.5));
        p.drawEllipse(hover_, brushRadius_ * s, brushRadius_ * s);
    }
    if (showTissue_ && !legend_.isEmpty()) {
        const QFontMetrics fm = p.fontMetrics();
        int wmax = 0;
        for (const auto& e : legend_) wmax = std::max(wmax, fm.horizontalAdvance(e.text));
        const int line = fm.height() + 4;
        const QRect box(width() - wmax - 40, 8, wmax + 32, line * int(legend_.size()) + 8);
        p.fillRect(box, QColor(0, 0, 0, 170));
        for (int i = 0; i < legend_.size(); ++i) {
            const QRect sw(box.x() + 6, box.y() + 6 + i * line, fm.height(), fm.height());
            p.fillRect(sw, legend_[i].color);
            p.setPen(Qt::white);
            p.drawRect(sw);
            p.drawText(QPoint(sw.right() + 8, sw.y() + fm.ascent()), legend_[i].text);
        }
    }
}

void WoundImageView::paintBrush(QPointF from, QPointF to) {
    QPainter p(&mask_);
    p.setRenderHint(QPainter::Antialiasing, false);
    const QColor c = tool_ == Tool::BrushAdd ? QColor(255, 255, 255) : QColor(0, 0, 0);
    p.setPen(QPen(c, 2.0 * brushRadius_, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    if (from == to) {
        p.setPen(Qt::NoPen);
        p.setBrush(c);
        p.drawEllipse(to, brushRadius_, brushRadius_);
    } else {
        p.drawLine(from, to);
    }
}

void WoundImageView::closePolygon() {
    if (polygon_.size() >= 3 && !mask_.isNull()) {
        const QImage before = mask_;
        {
            QPainter p(&mask_);
            p.setRenderHint(QPainter::Antialiasing, false);
            p.setPen(Qt::NoPen);
            p.setBrush(tool_ == Tool::PolygonAdd ? QColor(255, 255, 255) : QColor(0, 0, 0));
            p.drawPolygon(polygon_);
        }
        setMask(mask_);
        emit maskEdited(before, mask_,
                        tool_ == Tool::PolygonAdd ? tr("polygon add") : tr("polygon subtract"));
    }
    polygon_.clear();
    update();
}

void WoundImageView::mousePressEvent(QMouseEvent* e) {
    if (e->button() != Qt::LeftButton || mask_.isNull()) return;
    const QPointF ip = toImage(e->position());
    if (tool_ == Tool::BrushAdd || tool_ == Tool::BrushErase) {
        stroking_ = true;
        strokeBefore_ = mask_;
        lastPoint_ = ip;
        paintBrush(ip, ip);
        rebuildOverlay();
        update();
    } else if (tool_ == Tool::PolygonAdd || tool_ == Tool::PolygonSubtract) {
        // A click within 8 px (on screen) of the first vertex closes the polygon.
        if (polygon_.size() >= 3 &&
            QLineF(toWidget(polygon_.first()), e->position()).length() < 8) {
            closePolygon();
            return;
        }
        polygon_ << ip;
        update();
    }
}

void WoundImageView::mouseMoveEvent(QMouseEvent* e) {
    hover_ = e->position();
    if (stroking_) {
        const QPointF ip = toImage(e->position());
        paintBrush(lastPoint_, ip);
        lastPoint_ = ip;
        rebuildOverlay();
    }
    update();
}

void WoundImageView::mouseReleaseEvent(QMouseEvent* e) {
    if (e->button() != Qt::LeftButton || !stroking_) return;
    stroking_ = false;
    const QPointF ip = toImage(e->position());
    paintBrush(lastPoint_, ip);
    setMask(mask_);
    if (mask_ != strokeBefore_)
        emit maskEdited(strokeBefore_, mask_,
                        tool_ == Tool::BrushAdd ? tr("brush add") : tr("brush erase"));
    strokeBefore_ = {};
}

void WoundImageView::mouseDoubleClickEvent(QMouseEvent* e) {
    if (tool_ == Tool::PolygonAdd || tool_ == Tool::PolygonSubtract) {
        // The press of the double click added a vertex there already.
        closePolygon();
        return;
    }
    QWidget::mouseDoubleClickEvent(e);
}

void WoundImageView::keyPressEvent(QKeyEvent* e) {
    if (!polygon_.isEmpty() && (e->key() == Qt::Key_Return || e->key() == Qt::Key_Enter)) {
        closePolygon();
        return;
    }
    if (!polygon_.isEmpty() && e->key() == Qt::Key_Escape) {
        polygon_.clear();
        update();
        return;
    }
    QWidget::keyPressEvent(e);
}

}  // namespace pedis::widgets
