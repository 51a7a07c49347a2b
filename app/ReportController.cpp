#include "ReportController.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileDialog>
#include <QMessageBox>
#include <QPrintDialog>
#include <QPrinter>
#include <QWidget>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include "ImageConvert.h"
#include "SessionController.h"
#include "VtkView.h"
#include "core/Error.h"
#include "io/export/SessionRecord.h"
#include "records/RecordsDb.h"
#include "records/RecordsPage.h"
#include "records/SessionLink.h"
#include "render/SnapshotCamera.h"
#include "render/VtkConvert.h"
#include "report/Report.h"
#include "report/ReportFollowUp.h"

namespace pedis::app {

namespace {

/// The report's follow-up from the records (report::followUpsForKind: wound area, depth and
/// volume plots, or the foot measurements' table), when `s` is a scan attached to a patient
/// there; none otherwise (why goes to `log`, without patient data).
report::ReportFollowUps recordsFollowUps(RecordsPage* records, const core::Session& s,
                                         const std::function<void(const QString&)>& log) {
    if (!records || !records->ensureConnected().isEmpty()) return {};
    try {
        if (const auto link = records::scanOfSession(*records->db(), s.folder()))
            return report::followUpsForKind(*records->db(), link->patientId, s.kind());
    } catch (const Error& e) {
        log(QCoreApplication::translate("pedis::app::ReportController",
                                        "The report has no follow-up plot: %1")
                .arg(e.message()));
    }
    return {};
}

}  // namespace

ReportController::ReportController(QWidget* dialogParent, widgets::VtkView* view,
                                   const SessionController* sessions, RecordsPage* records,
                                   QObject* parent)
    : QObject(parent), dialogParent_(dialogParent), view_(view), sessions_(sessions), records_(records) {}

QImage ReportController::viewSnapshot(const std::vector<geometry::TriangleMesh>& meshes,
                                      const Eigen::Vector3d& direction, const Eigen::Vector3d& up) {
    // One job of the 3D view's scene (it lives on the view's thread): everything shown hidden,
    // the report's meshes seen from `direction` (render::frameForReport, as pedis-cli's report
    // draws them), then the scene and camera as they were. The live view never shows the
    // snapshot.
    std::vector<vtkSmartPointer<vtkActor>> actors;
    for (const auto& m : meshes) actors.push_back(render::makeMeshActor(m));
    vtkSmartPointer<vtkCamera> saved = vtkSmartPointer<vtkCamera>::New();
    std::vector<vtkProp*> hidden;
    return view_->grabImageWith(
        [&](vtkRenderer* renderer) {
            hidden = render::hideVisibleProps(renderer);
            for (const auto& a : actors) renderer->AddActor(a);
            saved->DeepCopy(renderer->GetActiveCamera());
            render::frameForReport(renderer, direction, up);
        },
        [&](vtkRenderer* renderer) {
            for (const auto& a : actors) renderer->RemoveActor(a);
            for (vtkProp* p : hidden) p->VisibilityOn();
            renderer->GetActiveCamera()->DeepCopy(saved);
        });
}

QString ReportController::writeReport(const QString& pdfPath, bool anonymise) {
    const core::Session* session = sessions_->session();
    if (!session || session->folder().isEmpty())
        return tr("Open or save a session first: the report is of a visit's session.");
    const report::SnapshotFunction snapshot = [this](const auto& meshes, const report::SnapshotView& v, int, int) {
        return widgets::fromQImage(viewSnapshot(meshes, v.direction, v.up), 4);
    };
    try {
        report::ReportOptions o;
        o.anonymise = anonymise;
        o.overwrite = true;  // the file dialog already asked before replacing a file
        const report::ReportFollowUps f =
            recordsFollowUps(records_, *session, [this](const QString& m) { emit message(m); });
        o.followUps = f.series;
        o.followUpAsTable = f.asTable;
        report::writeVisitReport(exports::loadSessionRecord(session->folder()), o, snapshot, pdfPath);
    } catch (const Error& e) {
        return e.message();
    }
    return {};
}

QString ReportController::printReportTo(QPrinter& printer) {
    const core::Session* session = sessions_->session();
    if (!session || session->folder().isEmpty())
        return tr("Open or save a session first: the report is of a visit's session.");
    try {
        const exports::SessionRecord record = exports::loadSessionRecord(session->folder());
        const report::SnapshotFunction snapshot = [this](const auto& meshes, const report::SnapshotView& v, int, int) {
            return widgets::fromQImage(viewSnapshot(meshes, v.direction, v.up), 4);
        };
        report::ReportOptions o;
        const report::ReportFollowUps f =
            recordsFollowUps(records_, *session, [this](const QString& m) { emit message(m); });
        o.followUps = f.series;
        o.followUpAsTable = f.asTable;
        report::paintVisitReport(printer, record, o, snapshot);
        emit message(printer.outputFormat() == QPrinter::PdfFormat
                         ? tr("Report printed to %1").arg(QDir::toNativeSeparators(printer.outputFileName()))
                         : tr("Report sent to the printer %1").arg(printer.printerName()));
    } catch (const Error& e) {
        return e.message();
    }
    return {};
}

void ReportController::reportAsPdf() {
    const QString path =
        QFileDialog::getSaveFileName(dialogParent_, tr("Report as PDF"), QString(), tr("PDF (*.pdf)"));
    if (path.isEmpty()) return;
    const QString error = writeReport(path);
    if (!error.isEmpty()) QMessageBox::warning(dialogParent_, tr("Report"), error);
    else emit message(tr("Report written to %1").arg(QDir::toNativeSeparators(path)));
}

void ReportController::printReport() {
    const core::Session* session = sessions_->session();
    if (!session || session->folder().isEmpty()) {
        QMessageBox::warning(dialogParent_, tr("Print report"),
                             tr("Open or save a session first: the report is of a visit's session."));
        return;
    }
    QPrinter printer(QPrinter::HighResolution);
    if (printSetup_ ? !printSetup_(printer)
                    : QPrintDialog(&printer, dialogParent_).exec() != QDialog::Accepted)
        return;
    const QString error = printReportTo(printer);
    if (!error.isEmpty()) QMessageBox::warning(dialogParent_, tr("Print report"), error);
}

}  // namespace pedis::app
