#pragma once
// The wound review's 2D panel: the photo with the outline and tissue overlays (WoundImageView),
// the editing tools (brush add / erase with its radius, polygon add / subtract) and the toggles
// of the overlays and of the 3D view (texture, depth map, boundary).
#include <QWidget>

#include "WoundImageView.h"

class QCheckBox;
class QSpinBox;
class QToolButton;

namespace pedis::widgets {

class WoundReviewPanel : public QWidget {
    Q_OBJECT
  public:
    explicit WoundReviewPanel(QWidget* parent = nullptr);
    WoundImageView* imageView() const { return image_; }
    QSpinBox* radiusBox() const { return radius_; }
    /// Selects the tool (and its button).
    void setTool(WoundImageView::Tool tool);
    /// 3D toggles: "texture", "depth", "boundary".
    bool isShown3d(const QString& what) const;
    void setShown3d(const QString& what, bool shown);

  signals:
    void toggled3d(const QString& what, bool shown);

  private:
    WoundImageView* image_;
    QSpinBox* radius_;
    QList<QToolButton*> tools_;
    QCheckBox *outline_, *tissue_, *texture_, *depth_, *boundary_;
};

}  // namespace pedis::widgets
