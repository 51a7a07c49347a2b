#pragma once
// The scalar bar of per-vertex values (e.g. wound depth in mm) in a VtkView, drawn with the
// pipeline's colour map (render::ColourMap): meshes coloured with render::ColourMap{low(),
// high()} (on a worker: wound::woundDepthMap) agree with the bar.
#include <QString>
#include <memory>

namespace pedis::widgets {

class VtkView;

class ScalarBar {
  public:
    explicit ScalarBar(VtkView* view);
    ~ScalarBar();
    /// Range of the map (values below lo get lo's colour, above hi hi's) and the bar's title.
    void setRange(double lo, double hi, const QString& title);
    void setVisible(bool visible);
    bool isVisible() const;
    double low() const;
    double high() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> d_;
};

}  // namespace pedis::widgets
