#pragma once
// Standard exports of a visit (issue #7 part 5), for the GUI and `pedis-cli export`:
// - meshes as STL/PLY/OBJ in mm (io/MeshIO);
// - measurements as CSV or JSON, each value with its unit and definition key;
// - wound measurements as an HL7 FHIR R4 Bundle of Observations with the LOINC codes of
//   domain.md (39126-8 length, 39125-0 width, 39127-6 depth, 89260-4 area; volume has none);
// - the wound photo as a DICOM VL Photographic Image (DicomExport.h).
// With ExportOptions::anonymise every name and identifier is left out (patient name, id, birth
// date, sex, visit id, session id); paths are never written. No existing file is replaced
// unless ExportOptions::overwrite.
//
//   SessionRecord r = loadSessionRecord("visit-1");
//   writeExportFile("visit-1.fhir.json", fhirObservationBundle(r, {}), {});
#include <QByteArray>
#include <QString>
#include <QStringList>

#include "io/export/SessionRecord.h"

namespace pedis::exports {

struct ExportOptions {
    bool anonymise = false;  ///< strip names and identifiers
    bool overwrite = false;  ///< replace existing files (the user confirmed)
};

/// Writes `bytes` atomically. Throws pedis::Error when `path` exists and !options.overwrite.
void writeExportFile(const QString& path, const QByteArray& bytes, const ExportOptions& options);

/// Columns: patient_id, visit_id, group, key, name, value, unit (RFC 4180, UTF-8, LF).
QByteArray measurementsCsv(const SessionRecord& record, const ExportOptions& options);
/// {"format": "pedis-measurements", "version": 1, "kind", "patient_id", "visit_id",
///  "session_id", "visit_date", "anonymised", "measurements": [{group, key, name, value, unit,
///  loinc, definition}]}; identifiers are absent when anonymised.
QByteArray measurementsJson(const SessionRecord& record, const ExportOptions& options);

/// A FHIR R4 Bundle (type collection) with one Observation per wound measurement. Throws
/// pedis::Error when the session is not a wound or has no metric values (no marker scale).
QByteArray fhirObservationBundle(const SessionRecord& record, const ExportOptions& options);

/// Copies the record's meshes into `dir` as <name>.<format> (stl, ply or obj; mm, same frame).
/// Returns the files written. Throws pedis::Error for an unknown format or no meshes.
QStringList exportMeshes(const SessionRecord& record, const QString& dir, const QString& format,
                         const ExportOptions& options);

/// A UID under the 2.25 root derived from `seed` (SHA-1, 128 bits): deterministic, and it
/// reveals nothing of the seed.
QString uidFromSeed(const QString& seed);

}  // namespace pedis::exports
