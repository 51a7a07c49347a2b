#include "records/RecordsDb.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSqlError>
#include <QUuid>
#include <algorithm>
#include <map>

#include "core/Error.h"
#include "records/Sql.h"

namespace pedis::records {

// --- sql helpers ---
namespace sql {

QSqlDatabase database(const QString& connection) {
    return QSqlDatabase::database(connection, false);
}

bool isSqlite(const QSqlDatabase& db) {
    return db.driverName() == QLatin1String("QSQLITE");
}

namespace {
QString firstLine(const QSqlError& e) {
    QString text = e.databaseText().isEmpty() ? e.driverText() : e.databaseText();
    text = text.section('\n', 0, 0).trimmed();
    return e.nativeErrorCode().isEmpty() ? text
                                         : QStringLiteral("%1 [%2]").arg(text, e.nativeErrorCode());
}
}  // namespace

QSqlQuery exec(const QSqlDatabase& db, const QString& what, const QString& statement,
               std::initializer_list<QVariant> values) {
    QSqlQuery q(db);
    q.setForwardOnly(true);
    // Statements without values run unprepared: PostgreSQL cannot PREPARE DDL.
    const bool ok = values.size() == 0 ? q.exec(statement) : [&] {
        if (!q.prepare(statement)) return false;
        // A null QString would bind as NULL: bind "" instead (NULL is an invalid QVariant).
        for (const QVariant& v : values)
            q.addBindValue(v.typeId() == QMetaType::QString && v.toString().isNull()
                               ? QVariant(QStringLiteral(""))
                               : v);
        return q.exec();
    }();
    if (!ok)
        throw Error(QStringLiteral("records: %1 failed: %2").arg(what, firstLine(q.lastError())));
    return q;
}

void transaction(const QSqlDatabase& db, const std::function<void()>& body) {
    QSqlQuery begin(db);
    if (!begin.exec(isSqlite(db) ? QStringLiteral("BEGIN IMMEDIATE") : QStringLiteral("BEGIN")))
        throw Error(QStringLiteral("records: cannot start a transaction: %1; the database may be "
                                   "busy or read-only")
                        .arg(firstLine(begin.lastError())));
    try {
        body();
    } catch (...) {
        QSqlQuery(db).exec(QStringLiteral("ROLLBACK"));
        throw;
    }
    QSqlQuery commit(db);
    if (!commit.exec(QStringLiteral("COMMIT"))) {
        const QString why = firstLine(commit.lastError());
        QSqlQuery(db).exec(QStringLiteral("ROLLBACK"));
        throw Error(QStringLiteral("records: saving failed and nothing was changed: %1").arg(why));
    }
}

}  // namespace sql

QString newId() {
    return QUuid::createUuid().toString(QUuid::WithoutBraces);
}
QString nowUtc() {
    return QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs);
}

