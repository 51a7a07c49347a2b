#include "VtkViewContext.h"

#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QSurfaceFormat>

namespace pedis::widgets {

namespace {
// What to do is the same for each failure: the machine's OpenGL (Mesa or the graphics driver).
QString withFix(const QString& what) {
    return what + QStringLiteral(
                      "; install Mesa's OpenGL drivers (Debian libgl1-mesa-dri) or the graphics "
                      "card's driver, then restart Pedis");
}
}  // namespace

struct VtkViewContext::Impl {
    std::unique_ptr<QOffscreenSurface> surface;
    std::unique_ptr<QOpenGLContext> context;  ///< lives on the rendering thread
};

VtkViewContext::VtkViewContext() : d_(std::make_unique<Impl>()) {}

VtkViewContext::~VtkViewContext() = default;

QString VtkViewContext::createSurface() {
    d_->surface = std::make_unique<QOffscreenSurface>();
    d_->surface->setFormat(QSurfaceFormat::defaultFormat());
    d_->surface->create();
    if (!d_->surface->isValid()) return withFix(QStringLiteral("no off-screen OpenGL surface"));
    return {};
}

QString VtkViewContext::createContext() {
    if (!d_->surface || !d_->surface->isValid())
        return withFix(QStringLiteral("no off-screen OpenGL surface"));
    d_->context = std::make_unique<QOpenGLContext>();
    d_->context->setFormat(d_->surface->format());
    QString error;
    if (!d_->context->create()) {
        error = QStringLiteral("no OpenGL context");
    } else if (const QSurfaceFormat f = d_->context->format(); f.version() < qMakePair(3, 2)) {
        error = QStringLiteral("OpenGL %1.%2; 3.2 is needed")
                    .arg(f.majorVersion())
                    .arg(f.minorVersion());
    } else if (!makeCurrent()) {
        error = QStringLiteral("the OpenGL context cannot be made current");
    }
    if (error.isEmpty()) return {};
    destroyContext();  // here, on the thread it belongs to
    return withFix(error);
}

bool VtkViewContext::makeCurrent() {
    if (!d_->context || !d_->surface) return false;
    return isCurrent() || d_->context->makeCurrent(d_->surface.get());
}

bool VtkViewContext::isCurrent() const {
    return d_->context && QOpenGLContext::currentContext() == d_->context.get() &&
           d_->context->surface() == d_->surface.get();
}

void VtkViewContext::destroyContext() {
    if (!d_->context) return;
    if (QOpenGLContext::currentContext() == d_->context.get()) d_->context->doneCurrent();
    d_->context.reset();
}

}  // namespace pedis::widgets
