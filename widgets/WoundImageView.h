#pragma once
// WoundImageView: photo 1 of a wound with its outline mask and tissue map as overlays, and the
// outline editing tools: a round brush that adds or erases (radius in photo pixels) and a
// polygon (click the vertices; a click on the first vertex, a double click or Enter closes it
// and adds or subtracts it; Escape drops it). Each finished stroke or polygon emits maskEdited
// with the mask before and after, so that the caller can push it on an undo stack.
// Coordinates: photo pixels, (0, 0) the top-left pixel's corner in Qt's convention; the photo
// is fitted into the widget keeping its aspect ratio.
#include <QImage>
#include <QList>
#include <QPolygonF>
#include <QWidget>

namespace pedis::widgets {

struct LegendEntry {
    QColor color;
    QString text;  ///< e.g. "Granulation 59 %"
};

class WoundImageView : public QWidget {
    Q_OBJECT
  public:
    enum class Tool { None, BrushAdd, BrushErase, PolygonAdd, PolygonSubtract };
    explicit WoundImageView(QWidget* parent = nullptr);

    void setPhoto(const QImage& photo);
    /// 8-bit mask of the photo's size, non-zero inside the wound (stored as 0 / 255).
    void setMask(const QImage& mask);
    QImage mask() const { return mask_; }
    /// RGBA tissue map of the photo's size (transparent outside the wound); null hides it.
    void setTissueMap(const QImage& rgba);
    void setLegend(const QList<LegendEntry>& entries);
    void setOutlineVisible(bool visible);
    void setTissueVisible(bool visible);
    bool isTissueVisible() const { return showTissue_; }

    void setTool(Tool tool);
    Tool tool() const { return tool_; }
    void setBrushRadius(int radiusPx);  ///< photo pixels, 1-200
    int brushRadius() const { return brushRadius_; }

    /// Photo pixel under a widget position (logical px), and back.
    QPointF toImage(QPointF widgetPos) const;
    QPointF toWidget(QPointF imagePos) const;
    QSize sizeHint() const override { return {640, 480}; }

  signals:
    /// A stroke or polygon changed the mask (`what`: "brush add", "polygon subtract", ...).
    void maskEdited(const QImage& before, const QImage& after, const QString& what);

  protected:
    void paintEvent(QPaintEvent*) override;
    void resizeEvent(QResizeEvent*) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void mouseDoubleClickEvent(QMouseEvent* e) override;
    void keyPressEvent(QKeyEvent* e) override;

  private:
    QRectF imageRect() const;
    void paintBrush(QPointF from, QPointF to);
    void closePolygon();
    void rebuildOverlay();

    QImage photo_, mask_, tissue_, overlay_;
    QList<LegendEntry> legend_;
    bool showOutline_ = true, showTissue_ = false;
    Tool tool_ = Tool::None;
    int brushRadius_ = 10;
    bool stroking_ = false;
    QImage strokeBefore_;
    QPointF lastPoint_;
    QPolygonF polygon_;  // photo px
    QPointF hover_;
};

}  // namespace pedis::widgets
