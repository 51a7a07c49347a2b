#include "ScalarBar.h"

#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextProperty.h>
#include <QPointer>

#include "VtkView.h"

namespace pedis::widgets {

struct ScalarBar::Impl {
    QPointer<VtkView> view;  // the bar may outlive the view (sibling children of a window)
    vtkNew<vtkLookupTable> lut;
    vtkNew<vtkScalarBarActor> bar;
    std::string title;
    double lo = 0, hi = 1;
};

ScalarBar::ScalarBar(VtkView* view) : d_(std::make_unique<Impl>()) {
    d_->view = view;
    d_->lut->SetHueRange(0.667, 0.0);  // blue (shallow) to red (deep)
    d_->lut->SetNumberOfTableValues(256);
    d_->lut->SetRange(0, 1);
    d_->lut->Build();
    d_->bar->SetLookupTable(d_->lut);
    d_->bar->SetNumberOfLabels(5);
    d_->bar->SetWidth(0.08);
    d_->bar->SetHeight(0.5);
    d_->bar->SetPosition(0.9, 0.25);
    d_->bar->GetTitleTextProperty()->SetFontSize(12);
    d_->bar->SetVisibility(false);
    view->renderer()->AddViewProp(d_->bar);
}

ScalarBar::~ScalarBar() {
    if (d_->view && d_->view->renderer()) d_->view->renderer()->RemoveViewProp(d_->bar);
}

void ScalarBar::setRange(double lo, double hi, const QString& title) {
    if (!(hi > lo)) hi = lo + 1;
    d_->lo = lo;
    d_->hi = hi;
    d_->lut->SetRange(lo, hi);
    d_->lut->Build();
    d_->title = title.toStdString();
    d_->bar->SetTitle(d_->title.c_str());
    if (d_->view) d_->view->update();
}

std::vector<geometry::Rgb8> ScalarBar::colours(const std::vector<float>& values) const {
    std::vector<geometry::Rgb8> out(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) {
        double rgb[3];
        d_->lut->GetColor(values[i], rgb);
        for (int c = 0; c < 3; ++c) out[i][c] = std::uint8_t(std::lround(255 * rgb[c]));
    }
    return out;
}

void ScalarBar::setVisible(bool visible) {
    d_->bar->SetVisibility(visible);
    if (d_->view) d_->view->update();
}

bool ScalarBar::isVisible() const {
    return d_->bar->GetVisibility();
}
double ScalarBar::low() const {
    return d_->lo;
}
double ScalarBar::high() const {
    return d_->hi;
}

}  // namespace pedis::widgets
