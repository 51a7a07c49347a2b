#pragma once
// Mouse drags and camera placement shared by the GUI tests of the 3D view and the review panels.
#include <QApplication>
#include <QMouseEvent>
#include <QTest>
#include <functional>

#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <Eigen/Core>

#include "VtkView.h"

namespace pedis::test {

/// A left-button drag on `w` from `from` to `to` (logical px) in `steps` moves; `afterStep(i)`
/// runs after move i (e.g. to read a value while dragging, or QTest::qWait for a hand's pace).
inline void dragWithMoves(QWidget* w, QPoint from, QPoint to, int steps,
                          const std::function<void(int)>& afterStep = {}) {
    QTest::mousePress(w, Qt::LeftButton, Qt::NoModifier, from);
    for (int i = 1; i <= steps; ++i) {
        const QPointF p = QPointF(from) + (QPointF(to - from) * i) / steps;
        QMouseEvent move(QEvent::MouseMove, p, w->mapToGlobal(p), Qt::NoButton, Qt::LeftButton,
                         Qt::NoModifier);
        QApplication::sendEvent(w, &move);
        if (afterStep) afterStep(i);
    }
    QTest::mouseRelease(w, Qt::LeftButton, Qt::NoModifier, to);
}

/// Looks straight down (-y) on `p` (world mm) from 400 mm, +z up the screen (the toes up for a
/// foot on the platform).
inline void lookDownOn(widgets::VtkView* view, const Eigen::Vector3d& p) {
    view->postToScene([p](vtkRenderer* r) {
        vtkCamera* c = r->GetActiveCamera();
        c->SetFocalPoint(p.x(), p.y(), p.z());
        c->SetPosition(p.x(), p.y() + 400, p.z());
        c->SetViewUp(0, 0, 1);
        c->SetViewAngle(30);
        r->ResetCameraClippingRange();
    });
}

/// The camera's position (world mm) once the view's queued changes are in.
inline Eigen::Vector3d cameraPosition(const widgets::VtkView* view) {
    Eigen::Vector3d eye;
    view->runInScene([&](vtkRenderer* r) { r->GetActiveCamera()->GetPosition(eye.data()); });
    return eye;
}

/// The camera's distance to its focal point (mm) once the view's queued changes are in.
inline double cameraDistance(const widgets::VtkView* view) {
    double d = 0;
    view->runInScene([&](vtkRenderer* r) { d = r->GetActiveCamera()->GetDistance(); });
    return d;
}

}  // namespace pedis::test
