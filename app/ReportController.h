#pragma once
// The GUI's visit report: File > Report as PDF and File > Print report, of the open session
// (SessionController), with the follow-up from the records when the session is attached to a
// patient there. Its 3D snapshots are taken in the 3D view's scene, framed by
// render::frameForReport as pedis-cli's report frames them.
#include <Eigen/Core>
#include <QImage>
#include <QObject>
#include <QString>
#include <functional>
#include <vector>

#include "geometry/Mesh.h"

class QPrinter;
class QWidget;

namespace pedis::widgets {
class VtkView;
}

namespace pedis::app {

class RecordsPage;
class SessionController;

class ReportController : public QObject {
    Q_OBJECT
  public:
    /// `dialogParent` parents the file and print dialogs and the warnings.
    ReportController(QWidget* dialogParent, widgets::VtkView* view, const SessionController* sessions,
                     RecordsPage* records, QObject* parent = nullptr);

    /// Writes the open session's visit report to `pdfPath` (replacing it: the file dialog asked).
    /// Returns "" or, when there is no session or no results, what to do.
    QString writeReport(const QString& pdfPath, bool anonymise = false);
    /// Prints the open session's report on `printer`. Returns "" or why not.
    QString printReportTo(QPrinter& printer);
    /// Replaces File > Print report's dialog (tests: a PDF printer, no dialog). Returns accepted.
    void setPrintSetup(std::function<bool(QPrinter&)> setup) { printSetup_ = std::move(setup); }

    /// File > Report as PDF...: a file dialog, then writeReport(); a warning when it fails.
    void reportAsPdf();
    /// File > Print report...: the print dialog (or the print setup), then printReportTo().
    void printReport();

    /// The 3D view's rendering of `meshes` (world mm) alone from `direction`, `up` up (report
    /// snapshots); the view never shows it, its items and camera stay as they were.
    QImage viewSnapshot(const std::vector<geometry::TriangleMesh>& meshes,
                        const Eigen::Vector3d& direction, const Eigen::Vector3d& up);

  signals:
    /// For the log.
    void message(const QString& text);

  private:
    QWidget* dialogParent_;
    widgets::VtkView* view_;
    const SessionController* sessions_;
    RecordsPage* records_;
    std::function<bool(QPrinter&)> printSetup_;
};

}  // namespace pedis::app
