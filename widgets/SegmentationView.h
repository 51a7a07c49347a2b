#pragma once
// The segmentation overlays of a capture (issue #6, foot workflow part 6): one tile per camera
// with the pipeline's overlay image (colour rig: the HSI silhouette, background darkened and
// outline drawn; RGB-D rig: the IR mask, removed and band-pass-rejected pixels coloured) and
// its caption. Display only: the overlays are computed in pipeline/.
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
    /// One (camera, overlay) per tile, in order; `legend` (rich text) is shown under the tiles;
    /// `notes[i]`, when given, is written under tile i's camera name.
    void setViews(const QList<QPair<QString, QImage>>& views, const QString& legend,
                  const QStringList& notes = {});
    void clear();
    QStringList cameras() const;
    QImage image(const QString& camera) const;
    /// The note shown on `camera`'s tile ("" when none).
    QString note(const QString& camera) const;
    QString legend() const;

  protected:
    void resizeEvent(QResizeEvent* event) override;

  private:
    void layoutTiles();
    void scaleTiles();

    QList<QPair<QString, QImage>> views_;
    QStringList notes_;
    QGridLayout* grid_;
    QLabel* legend_;
    QList<QLabel*> tiles_;
};

}  // namespace pedis::widgets
