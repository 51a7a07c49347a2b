#pragma once
// VtkViewContext: the OpenGL context VtkView renders in, on an off-screen surface (a GLX
// pbuffer under xcb). VTK draws into its own framebuffer objects and VtkView reads the frame
// back; nothing of it is in the widget tree, so Qt keeps composing the window by raster.
// Not EGL surfaceless: Debian's GLEW is built for GLX, and its glewInit() (hence VTK's
// initialisation) fails without a current GLX display.
//
// Its own file: Qt's OpenGL headers cannot be included after GLEW's (VtkView.cpp uses VTK's).
#include <QString>
#include <memory>

namespace pedis::widgets {

class VtkViewContext {
  public:
    VtkViewContext();
    ~VtkViewContext();
    VtkViewContext(const VtkViewContext&) = delete;
    VtkViewContext& operator=(const VtkViewContext&) = delete;

    /// Creates the context in the default QSurfaceFormat (VtkView::setDefaultSurfaceFormat) and
    /// makes it current. Empty on success, else why there is no usable context.
    QString create();
    bool makeCurrent();
    bool isCurrent() const;
    /// Releases the context if it is current (before it is destroyed).
    void doneCurrent();

  private:
    struct Impl;
    std::unique_ptr<Impl> d_;
};

}  // namespace pedis::widgets
