#pragma once
// VtkViewContext: the OpenGL context a VtkView renders in, on an off-screen surface (a GLX
// pbuffer under xcb). VTK draws into its own framebuffer objects and VtkView reads the frame
// back; nothing of it is in the widget tree, so Qt keeps composing the window by raster.
// Not EGL surfaceless: Debian's GLEW is built for GLX, and its glewInit() (hence VTK's
// initialisation) fails without a current GLX display.
//
// Threads: the surface is created and destroyed on the GUI thread (Qt requires it), the
// context on the scene thread that renders with it.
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

    /// GUI thread: the off-screen surface in the default QSurfaceFormat
    /// (VtkView::setDefaultSurfaceFormat). Empty on success, else why there is none.
    QString createSurface();
    /// Rendering thread, after createSurface(): creates the context there and makes it
    /// current. Empty on success, else why there is no usable context.
    QString createContext();
    bool makeCurrent();
    bool isCurrent() const;
    /// Rendering thread: releases and destroys the context (before the surface goes).
    void destroyContext();

  private:
    struct Impl;
    std::unique_ptr<Impl> d_;
};

}  // namespace pedis::widgets
