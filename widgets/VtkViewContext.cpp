#include "VtkViewContext.h"

#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QSurfaceFormat>

namespace pedis::widgets {

struct VtkViewContext::Impl {
    QOpenGLContext context;
    QOffscreenSurface surface;
};

VtkViewContext::VtkViewContext() : d_(std::make_unique<Impl>()) {}

VtkViewContext::~VtkViewContext() {
    doneCurrent();
}

QString VtkViewContext::create() {
    d_->context.setFormat(QSurfaceFormat::defaultFormat());
    // What to do is the same for each: the machine's OpenGL (Mesa or the graphics driver).
    const QString fix = QStringLiteral(
        "; install Mesa's OpenGL drivers (Debian libgl1-mesa-dri) or the graphics card's driver, "
        "then restart Pedis");
    if (!d_->context.create()) return QStringLiteral("no OpenGL context") + fix;
    const QSurfaceFormat f = d_->context.format();
    if (f.version() < qMakePair(3, 2))
        return QStringLiteral("OpenGL %1.%2; 3.2 is needed")
                   .arg(f.majorVersion())
                   .arg(f.minorVersion()) +
               fix;
    d_->surface.setFormat(f);
    d_->surface.create();
    if (!d_->surface.isValid()) return QStringLiteral("no off-screen OpenGL surface") + fix;
    if (!makeCurrent()) return QStringLiteral("the OpenGL context cannot be made current") + fix;
    return {};
}

bool VtkViewContext::makeCurrent() {
    return isCurrent() || (d_->surface.isValid() && d_->context.makeCurrent(&d_->surface));
}

bool VtkViewContext::isCurrent() const {
    return QOpenGLContext::currentContext() == &d_->context &&
           d_->context.surface() == &d_->surface;
}

void VtkViewContext::doneCurrent() {
    if (QOpenGLContext::currentContext() == &d_->context) d_->context.doneCurrent();
}

}  // namespace pedis::widgets