namespace {

using sql::exec;

// The schema this build writes (version 2). Portable SQL: TEXT ids (UUIDs), ISO dates as TEXT,
// DOUBLE PRECISION values; both SQLite and PostgreSQL accept every statement as written.
const QStringList& schemaV2() {
    static const QStringList s = {
        "CREATE TABLE patients (id TEXT PRIMARY KEY, identifier TEXT NOT NULL UNIQUE, "
        "family_name TEXT NOT NULL, given_name TEXT NOT NULL, birth_date TEXT NOT NULL DEFAULT '', "
        "sex TEXT NOT NULL DEFAULT '', visit_count INTEGER NOT NULL DEFAULT 0, "
        "created_utc TEXT NOT NULL, modified_utc TEXT NOT NULL)",
        "CREATE TABLE visits (id TEXT PRIMARY KEY, patient_id TEXT NOT NULL REFERENCES "
        "patients(id), visit_date TEXT NOT NULL, created_utc TEXT NOT NULL, "
        "number INTEGER NOT NULL DEFAULT 0)",
        "CREATE UNIQUE INDEX visits_patient_number ON visits(patient_id, number)",
        "CREATE TABLE scans (id TEXT PRIMARY KEY, visit_id TEXT NOT NULL REFERENCES visits(id), "
        "kind TEXT NOT NULL CHECK (kind IN ('foot', 'wound')), session_folder TEXT NOT NULL, "
        "session_id TEXT NOT NULL, results_file TEXT NOT NULL, imported_utc TEXT NOT NULL, "
        "site TEXT NOT NULL DEFAULT '')",
        "CREATE TABLE measurements (id TEXT PRIMARY KEY, scan_id TEXT NOT NULL REFERENCES "
        "scans(id), name TEXT NOT NULL, value DOUBLE PRECISION NOT NULL, unit TEXT NOT NULL, "
        "side TEXT NOT NULL DEFAULT '')",
        "CREATE UNIQUE INDEX measurements_scan_side_name ON measurements(scan_id, side, name)",
        "CREATE TABLE notes (id TEXT PRIMARY KEY, patient_id TEXT NOT NULL REFERENCES "
        "patients(id), visit_id TEXT REFERENCES visits(id), created_utc TEXT NOT NULL, "
        "body TEXT NOT NULL)",
        "CREATE INDEX visits_patient ON visits(patient_id)",
        "CREATE INDEX scans_visit ON scans(visit_id)",
    };
    return s;
}

// Version 1 -> 2: visits get a per-patient number (patients.visit_count), the visit's free-text
// note moves into the notes table, scans get a site, foot measurements named "left_x"/"right_x"
// get a side column. Never edit a released migration; add the next one.
void migrate1to2(const QSqlDatabase& db) {
    exec(db, "migration 1->2",
         "ALTER TABLE patients ADD COLUMN visit_count INTEGER NOT NULL DEFAULT 0");
    exec(db, "migration 1->2", "ALTER TABLE visits ADD COLUMN number INTEGER NOT NULL DEFAULT 0");
    exec(db, "migration 1->2", "ALTER TABLE scans ADD COLUMN site TEXT NOT NULL DEFAULT ''");
    exec(db, "migration 1->2", "ALTER TABLE measurements ADD COLUMN side TEXT NOT NULL DEFAULT ''");
    exec(db, "migration 1->2",
         "CREATE TABLE notes (id TEXT PRIMARY KEY, patient_id TEXT NOT NULL REFERENCES "
         "patients(id), visit_id TEXT REFERENCES visits(id), created_utc TEXT NOT NULL, "
         "body TEXT NOT NULL)");
    // Number the visits per patient by date (then creation time, then id: deterministic).
    QSqlQuery q = exec(db, "migration 1->2",
                       "SELECT id, patient_id, note, created_utc FROM visits "
                       "ORDER BY patient_id, visit_date, created_utc, id");
    struct Row {
        QString id, patient, note, created;
    };
    QList<Row> rows;
    while (q.next())
        rows.append({q.value(0).toString(), q.value(1).toString(), q.value(2).toString(),
                     q.value(3).toString()});
    q.finish();
    std::map<QString, int> counts;
    for (const Row& r : rows) {
        const int n = ++counts[r.patient];
        exec(db, "migration 1->2", "UPDATE visits SET number = ? WHERE id = ?", {n, r.id});
        if (!r.note.trimmed().isEmpty())
            exec(db, "migration 1->2",
                 "INSERT INTO notes (id, patient_id, visit_id, created_utc, body) VALUES (?, ?, ?, "
                 "?, ?)",
                 {newId(), r.patient, r.id, r.created, r.note});
    }
    for (const auto& [patient, n] : counts)
        exec(db, "migration 1->2", "UPDATE patients SET visit_count = ? WHERE id = ?",
             {n, patient});
    exec(db, "migration 1->2", "ALTER TABLE visits DROP COLUMN note");
    QSqlQuery m = exec(db, "migration 1->2", "SELECT id, name FROM measurements ORDER BY id");
    QList<std::pair<QString, QString>> named;
    while (m.next()) named.append({m.value(0).toString(), m.value(1).toString()});
    m.finish();
    for (const auto& [id, name] : named)
        for (const QString side : {QStringLiteral("left"), QStringLiteral("right")})
            if (name.startsWith(side + "_"))
                exec(db, "migration 1->2",
                     "UPDATE measurements SET side = ?, name = ? WHERE id = ?",
                     {side, name.mid(side.size() + 1), id});
    exec(db, "migration 1->2",
         "CREATE UNIQUE INDEX visits_patient_number ON visits(patient_id, number)");
    exec(db, "migration 1->2",
         "CREATE UNIQUE INDEX measurements_scan_side_name ON measurements(scan_id, side, name)");
    exec(db, "migration 1->2", "CREATE INDEX visits_patient ON visits(patient_id)");
    exec(db, "migration 1->2", "CREATE INDEX scans_visit ON scans(visit_id)");
}

const std::map<int, void (*)(const QSqlDatabase&)>& migrations() {
    static const std::map<int, void (*)(const QSqlDatabase&)> m = {{1, migrate1to2}};
    return m;
}

bool hasTable(const QSqlDatabase& db, const QString& name) {
    return db.tables(QSql::Tables).contains(name, Qt::CaseInsensitive);
}

int currentVersion(const QSqlDatabase& db) {
    if (!hasTable(db, "schema_version")) return 0;
    QSqlQuery q = exec(db, "reading the schema version", "SELECT MAX(version) FROM schema_version");
    return q.next() ? q.value(0).toInt() : 0;
}

void ensurePrivateFolder(const QString& dir, bool enforce) {
    const QFileDevice::Permissions ownerOnly =
        QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner;
    QStringList missing;  // created here: owner only
    for (QString d = QDir::cleanPath(dir); !QFileInfo::exists(d); d = QFileInfo(d).path())
        missing.prepend(d);
    for (const QString& d : missing) {
        if (!QDir().mkdir(d) && !QFileInfo(d).isDir())
            throw Error(QStringLiteral("cannot create the records folder '%1'; check the path and "
                                       "that you may write there")
                            .arg(d));
        QFile::setPermissions(d, ownerOnly);
    }
    if (enforce) QFile::setPermissions(dir, ownerOnly);
}

void restrictToOwner(const QString& file) {
    if (QFileInfo::exists(file))
        QFile::setPermissions(file, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
}

Patient patientFrom(const QSqlQuery& q) {
    Patient p;
    p.id = q.value(0).toString();
    p.identifier = q.value(1).toString();
    p.familyName = q.value(2).toString();
    p.givenName = q.value(3).toString();
    p.birthDate = q.value(4).toString();
    p.sex = q.value(5).toString();
    p.visitCount = q.value(6).toInt();
    p.createdUtc = q.value(7).toString();
    p.modifiedUtc = q.value(8).toString();
    return p;
}
const char* kPatientColumns =
    "SELECT id, identifier, family_name, given_name, birth_date, sex, visit_count, created_utc, "
    "modified_utc FROM patients ";

Visit visitFrom(const QSqlQuery& q) {
    return Visit{q.value(0).toString(), q.value(1).toString(), q.value(2).toInt(),
                 QDate::fromString(q.value(3).toString(), Qt::ISODate), q.value(4).toString()};
}
const char* kVisitColumns = "SELECT id, patient_id, number, visit_date, created_utc FROM visits ";

void checkPatientFields(const QString& identifier, const QString& family,
                        const QString& birthDate) {
    if (identifier.trimmed().isEmpty())
        throw Error(QStringLiteral("a patient needs an identifier (the clinic's patient number)"));
    if (family.trimmed().isEmpty()) throw Error(QStringLiteral("a patient needs a family name"));
    if (!birthDate.isEmpty() && !QDate::fromString(birthDate, Qt::ISODate).isValid())
        throw Error(QStringLiteral("the birth date must be written YYYY-MM-DD"));
}

}  // namespace

RecordsDb::RecordsDb(const ConnectionSettings& settings)
    : settings_(settings), connection_(QStringLiteral("pedis-records-") + newId()) {
    try {
        open();
        createOrMigrate();
    } catch (...) {
        QSqlDatabase::removeDatabase(connection_);
        throw;
    }
}

RecordsDb::~RecordsDb() {
    {
        QSqlDatabase db = sql::database(connection_);
        if (db.isOpen()) db.close();
    }
    QSqlDatabase::removeDatabase(connection_);
}

void RecordsDb::open() {
    const bool sqlite = settings_.backend == ConnectionSettings::Backend::SQLite;
    const QString driver = sqlite ? QStringLiteral("QSQLITE") : QStringLiteral("QPSQL");
    if (!QSqlDatabase::isDriverAvailable(driver))
        throw Error(
            sqlite
                ? QStringLiteral("the Qt SQLite driver is missing; install libqt6sql6-sqlite")
                : QStringLiteral("the Qt PostgreSQL driver is missing; install libqt6sql6-psql"));
    QSqlDatabase db = QSqlDatabase::addDatabase(driver, connection_);
    if (sqlite) {
        const bool isDefault = settings_.sqlitePath.isEmpty();
        const QString path =
            QFileInfo(isDefault ? ConnectionSettings::defaultSqlitePath() : settings_.sqlitePath)
                .absoluteFilePath();
        settings_.sqlitePath = path;
        ensurePrivateFolder(QFileInfo(path).path(), isDefault);
        if (!QFileInfo::exists(path)) {
            QFile f(path);
            if (!f.open(QIODevice::WriteOnly, QFileDevice::ReadOwner | QFileDevice::WriteOwner))
                throw Error(QStringLiteral("cannot create the records database '%1': %2")
                                .arg(path, f.errorString()));
        }
        restrictToOwner(path);  // SQLite gives -wal and -shm the database file's mode
        db.setDatabaseName(path);
        db.setConnectOptions(QStringLiteral("QSQLITE_BUSY_TIMEOUT=30000"));
        if (!db.open())
            throw Error(QStringLiteral("cannot open the records database '%1': %2")
                            .arg(path, db.lastError().text()));
        QSqlQuery q(db);
        if (!q.exec("PRAGMA journal_mode=WAL") || !q.next() ||
            q.value(0).toString().toLower() != "wal")
            throw Error(QStringLiteral("'%1' is not a usable records database (%2); choose another "
                                       "file or restore it from a backup")
                            .arg(path, q.lastError().text().isEmpty()
                                           ? QStringLiteral("WAL journal refused")
                                           : q.lastError().text()));
        exec(db, "setting up the database", "PRAGMA foreign_keys=ON");
        exec(db, "setting up the database", "PRAGMA synchronous=FULL");
        restrictToOwner(path + "-wal");
        restrictToOwner(path + "-shm");
    } else {
        if (settings_.user.isEmpty())
            throw Error(
                QStringLiteral("PostgreSQL records need a user name (--pg-user, or "
                               "Settings > Records)"));
        db.setHostName(settings_.host);
        db.setPort(settings_.port);
        db.setDatabaseName(settings_.database);
        db.setUserName(settings_.user);
        if (!settings_.password.isEmpty())
            db.setPassword(settings_.password);
        else if (!settings_.passwordEnv.isEmpty() &&
                 qEnvironmentVariableIsSet(qPrintable(settings_.passwordEnv)))
            db.setPassword(qEnvironmentVariable(qPrintable(settings_.passwordEnv)));
        db.setConnectOptions(QStringLiteral("connect_timeout=%1")
                                 .arg(std::clamp(settings_.connectTimeout_s, 2, 600)));
        if (!db.open())
            throw Error(QStringLiteral("cannot connect to %1: %2; check the server address, the "
                                       "user and the password (%3, PGPASSWORD or ~/.pgpass)")
                            .arg(settings_.describe(),
                                 db.lastError().text().section('\n', 0, 0).trimmed(),
                                 settings_.passwordEnv));
        exec(db, "setting up the connection", "SET client_min_messages TO WARNING");
    }
}

void RecordsDb::createOrMigrate() {
    QSqlDatabase db = sql::database(connection_);
    try {
        sql::transaction(db, [&] {
            int version = currentVersion(db);
            if (version > kSchemaVersion)
                throw Error(
                    QStringLiteral("the records database has schema version %1, written by a "
                                   "newer Pedis; this version reads up to %2. Update Pedis "
                                   "on this workstation.")
                        .arg(version)
                        .arg(kSchemaVersion));
            if (version == kSchemaVersion) return;
            if (version == 0) {
                if (hasTable(db, "patients"))
                    throw Error(
                        QStringLiteral("the database holds tables but no schema_version; it "
                                       "is not a Pedis records database"));
                exec(db, "creating the schema",
                     "CREATE TABLE schema_version (version INTEGER NOT NULL, applied_utc TEXT NOT "
                     "NULL)");
                for (const QString& s : schemaV2()) exec(db, "creating the schema", s);
                exec(db, "creating the schema", "INSERT INTO schema_version VALUES (?, ?)",
                     {kSchemaVersion, nowUtc()});
                return;
            }
            for (; version < kSchemaVersion; ++version) {
                auto it = migrations().find(version);
                if (it == migrations().end())
                    throw Error(QStringLiteral("no migration from records schema %1").arg(version));
                it->second(db);
                exec(db, "migration", "INSERT INTO schema_version VALUES (?, ?)",
                     {version + 1, nowUtc()});
            }
        });
    } catch (const Error&) {
        // Another workstation may have created or migrated the schema at the same moment.
        if (currentVersion(db) != kSchemaVersion) throw;
    }
}

int RecordsDb::schemaVersion() const {
    return currentVersion(sql::database(connection_));
}

QList<int> RecordsDb::schemaHistory() const {
    QSqlQuery q = exec(sql::database(connection_), "reading the schema history",
                       "SELECT version FROM schema_version ORDER BY version");
    QList<int> v;
    while (q.next()) v << q.value(0).toInt();
    return v;
}

Patient RecordsDb::addPatient(const NewPatient& in) {
    checkPatientFields(in.identifier, in.familyName, in.birthDate);
    QSqlDatabase db = sql::database(connection_);
    Patient p{newId(),
              in.identifier.trimmed(),
              in.familyName.trimmed(),
              in.givenName.trimmed(),
              in.birthDate,
              in.sex.trimmed(),
              0,
              nowUtc(),
              {}};
    p.modifiedUtc = p.createdUtc;
    sql::transaction(db, [&] {
        QSqlQuery dup = exec(db, "checking the patient identifier",
                             "SELECT COUNT(*) FROM patients WHERE identifier = ?", {p.identifier});
        if (dup.next() && dup.value(0).toInt() > 0)
            throw Error(
                QStringLiteral("a patient with this identifier already exists; open that "
                               "patient instead ('pedis-cli records patient list')"));
        exec(db, "adding a patient",
             "INSERT INTO patients (id, identifier, family_name, given_name, birth_date, sex, "
             "visit_count, created_utc, modified_utc) VALUES (?, ?, ?, ?, ?, ?, 0, ?, ?)",
             {p.id, p.identifier, p.familyName, p.givenName, p.birthDate, p.sex, p.createdUtc,
              p.modifiedUtc});
    });
    return p;
}

void RecordsDb::updatePatient(const Patient& p) {
    checkPatientFields(p.identifier, p.familyName, p.birthDate);
    QSqlDatabase db = sql::database(connection_);
    sql::transaction(db, [&] {
        QSqlQuery dup = exec(db, "checking the patient identifier",
                             "SELECT COUNT(*) FROM patients WHERE identifier = ? AND id <> ?",
                             {p.identifier.trimmed(), p.id});
        if (dup.next() && dup.value(0).toInt() > 0)
            throw Error(
                QStringLiteral("another patient already has this identifier; nothing was changed"));
        QSqlQuery q = exec(db, "updating a patient",
                           "UPDATE patients SET identifier = ?, family_name = ?, given_name = ?, "
                           "birth_date = ?, sex = ?, modified_utc = ? WHERE id = ?",
                           {p.identifier.trimmed(), p.familyName.trimmed(), p.givenName.trimmed(),
                            p.birthDate, p.sex.trimmed(), nowUtc(), p.id});
        if (q.numRowsAffected() != 1)
            throw Error(QStringLiteral(
                "the patient to update is not in the records (deleted on another workstation?)"));
    });
}

std::optional<Patient> RecordsDb::findPatient(const QString& key) const {
    QSqlQuery q =
        exec(sql::database(connection_), "looking up a patient",
             QString(kPatientColumns) + "WHERE id = ? OR identifier = ? ORDER BY id", {key, key});
    if (!q.next()) return std::nullopt;
    return patientFrom(q);
}

Patient RecordsDb::patient(const QString& key) const {
    if (auto p = findPatient(key)) return *p;
    throw Error(
        QStringLiteral("no patient has the given id or identifier; 'pedis-cli records "
                       "patient list' lists them"));
}

QList<Patient> RecordsDb::patients() const {
    QSqlQuery q = exec(sql::database(connection_), "listing patients",
                       QString(kPatientColumns) + "ORDER BY family_name, given_name, identifier");
    QList<Patient> list;
    while (q.next()) list << patientFrom(q);
    return list;
}

Visit RecordsDb::addVisit(const QString& patientId, const QDate& date) {
    if (!date.isValid())
        throw Error(QStringLiteral("the visit date must be a valid date (YYYY-MM-DD)"));
    QSqlDatabase db = sql::database(connection_);
    Visit v{newId(), patientId, 0, date, nowUtc()};
    sql::transaction(db, [&] {
        // The UPDATE takes the patient's row lock (PostgreSQL) or the write lock (SQLite), so two
        // workstations adding visits at once get consecutive numbers.
        QSqlQuery u =
            exec(db, "numbering the visit",
                 "UPDATE patients SET visit_count = visit_count + 1 WHERE id = ?", {patientId});
        if (u.numRowsAffected() != 1)
            throw Error(QStringLiteral("the visit's patient is not in the records"));
        QSqlQuery n = exec(db, "numbering the visit",
                           "SELECT visit_count FROM patients WHERE id = ?", {patientId});
        if (!n.next()) throw Error(QStringLiteral("the visit's patient is not in the records"));
        v.number = n.value(0).toInt();
        exec(db, "adding a visit",
             "INSERT INTO visits (id, patient_id, number, visit_date, created_utc) VALUES (?, ?, "
             "?, ?, ?)",
             {v.id, v.patientId, v.number, date.toString(Qt::ISODate), v.createdUtc});
    });
    return v;
}

Visit RecordsDb::visit(const QString& visitId) const {
    QSqlQuery q = exec(sql::database(connection_), "looking up a visit",
                       QString(kVisitColumns) + "WHERE id = ?", {visitId});
    if (!q.next())
        throw Error(QStringLiteral("no visit has id '%1'; 'pedis-cli records timeline PATIENT' "
                                   "lists a patient's visits")
                        .arg(visitId));
    return visitFrom(q);
}

QList<Visit> RecordsDb::visits(const QString& patientId) const {
    QSqlQuery q = exec(sql::database(connection_), "listing visits",
                       QString(kVisitColumns) + "WHERE patient_id = ? ORDER BY visit_date, number",
                       {patientId});
    QList<Visit> list;
    while (q.next()) list << visitFrom(q);
    return list;
}

Scan RecordsDb::addScan(const QString& visitId, Scan scan) {
    if (scan.kind != "foot" && scan.kind != "wound")
        throw Error(QStringLiteral("a scan's kind must be foot or wound, not '%1'").arg(scan.kind));
    QSqlDatabase db = sql::database(connection_);
    scan.id = newId();
    scan.visitId = visitId;
    scan.importedUtc = nowUtc();
    sql::transaction(db, [&] {
        QSqlQuery v =
            exec(db, "checking the visit", "SELECT COUNT(*) FROM visits WHERE id = ?", {visitId});
        if (!v.next() || v.value(0).toInt() != 1)
            throw Error(QStringLiteral("no visit has id '%1'; add the visit first").arg(visitId));
        exec(db, "adding a scan",
             "INSERT INTO scans (id, visit_id, kind, site, session_folder, session_id, "
             "results_file, "
             "imported_utc) VALUES (?, ?, ?, ?, ?, ?, ?, ?)",
             {scan.id, visitId, scan.kind, scan.site, scan.sessionFolder, scan.sessionId,
              scan.resultsFile, scan.importedUtc});
        for (const Measurement& m : scan.measurements)
            exec(db, "adding a measurement",
                 "INSERT INTO measurements (id, scan_id, side, name, value, unit) VALUES (?, ?, ?, "
                 "?, ?, ?)",
                 {newId(), scan.id, m.side, m.name, m.value, m.unit});
    });
    return scan;
}

QList<Scan> RecordsDb::scans(const QString& visitId) const {
    QSqlDatabase db = sql::database(connection_);
    QSqlQuery q = exec(db, "listing scans",
                       "SELECT id, visit_id, kind, site, session_folder, session_id, results_file, "
                       "imported_utc FROM scans WHERE visit_id = ? ORDER BY imported_utc, id",
                       {visitId});
    QList<Scan> list;
    while (q.next())
        list << Scan{q.value(0).toString(), q.value(1).toString(), q.value(2).toString(),
                     q.value(3).toString(), q.value(4).toString(), q.value(5).toString(),
                     q.value(6).toString(), q.value(7).toString(), {}};
    for (Scan& s : list) {
        QSqlQuery m = exec(db, "reading measurements",
                           "SELECT side, name, value, unit FROM measurements WHERE scan_id = ? "
                           "ORDER BY side, name",
                           {s.id});
        while (m.next())
            s.measurements << Measurement{m.value(0).toString(), m.value(1).toString(),
                                          m.value(2).toDouble(), m.value(3).toString()};
    }
    return list;
}

Note RecordsDb::addNote(const QString& patientId, const QString& visitId, const QString& text) {
    if (text.trimmed().isEmpty()) throw Error(QStringLiteral("a note needs some text"));
    QSqlDatabase db = sql::database(connection_);
    Note n{newId(), patientId, visitId, nowUtc(), text};
    sql::transaction(db, [&] {
        QSqlQuery p = exec(db, "checking the patient", "SELECT COUNT(*) FROM patients WHERE id = ?",
                           {patientId});
        if (!p.next() || p.value(0).toInt() != 1)
            throw Error(QStringLiteral("the note's patient is not in the records"));
        if (!visitId.isEmpty()) {
            QSqlQuery v = exec(db, "checking the visit",
                               "SELECT COUNT(*) FROM visits WHERE id = ? AND patient_id = ?",
                               {visitId, patientId});
            if (!v.next() || v.value(0).toInt() != 1)
                throw Error(
                    QStringLiteral("visit '%1' is not a visit of this patient").arg(visitId));
        }
        exec(db, "adding a note",
             "INSERT INTO notes (id, patient_id, visit_id, created_utc, body) VALUES (?, ?, ?, ?, "
             "?)",
             {n.id, patientId,
              visitId.isEmpty() ? QVariant() : QVariant(visitId),
              n.createdUtc, text});
    });
    return n;
}

QList<Note> RecordsDb::notes(const QString& patientId) const {
    QSqlQuery q = exec(sql::database(connection_), "reading notes",
                       "SELECT id, patient_id, visit_id, created_utc, body FROM notes WHERE "
                       "patient_id = ? ORDER BY created_utc, id",
                       {patientId});
    QList<Note> list;
    while (q.next())
        list << Note{q.value(0).toString(), q.value(1).toString(), q.value(2).toString(),
                     q.value(3).toString(), q.value(4).toString()};
    return list;
}

}  // namespace pedis::records
