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

// The VTK objects are built, changed and dropped on the view's scene thread (the scalar bar's
// text actors reach VTK's text renderer, a process-wide singleton the scene thread uses);
// low(), high() and isVisible() answer from this side.
struct ScalarBar::Impl {
    /// Touched only by the view's scene jobs.
    struct Vtk {
        vtkSmartPointer<vtkLookupTable> lut;
        vtkSmartPointer<vtkScalarBarActor> bar;
    };
    QPointer<VtkView> view;  // the bar may outlive the view (sibling children of a window)
    std::shared_ptr<Vtk> vtk = std::make_shared<Vtk>();
    double lo = 0, hi = 1;
    bool visible = false;
};

ScalarBar::ScalarBar(VtkView* view) : d_(std::make_unique<Impl>()) {
    d_->view = view;
    view->postToScene([vtk = d_->vtk](vtkRenderer* r) {
        // The pipeline's colour map (render::ColourMap, which also colours the meshes on
        // workers): blue (shallow) to red (deep), loaded as the table (no hue range built).
        vtk->lut = vtkSmartPointer<vtkLookupTable>::New();
        vtk->lut->SetNumberOfTableValues(render::ColourMap::kSteps);
        vtk->lut->SetRange(0, 1);
        for (int i = 0; i < render::ColourMap::kSteps; ++i) {
            const geometry::Rgb8& c = render::ColourMap::table()[std::size_t(i)];
            vtk->lut->SetTableValue(i, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0, 1.0);
        }
        vtk->bar = vtkSmartPointer<vtkScalarBarActor>::New();
        vtk->bar->SetLookupTable(vtk->lut);
        vtk->bar->SetNumberOfLabels(5);
        vtk->bar->SetWidth(0.08);
        vtk->bar->SetHeight(0.5);
        vtk->bar->SetPosition(0.9, 0.25);
        vtk->bar->GetTitleTextProperty()->SetFontSize(12);
        vtk->bar->SetVisibility(false);
        r->AddViewProp(vtk->bar);
    });
}

ScalarBar::~ScalarBar() {
    if (d_->view)
        d_->view->postToScene([vtk = d_->vtk](vtkRenderer* r) { r->RemoveViewProp(vtk->bar); });
}

void ScalarBar::setRange(double lo, double hi, const QString& title) {
    if (!(hi > lo)) hi = lo + 1;
    d_->lo = lo;
    d_->hi = hi;
    if (!d_->view) return;
    d_->view->postToScene([vtk = d_->vtk, lo, hi, title = title.toStdString()](vtkRenderer*) {
        vtk->lut->SetRange(lo, hi);  // the table stays render::ColourMap's
        vtk->bar->SetTitle(title.c_str());
    });
}

void ScalarBar::setVisible(bool visible) {
    d_->visible = visible;
    if (d_->view)
        d_->view->postToScene(
            [vtk = d_->vtk, visible](vtkRenderer*) { vtk->bar->SetVisibility(visible); });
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
