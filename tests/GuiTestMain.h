#pragma once
// main() of the GUI tests that show a VtkView: its OpenGL surface format must be the default
// before the QApplication exists, as in the application (app/main.cpp).
#include <QApplication>
#include <QMouseEvent>
#include <QTest>
#include <functional>

#include "VtkView.h"

#define PEDIS_VTK_GUI_TEST_MAIN(TestClass)                  \
    int main(int argc, char** argv) {                       \
        pedis::widgets::VtkView::setDefaultSurfaceFormat(); \
        QApplication app(argc, argv);                       \
        TestClass t;                                        \
        return QTest::qExec(&t, argc, argv);                \
    }

namespace pedis::test {

/// Press the left button at `from` (widget pixels), move in `steps` QMouseEvents to `to` with the
/// button held (calling `afterStep(i)` after move i), release at `to`.
inline void dragWithMoves(QWidget* w, QPoint from, QPoint to, int steps = 10,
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

}  // namespace pedis::test
