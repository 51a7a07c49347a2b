#include "io/export/SessionRecord.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/JsonFile.h"
#include "core/SessionFiles.h"

namespace pedis::exports {
namespace {

QJsonObject readJson(const QString& path) {
    return core::readRequiredJsonObjectFile(
        path, QStringLiteral("rewrite it with 'pedis-cli run SESSION --out DIR'"));
}

void addRows(SessionRecord& r, const QString& group, const QJsonObject& values,
             const QList<measurement::MeasurementDefinition>& table) {
    for (const auto& d : table)
        if (values.value(d.key).isDouble()) r.rows.append(MeasurementRow{group, d, values.value(d.key).toDouble()});
}

}  // namespace

SessionRecord loadSessionRecord(const QString& sessionFolder, const QString& resultsFolder) {
    const QDir session(sessionFolder);
    if (!QFileInfo(sessionFolder).isDir() || !session.exists("session.json"))
        throw Error(QStringLiteral("'%1' is not a session folder (no session.json); give the folder "
                                   "of a visit's capture")
                        .arg(sessionFolder));
    const QJsonObject s = readJson(session.filePath("session.json"));
    SessionRecord r;
    r.folder = session.absolutePath();
    r.kind = s.value("kind").toString();
    r.sessionId = s.value("session_id").toString();
    const QJsonObject patient = s.value("patient").toObject(), visit = s.value("visit").toObject();
    r.patient = {s.value("patient_id").toString(), s.value("visit_id").toString(),
                 patient.value("name").toString(), patient.value("birth_date").toString(),
                 patient.value("sex").toString(), visit.value("date").toString()};
    if (!r.patient.birthDate.isEmpty() && !QDate::fromString(r.patient.birthDate, Qt::ISODate).isValid())
        throw Error(QStringLiteral("session.json: patient birth_date '%1' is not a date; write it "
                                   "as YYYY-MM-DD")
                        .arg(r.patient.birthDate));
    if (!r.patient.visitDate.isEmpty() && !QDate::fromString(r.patient.visitDate, Qt::ISODate).isValid())
        throw Error(QStringLiteral("session.json: visit date '%1' is not a date; write it as YYYY-MM-DD")
                        .arg(r.patient.visitDate));

    const QDir results(resultsFolder.isEmpty() ? core::files::resultsFolderOf(session.path())
                                               : resultsFolder);
    if (!core::files::holdsResults(results.path()))
        throw Error(QStringLiteral("'%1' holds no results (measurements.json or wound.json); run "
                                   "'pedis-cli run %2 --out %2/results' first")
                        .arg(results.path(), sessionFolder));
    r.resultsFolder = results.absolutePath();

    if (results.exists(core::files::kWound)) {
        r.kind = QStringLiteral("wound");
        const QJsonObject w = readJson(results.filePath(core::files::kWound));
        if (w.value("scale_source").toString() == QLatin1String("none"))
            r.notes << QStringLiteral("Relative shape only: no metric scale (%1). No value in mm, "
                                      "cm2 or cm3 is given.")
                           .arg(w.value("message").toString());
        addRows(r, QStringLiteral("wound"), w, measurement::woundMeasurementDefinitions());
        if (results.exists(core::files::kWoundMesh))
            r.meshFiles << results.absoluteFilePath(core::files::kWoundMesh);
        const QJsonArray photos = s.value("capture").toObject().value("photos").toArray();
        if (!photos.isEmpty()) {
            const QJsonValue p = photos.first();
            const QString file = p.isObject() ? p.toObject().value("file").toString() : p.toString();
            if (!file.isEmpty() && session.exists(file)) r.photo = session.absoluteFilePath(file);
        }
        // The outline the measurements come from: the clinician's edit when there is one.
        const QString edited = w.value("review").toObject().value("outline_mask").toString();
        if (!edited.isEmpty() && results.exists(edited))
            r.outlineMask = results.absoluteFilePath(edited);
        else if (session.exists(core::files::kAutomaticOutline))
            r.outlineMask = session.absoluteFilePath(core::files::kAutomaticOutline);
    } else {
        const QJsonObject m = readJson(results.filePath(core::files::kMeasurements));
        for (const QString foot : {QStringLiteral("left"), QStringLiteral("right")}) {
            if (!m.value(foot).isObject()) continue;
            // The values the clinician saw: a reviewed foot's reported values.
            addRows(r, foot, core::files::reportedFootValues(m.value(foot).toObject()),
                    measurement::footMeasurementDefinitions());
            for (const QString ext : {QStringLiteral("ply"), QStringLiteral("stl")})
                if (results.exists(core::files::footMeshFile(foot, ext))) {
                    r.meshFiles << results.absoluteFilePath(core::files::footMeshFile(foot, ext));
                    break;
                }
        }
        // The plausibility warnings written with the values (issue 19 part 6): a report or an
        // export of a flagged result says so.
        for (const auto& f : m.value("quality").toObject().value("flags").toArray())
            r.notes << QStringLiteral("Plausibility warning: %1").arg(f.toObject().value("message").toString());
        if (r.rows.isEmpty())
            throw Error(QStringLiteral("'%1' has no foot measurements; run 'pedis-cli run %2 --out "
                                       "%2/results' again")
                            .arg(results.filePath(core::files::kMeasurements), sessionFolder));
    }
    return r;
}

SessionRecord anonymised(const SessionRecord& record) {
    SessionRecord r = record;
    r.patient = PatientInfo{};
    r.patient.visitDate = record.patient.visitDate;  // a date alone identifies nobody
    r.sessionId.clear();
    r.anonymisedRecord = true;
    return r;
}

FollowUpSeries followUpFromJson(const QJsonObject& json) {
    FollowUpSeries s;
    s.label = json.value("label").toString();
    s.unit = json.value("unit").toString();
    const QJsonArray points = json.value("points").toArray();
    if (points.isEmpty())
        throw Error(QStringLiteral("follow-up series: no \"points\"; give [{\"date\": \"YYYY-MM-DD\", "
                                   "\"value\": number}, ...]"));
    for (const auto& v : points) {
        const QJsonObject p = v.toObject();
        const QDate d = QDate::fromString(p.value("date").toString(), Qt::ISODate);
        if (!d.isValid())
            throw Error(QStringLiteral("follow-up series: date '%1' is not YYYY-MM-DD")
                            .arg(p.value("date").toString()));
        if (!p.value("value").isDouble())
            throw Error(QStringLiteral("follow-up series: the value of %1 is not a number")
                            .arg(d.toString(Qt::ISODate)));
        s.dates.push_back(d);
        s.values.push_back(p.value("value").toDouble());
    }
    return s;
}

}  // namespace pedis::exports
