#pragma once
// main() of the GUI tests that show a VtkView: its OpenGL surface format must be the default
// before the QApplication exists, as in the application (app/main.cpp).
#include <QApplication>
#include <QTest>

#include "VtkView.h"

#define PEDIS_VTK_GUI_TEST_MAIN(TestClass)                  \
    int main(int argc, char** argv) {                       \
        pedis::widgets::VtkView::setDefaultSurfaceFormat(); \
        QApplication app(argc, argv);                       \
        TestClass t;                                        \
        return QTest::qExec(&t, argc, argv);                \
    }
