// pedis: the workstation GUI.
#include <QAbstractButton>
#include <QApplication>
#include <QDockWidget>
#include <QListWidget>
#include <QSettings>
#include <QTemporaryDir>
#include <QTextStream>
#include <QTimer>
#include <memory>

#include "core/Pipeline.h"

#include "AcquisitionController.h"
#include "CalibrationWizard.h"
#include "MainWindow.h"
#include "Translations.h"
#include "VtkView.h"
#include "simulation/sources/SimulatedCalibrationSources.h"
#include "records/Connection.h"
#include "records/RecordsPage.h"

namespace {

/// Writes `widget` to `path`, prints the result and quits.
void grabAndQuit(QApplication& app, QWidget* widget, const QString& path, int delayMs = 800) {
    QTimer::singleShot(delayMs, &app, [&app, widget, path] {
        QImage image = widget->grab().toImage();
        if (image.width() > 1200 ||
            image.height() > 800)  // the README's pictures: at most 1200 x 800
            image = image.scaled(1200, 800, Qt::KeepAspectRatio, Qt::SmoothTransformation);
        const bool ok = image.save(path);
        QTextStream(ok ? stdout : stderr)
            << (ok ? "screenshot written to " : "cannot write screenshot ") << path << Qt::endl;
        app.exit(ok ? 0 : 1);
    });
}

/// Calls `done` once `ready` holds (polled every 100 ms).
void when(QObject* context, std::function<bool()> ready, std::function<void()> done) {
    auto* t = new QTimer(context);
    t->setInterval(100);
    QObject::connect(t, &QTimer::timeout, context,
                     [t, ready = std::move(ready), done = std::move(done)] {
                         if (!ready()) return;
                         t->stop();
                         t->deleteLater();
                         done();
                     });
    t->start();
}

void raiseDock(QMainWindow& window, const char* name, int width) {
    if (auto* d = window.findChild<QDockWidget*>(name)) {
        d->show();
        d->raise();
        window.resizeDocks({d}, {width}, Qt::Horizontal);
    }
}

void hideDocks(QMainWindow& window, std::initializer_list<const char*> names) {
    for (const char* name : names)
        if (auto* d = window.findChild<QDockWidget*>(name)) d->hide();
}

}  // namespace

