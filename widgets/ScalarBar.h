#pragma once
// The scalar bar of per-vertex values (e.g. wound depth in mm) in a VtkView, drawn with the
// pipeline's colour map (render::ColourMap): meshes coloured with that map on a worker, or with
// colours() here, agree with the bar.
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
    /// Colours of `values` on the map (blue low, red high): render::ColourMap{low(), high()}.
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
