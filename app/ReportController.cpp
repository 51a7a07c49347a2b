#include "ReportController.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileDialog>
#include <QMessageBox>
#include <QPrintDialog>
#include <QPrinter>
#include <QWidget>

#include <cmath>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <QJsonArray>
#include <QJsonDocument>

#include "FootReviewController.h"
#include "ImageConvert.h"
#include "SessionController.h"
#include "VtkView.h"
#include "WoundReviewController.h"
#include "core/Error.h"
#include "core/Pipeline.h"
#include "core/SessionFiles.h"
#include "measurement/FootReview.h"
#include "measurement/MeasurementDefinitions.h"
#include "wound/WoundData.h"
#include "wound/WoundReview.h"
#include "workflows/StageIds.h"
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

/// The patient and visit of session.json (as exports::loadSessionRecord reads them).
exports::PatientInfo patientOf(const QJsonObject& s) {
    const QJsonObject patient = s.value("patient").toObject(), visit = s.value("visit").toObject();
    return {s.value("patient_id").toString(), s.value("visit_id").toString(),
            patient.value("name").toString(), patient.value("birth_date").toString(),
            patient.value("sex").toString(), visit.value("date").toString()};
}

/// Rows of `group` from `values` (keys of `table`), in the table's order; those differing from
/// `automatic` (by more than the shown resolution's tenth) go into `edited` as "group/key".
void addRows(exports::SessionRecord& r, const QString& group, const QJsonObject& values,
             const QJsonObject& automatic, const QList<measurement::MeasurementDefinition>& table,
             QSet<QString>& edited) {
    for (const auto& d : table) {
        if (!values.value(d.key).isDouble()) continue;
        const double v = values.value(d.key).toDouble();
        r.rows.append(exports::MeasurementRow{group, d, v});
        const QJsonValue a = automatic.value(d.key);
        if (!a.isDouble() || std::abs(a.toDouble() - v) > 0.1 * std::pow(10.0, -d.decimals))
            edited.insert(group + QLatin1Char('/') + d.key);
    }
}

}  // namespace

QString ReportController::sourceNote() const {
    // The report is always of the review on screen (issue 20, item 1): say so when the saved
    // files differ from it.
    const core::Session* session = sessions_->session();
    if (!session || session->folder().isEmpty())
        return QStringLiteral(" ") + tr("(the review on screen; it is not saved as a session)");
    if (sessions_->isModified())
        return QStringLiteral(" ") +
               tr("(the review on screen, with its unsaved changes; the session's files are "
                  "unchanged until you save)");
    return {};
}

void ReportController::setReviews(FootReviewController* foot, const WoundReviewController* wound,
                                  std::function<core::Pipeline*()> pipeline,
                                  std::function<QString()> pipelineId) {
    foot_ = foot;
    wound_ = wound;
    pipeline_ = std::move(pipeline);
    pipelineId_ = std::move(pipelineId);
}