int main(int argc, char** argv) {
    pedis::widgets::VtkView::setDefaultSurfaceFormat();  // before the QApplication exists
    QApplication app(argc, argv);
    QApplication::setApplicationName("pedis");
    QApplication::setOrganizationName("pedis");
    // No application display name: the platform would append it to the main window's title,
    // which is already "<session> - Pedis*" (issue 20, item 2).
    QApplication::setApplicationVersion(PEDIS_VERSION);
    pedis::app::installTranslations(QSettings().value("language").toString());
    pedis::app::MainWindow window;
    window.show();
    // pedis [--screenshot PNG [--screenshot-page PAGE]] [SESSION_FOLDER | MESH_FILE]
    // PAGE (documentation pictures, simulated rigs): acquisition (live previews),
    // calibration-wizard (tower block results with the detection overlay), foot-review,
    // colour (the HSI silhouettes dock), wound-review, records (the first patient's timeline
    // and wound-area chart; the argument is the SQLite records file, not a session);
    // default: the window as it opens.
    QStringList args = app.arguments().mid(1);
    QString screenshot, page;
    if (const qsizetype i = args.indexOf("--screenshot"); i >= 0 && i + 1 < args.size()) {
        screenshot = args[i + 1];
        args.remove(i, 2);
    }
    if (const qsizetype i = args.indexOf("--screenshot-page"); i >= 0 && i + 1 < args.size()) {
        page = args[i + 1];
        args.remove(i, 2);
    }
    const QStringList pages{
        "",       "acquisition", "calibration-wizard", "foot-review", "colour", "wound-review",
        "records"};
    if (!pages.contains(page)) {
        QTextStream(stderr) << "pedis: unknown --screenshot-page '" << page << "'; choose one of "
                            << pages.mid(1).join(", ") << Qt::endl;
        return 2;
    }
    if (!screenshot.isEmpty())
        window.resize(1200, 800);  // the README's pictures: at most 1200 x 800
    for (const QString& a : args) {
        if (page == "records") break;  // the records file, opened below
        if (a.endsWith(".stl", Qt::CaseInsensitive) || a.endsWith(".ply", Qt::CaseInsensitive) ||
            a.endsWith(".obj", Qt::CaseInsensitive))
            window.openMesh(a);
        else
            window.openSession(a);
    }
    // Autosaves left by a crash: offered once the window is up (opening a session offers its own).
    if (args.isEmpty() && screenshot.isEmpty())
        QTimer::singleShot(0, &window, [&window] { window.offerRecovery(); });
    QTemporaryDir scratch;  // the calibration wizard's page saves nothing the user keeps
    std::unique_ptr<pedis::acquisition::FrameSource> towerSource;
    std::unique_ptr<pedis::widgets::CalibrationWizard> wizard;
    // The pictures show one workflow: the other workflow's docks are closed.
    if (!screenshot.isEmpty() && page != "wound-review" && !page.isEmpty())
        hideDocks(window, {"woundPhotoDock", "woundMeasurementsDock"});
    if (!screenshot.isEmpty() && page == "wound-review")
        hideDocks(window, {"measurementsDock", "recordsDock", "segmentationDock"});
    if (!screenshot.isEmpty() && page == "acquisition") {
        hideDocks(window, {"measurementsDock", "recordsDock", "segmentationDock", "optionsDock"});
        window.acquisition()->chooseRig("sim-rgbd");
        window.acquisition()->showPreviews();
        raiseDock(window, "previewsDock", 900);
        grabAndQuit(app, &window, screenshot, 4000);  // a few frames per camera
    } else if (!screenshot.isEmpty() && page == "calibration-wizard") {
        towerSource = pedis::simulation::makeSimulatedTowerSource(1);
        wizard = std::make_unique<pedis::widgets::CalibrationWizard>(
            pedis::calibration::RigCalibrationMethod::Tower, towerSource.get(), scratch.path(), 5,
            &window);
        wizard->resize(1100, 720);
        wizard->show();
        wizard->next();
        auto* w = wizard.get();
        when(
            w, [w] { return w->button(QWizard::NextButton)->isEnabled(); },
            [&app, w, screenshot] {
                w->next();
                when(
                    w, [w] { return w->button(QWizard::FinishButton)->isEnabled(); },
                    [&app, w, screenshot] {
                        w->selectCamera(0);
                        grabAndQuit(app, w, screenshot);
                    });
            });
    } else if (!screenshot.isEmpty() && page == "records") {
        hideDocks(window, {"measurementsDock", "segmentationDock", "optionsDock", "stagesDock"});
        pedis::app::RecordsPage* records = window.records();
        const QString err =
            args.isEmpty()
                ? QStringLiteral("give the records file (SQLite)")
                : records->connectTo(pedis::records::ConnectionSettings::sqlite(args.first()));
        if (!err.isEmpty()) {
            QTextStream(stderr) << "pedis: records page: " << err << Qt::endl;
            return 1;
        }
        if (records->patientList()->count() > 0) records->patientList()->setCurrentRow(0);
        records->setMetric("wound_area_mm2");
        raiseDock(window, "recordsDock", 1000);
        grabAndQuit(app, &window, screenshot, 1500);
    } else if (!screenshot.isEmpty()) {
        // Once the pipeline has finished (it was started above; its run ends in the event loop).
        const auto grab = [&] {
            if (page == "colour" || page == "foot-review") {
                hideDocks(window, {"optionsDock"});
                raiseDock(window, "stagesDock", 230);
            }
            if (page == "colour") raiseDock(window, "segmentationDock", 470);
            if (page == "foot-review") raiseDock(window, "measurementsDock", 400);
            // The 3D view's new size is known after the layout: fit the feet to it then.
            QTimer::singleShot(300, &window, [&window] { window.view()->resetCamera(); });
            grabAndQuit(app, &window, screenshot);
        };
        if (window.pipeline()->isRunning())
            QObject::connect(window.pipeline(), &pedis::core::Pipeline::finished, &app, grab);
        else
            grab();
    }
    return app.exec();
}
