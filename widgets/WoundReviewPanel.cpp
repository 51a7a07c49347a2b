#include "WoundReviewPanel.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>

namespace pedis::widgets {

WoundReviewPanel::WoundReviewPanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    auto* tools = new QHBoxLayout;
    auto* group = new QButtonGroup(this);
    using T = WoundImageView::Tool;
    const struct {
        T tool;
        QString text, tip, name;
        QKeySequence key;
    } defs[] = {
        {T::None, tr("View"), tr("No editing (V)"), "toolNone", QKeySequence(Qt::Key_V)},
        {T::BrushAdd, tr("Brush +"), tr("Brush: paint to add to the wound (B)"), "toolBrushAdd",
         QKeySequence(Qt::Key_B)},
        {T::BrushErase, tr("Brush -"), tr("Brush: paint to erase from the wound (E)"),
         "toolBrushErase", QKeySequence(Qt::Key_E)},
        {T::PolygonAdd, tr("Polygon +"),
         tr("Polygon: click the vertices, click the first one again (or double-click, Enter) to "
            "add it (P)"),
         "toolPolygonAdd", QKeySequence(Qt::Key_P)},
        {T::PolygonSubtract, tr("Polygon -"),
         tr("Polygon: click the vertices, click the first one again (or double-click, Enter) to "
            "subtract it "
            "(Shift+P)"),
         "toolPolygonSubtract", QKeySequence(Qt::SHIFT | Qt::Key_P)},
    };
    image_ = new WoundImageView(this);
    image_->setObjectName("woundImage");
    for (const auto& d : defs) {
        auto* b = new QToolButton(this);
        b->setText(d.text);
        b->setToolTip(d.tip);
        b->setObjectName(d.name);
        b->setCheckable(true);
        b->setShortcut(d.key);
        b->setChecked(d.tool == T::None);
        group->addButton(b);
        tools->addWidget(b);
        tools_ << b;
        connect(b, &QToolButton::toggled, this, [this, t = d.tool](bool on) {
            if (on) image_->setTool(t);
        });
    }
    tools->addWidget(new QLabel(tr("Radius"), this));
    radius_ = new QSpinBox(this);
    radius_->setObjectName("brushRadius");
    radius_->setRange(1, 200);
    radius_->setSuffix(tr(" px"));
    radius_->setValue(image_->brushRadius());
    radius_->setToolTip(tr("Brush radius in photo pixels"));
    tools->addWidget(radius_);
    tools->addStretch(1);
    connect(radius_, &QSpinBox::valueChanged, image_, &WoundImageView::setBrushRadius);
    layout->addLayout(tools);

    auto* toggles = new QHBoxLayout;
    const auto box = [&](const QString& text, const QString& name, bool on) {
        auto* c = new QCheckBox(text, this);
        c->setObjectName(name);
        c->setChecked(on);
        toggles->addWidget(c);
        return c;
    };
    outline_ = box(tr("Outline"), "showOutline", true);
    tissue_ = box(tr("Tissue map"), "showTissue", false);
    texture_ = box(tr("3D: texture"), "showTexture", true);
    depth_ = box(tr("3D: depth map"), "showDepth", false);
    boundary_ = box(tr("3D: boundary"), "showBoundary", true);
    toggles->addStretch(1);
    layout->addLayout(toggles);
    layout->addWidget(image_, 1);
    connect(outline_, &QCheckBox::toggled, image_, &WoundImageView::setOutlineVisible);
    connect(tissue_, &QCheckBox::toggled, image_, &WoundImageView::setTissueVisible);
    connect(texture_, &QCheckBox::toggled, this,
            [this](bool on) { emit toggled3d("texture", on); });
    connect(depth_, &QCheckBox::toggled, this, [this](bool on) { emit toggled3d("depth", on); });
    connect(boundary_, &QCheckBox::toggled, this,
            [this](bool on) { emit toggled3d("boundary", on); });
}

void WoundReviewPanel::setTool(WoundImageView::Tool tool) {
    tools_[int(tool)]->setChecked(true);
}

bool WoundReviewPanel::isShown3d(const QString& what) const {
    if (what == "texture") return texture_->isChecked();
    if (what == "depth") return depth_->isChecked();
    return boundary_->isChecked();
}

void WoundReviewPanel::setShown3d(const QString& what, bool shown) {
    (what == "texture" ? texture_ : what == "depth" ? depth_ : boundary_)->setChecked(shown);
}

}  // namespace pedis::widgets
