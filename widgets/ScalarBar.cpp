#include "ScalarBar.h"

#include <vtkLookupTable.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextProperty.h>
#include <QPointer>
#include <string>

#include "VtkView.h"
#include "render/ColourMap.h"

namespace pedis::widgets {

// The VTK objects are built here and then changed only on the view's scene thread (its jobs
// hold them by smart pointer); low(), high() and isVisible() answer from this side.
struct ScalarBar::Impl {
    QPointer<VtkView> view;  // the bar may outlive the view (sibling children of a window)
    vtkSmartPointer<vtkLookupTable> lut = vtkSmartPointer<vtkLookupTable>::New();
    vtkSmartPointer<vtkScalarBarActor> bar = vtkSmartPointer<vtkScalarBarActor>::New();
    double lo = 0, hi = 1;
    bool visible = false;
};

ScalarBar::ScalarBar(VtkView* view) : d_(std::make_unique<Impl>()) {
    d_->view = view;
    // The pipeline's colour map (render::ColourMap, which also colours the meshes on workers):
    // blue (shallow) to red (deep), loaded as the table (no hue range built).
    d_->lut->SetNumberOfTableValues(render::ColourMap::kSteps);
    d_->lut->SetRange(0, 1);
    for (int i = 0; i < render::ColourMap::kSteps; ++i) {
        const geometry::Rgb8& c = render::ColourMap::table()[std::size_t(i)];
        d_->lut->SetTableValue(i, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0, 1.0);
    }
    d_->bar->SetLookupTable(d_->lut);
    d_->bar->SetNumberOfLabels(5);
    d_->bar->SetWidth(0.08);
    d_->bar->SetHeight(0.5);
    d_->bar->SetPosition(0.9, 0.25);
    d_->bar->GetTitleTextProperty()->SetFontSize(12);
    d_->bar->SetVisibility(false);
    view->postToScene([bar = d_->bar](vtkRenderer* r) { r->AddViewProp(bar); });
}

ScalarBar::~ScalarBar() {
    if (d_->view)
        d_->view->postToScene([bar = d_->bar](vtkRenderer* r) { r->RemoveViewProp(bar); });
}

void ScalarBar::setRange(double lo, double hi, const QString& title) {
    if (!(hi > lo)) hi = lo + 1;
    d_->lo = lo;
    d_->hi = hi;
    if (!d_->view) return;
    d_->view->postToScene(
        [lut = d_->lut, bar = d_->bar, lo, hi, title = title.toStdString()](vtkRenderer*) {
            lut->SetRange(lo, hi);  // the table stays render::ColourMap's
            bar->SetTitle(title.c_str());
        });
}

void ScalarBar::setVisible(bool visible) {
    d_->visible = visible;
    if (d_->view)
        d_->view->postToScene(
            [bar = d_->bar, visible](vtkRenderer*) { bar->SetVisibility(visible); });
}

bool ScalarBar::isVisible() const {
    return d_->visible;
}
double ScalarBar::low() const {
    return d_->lo;
}
double ScalarBar::high() const {
    return d_->hi;
}

}  // namespace pedis::widgets
