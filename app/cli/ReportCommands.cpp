// pedis-cli commands of the visit's report and standard exports (issue #7 parts 4-5):
//   pedis-cli report SESSION --out FILE.pdf [--anonymise] [--follow-up SERIES.json] [--results DIR]
//                    [--db FILE|postgresql://USER@HOST:PORT/DB [--patient ID] [--metric area]]
//   pedis-cli export measurements|fhir|dicom|mesh SESSION --out FILE|DIR [--format F] [--anonymise]
// `report` needs a QGuiApplication; cli_main.cpp creates one on the offscreen platform for it.
#include <vtkActor.h>
#include <vtkRenderer.h>

#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QUrl>

#include "CliCommands.h"
#include "OutputFolder.h"
#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/JsonFile.h"
#include "io/export/DicomExport.h"
#include "io/export/Exports.h"
#include "records/RecordsDb.h"
#include "records/SessionLink.h"
#include "render/OffscreenRenderer.h"
#include "render/SnapshotCamera.h"
#include "render/VtkConvert.h"
#include "report/Report.h"
#include "report/ReportFollowUp.h"

namespace pedis::cli {
namespace {

/// Headless snapshot through OSMesa: meshes in their own colours (grey when none), framed to fit.
io::RgbaImage renderHeadless(const std::vector<geometry::TriangleMesh>& meshes,
                             const report::SnapshotView& view, int w, int h) {
    render::OffscreenRenderer r(w, h);
    r.renderer()->SetBackground(0.16, 0.18, 0.22);
    for (const auto& m : meshes) r.renderer()->AddActor(render::makeMeshActor(m));
    render::frameForReport(r.renderer(), view.direction, view.up);  // as the GUI's report
    return r.render();
}

exports::SessionRecord recordFrom(const QCommandLineParser& p, const QString& cmd, int positional = 0) {
    if (p.positionalArguments().size() <= positional)
        throw UsageError_{QStringLiteral("%1: name the session folder (see 'pedis-cli %1 --help')").arg(cmd)};
    return exports::loadSessionRecord(p.positionalArguments().at(positional), p.value("results"));
}

/// --db: an SQLite file, or postgresql://USER@HOST[:PORT]/DATABASE (the password from
/// $PEDIS_PG_PASSWORD, PGPASSWORD or ~/.pgpass; one written in the URL is refused).
records::ConnectionSettings databaseFrom(const QString& spec) {
    if (!spec.startsWith("postgresql://") && !spec.startsWith("postgres://"))
        return records::ConnectionSettings::sqlite(spec);
    const QUrl url(spec, QUrl::StrictMode);
    const QString db = url.path().mid(1);
    if (!url.isValid() || url.host().isEmpty() || url.userName().isEmpty() || db.isEmpty() ||
        db.contains('/'))
        throw UsageError_{QStringLiteral("report: --db '%1' is not postgresql://USER@HOST:PORT/DATABASE")
                              .arg(url.toDisplayString(QUrl::RemovePassword))};
    if (!url.password().isEmpty())
        throw UsageError_{QStringLiteral("report: do not write the password in --db; set "
                                         "PEDIS_PG_PASSWORD or use ~/.pgpass")};
    return records::ConnectionSettings::postgres(url.host(), url.port(5432), db, url.userName());
}

int cmdReport(const QStringList& args) {
    QCommandLineParser p;
    p.addPositionalArgument("session", "The visit's session folder.");
    p.addOption({"out", "PDF file to write (an existing file is kept unless --overwrite).", "file.pdf"});
    p.addOption({"anonymise", "No name or identifier in the report."});
    p.addOption({"follow-up", "A series to plot: {\"label\", \"unit\", \"points\": [{\"date\", \"value\"}]}.", "series.json"});
    p.addOption({"results", "Folder of the result files (default SESSION/results, else SESSION).", "dir"});
    p.addOption({"db", "Plot the follow-up from the records: an SQLite file or postgresql://USER@HOST:PORT/DB.", "file|url"});
    p.addOption({"patient", "With --db: the patient (identifier or id); default: the patient the session is attached to.", "id"});
    p.addOption(
        {"metric",
         "With --db: plot only this metric: area, depth, volume or a stored metric name (default: "
         "wound area, depth and volume plots, or the foot measurements of both sides as a table).",
         "name"});
    p.addOption({"side", "With --db and a foot metric: left or right.", "side"});
    p.addOption({"overwrite", "Replace an existing PDF."});
    p.addOption({"json", "Print the pages and where each figure is (page fractions)."});
    parseOrThrow(p, "report", args);
    if (p.isSet("db") && p.isSet("follow-up"))
        throw UsageError_{QStringLiteral("report: give --follow-up or --db, not both")};
    for (const char* o : {"patient", "metric", "side"})
        if (p.isSet(o) && !p.isSet("db"))
            throw UsageError_{QStringLiteral("report: --%1 goes with --db").arg(o)};
    if (!p.isSet("out")) throw UsageError_{QStringLiteral("report: give --out FILE.pdf")};
    if (p.positionalArguments().size() != 1) throw UsageError_{QStringLiteral("report: name one session folder")};
    checkOutputFile(p.value("out"));  // before any work (issue 18)
    const exports::SessionRecord record = recordFrom(p, "report");
    report::ReportOptions o;
    o.anonymise = p.isSet("anonymise");
    o.overwrite = p.isSet("overwrite");
    if (p.isSet("follow-up"))
        o.followUps = {exports::followUpFromJson(core::readRequiredJsonObjectFile(
            p.value("follow-up"),
            QStringLiteral("give --follow-up a follow-up series (JSON: label, unit, points)")))};
    if (p.isSet("db")) {
        const records::RecordsDb db(databaseFrom(p.value("db")));
        QString patient = p.value("patient");
        if (patient.isEmpty()) {
            const auto link = records::scanOfSession(db, p.positionalArguments().first());
            if (!link)
                throw UsageError_{QStringLiteral("report: the session is not attached to a patient in "
                                                 "these records; give --patient ID")};
            patient = link->patientId;
        }
        if (p.isSet("metric")) {
            o.followUps = {
                report::followUpFromRecords(db, patient, p.value("metric"), p.value("side"))};
        } else {  // the metrics of the scan's kind: wound area, depth, volume; the foot's table
            const report::ReportFollowUps f = report::followUpsForKind(db, patient, record.kind);
            o.followUps = f.series;
            o.followUpAsTable = f.asTable;
        }
    }
    const report::ReportSummary s = report::writeVisitReport(record, o, renderHeadless, p.value("out"));
    if (p.isSet("json")) {
        QJsonArray figures;
        for (const auto& f : s.figures)
            figures.append(QJsonObject{{"what", f.what}, {"page", f.page},
                                       {"x", f.pageFraction.x()}, {"y", f.pageFraction.y()},
                                       {"width", f.pageFraction.width()}, {"height", f.pageFraction.height()}});
        printLine(QString::fromUtf8(QJsonDocument(QJsonObject{{"pdf", p.value("out")}, {"pages", s.pages},
                                                              {"figures", figures},
                                                              {"measurements", QJsonArray::fromStringList(s.measurementNames)}})
                                        .toJson(QJsonDocument::Indented)).trimmed());
    } else {
        printLine(QStringLiteral("report written to %1 (%2 page(s), %3 measurement(s))")
                      .arg(p.value("out")).arg(s.pages).arg(s.measurementNames.size()));
    }
    return Success;
}

int cmdExport(const QStringList& args) {
    QCommandLineParser p;
    p.addPositionalArgument("what", "measurements, fhir, dicom or mesh");
    p.addPositionalArgument("session", "The visit's session folder.");
    p.addOption({"out", "File to write (a folder for mesh).", "path"});
    p.addOption({"format", "measurements: csv or json; mesh: stl, ply or obj.", "f"});
    p.addOption({"anonymise", "Strip names and identifiers (patient, visit, session)."});
    p.addOption({"results", "Folder of the result files (default SESSION/results, else SESSION).", "dir"});
    p.addOption({"overwrite", "Replace existing files."});
    parseOrThrow(p, "export", args);
    const QStringList pos = p.positionalArguments();
    const QStringList kinds{"measurements", "fhir", "dicom", "mesh"};
    if (pos.size() != 2 || !kinds.contains(pos.first()))
        throw UsageError_{QStringLiteral("export: give one of %1 and a session folder, e.g. 'pedis-cli "
                                         "export fhir visit-1 --out visit-1.fhir.json'").arg(kinds.join(", "))};
    if (!p.isSet("out")) throw UsageError_{QStringLiteral("export %1: give --out").arg(pos.first())};
    if (pos.first() == "mesh") checkOutputFolder(p.value("out"));  // before any work (issue 18)
    else checkOutputFile(p.value("out"));
    const exports::SessionRecord record = recordFrom(p, "export", 1);
    exports::ExportOptions o;
    o.anonymise = p.isSet("anonymise");
    o.overwrite = p.isSet("overwrite");
    const QString what = pos.first(), out = p.value("out");
    QStringList written;
    if (what == "measurements") {
        const QString format = p.value("format").isEmpty() ? QFileInfo(out).suffix().toLower() : p.value("format");
        if (format == "csv") exports::writeExportFile(out, exports::measurementsCsv(record, o), o);
        else if (format == "json") exports::writeExportFile(out, exports::measurementsJson(record, o), o);
        else throw UsageError_{QStringLiteral("export measurements: --format csv or json (or an .csv/.json file name)")};
        written << out;
    } else if (what == "fhir") {
        exports::writeExportFile(out, exports::fhirObservationBundle(record, o), o);
        written << out;
    } else if (what == "dicom") {
        exports::writeDicomPhoto(record, out, o);
        written << out;
    } else {
        if (!p.isSet("format")) throw UsageError_{QStringLiteral("export mesh: give --format stl, ply or obj")};
        written = exports::exportMeshes(record, out, p.value("format"), o);
    }
    for (const QString& f : written) printLine(QStringLiteral("written: ") + f);
    return Success;
}

}  // namespace

QList<Command> reportCommands() {
    return {
        {"report", "PDF report of a visit: patient, 3D snapshots, measurements with definitions, wound photo and tissue.",
         "SESSION --out FILE.pdf [--anonymise] [--follow-up SERIES.json | --db FILE|URL [--patient ID] [--metric area]] "
         "[--results DIR] [--overwrite] [--json]", cmdReport},
        {"export", "Standard exports: measurements CSV/JSON, wound FHIR Observations, DICOM photo, meshes.",
         "measurements|fhir|dicom|mesh SESSION --out FILE|DIR [--format csv|json|stl|ply|obj] [--anonymise] "
         "[--results DIR] [--overwrite]", cmdExport},
    };
}

}  // namespace pedis::cli
