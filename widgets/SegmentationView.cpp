#include "SegmentationView.h"

#include <QGridLayout>
#include <QLabel>
#include <QVBoxLayout>
#include <cmath>

namespace pedis::widgets {

SegmentationView::SegmentationView(QWidget* parent) : QWidget(parent) {
    setObjectName("segmentationView");
    auto* layout = new QVBoxLayout(this);
    grid_ = new QGridLayout;
    layout->addLayout(grid_, 1);
    legend_ = new QLabel(
        tr("No segmentation yet: the overlays appear when the segmentation stage has run."), this);
    legend_->setWordWrap(true);
    layout->addWidget(legend_);
}

void SegmentationView::setViews(const QList<QPair<QString, QImage>>& views, const QString& legend,
                                const QStringList& notes) {
    views_ = views;
    notes_ = notes;
    legend_->setText(legend);
    layoutTiles();
}

void SegmentationView::clear() {
    views_.clear();
    notes_.clear();
    legend_->setText(
        tr("No segmentation yet: the overlays appear when the segmentation stage has run."));
    layoutTiles();
}

QStringList SegmentationView::cameras() const {
    QStringList out;
    for (const auto& [camera, image] : views_) out << camera;
    return out;
}

QImage SegmentationView::image(const QString& camera) const {
    for (const auto& [name, image] : views_)
        if (name == camera) return image;
    return {};
}

QString SegmentationView::note(const QString& camera) const {
    for (int i = 0; i < views_.size() && i < notes_.size(); ++i)
        if (views_[i].first == camera) return notes_[i];
    return {};
}

QString SegmentationView::legend() const {
    return legend_->text();
}

void SegmentationView::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    scaleTiles();
}

void SegmentationView::layoutTiles() {
    for (QLabel* t : tiles_) {
        grid_->removeWidget(t);
        t->hide();
        t->deleteLater();
    }
    tiles_.clear();
    if (views_.isEmpty()) return;
    const int columns = int(std::ceil(std::sqrt(double(views_.size()))));
    for (int i = 0; i < views_.size(); ++i) {
        auto* tile = new QLabel(this);
        tile->setAlignment(Qt::AlignCenter);
        tile->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Ignored);  // no resize feedback
        const QString note = i < notes_.size() ? notes_[i] : QString();
        const QString text = note.isEmpty() ? views_[i].first : views_[i].first + '\n' + note;
        tile->setToolTip(text);
        auto* caption = new QLabel(text, tile);
        caption->setObjectName(QStringLiteral("caption"));
        caption->setStyleSheet(
            QStringLiteral("background: rgba(0,0,0,140); color: white; padding: 1px 4px;"));
        caption->move(4, 4);
        grid_->addWidget(tile, i / columns, i % columns);
        tiles_ << tile;
    }
    scaleTiles();
}

void SegmentationView::scaleTiles() {
    if (tiles_.isEmpty()) return;
    const int columns = int(std::ceil(std::sqrt(double(views_.size()))));
    const int rows = int((views_.size() + columns - 1) / columns);
    const int w = std::max(60, width() / columns - 12),
              h = std::max(45, (height() - 60) / rows - 12);
    for (int i = 0; i < tiles_.size() && i < views_.size(); ++i)
        tiles_[i]->setPixmap(QPixmap::fromImage(
            views_[i].second.scaled(w, h, Qt::KeepAspectRatio, Qt::SmoothTransformation)));
}

}  // namespace pedis::widgets
