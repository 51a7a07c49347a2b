#pragma once
// What a visit's session folder holds for reports and exports: the patient header, the
// measurements with their definitions, the meshes, the wound photo and its outline. Read from
// session.json and the result files that `pedis-cli run SESSION --out DIR` writes
// (measurements.json, left.ply/right.ply for a foot scan; wound.json, wound_mesh.ply for a
// wound), by default in SESSION/results or SESSION itself.
//
//   SessionRecord r = loadSessionRecord("visits/2026-01-05");
//   if (options.anonymise) r = anonymised(r);
//   for (const MeasurementRow& m : r.rows) qDebug() << m.group << m.definition.name << m.value;
#include <QDate>
#include <QJsonObject>
#include <QList>
#include <QString>
#include <QStringList>
#include <vector>

#include "measurement/MeasurementDefinitions.h"

namespace pedis::exports {

/// The patient and visit fields of session.json: "patient_id", "visit_id" and the optional
/// objects "patient": {"name", "birth_date" (YYYY-MM-DD), "sex" (M, F, O)} and
/// "visit": {"date" (YYYY-MM-DD)}.
struct PatientInfo {
    QString patientId, visitId, name, birthDate, sex, visitDate;
    bool anonymous() const { return patientId.isEmpty() && name.isEmpty(); }
};

/// One reported value: `group` is "left", "right" (foot) or "wound".
struct MeasurementRow {
    QString group;
    measurement::MeasurementDefinition definition;
    double value = 0;  ///< in definition.unit
};

struct SessionRecord {
    QString folder;         ///< absolute session folder
    QString resultsFolder;  ///< absolute folder of the result files
    QString kind;           ///< session.json "kind": foot-rgbd, foot-color, wound, mesh
    QString sessionId;
    PatientInfo patient;
    bool anonymisedRecord = false;
    QList<MeasurementRow> rows;
    QStringList meshFiles;  ///< absolute paths, mm (foot: world frame; wound: camera_1 frame)
    QString photo;          ///< wound: the first photo (absolute), "" otherwise
    QString outlineMask;    ///< wound: photo-1 outline mask (255 inside), "" when none
    QStringList notes;      ///< facts the report must state (e.g. relative shape only)
    bool isWound() const { return kind == QLatin1String("wound"); }
};

/// Reads `sessionFolder`. `resultsFolder` empty: SESSION/results when it holds results, else
/// SESSION. Throws pedis::Error naming the folder when it is not a session or has no results
/// (and saying which command writes them).
SessionRecord loadSessionRecord(const QString& sessionFolder, const QString& resultsFolder = {});

/// The same record with every name and identifier removed (patient, visit, session id; paths
/// are never exported).
SessionRecord anonymised(const SessionRecord& record);

/// A measurement over visits, for the report's follow-up plot (filled from the records).
struct FollowUpSeries {
    QString label;  ///< e.g. "Wound area"
    QString unit;   ///< e.g. "cm2"
    std::vector<QDate> dates;
    std::vector<double> values;  ///< one per date, in `unit`
};
/// {"label", "unit", "points": [{"date": "YYYY-MM-DD", "value": v}, ...]}. Throws pedis::Error
/// saying what is wrong (no points, a bad date, a value that is not a number).
FollowUpSeries followUpFromJson(const QJsonObject& json);

}  // namespace pedis::exports
