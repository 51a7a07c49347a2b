// The main window under Xvfb: menus, the French catalogue, opening a mesh through the pipeline
// into the 3D view, saving and reopening a session, the About box's versions.
#include <QMenuBar>
#include <QProgressBar>
#include <QTemporaryDir>
#include <QtTest>
#include <QSettings>
#include <QToolBar>
#include <QDockWidget>

#include "MainWindow.h"
#include "TestMeshes.h"
#include "Translations.h"
#include "VtkView.h"
#include "core/Pipeline.h"
#include "core/Session.h"
#include "io/MeshIO.h"
#include "simulation/FootPhantom.h"
#include "GuiTestMain.h"

using namespace pedis;

class TestMainWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("pedis-test");
        QCoreApplication::setApplicationName("pedis-test");
    }

    void opensWithMenusAndWorkflows() {
        app::installTranslations("en");
        app::MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QStringList menus;
        for (QAction* a : w.menuBar()->actions()) menus << a->text();
        QCOMPARE(menus, QStringList({"&File", "&Edit", "&Workflow", "&Calibrate", "&Pipeline", "&View", "&Settings", "&Help"}));
        w.setWorkflow("foot");
        QVERIFY(w.pipeline()->stageIds().contains("calibration"));
        QVERIFY(w.pipeline()->stageIds().contains("left_measure") && w.pipeline()->stageIds().contains("right_mesh"));
        w.setWorkflow("wound");
        QCOMPARE(w.workflow(), QString("wound"));
        // The wound pipeline: calibration, two views, scale, dense matching, mesh, measurements.
        QVERIFY(w.pipeline()->stageIds().contains("two_view") && w.pipeline()->stageIds().contains("measure"));
    }

    void windowLayoutIsRemembered() {
        // A dock moved and the 3D items toolbar hidden, the window closed: the next window (the
        // next start) opens with the same layout and size.
        QSize size;
        {
            app::MainWindow w;
            w.resize(1100, 760);
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            auto* log = w.findChild<QDockWidget*>("logDock");
            auto* bar = w.findChild<QToolBar*>("viewItemsBar");
            QVERIFY(log && bar);
            QVERIFY(w.dockWidgetArea(log) != Qt::LeftDockWidgetArea);
            w.addDockWidget(Qt::LeftDockWidgetArea, log);
            bar->hide();
            size = w.size();
            w.close();
        }
        app::MainWindow again;
        again.show();
        QVERIFY(QTest::qWaitForWindowExposed(&again));
        auto* log = again.findChild<QDockWidget*>("logDock");
        QCOMPARE(again.dockWidgetArea(log), Qt::LeftDockWidgetArea);
        QVERIFY(!again.findChild<QToolBar*>("viewItemsBar")->isVisible());
        QCOMPARE(again.size(), size);
        QSettings().remove("window");  // the other tests start from the default layout
    }

    void frenchCatalogueChangesMainMenu() {
        QCOMPARE(app::installTranslations("fr"), QString("fr_FR"));
        {
            app::MainWindow w;
            QCOMPARE(w.menuBar()->actions().first()->text(), QString("&Fichier"));
            QCOMPARE(w.menuBar()->actions()[1]->text(), QString::fromUtf8("É&dition"));
        }
        QCOMPARE(app::installTranslations("it"), QString("it_IT"));
        {
            app::MainWindow w;
            QCOMPARE(w.menuBar()->actions().first()->text(), QString("&File"));  // Italian: File
            QCOMPARE(w.menuBar()->actions().last()->text(), QString("&Aiuto"));
        }
        QCOMPARE(app::installTranslations("zh_CN"), QString("zh_CN"));
        {
            app::MainWindow w;
            QVERIFY(w.menuBar()->actions().first()->text().contains(QString::fromUtf8("文件")));
        }
        app::installTranslations("en");
    }

    void openMeshRunsPipelineAndShowsIt() {
        QTemporaryDir dir;
        simulation::FootPhantomParams foot;
        foot.voxel_mm = 3;
        io::writeMesh(simulation::makeRightFootLocal(foot), dir.filePath("s.stl"));
        app::MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.setWorkflow("foot");
        w.openMesh(dir.filePath("s.stl"));  // the foot workflow stands it up and measures it
        QCOMPARE(w.pipelineId(), QString("foot-mesh"));
        QVERIFY(w.pipeline()->waitForFinished(30000));
        QCOMPARE(w.pipeline()->state("check").status, core::StageStatus::Done);
        QCOMPARE(w.pipeline()->state("measure").status, core::StageStatus::Done);
        QVERIFY2(w.pipeline()->state("measure").message.contains("L 260.0 mm"),
                 qPrintable(w.pipeline()->state("measure").message));
        QTRY_VERIFY(w.view()->items().contains("mesh"));
        QTRY_COMPARE(w.findChild<QProgressBar*>()->value(), 100);

        // Save, then reopen in a fresh window: the options come back and the mesh is shown.
        const QString session = dir.filePath("visit");
        QVERIFY(w.saveSessionTo(session));
        QCOMPARE(core::Session::load(session).stageOptions("load").value("path").toString(),
                 dir.filePath("s.stl"));
        QVERIFY(w.recentSessions().contains(QFileInfo(session).absoluteFilePath()));
        app::MainWindow w2;
        w2.show();
        QVERIFY(w2.openSession(session));
        QVERIFY(w2.pipeline()->waitForFinished(30000));
        QTRY_VERIFY(w2.view()->items().contains("mesh"));
    }
};

PEDIS_VTK_GUI_TEST_MAIN(TestMainWindow)
#include "test_mainwindow.moc"
