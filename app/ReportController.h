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
#include "io/export/SessionRecord.h"

class QPrinter;
class QWidget;

namespace pedis::core {
class Pipeline;
}
namespace pedis::report {
struct ReportOptions;
}
namespace pedis::widgets {
class VtkView;
}

namespace pedis::app {

class FootReviewController;
class RecordsPage;
class SessionController;
class WoundReviewController;

class ReportController : public QObject {
    Q_OBJECT
  public:
    /// `dialogParent` parents the file and print dialogs and the warnings.
    ReportController(QWidget* dialogParent, widgets::VtkView* view, const SessionController* sessions,
                     RecordsPage* records, QObject* parent = nullptr);

    /// The reviews whose state on screen the report takes (issue 20, item 1), the current
    /// pipeline (the automatic results, to mark the edited values) and its id.
    void setReviews(FootReviewController* foot, const WoundReviewController* wound,
                    std::function<core::Pipeline*()> pipeline, std::function<QString()> pipelineId);

    /// The report's record as on screen: the open session's patient and visit with the review's
    /// current values (moved landmarks, typed values, the edited outline), saved or not; fills
    /// `options` with the in-memory meshes and outline and the rows that differ from the
    /// pipeline's result. Without a measured review: the session's saved results. Throws
    /// pedis::Error saying what to do when there is nothing to report.
    exports::SessionRecord currentRecord(report::ReportOptions& options) const;

    /// Writes the visit report of what is on screen to `pdfPath` (replacing it: the file dialog
    /// asked); an unsaved session's report is of its in-memory review (File > Report as PDF
    /// says so in the log and the status bar). Returns "" or, when there is nothing to report,
    /// what to do.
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
    /// " (the review on screen...)" when the saved session differs from it, else "".
    QString sourceNote() const;

    QWidget* dialogParent_;
    widgets::VtkView* view_;
    const SessionController* sessions_;
    RecordsPage* records_;
    std::function<bool(QPrinter&)> printSetup_;
    FootReviewController* foot_ = nullptr;
    const WoundReviewController* wound_ = nullptr;
    std::function<core::Pipeline*()> pipeline_;
    std::function<QString()> pipelineId_;
};

}  // namespace pedis::app
