#pragma once
// Patient records: patients, visits, scans (a foot or wound capture, linking to its session
// folder), the measurements imported from the session's results, and notes. The same code and
// SQL run on SQLite (default, one file per user) and PostgreSQL (a clinic's shared database).
// Every write is one transaction. Nothing here logs patient names or identifiers, and error
// messages never quote them.
//
//   RecordsDb db(ConnectionSettings::sqlite("/home/me/records.sqlite"));  // created/migrated
//   Patient p = db.addPatient({.identifier = "MRN-1", .familyName = "Doe", .givenName = "J"});
//   Visit v = db.addVisit(p.id, QDate(2026, 1, 5));
//   Scan s = db.addScan(v.id, readSessionResults("/scans/visit-1"));
#include <QDate>
#include <QList>
#include <QString>
#include <optional>

#include "records/Connection.h"

namespace pedis::records {

struct Patient {
    QString id;          ///< internal id (UUID), stable
    QString identifier;  ///< the clinic's identifier (MRN); unique
    QString familyName;
    QString givenName;
    QString birthDate;   ///< YYYY-MM-DD or empty
    QString sex;         ///< free text as the clinic records it, may be empty
    int visitCount = 0;  ///< number of visits so far (the last visit's number)
    QString createdUtc, modifiedUtc;
};

struct Visit {
    QString id;
    QString patientId;
    int number = 0;  ///< 1, 2, ... in the order the visits were recorded, per patient
    QDate date;      ///< the day of the visit (local calendar day)
    QString createdUtc;
};

/// One measured value of a scan: wound metrics have side "", foot metrics "left" or "right".
/// Units are in the name and in `unit` (mm, mm2, mm3, deg).
struct Measurement {
    QString side;
    QString name;  ///< e.g. wound_area_mm2, foot_length_mm
    double value = 0;
    QString unit;
};

struct Scan {
    QString id;
    QString visitId;
    QString kind;           ///< "foot" or "wound"
    QString site;           ///< anatomical site, e.g. "left heel"; may be empty
    QString sessionFolder;  ///< absolute path of the session folder
    QString sessionId;      ///< session.json's session_id
    QString resultsFile;    ///< absolute path of the measurements.json / wound.json imported
    QString importedUtc;
    QList<Measurement> measurements;
};

struct Note {
    QString id;
    QString patientId;
    QString visitId;  ///< empty for a note about the patient
    QString createdUtc;
    QString text;
};

struct NewPatient {
    QString identifier, familyName, givenName, birthDate, sex;
};

class RecordsDb {
  public:
    /// Schema version this build writes; older databases are migrated when opened.
    static constexpr int kSchemaVersion = 2;

    /// Opens the database, creating the schema in an empty one and migrating an older one (in one
    /// transaction). SQLite: the file is created with mode 0600 in a folder created with 0700
    /// (the default data folder is always kept at 0700), WAL journal. Throws pedis::Error with
    /// what to do (unreachable server, wrong password, newer schema, not a database).
    explicit RecordsDb(const ConnectionSettings& settings);
    ~RecordsDb();
    RecordsDb(const RecordsDb&) = delete;
    RecordsDb& operator=(const RecordsDb&) = delete;

    const ConnectionSettings& settings() const { return settings_; }
    int schemaVersion() const;
    /// Versions applied so far, oldest first (the schema_version table).
    QList<int> schemaHistory() const;

    Patient addPatient(const NewPatient& p);
    /// Changes names, birth date and sex of `p.id` (identifier too, if still unique).
    void updatePatient(const Patient& p);
    /// By internal id or by the clinic's identifier. Throws when none matches (the message does
    /// not repeat what was searched for).
    Patient patient(const QString& idOrIdentifier) const;
    std::optional<Patient> findPatient(const QString& idOrIdentifier) const;
    /// Sorted by family name, given name, identifier.
    QList<Patient> patients() const;

    /// Adds a visit on `date`; its number is the patient's next one (safe with several writers).
    Visit addVisit(const QString& patientId, const QDate& date);
    Visit visit(const QString& visitId) const;
    /// Sorted by date, then number.
    QList<Visit> visits(const QString& patientId) const;

    /// Records a scan of `visitId` with its measurements (one transaction). `scan.id`,
    /// `visitId` and `importedUtc` are filled in.
    Scan addScan(const QString& visitId, Scan scan);
    /// Scans of a visit with their measurements, in the order they were added.
    QList<Scan> scans(const QString& visitId) const;

    Note addNote(const QString& patientId, const QString& visitId, const QString& text);
    /// Notes of a patient (all visits), oldest first.
    QList<Note> notes(const QString& patientId) const;

    /// For queries (FollowUp.cpp): the Qt SQL connection name.
    QString connectionName() const { return connection_; }

  private:
    void open();
    void createOrMigrate();
    ConnectionSettings settings_;
    QString connection_;
};

/// The internal id of a new row (UUID text, so both backends share one schema).
QString newId();
/// Current UTC time, ISO 8601 with milliseconds.
QString nowUtc();

}  // namespace pedis::records
