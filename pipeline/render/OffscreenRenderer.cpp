#include "render/OffscreenRenderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <cstdlib>
#include <cstring>

#include "core/Error.h"

// Debian's VTK uses a GLEW built for GLX: glewInit() asks glXGetProcAddressARB for every entry
// point. While an OSMesa context is current those must come from OSMesa; otherwise (a GLX window
// in the same process) they are forwarded to the real GLX. The executable exports these.
extern "C" {
using GlxProc = void (*)();
using GlxGetProc = GlxProc (*)(const unsigned char*);

static GlxProc forwardToGlx(const char* symbol, const unsigned char* name) {
    auto real = reinterpret_cast<GlxGetProc>(dlsym(RTLD_NEXT, symbol));
    return real ? real(name) : nullptr;
}
__attribute__((visibility("default"))) GlxProc glXGetProcAddressARB(const unsigned char* name) {
    if (OSMesaGetCurrentContext())
        return reinterpret_cast<GlxProc>(OSMesaGetProcAddress(reinterpret_cast<const char*>(name)));
    return forwardToGlx("glXGetProcAddressARB", name);
}
__attribute__((visibility("default"))) GlxProc glXGetProcAddress(const unsigned char* name) {
    if (OSMesaGetCurrentContext())
        return reinterpret_cast<GlxProc>(OSMesaGetProcAddress(reinterpret_cast<const char*>(name)));
    return forwardToGlx("glXGetProcAddress", name);
}
}

namespace pedis::render {

struct OffscreenRenderer::Impl {
    int width = 0, height = 0;
    OSMesaContext context = nullptr;
    std::vector<unsigned char> buffer;  // OSMesa's colour buffer (RGBA, bottom row first)
    vtkNew<vtkGenericOpenGLRenderWindow> window;
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkCallbackCommand> onCurrentQuery, onMakeCurrent;

    void makeCurrent() {
        if (!OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, width, height))
            throw Error(QStringLiteral("headless rendering: OSMesaMakeCurrent failed"));
    }
};

OffscreenRenderer::OffscreenRenderer(int widthPx, int heightPx) : d(std::make_unique<Impl>()) {
    if (widthPx <= 0 || heightPx <= 0 || widthPx > 8192 || heightPx > 8192)
        throw Error(QStringLiteral("headless rendering: image size %1 x %2 px is outside 1-8192")
                        .arg(widthPx)
                        .arg(heightPx));
    d->width = widthPx;
    d->height = heightPx;
    d->buffer.assign(std::size_t(widthPx) * heightPx * 4, 0);
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                           OSMESA_STENCIL_BITS, 8, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 2, 0};
    d->context = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!d->context)
        throw Error(QStringLiteral("headless rendering: OSMesa could not create an OpenGL 3.2 "
                                   "core context; install libosmesa6 (Mesa) and retry"));
    d->makeCurrent();

    // The generic window asks whether its context is current / usable: it always is.
    d->onCurrentQuery->SetCallback([](vtkObject*, unsigned long, void*, void* callData) {
        *static_cast<bool*>(callData) = true;
    });
    d->onMakeCurrent->SetClientData(d.get());
    d->onMakeCurrent->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
        static_cast<Impl*>(client)->makeCurrent();
    });
    auto& w = d->window;
    w->AddObserver(vtkCommand::WindowIsCurrentEvent, d->onCurrentQuery);
    w->AddObserver(vtkCommand::WindowSupportsOpenGLEvent, d->onCurrentQuery);
    w->AddObserver(vtkCommand::WindowMakeCurrentEvent, d->onMakeCurrent);
    w->SetOwnContext(false);
    w->SetIsCurrent(true);
    w->SetReadyForRendering(true);
    w->SetSize(widthPx, heightPx);
    w->SetMultiSamples(0);
    w->SetOffScreenRendering(false);
    w->AddRenderer(d->renderer);
    using GetString = const unsigned char* (*)(unsigned int);
    auto getString = reinterpret_cast<GetString>(OSMesaGetProcAddress("glGetString"));
    const char* version = getString ? reinterpret_cast<const char*>(getString(0x1F02)) : nullptr;
    if (!version || std::atoi(version) < 3)
        throw Error(QStringLiteral("headless rendering: OSMesa offers OpenGL '%1'; 3.2 is needed")
                        .arg(QString::fromLatin1(version ? version : "none")));
    w->OpenGLInitContext();
}

OffscreenRenderer::~OffscreenRenderer() {
    d->window->RemoveAllObservers();
    d->window->Finalize();
    if (d->context) OSMesaDestroyContext(d->context);
}

vtkRenderer* OffscreenRenderer::renderer() const { return d->renderer; }
vtkRenderWindow* OffscreenRenderer::renderWindow() const { return d->window; }

io::RgbaImage OffscreenRenderer::render() {
    d->makeCurrent();
    d->window->Render();
    vtkNew<vtkUnsignedCharArray> pixels;
    d->window->GetRGBACharPixelData(0, 0, d->width - 1, d->height - 1, /*front=*/0, pixels);
    io::RgbaImage img;
    img.width = d->width;
    img.height = d->height;
    img.channels = 4;
    img.pixels.resize(std::size_t(d->width) * d->height * 4);
    const std::size_t row = std::size_t(d->width) * 4;
    const auto* src = pixels->GetPointer(0);
    for (int y = 0; y < d->height; ++y)  // OpenGL rows start at the bottom
        std::memcpy(img.pixels.data() + std::size_t(y) * row,
                    src + std::size_t(d->height - 1 - y) * row, row);
    for (std::size_t i = 3; i < img.pixels.size(); i += 4) img.pixels[i] = 255;
    return img;
}

}  // namespace pedis::render
