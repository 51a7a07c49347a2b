#pragma once
// The segmentation overlays of a capture (issue #6, foot workflow part 6): one tile per camera
// with the pipeline's overlay image (colour rig: the HSI silhouette, background darkened and
// outline drawn) and its caption. Display only: the overlays are computed in pipeline/.
#include <QImage>
#include <QList>
#include <QPair>
#include <QWidget>

class QGridLayout;
class QLabel;

namespace pedis::widgets {

class SegmentationView : public QWidget {
    Q_OBJECT
  public:
    explicit SegmentationView(QWidget* parent = nullptr);
    /// One (camera, overlay) per tile, in order; `legend` is shown under the tiles.
    void setViews(const QList<QPair<QString, QImage>>& views, const QString& legend);
    void clear();
    QStringList cameras() const;
    QImage image(const QString& camera) const;

  protected:
    void resizeEvent(QResizeEvent* event) override;

  private:
    void layoutTiles();
    void scaleTiles();

    QList<QPair<QString, QImage>> views_;
    QGridLayout* grid_;
    QLabel* legend_;
    QList<QLabel*> tiles_;
};

}  // namespace pedis::widgets
