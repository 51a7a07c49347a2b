#pragma once
// A colour map for per-vertex values (e.g. wound depth in mm) and its scalar bar in a VtkView:
// the same lookup table colours the mesh and draws the bar, so they always agree.
#include <QString>
#include <memory>
#include <vector>

#include "geometry/Mesh.h"

namespace pedis::widgets {

class VtkView;

class ScalarBar {
  public:
    explicit ScalarBar(VtkView* view);
    ~ScalarBar();
    /// Range of the map (values below lo get lo's colour, above hi hi's) and the bar's title.
    void setRange(double lo, double hi, const QString& title);
    /// Colours of `values` on the map (blue low, red high).
    std::vector<geometry::Rgb8> colours(const std::vector<float>& values) const;
    void setVisible(bool visible);
    bool isVisible() const;
    double low() const;
    double high() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> d_;
};

}  // namespace pedis::widgets
