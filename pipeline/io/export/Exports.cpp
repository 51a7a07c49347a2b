#include "io/export/Exports.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QUuid>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "io/MeshIO.h"

namespace pedis::exports {
namespace {

SessionRecord prepared(const SessionRecord& record, const ExportOptions& options) {
    return options.anonymise ? anonymised(record) : record;
}

QString csvField(const QString& s) {
    if (!s.contains(QLatin1Char(',')) && !s.contains(QLatin1Char('"')) && !s.contains(QLatin1Char('\n')))
        return s;
    return QLatin1Char('"') + QString(s).replace(QLatin1String("\""), QLatin1String("\"\"")) + QLatin1Char('"');
}

QString fullPrecision(double v) { return QString::number(v, 'g', 12); }

}  // namespace

void writeExportFile(const QString& path, const QByteArray& bytes, const ExportOptions& options) {
    if (QFileInfo::exists(path) && !options.overwrite)
        throw Error(QStringLiteral("'%1' exists and is kept; choose another file name or allow "
                                   "replacing it (--overwrite)")
                        .arg(path));
    writeFileAtomically(path, bytes);
}

QByteArray measurementsCsv(const SessionRecord& record, const ExportOptions& options) {
    const SessionRecord r = prepared(record, options);
    QString text = QStringLiteral("patient_id,visit_id,group,key,name,value,unit\n");
    for (const MeasurementRow& m : r.rows)
        text += QStringList{csvField(r.patient.patientId), csvField(r.patient.visitId), m.group,
                            m.definition.key, csvField(m.definition.name), fullPrecision(m.value),
                            m.definition.unit}
                    .join(QLatin1Char(',')) +
                QLatin1Char('\n');
    return text.toUtf8();
}

QByteArray measurementsJson(const SessionRecord& record, const ExportOptions& options) {
    const SessionRecord r = prepared(record, options);
    QJsonArray rows;
    for (const MeasurementRow& m : r.rows) {
        QJsonObject o{{"group", m.group}, {"key", m.definition.key}, {"name", m.definition.name},
                      {"value", m.value}, {"unit", m.definition.unit},
                      {"definition", m.definition.definition}};
        if (!m.definition.loinc.isEmpty()) o["loinc"] = m.definition.loinc;
        rows.append(o);
    }
    QJsonObject j{{"format", "pedis-measurements"}, {"version", 1}, {"kind", r.kind},
                  {"anonymised", r.anonymisedRecord}, {"measurements", rows}};
    if (!r.patient.visitDate.isEmpty()) j["visit_date"] = r.patient.visitDate;
    if (!r.anonymisedRecord) {
        j["patient_id"] = r.patient.patientId;
        j["visit_id"] = r.patient.visitId;
        j["session_id"] = r.sessionId;
    }
    if (!r.notes.isEmpty()) j["notes"] = QJsonArray::fromStringList(r.notes);
    return QJsonDocument(j).toJson(QJsonDocument::Indented);
}

QByteArray fhirObservationBundle(const SessionRecord& record, const ExportOptions& options) {
    const SessionRecord r = prepared(record, options);
    if (!r.isWound())
        throw Error(QStringLiteral("FHIR export: session '%1' is a %2 session; FHIR Observations are "
                                   "exported for wound sessions (use CSV or JSON for foot measurements)")
                        .arg(QDir(record.folder).dirName(), r.kind));
    if (r.rows.isEmpty())
        throw Error(QStringLiteral("FHIR export: the wound has no metric measurements (%1); photograph "
                                   "it with the printed marker so that values in mm and cm2 exist")
                        .arg(r.notes.join(QLatin1Char(' '))));
    // Resource ids: name-based UUIDs of the session id (one-way, so also when anonymised).
    const QString seed = (r.anonymisedRecord ? QStringLiteral("anonymous:") : QString()) + record.sessionId;
    const QUuid ns = QUuid::fromString(QStringLiteral("6f1d2a4e-8c39-4c5e-9a57-2f0b3e1d7c11"));
    QJsonArray entries;
    for (const MeasurementRow& m : r.rows) {
        const auto& d = m.definition;
        const QString id = QUuid::createUuidV5(ns, seed + QStringLiteral("/") + d.key).toString(QUuid::WithoutBraces);
        QJsonObject coding = d.loinc.isEmpty()
                                 ? QJsonObject{{"system", "urn:pedis:measurement"}, {"code", d.key},
                                               {"display", d.name}}
                                 : QJsonObject{{"system", "http://loinc.org"}, {"code", d.loinc},
                                               {"display", d.loincDisplay}};
        QJsonObject obs{
            {"resourceType", "Observation"},
            {"id", id},
            {"status", "final"},
            {"category",
             QJsonArray{QJsonObject{
                 {"coding", QJsonArray{QJsonObject{
                                {"system", "http://terminology.hl7.org/CodeSystem/observation-category"},
                                {"code", "exam"},
                                {"display", "Exam"}}}}}}},
            {"code", QJsonObject{{"coding", QJsonArray{coding}}, {"text", d.name}}},
            {"valueQuantity", QJsonObject{{"value", m.value}, {"unit", d.unit},
                                          {"system", "http://unitsofmeasure.org"}, {"code", d.unit}}},
            {"method", QJsonObject{{"text", "Pedis: two-photo 3D reconstruction with marker scale"}}},
            {"note", QJsonArray{QJsonObject{{"text", d.definition}}}},
        };
        if (!r.patient.visitDate.isEmpty()) obs["effectiveDateTime"] = r.patient.visitDate;
        if (!r.anonymisedRecord && !r.patient.patientId.isEmpty()) {
            QJsonObject subject{{"identifier", QJsonObject{{"value", r.patient.patientId}}}};
            if (!r.patient.name.isEmpty()) subject["display"] = r.patient.name;
            obs["subject"] = subject;
        }
        if (!r.anonymisedRecord && !r.patient.visitId.isEmpty())
            obs["identifier"] = QJsonArray{QJsonObject{{"system", "urn:pedis:visit"},
                                                       {"value", r.patient.visitId + "/" + d.key}}};
        entries.append(QJsonObject{{"fullUrl", QStringLiteral("urn:uuid:") + id}, {"resource", obs}});
    }
    const QJsonObject bundle{{"resourceType", "Bundle"}, {"type", "collection"}, {"entry", entries}};
    return QJsonDocument(bundle).toJson(QJsonDocument::Indented);
}

QStringList exportMeshes(const SessionRecord& record, const QString& dir, const QString& format,
                         const ExportOptions& options) {
    const QString ext = format.toLower();
    if (!io::meshExtensions().contains(ext))
        throw Error(QStringLiteral("mesh export: unknown format '%1'; choose one of %2")
                        .arg(format, io::meshExtensions().join(", ")));
    if (record.meshFiles.isEmpty())
        throw Error(QStringLiteral("mesh export: '%1' has no meshes; run the session's pipeline with "
                                   "--out first")
                        .arg(record.resultsFolder));
    if (!QDir().mkpath(dir))
        throw Error(QStringLiteral("cannot create the folder '%1'; check the path and that you may "
                                   "write there")
                        .arg(dir));
    QStringList written;
    for (const QString& file : record.meshFiles) {
        const QString target = QDir(dir).filePath(QFileInfo(file).completeBaseName() + '.' + ext);
        if (QFileInfo::exists(target) && !options.overwrite)
            throw Error(QStringLiteral("'%1' exists and is kept; choose another folder or allow "
                                       "replacing it (--overwrite)")
                            .arg(target));
        io::writeMesh(io::readMesh(file), target);
        written << target;
    }
    return written;
}

QString uidFromSeed(const QString& seed) {
    const QByteArray h = QCryptographicHash::hash(seed.toUtf8(), QCryptographicHash::Sha1).left(16);
    // 128-bit big-endian integer to decimal by repeated division.
    std::vector<unsigned> n(h.begin(), h.end());
    for (auto& b : n) b &= 0xFFu;
    QString digits;
    bool nonZero = true;
    while (nonZero) {
        unsigned rem = 0;
        nonZero = false;
        for (auto& b : n) {
            const unsigned cur = rem * 256 + b;
            b = cur / 10;
            rem = cur % 10;
            nonZero = nonZero || b != 0;
        }
        digits.prepend(QChar('0' + int(rem)));
    }
    return QStringLiteral("2.25.") + digits;
}

}  // namespace pedis::exports
