#pragma once
// Renders a VTK scene to an image with no display at all (no X server), through OSMesa
// (Mesa llvmpipe). Used by the render tests and by `pedis-cli snapshot`.
//
//   OffscreenRenderer r(800, 600);
//   r.renderer()->AddActor(makeMeshActor(mesh));
//   r.renderer()->ResetCamera();
//   io::writePng("snapshot.png", r.render());
//
// Link it only into executables that do not open a GLX window (the library overrides
// glXGetProcAddress for GLEW while an OSMesa context is current; see platform-notes.md).
// Executables that use it need ENABLE_EXPORTS (CMake) so that the override is visible.
#include <memory>

#include "io/Images.h"

class vtkRenderer;
class vtkRenderWindow;

namespace pedis::render {

class OffscreenRenderer {
public:
    /// Creates an OSMesa context of `widthPx` x `heightPx`. Throws pedis::Error when OSMesa
    /// cannot give an OpenGL 3.2 core context.
    OffscreenRenderer(int widthPx, int heightPx);
    ~OffscreenRenderer();
    OffscreenRenderer(const OffscreenRenderer&) = delete;
    OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

    vtkRenderer* renderer() const;
    vtkRenderWindow* renderWindow() const;
    /// Renders the scene and returns the frame (RGBA, channels = 4, top row first, alpha 255).
    io::RgbaImage render();

private:
    struct Impl;
    std::unique_ptr<Impl> d;
};

}  // namespace pedis::render