exports::SessionRecord ReportController::currentRecord(report::ReportOptions& o) const {
    const core::Session* session = sessions_->session();
    const bool saved = session && !session->folder().isEmpty();
    const bool woundShown = pipelineId_ && pipelineId_() == QLatin1String(workflows::ids::kWoundPipeline);
    const bool footShown = !woundShown && foot_ && !foot_->feet().isEmpty();
    const bool woundMeasured = woundShown && wound_ && wound_->result();
    if (!footShown && !woundMeasured) {
        // Nothing measured on screen (the pipeline not run): the session's saved results.
        if (!saved)
            throw Error(tr("Nothing to report yet: open a session or a mesh and run its pipeline "
                           "(Pipeline > Run)."));
        if (!core::files::holdsResults(core::files::resultsFolderOf(session->folder())))
            throw Error(tr("The session has no results yet: run its pipeline (Pipeline > Run), "
                           "then make the report."));
        return exports::loadSessionRecord(session->folder());
    }
    exports::SessionRecord r;
    if (session) {
        r.folder = session->folder();
        r.kind = session->kind();
        r.sessionId = session->id();
        r.patient = patientOf(session->json());
    }
    if (footShown) {
        if (r.kind.isEmpty() || r.kind == QLatin1String("wound"))
            r.kind = pipelineId_ && pipelineId_() == QLatin1String("foot-mesh") ? QStringLiteral("mesh")
                                                                               : QStringLiteral("foot-rgbd");
        // The values on screen: a reviewed foot's reported values (core::files::reportedFootValues,
        // as Save writes them), against the pipeline's.
        for (const QString side : {QStringLiteral("left"), QStringLiteral("right")}) {
            if (!foot_->feet().contains(side)) continue;
            const measurement::FootReview& review = foot_->feet()[side];
            addRows(r, side, core::files::reportedFootValues(measurement::reviewFootJson(review)),
                    measurement::toJson(review.automatic), measurement::footMeasurementDefinitions(), o.editedRows);
            if (const auto mesh = foot_->mesh(side)) o.meshes.push_back(mesh->mesh);
        }
        return r;
    }
    r.kind = QStringLiteral("wound");
    const wound::WoundMeasurements& m = wound_->result()->measurements;
    if (!m.metric)
        r.notes << QStringLiteral("Relative shape only: no metric scale (%1). No value in mm, "
                                  "cm2 or cm3 is given.")
                       .arg(m.message);
    // Edited: the outline is the clinician's and the value differs from the pipeline's (the
    // review's own measure of the automatic outline is no edit).
    QJsonObject automatic = m.toJson();
    if (wound_->isEdited() && pipeline_)
        if (const auto a = std::dynamic_pointer_cast<const wound::WoundMeasurements>(
                pipeline_()->result(workflows::ids::kMeasure)))
            automatic = a->toJson();
    addRows(r, QStringLiteral("wound"), m.toJson(), automatic,
            measurement::woundMeasurementDefinitions(), o.editedRows);
    if (session) {
        const QJsonArray photos = session->json().value("capture").toObject().value("photos").toArray();
        if (!photos.isEmpty() && saved) {
            const QJsonValue p = photos.first();
            const QString file = p.isObject() ? p.toObject().value("file").toString() : p.toString();
            if (!file.isEmpty() && QDir(session->folder()).exists(file))
                r.photo = QDir(session->folder()).absoluteFilePath(file);
        }
    }
    if (!wound_->mask().isNull()) o.outlineMask = widgets::fromQImage(wound_->mask(), 1);
    if (const auto mesh = wound_->mesh()) o.meshes.push_back(mesh->mesh);
    return r;
}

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
    const report::SnapshotFunction snapshot = [this](const auto& meshes, const report::SnapshotView& v, int, int) {
        return widgets::fromQImage(viewSnapshot(meshes, v.direction, v.up), 4);
    };
    try {
        if (foot_) foot_->waitForRemeasure();  // the last drag's values
        report::ReportOptions o;
        o.anonymise = anonymise;
        o.overwrite = true;  // the file dialog already asked before replacing a file
        const exports::SessionRecord record = currentRecord(o);
        if (session && !session->folder().isEmpty()) {
            const report::ReportFollowUps f =
                recordsFollowUps(records_, *session, [this](const QString& m) { emit message(m); });
            o.followUps = f.series;
            o.followUpAsTable = f.asTable;
        }
        report::writeVisitReport(record, o, snapshot, pdfPath);
    } catch (const Error& e) {
        return e.message();
    }
    return {};
}

QString ReportController::printReportTo(QPrinter& printer) {
    const core::Session* session = sessions_->session();
    try {
        if (foot_) foot_->waitForRemeasure();
        report::ReportOptions o;
        const exports::SessionRecord record = currentRecord(o);
        const report::SnapshotFunction snapshot = [this](const auto& meshes, const report::SnapshotView& v, int, int) {
            return widgets::fromQImage(viewSnapshot(meshes, v.direction, v.up), 4);
        };
        if (session && !session->folder().isEmpty()) {
            const report::ReportFollowUps f =
                recordsFollowUps(records_, *session, [this](const QString& m) { emit message(m); });
            o.followUps = f.series;
            o.followUpAsTable = f.asTable;
        }
        report::paintVisitReport(printer, record, o, snapshot);
        emit message((printer.outputFormat() == QPrinter::PdfFormat
                          ? tr("Report printed to %1").arg(QDir::toNativeSeparators(printer.outputFileName()))
                          : tr("Report sent to the printer %1").arg(printer.printerName())) +
                     sourceNote());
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
    else emit message(tr("Report written to %1").arg(QDir::toNativeSeparators(path)) + sourceNote());
}

void ReportController::printReport() {
    try {
        report::ReportOptions o;
        currentRecord(o);  // something to print, before the print dialog
    } catch (const Error& e) {
        QMessageBox::warning(dialogParent_, tr("Print report"), e.message());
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
