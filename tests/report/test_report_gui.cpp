// The GUI's visit report under Xvfb: File > Report as PDF on an open session writes the PDF
// with the snapshot taken in the 3D view (not blank) and the measurement table; the 3D view's
// items and camera are as before; without a session the window says what to do.
#include <QJsonDocument>
#include <QJsonObject>
#include <QMenuBar>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "MainWindow.h"
#include "TestMeshes.h"
#include "VtkView.h"
#include "core/AtomicFile.h"
#include "io/MeshIO.h"
#include "io/Images.h"
#include "GuiTestMain.h"

using namespace pedis;

class TestReportGui : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("pedis-test");
        QCoreApplication::setApplicationName("pedis-test");
    }

    void reportFromTheOpenSession() {
        QTemporaryDir tmp;
        const QString session = tmp.filePath("visit");
        QDir().mkpath(session + "/results");
        writeFileAtomically(session + "/session.json",
                            QJsonDocument(QJsonObject{{"schema_version", 1}, {"session_id", "gui-test"},
                                                      {"kind", "mesh"}, {"patient_id", "PID-77"}})
                                .toJson());
        const QJsonObject foot{{"foot_length", 251.25}, {"foot_width", 98.5}, {"ball_girth", 241.0},
                               {"instep_girth", 250.75}, {"short_heel_girth", 320.5},
                               {"metatarsus_height", 34.25}, {"tarsus_height", 60.5}, {"talus_height", 75.0}};
        writeFileAtomically(session + "/results/measurements.json",
                            QJsonDocument(QJsonObject{{"units", "mm"}, {"right", foot}}).toJson());
        io::writeMesh(test::box(100, 60, 250), session + "/results/right.ply");

        app::MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(!w.writeReport(tmp.filePath("none.pdf")).isEmpty());  // no session yet
        QVERIFY(w.openSession(session));
        w.view()->showMesh("sphere", test::sphere(30.f));
        const auto cameraPosition = [&] {
            Eigen::Vector3d eye;
            w.view()->runInScene(
                [&](vtkRenderer* r) { r->GetActiveCamera()->GetPosition(eye.data()); });
            return eye;
        };
        const Eigen::Vector3d before = cameraPosition();

        const QString pdf = tmp.filePath("visit.pdf");
        const QString error = w.writeReport(pdf);
        QVERIFY2(error.isEmpty(), qPrintable(error));
        QVERIFY(QFileInfo(pdf).size() > 1000);
        // The view is as it was: the user's item shown, the report's meshes gone, same camera.
        QCOMPARE(w.view()->items(), QStringList{"sphere"});
        QVERIFY(w.view()->isItemVisible("sphere"));
        QCOMPARE(cameraPosition(), before);

        QProcess text;
        text.start("pdftotext", {pdf, "-"});
        QVERIFY(text.waitForFinished(60000));
        const QString t = QString::fromUtf8(text.readAllStandardOutput()).simplified();
        QVERIFY2(t.contains("Ball girth") && t.contains("241.0") && t.contains("PID-77"), qPrintable(t));
        // The snapshot (upper part of page 1) is the dark 3D view with the box on it.
        QProcess ppm;
        ppm.start("pdftoppm", {"-r", "50", "-png", "-singlefile", "-f", "1", "-l", "1", pdf, tmp.filePath("p1")});
        QVERIFY(ppm.waitForFinished(60000));
        const io::RgbaImage page = io::readRgbaImage(tmp.filePath("p1.png"));
        int dark = 0, n = 0;
        for (int v = page.height * 25 / 100; v < page.height * 35 / 100; ++v)
            for (int u = page.width * 15 / 100; u < page.width * 85 / 100; ++u, ++n)
                dark += page.pixels[(std::size_t(v) * page.width + u) * 4] < 200;
        QVERIFY2(dark > n / 2, qPrintable(QStringLiteral("%1 of %2 dark").arg(dark).arg(n)));
    }
};

PEDIS_VTK_GUI_TEST_MAIN(TestReportGui)
#include "test_report_gui.moc"
