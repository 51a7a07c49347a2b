#pragma once
// The orthotist's review of a measured visit, as issue #6's acceptance names it, for the GUI
// tests that reach it from another start (e.g. the calibration wizard and the capture).
#include <QFile>
#include <QFileInfo>
#include <QPoint>
#include <QString>
#include <QTest>
#include <QUndoStack>
#include <cmath>

#include "FootReviewController.h"
#include "MainWindow.h"
#include "ViewTestUtil.h"
#include "VtkView.h"
#include "core/Pipeline.h"

namespace pedis::test {

/// In `w`, with the visit `session` open and both feet measured: P6 of the right foot dragged
/// 25 px with QTest mouse events on the 3D view changes the instep girth and undo restores it
/// (redo moves it again); the meshes (STL, mm) and the measurements (CSV) are exported into
/// `outDir`; the session is saved and re-opened in a new window, which reports the edited girth.
/// Empty when all of it held, else what did not.
inline QString reviewDragUndoExportReopen(app::MainWindow& w, const QString& session,
                                          const QString& outDir) {
    const auto instep = [](const app::MainWindow& m) {
        return m.review()->feet().value("right").value("instep_girth");
    };
    widgets::VtkView* view = w.view();
    const std::optional<Eigen::Vector3d> p6 = view->handlePosition("right", "P6");
    if (!p6) return "the right foot has no P6 handle";
    lookDownOn(view, *p6);
    const QPoint from = *view->handleScreenPosition("right", "P6");
    const double before = instep(w);
    const int entries = w.undoStack()->count();
    dragWithMoves(view, from, from + QPoint(0, -25), 10, [](int) { QTest::qWait(20); });
    // The release comes after the drag's last pick (scene thread), then the exact re-measure.
    if (!QTest::qWaitFor([&] { return w.undoStack()->count() == entries + 1; }, 10000))
        return "the drag made no undo entry";
    if (!w.review()->waitForRemeasure()) return "the re-measure after the drag did not finish";
    const double after = instep(w);
    if (!(std::abs(after - before) > 0.1))
        return QString("the drag left the instep girth at %1 mm (was %2)").arg(after).arg(before);
    w.undoStack()->undo();
    w.review()->waitForRemeasure();
    if (instep(w) != before)
        return QString("undo gave an instep girth of %1 mm, not %2").arg(instep(w)).arg(before);
    w.undoStack()->redo();
    w.review()->waitForRemeasure();
    if (instep(w) != after) return "redo did not move P6 again";

    if (!w.exportMeshes(outDir + "/meshes", "stl", false)) return "the STL export failed";
    for (const char* side : {"left", "right"})
        if (QFileInfo(outDir + QString("/meshes/%1.stl").arg(side)).size() < 1000)
            return QString("no %1.stl exported").arg(side);
    if (!w.exportMeasurements(outDir + "/measurements.csv")) return "the CSV export failed";
    QFile csv(outDir + "/measurements.csv");
    if (!csv.open(QIODevice::ReadOnly) ||
        !QString::fromUtf8(csv.readAll())
             .contains(QString("right,instep_girth,C2,Instep girth,%1,").arg(after, 0, 'f', 2)))
        return "the CSV does not hold the edited instep girth";

    if (!w.saveSessionTo(session)) return "the session was not saved";
    app::MainWindow reopened;
    reopened.resize(1200, 800);
    reopened.show();
    if (!reopened.openSession(session)) return "the saved session did not re-open";
    const bool measured = QTest::qWaitFor(
        [&] {
            return !reopened.pipeline()->isRunning() &&
                   reopened.review()->feet().contains("right") &&
                   !reopened.review()->isRemeasuring();
        },
        240000);
    if (!measured) return "the re-opened session did not measure the right foot";
    if (std::abs(instep(reopened) - after) > 1e-6)
        return QString("the re-opened session reports %1 mm, not the edited %2 mm")
            .arg(instep(reopened))
            .arg(after);
    return {};
}

}  // namespace pedis::test
