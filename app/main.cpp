// pedis: the workstation GUI.
#include <QApplication>
#include <QSettings>
#include <QTextStream>
#include <QTimer>

#include "core/Pipeline.h"

#include "MainWindow.h"
#include "Translations.h"
#include "VtkView.h"

int main(int argc, char** argv) {
    pedis::widgets::VtkView::setDefaultSurfaceFormat();  // before the QApplication exists
    QApplication app(argc, argv);
    QApplication::setApplicationName("pedis");
    QApplication::setOrganizationName("pedis");
    QApplication::setApplicationDisplayName("Pedis");
    QApplication::setApplicationVersion(PEDIS_VERSION);
    pedis::app::installTranslations(QSettings().value("language").toString());
    pedis::app::MainWindow window;
    window.show();
    // pedis [--screenshot PNG] [SESSION_FOLDER | MESH_FILE]
    QStringList args = app.arguments().mid(1);
    QString screenshot;
    if (const qsizetype i = args.indexOf("--screenshot"); i >= 0 && i + 1 < args.size()) {
        screenshot = args[i + 1];
        args.remove(i, 2);
    }
    for (const QString& a : args) {
        if (a.endsWith(".stl", Qt::CaseInsensitive) || a.endsWith(".ply", Qt::CaseInsensitive) ||
            a.endsWith(".obj", Qt::CaseInsensitive))
            window.openMesh(a);
        else
            window.openSession(a);
    }
    // Autosaves left by a crash: offered once the window is up (opening a session offers its own).
    if (args.isEmpty()) QTimer::singleShot(0, &window, [&window] { window.offerRecovery(); });
    if (!screenshot.isEmpty()) {
        // For documentation and checks: grab the window once the pipeline has finished (the
        // pipeline opening the arguments was built above; its run ends in the event loop).
        const auto grab = [&] {
            QTimer::singleShot(800, &app, [&] {
                const bool ok = window.grab().save(screenshot);
                QTextStream(ok ? stdout : stderr)
                    << (ok ? "screenshot written to " : "cannot write screenshot ") << screenshot
                    << Qt::endl;
                app.exit(ok ? 0 : 1);
            });
        };
        if (window.pipeline()->isRunning())
            QObject::connect(window.pipeline(), &pedis::core::Pipeline::finished, &app, grab);
        else
            grab();
    }
    return app.exec();
}
