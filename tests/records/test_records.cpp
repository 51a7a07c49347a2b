// Patient records on the backend chosen by PEDIS_TEST_BACKEND (sqlite or postgres): create,
// read, update; session import; migrations from schema 1; two connections writing at once;
// the follow-up series; no patient data in logs or messages; the records CLI.
#include <sys/stat.h>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSet>
#include <QSettings>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QtTest>
#include <atomic>
#include <functional>
#include <thread>
#include <tuple>

#include "RecordsTestUtil.h"
#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/Session.h"
#include "measurement/FootMeasurement.h"
#include "records/FollowUp.h"
#include "records/RecordsDb.h"
#include "records/SessionImport.h"
#include "wound/WoundData.h"

using namespace pedis;
using namespace pedis::records;

namespace {

QStringList gMessages;  // everything logged while a test runs
void captureMessages(QtMsgType, const QMessageLogContext&, const QString& msg) {
    gMessages << msg;
}

/// A wound session folder with a wound.json as the wound pipeline writes it.
QString woundSession(const QTemporaryDir& tmp, const QString& name, double area_cm2,
                     double depth_mm, double volume_cm3) {
    const QString dir = tmp.filePath(name);
    core::Session::create("wound").save(dir);
    wound::WoundMeasurements m;
    m.metric = true;
    m.area_cm2 = area_cm2;
    m.maxDepth_mm = depth_mm;
    m.volume_cm3 = volume_cm3;
    m.length_mm = 40;
    m.width_mm = 25;
    m.perimeter_mm = 110;
    writeFileAtomically(dir + "/wound.json", QJsonDocument(m.toJson()).toJson());
    return dir;
}

/// A foot session folder with measurements.json for both feet (the RGB-D pipeline's schema).
QString footSession(const QTemporaryDir& tmp, const QString& name, double leftLength,
                    double rightLength) {
    const QString dir = tmp.filePath(name);
    core::Session::create("foot-rgbd").save(dir);
    QJsonObject j{{"units", "mm"}};
    for (const auto& [side, length] :
         {std::pair{QString("left"), leftLength}, std::pair{QString("right"), rightLength}}) {
        measurement::FootMeasurements m;
        m.footLength_mm = length;
        m.footWidth_mm = 95;
        m.ballGirth.convex_mm = 240;
        m.ballGirth.section_mm = 238;
        j[side] = measurement::toJson(m);
    }
    writeFileAtomically(dir + "/measurements.json", QJsonDocument(j).toJson());
    return dir;
}

int modeBits(const QString& path) {
    struct stat st;
    return ::stat(QFile::encodeName(path).constData(), &st) == 0 ? int(st.st_mode & 0777) : -1;
}

int count(const RecordsDb& db, const QString& statement) {
    QSqlQuery q(QSqlDatabase::database(db.connectionName()));
    if (!q.exec(statement) || !q.next()) qFatal("query failed: %s", qPrintable(statement));
    return q.value(0).toInt();
}

}  // namespace

class TestRecords : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    int dbCounter_ = 0;
    ConnectionSettings fresh() {
        return test::freshDatabase(QStringLiteral("pedis_t%1").arg(++dbCounter_), tmp_);
    }

  private slots:
    void initTestCase() {
        PEDIS_REQUIRE_BACKEND();
        qInfo() << "backend:" << (test::usePostgres() ? "PostgreSQL" : "SQLite");
    }

    void connectionSettings() {
        const QString ini = tmp_.filePath("prefs.ini");
        {
            QSettings prefs(ini, QSettings::IniFormat);
            ConnectionSettings::parsePostgres("db.clinic:5433/pedis", "nurse1").toSettings(prefs);
        }
        QSettings prefs(ini, QSettings::IniFormat);
        const ConnectionSettings back = ConnectionSettings::fromSettings(prefs);
        QCOMPARE(back.backend, ConnectionSettings::Backend::PostgreSQL);
        QCOMPARE(back.host, QString("db.clinic"));
        QCOMPARE(back.port, 5433);
        QCOMPARE(back.database, QString("pedis"));
        QCOMPARE(back.user, QString("nurse1"));
        QCOMPARE(back.passwordEnv, QString("PEDIS_PG_PASSWORD"));
        for (const QString& key : prefs.allKeys())
            QVERIFY2(!key.contains("password", Qt::CaseInsensitive) || key.endsWith("password_env"),
                     qPrintable(key));
        QCOMPARE(ConnectionSettings::parsePostgres("h/db", "u").port, 5432);
        QVERIFY_THROWS_EXCEPTION(Error, ConnectionSettings::parsePostgres("h:99999/db", "u"));
        QVERIFY_THROWS_EXCEPTION(Error, ConnectionSettings::parsePostgres("nohost", "u"));
        prefs.setValue("records/backend", "oracle");
        QVERIFY_THROWS_EXCEPTION(Error, ConnectionSettings::fromSettings(prefs));
        QVERIFY(ConnectionSettings::defaultSqlitePath().endsWith("/records.sqlite"));
    }

    void createReadUpdate() {
        RecordsDb db(fresh());
        QCOMPARE(db.schemaVersion(), RecordsDb::kSchemaVersion);
        const Patient p = db.addPatient({"MRN-0001", "Durand", "Alice", "1950-03-02", "F"});
        QVERIFY(!p.id.isEmpty());
        Patient back = db.patient("MRN-0001");
        QCOMPARE(back.id, p.id);
        QCOMPARE(back.familyName, QString("Durand"));
        QCOMPARE(back.birthDate, QString("1950-03-02"));
        QCOMPARE(db.patient(p.id).identifier, QString("MRN-0001"));
        back.givenName = "Alicia";
        back.identifier = "MRN-0001b";
        db.updatePatient(back);
        QCOMPARE(db.patient(p.id).givenName, QString("Alicia"));
        QVERIFY(!db.findPatient("MRN-0001"));
        QVERIFY_THROWS_EXCEPTION(Error, db.addPatient({"MRN-0001b", "Other", "", "", ""}));
        QVERIFY_THROWS_EXCEPTION(Error, db.addPatient({"MRN-2", "X", "", "02/03/1950", ""}));
        QVERIFY_THROWS_EXCEPTION(Error, db.patient("nobody"));
        db.addPatient({"MRN-0002", "Bernard", "Bob", "", ""});
        QCOMPARE(db.patients().size(), 2);
        QCOMPARE(db.patients().first().familyName, QString("Bernard"));  // sorted by name

        const Visit v1 = db.addVisit(p.id, QDate(2026, 1, 5));
        const Visit v2 = db.addVisit(p.id, QDate(2026, 1, 19));
        QCOMPARE(v1.number, 1);
        QCOMPARE(v2.number, 2);
        QCOMPARE(db.patient(p.id).visitCount, 2);
        QCOMPARE(db.visits(p.id).size(), 2);
        QCOMPARE(db.visit(v2.id).date, QDate(2026, 1, 19));
        db.addNote(p.id, v1.id, "dressing changed");
        db.addNote(p.id, {}, "diabetic, type 2");
        QCOMPARE(db.notes(p.id).size(), 2);
        QVERIFY_THROWS_EXCEPTION(Error, db.addNote(p.id, "no-such-visit", "x"));
        QVERIFY_THROWS_EXCEPTION(Error, db.addVisit("no-such-patient", QDate(2026, 1, 1)));
    }

    void scanImport() {
        RecordsDb db(fresh());
        const Patient p = db.addPatient({"MRN-10", "Costa", "Carla", "", ""});
        const Visit v = db.addVisit(p.id, QDate(2026, 2, 1));
        const Scan w = db.addScan(
            v.id,
            readSessionResults(woundSession(tmp_, "w-import", 12.5, 4.2, 1.8), {}, "left heel"));
        const Scan f =
            db.addScan(v.id, readSessionResults(footSession(tmp_, "f-import", 251.0, 252.5)));
        const QList<Scan> scans = db.scans(v.id);
        QCOMPARE(scans.size(), 2);
        const Scan& wb = scans[0].id == w.id ? scans[0] : scans[1];
        const Scan& fb = scans[0].id == f.id ? scans[0] : scans[1];
        QCOMPARE(wb.kind, QString("wound"));
        QCOMPARE(wb.site, QString("left heel"));
        QVERIFY(wb.sessionFolder.endsWith("w-import"));
        QVERIFY(!wb.sessionId.isEmpty());
        const auto value = [](const Scan& s, const QString& side, const QString& name) {
            for (const Measurement& m : s.measurements)
                if (m.side == side && m.name == name) return m.value;
            return -1.0;
        };
        QCOMPARE(value(wb, "", "wound_area_mm2"), 1250.0);    // 12.5 cm2
        QCOMPARE(value(wb, "", "wound_volume_mm3"), 1800.0);  // 1.8 cm3
        QCOMPARE(value(wb, "", "wound_depth_mm"), 4.2);
        QCOMPARE(fb.kind, QString("foot"));
        QCOMPARE(value(fb, "left", "foot_length_mm"), 251.0);
        QCOMPARE(value(fb, "right", "foot_length_mm"), 252.5);
        QCOMPARE(value(fb, "right", "ball_girth_section_mm"), 238.0);

        // Clear refusals; nothing recorded for them.
        QTemporaryDir empty;
        QVERIFY_THROWS_EXCEPTION(Error, readSessionResults(empty.path()));
        const QString noResults = tmp_.filePath("no-results");
        core::Session::create("wound").save(noResults);
        try {
            readSessionResults(noResults);
            QFAIL("a session without wound.json must be refused");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("wound.json") && e.message().contains("run"),
                     qPrintable(e.message()));
        }
        const QString relative = tmp_.filePath("relative");
        core::Session::create("wound").save(relative);
        wound::WoundMeasurements m;
        m.message = "no marker";
        writeFileAtomically(relative + "/wound.json", QJsonDocument(m.toJson()).toJson());
        QVERIFY_THROWS_EXCEPTION(Error, readSessionResults(relative));
        QVERIFY_THROWS_EXCEPTION(
            Error,
            db.addScan("no-such-visit", readSessionResults(woundSession(tmp_, "w2", 1, 1, 1))));
        QCOMPARE(count(db, "SELECT COUNT(*) FROM scans"), 2);
    }

    void migrationFromVersion1() {
        const ConnectionSettings s = fresh();
        {
            // A version-1 database as Pedis 0.1 wrote it, built by hand.
            QSqlDatabase raw =
                QSqlDatabase::addDatabase(test::usePostgres() ? "QPSQL" : "QSQLITE", "v1");
            if (test::usePostgres()) {
                raw.setHostName(s.host);
                raw.setPort(s.port);
                raw.setUserName(s.user);
                raw.setPassword(qEnvironmentVariable("PEDIS_TEST_PG_PASSWORD"));
                raw.setDatabaseName(s.database);
            } else {
                raw.setDatabaseName(s.sqlitePath);
            }
            QVERIFY(raw.open());
            QSqlQuery q(raw);
            for (const char* st : {
                     "CREATE TABLE schema_version (version INTEGER NOT NULL, applied_utc TEXT NOT "
                     "NULL)",
                     "INSERT INTO schema_version VALUES (1, '2025-06-01T10:00:00Z')",
                     "CREATE TABLE patients (id TEXT PRIMARY KEY, identifier TEXT NOT NULL UNIQUE, "
                     "family_name TEXT NOT NULL, given_name TEXT NOT NULL, birth_date TEXT NOT "
                     "NULL DEFAULT '', "
                     "sex TEXT NOT NULL DEFAULT '', created_utc TEXT NOT NULL, modified_utc TEXT "
                     "NOT NULL)",
                     "CREATE TABLE visits (id TEXT PRIMARY KEY, patient_id TEXT NOT NULL "
                     "REFERENCES patients(id), "
                     "visit_date TEXT NOT NULL, note TEXT, created_utc TEXT NOT NULL)",
                     "CREATE TABLE scans (id TEXT PRIMARY KEY, visit_id TEXT NOT NULL REFERENCES "
                     "visits(id), "
                     "kind TEXT NOT NULL CHECK (kind IN ('foot', 'wound')), session_folder TEXT "
                     "NOT NULL, "
                     "session_id TEXT NOT NULL, results_file TEXT NOT NULL, imported_utc TEXT NOT "
                     "NULL)",
                     "CREATE TABLE measurements (id TEXT PRIMARY KEY, scan_id TEXT NOT NULL "
                     "REFERENCES scans(id), "
                     "name TEXT NOT NULL, value DOUBLE PRECISION NOT NULL, unit TEXT NOT NULL)",
                     "INSERT INTO patients VALUES ('p1', 'MRN-77', 'Eriksen', 'Eva', '', '', 't', "
                     "'t')",
                     "INSERT INTO visits VALUES ('v2', 'p1', '2025-07-01', 'healing well', "
                     "'2025-07-01T09:00:00Z')",
                     "INSERT INTO visits VALUES ('v1', 'p1', '2025-06-03', '', "
                     "'2025-06-03T09:00:00Z')",
                     "INSERT INTO scans VALUES ('s1', 'v1', 'foot', '/scans/a', 'sa', "
                     "'/scans/a/measurements.json', 't')",
                     "INSERT INTO scans VALUES ('s2', 'v2', 'wound', '/scans/b', 'sb', "
                     "'/scans/b/wound.json', 't')",
                     "INSERT INTO measurements VALUES ('m1', 's1', 'left_foot_length_mm', 250.5, "
                     "'mm')",
                     "INSERT INTO measurements VALUES ('m2', 's1', 'right_foot_length_mm', 251.5, "
                     "'mm')",
                     "INSERT INTO measurements VALUES ('m3', 's2', 'wound_area_mm2', 900, 'mm2')",
                 })
                QVERIFY2(q.exec(st), qPrintable(q.lastError().text()));
            raw.close();
        }
        QSqlDatabase::removeDatabase("v1");
        RecordsDb db(s);
        QCOMPARE(db.schemaVersion(), 2);
        QCOMPARE(db.schemaHistory(), (QList<int>{1, 2}));
        const Patient p = db.patient("MRN-77");
        QCOMPARE(p.visitCount, 2);
        const QList<Visit> visits = db.visits(p.id);
        QCOMPARE(visits.size(), 2);
        QCOMPARE(visits[0].id, QString("v1"));  // numbered by date
        QCOMPARE(visits[0].number, 1);
        QCOMPARE(visits[1].number, 2);
        const QList<Note> notes = db.notes(p.id);
        QCOMPARE(notes.size(), 1);
        QCOMPARE(notes[0].text, QString("healing well"));
        QCOMPARE(notes[0].visitId, QString("v2"));
        const Scan foot = db.scans("v1").first();
        QCOMPARE(foot.site, QString());
        QCOMPARE(foot.measurements.size(), 2);
        QCOMPARE(foot.measurements[0].side, QString("left"));
        QCOMPARE(foot.measurements[0].name, QString("foot_length_mm"));
        QCOMPARE(series(db, p.id, "foot_length_mm", "right").points.first().value, 251.5);
        QCOMPARE(series(db, p.id, "wound_area_mm2").points.first().value, 900.0);
        // The migrated database takes new rows like a new one.
        const Visit v3 = db.addVisit(p.id, QDate(2025, 8, 1));
        QCOMPARE(v3.number, 3);
        // Opening again does not migrate twice.
        RecordsDb again(s);
        QCOMPARE(again.schemaHistory(), (QList<int>{1, 2}));
    }

    void newerSchemaIsRefused() {
        const ConnectionSettings s = fresh();
        {
            RecordsDb db(s);
            QSqlQuery q(QSqlDatabase::database(db.connectionName()));
            QVERIFY(q.exec("INSERT INTO schema_version VALUES (99, 'x')"));
        }
        try {
            RecordsDb db(s);
            QFAIL("a newer schema must be refused");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("newer Pedis"), qPrintable(e.message()));
        }
    }

    void sqliteFileIsPrivate() {
        if (test::usePostgres()) QSKIP("SQLite only: file modes");
        const QString path = tmp_.filePath("private/sub/records.sqlite");
        {
            RecordsDb db(ConnectionSettings::sqlite(path));
            db.addPatient({"MRN-P", "Private", "", "", ""});
            for (const QString f : {path, path + "-wal", path + "-shm"}) {
                QVERIFY2(QFileInfo::exists(f), qPrintable(f));
                QCOMPARE(modeBits(f), 0600);
            }
            QCOMPARE(modeBits(tmp_.filePath("private")), 0700);  // created by RecordsDb
            QCOMPARE(modeBits(tmp_.filePath("private/sub")), 0700);
            QSqlQuery q(QSqlDatabase::database(db.connectionName()));
            QVERIFY(q.exec("PRAGMA journal_mode") && q.next());
            QCOMPARE(q.value(0).toString(), QString("wal"));
        }
        // Not a database: a clear message, and the file is left as it was.
        const QString bogus = tmp_.filePath("bogus.sqlite");
        writeFileAtomically(bogus, QByteArray(4096, 'x'));
        try {
            RecordsDb db(ConnectionSettings::sqlite(bogus));
            QFAIL("a file that is not a database must be refused");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("not a usable records database"),
                     qPrintable(e.message()));
        }
        QCOMPARE(readWholeFile(bogus), QByteArray(4096, 'x'));
    }

    void twoConnectionsWritingAtOnce() {
        const ConnectionSettings s = fresh();
        QString patientId;
        {
            RecordsDb db(s);
            patientId = db.addPatient({"MRN-C", "Concurrent", "", "", ""}).id;
        }
        const QString session = footSession(tmp_, "f-conc", 250, 251);
        const Scan scan = readSessionResults(session);
        constexpr int kPerWriter = 25;
        std::atomic<int> failures{0};
        QStringList errors[2];
        const auto writer = [&](int w) {
            try {
                RecordsDb db(s);  // its own connection
                for (int i = 0; i < kPerWriter; ++i) {
                    const Visit v = db.addVisit(patientId, QDate(2026, 3, 1).addDays(i));
                    db.addScan(v.id, scan);
                    db.addNote(patientId, v.id, QStringLiteral("writer %1 visit %2").arg(w).arg(i));
                }
            } catch (const std::exception& e) {
                errors[w] << QString::fromUtf8(e.what());
                ++failures;
            }
        };
        std::thread a(writer, 0), b(writer, 1);
        a.join();
        b.join();
        QVERIFY2(failures == 0, qPrintable(errors[0].join("; ") + errors[1].join("; ")));
        RecordsDb db(s);
        const QList<Visit> visits = db.visits(patientId);
        QCOMPARE(visits.size(), 2 * kPerWriter);
        QSet<int> numbers;
        for (const Visit& v : visits) numbers.insert(v.number);
        QCOMPARE(numbers.size(), 2 * kPerWriter);  // unique ...
        QCOMPARE(*std::max_element(numbers.begin(), numbers.end()),
                 2 * kPerWriter);  // ... and 1..N
        QCOMPARE(db.patient(patientId).visitCount, 2 * kPerWriter);
        QCOMPARE(count(db, "SELECT COUNT(*) FROM scans"), 2 * kPerWriter);
        QCOMPARE(count(db, "SELECT COUNT(*) FROM measurements"),
                 2 * kPerWriter * int(scan.measurements.size()));
        QCOMPARE(db.notes(patientId).size(), 2 * kPerWriter);
    }

    void followUpSeries() {
        RecordsDb db(fresh());
        const Patient p = db.addPatient({"MRN-F", "Fischer", "Franz", "", ""});
        struct V {
            int day;
            double area_cm2, depth, volume;
        };
        const QList<V> plan = {{0, 20.0, 6.0, 4.0},
                               {14, 16.0, 5.0, 3.0},
                               {27, 11.0, 4.0, 2.0},
                               {30, 10.0, 3.5, 1.5},
                               {56, 4.0, 1.0, 0.5}};
        const QDate d0(2026, 1, 5);
        QStringList visitIds;
        for (const V& v : plan) {
            const Visit vis = db.addVisit(p.id, d0.addDays(v.day));
            visitIds << vis.id;
            db.addScan(vis.id,
                       readSessionResults(woundSession(tmp_, QStringLiteral("fu-%1").arg(v.day),
                                                       v.area_cm2, v.depth, v.volume)));
        }
        // A second scan at the last visit replaces the first one's value in the series.
        db.addScan(visitIds.last(),
                   readSessionResults(woundSession(tmp_, "fu-56b", 3.0, 1.0, 0.4)));
        const Series s = series(db, p.id, "wound_area_mm2");
        QCOMPARE(s.unit, QString("mm2"));
        QCOMPARE(s.points.size(), 5);
        QCOMPARE(s.points[1].day, 14);
        QCOMPARE(s.points[4].value, 300.0);
        QVERIFY(!s.points[0].changeFromPreviousPct);
        QCOMPARE(*s.points[1].changeFromPreviousPct, -20.0);  // 2000 -> 1600
        QCOMPARE(*s.points[2].changeFromBaselinePct, -45.0);  // 2000 -> 1100
        QVERIFY(qAbs(*s.points[3].changeFromPreviousPct - (-100.0 / 11.0)) < 1e-9);
        QVERIFY(s.areaReduction4w && s.areaReduction4w->available);
        QCOMPARE(s.areaReduction4w->day, 27);  // |27 - 28| < |30 - 28|
        QCOMPARE(s.areaReduction4w->reductionPct, 45.0);
        QVERIFY(s.areaReduction4w->meetsThreshold);
        const QJsonObject j = toJson(s);
        QCOMPARE(j["area_reduction_4_weeks"].toObject()["reduction_pct"].toDouble(), 45.0);
        QCOMPARE(j["points"].toArray().size(), 5);
        QCOMPARE(series(db, p.id, "wound_volume_mm3").points[0].value, 4000.0);
        QCOMPARE(series(db, p.id, "wound_depth_mm").points[2].value, 4.0);
        QVERIFY(!series(db, p.id, "wound_depth_mm").areaReduction4w);

        const Timeline t = timeline(db, "MRN-F");
        QCOMPARE(t.visits.size(), 5);
        QCOMPARE(t.visits.last().scans.size(), 2);
        QCOMPARE(toJson(t)["visits"].toArray().size(), 5);
        QVERIFY(!toJson(t, false)["patient"].toObject().contains("family_name"));

        const VisitComparison c = compareVisits(db, visitIds[0], visitIds[2]);
        bool found = false;
        for (const ComparisonRow& r : c.rows)
            if (r.metric == "wound_area_mm2") {
                found = true;
                QCOMPARE(*r.a, 2000.0);
                QCOMPARE(*r.b, 1100.0);
                QCOMPARE(*r.difference, -900.0);
                QCOMPARE(*r.changePct, -45.0);
            }
        QVERIFY(found);
        QCOMPARE(toJson(c)["days_between"].toInt(), 27);
        QVERIFY_THROWS_EXCEPTION(Error, series(db, p.id, "wound_colour"));
    }

    void areaReductionWindow() {
        const auto make = [](QList<std::pair<int, double>> days) {
            Series s;
            s.metric = "wound_area_mm2";
            int n = 0;
            for (const auto& [day, v] : days) {
                SeriesPoint p;
                p.visitNumber = ++n;
                p.visitId = QString::number(n);
                p.date = QDate(2026, 1, 1).addDays(day);
                p.value = v;
                s.points << p;
            }
            return makeSeries(s);
        };
        // Tie between day 26 and day 30: the earlier visit.
        Series tie = make({{0, 1000}, {26, 700}, {30, 500}});
        QCOMPARE(tie.areaReduction4w->day, 26);
        QCOMPARE(tie.areaReduction4w->reductionPct, 30.0);
        QVERIFY(!tie.areaReduction4w->meetsThreshold);
        // Window edges: day 21 and 35 count, 20 and 36 do not.
        QCOMPARE(make({{0, 1000}, {21, 600}}).areaReduction4w->available, true);
        QCOMPARE(make({{0, 1000}, {35, 600}}).areaReduction4w->available, true);
        QCOMPARE(make({{0, 1000}, {20, 600}, {36, 500}}).areaReduction4w->available, false);
        QVERIFY(make({{0, 1000}, {20, 600}}).areaReduction4w->reason.contains("21-35"));
        // Unsorted input is ordered by date; a growing wound gives a negative reduction.
        Series grew = make({{28, 1200}, {0, 1000}});
        QCOMPARE(grew.points.first().day, 0);
        QCOMPARE(grew.areaReduction4w->reductionPct, -20.0);
        QCOMPARE(make({{0, 0}, {28, 10}}).areaReduction4w->available, false);
    }

    void footSeriesAndSides() {
        RecordsDb db(fresh());
        const Patient p = db.addPatient({"MRN-S", "Silva", "", "", ""});
        const Visit a = db.addVisit(p.id, QDate(2026, 1, 1));
        const Visit b = db.addVisit(p.id, QDate(2026, 7, 1));
        db.addScan(a.id, readSessionResults(footSession(tmp_, "fs-a", 250.0, 252.0)));
        db.addScan(b.id, readSessionResults(footSession(tmp_, "fs-b", 251.0, 252.5)));
        try {
            series(db, p.id, "foot_length_mm");
            QFAIL("a foot metric of both feet needs a side");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("left or right"), qPrintable(e.message()));
        }
        const Series left = series(db, p.id, "foot_length_mm", "left");
        QCOMPARE(left.points.size(), 2);
        QCOMPARE(left.points[1].value, 251.0);
        QVERIFY(qAbs(*left.points[1].changeFromPreviousPct - 0.4) < 1e-9);
        QCOMPARE(left.points[1].day, 181);
        const VisitComparison c = compareVisits(db, a.id, b.id);
        QCOMPARE(c.rows.size(), 24);  // 12 metrics x 2 feet
    }

    void noPatientDataInLogsOrMessages() {
        gMessages.clear();
        const auto previous = qInstallMessageHandler(captureMessages);
        QStringList errors;
        {
            RecordsDb db(fresh());
            const Patient p =
                db.addPatient({"SECRET-ID-42", "Zebedee", "Quentin", "1940-01-01", ""});
            for (const auto& bad : std::initializer_list<std::function<void()>>{
                     [&] {
                         db.addPatient({"SECRET-ID-42", "Zebedee", "Quentin", "", ""});
                     },
                     [&] { db.patient("SECRET-ID-43"); },
                     [&] {
                         Patient q = p;
                         q.identifier = "";
                         db.updatePatient(q);
                     },
                     [&] { db.addVisit(p.id, QDate()); },
                 }) {
                try {
                    bad();
                    errors << "no error";
                } catch (const Error& e) {
                    errors << e.message();
                }
            }
            const Visit v = db.addVisit(p.id, QDate(2026, 1, 1));
            db.addScan(v.id, readSessionResults(woundSession(tmp_, "log-w", 5, 2, 1)));
            timeline(db, p.id);
            series(db, p.id, "wound_area_mm2");
        }
        qInstallMessageHandler(previous);
        QVERIFY2(!errors.contains("no error"), qPrintable(errors.join(" | ")));
        for (const QString& text : gMessages + errors)
            for (const char* secret : {"SECRET-ID", "Zebedee", "Quentin", "1940-01-01"})
                QVERIFY2(!text.contains(secret), qPrintable(text));
    }

    void commandLine() {
        const ConnectionSettings s = fresh();
        QStringList conn;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        if (test::usePostgres()) {
            conn = {"--pg", QStringLiteral("%1:%2/%3").arg(s.host).arg(s.port).arg(s.database),
                    "--pg-user", s.user};
            env.insert("PEDIS_PG_PASSWORD", qEnvironmentVariable("PEDIS_TEST_PG_PASSWORD"));
        } else {
            conn = {"--db", s.sqlitePath};
        }
        const auto cli = [&](const QStringList& args, int expectedExit) {
            QProcess proc;
            proc.setProcessEnvironment(env);
            proc.start(PEDIS_CLI, QStringList{"records"} + args);
            proc.waitForFinished(60000);
            const QByteArray out = proc.readAllStandardOutput();
            const QByteArray err = proc.readAllStandardError();
            if (proc.exitCode() != expectedExit)
                qWarning() << args << "exit" << proc.exitCode() << out << err;
            return std::tuple{proc.exitCode(), QString::fromUtf8(out).trimmed(),
                              QString::fromUtf8(err)};
        };
        auto [rc, pid, e0] = cli(conn + QStringList{"patient", "add", "--identifier", "CLI-1",
                                                    "--family", "Klein", "--given", "Karl"},
                                 0);
        QCOMPARE(rc, 0);
        auto [rc1, v1, e1] = cli(
            conn + QStringList{"visit", "add", "CLI-1", "--date", "2026-01-05", "--note", "first"},
            0);
        QCOMPARE(rc1, 0);
        auto [rc2, v2, e2] =
            cli(conn + QStringList{"visit", "add", "CLI-1", "--date", "2026-02-02"}, 0);
        QCOMPARE(rc2, 0);
        QCOMPARE(std::get<0>(cli(conn + QStringList{"scan", "add", "--visit", v1, "--session",
                                                    woundSession(tmp_, "cli-a", 10, 3, 1)},
                                 0)),
                 0);
        QCOMPARE(std::get<0>(cli(conn + QStringList{"scan", "add", "--visit", v2, "--session",
                                                    woundSession(tmp_, "cli-b", 4, 2, 0.5)},
                                 0)),
                 0);
        auto [rc3, json, e3] =
            cli(conn + QStringList{"series", "CLI-1", "--metric", "wound_area_mm2", "--json"}, 0);
        QCOMPARE(rc3, 0);
        const QJsonObject sj = QJsonDocument::fromJson(json.toUtf8()).object();
        QCOMPARE(sj["points"].toArray().size(), 2);
        QCOMPARE(sj["points"].toArray()[1].toObject()["change_from_baseline_pct"].toDouble(),
                 -60.0);
        QCOMPARE(sj["area_reduction_4_weeks"].toObject()["reduction_pct"].toDouble(),
                 60.0);  // day 28
        auto [rc4, tl, e4] = cli(conn + QStringList{"timeline", "CLI-1", "--json"}, 0);
        QCOMPARE(rc4, 0);
        const QJsonObject tj = QJsonDocument::fromJson(tl.toUtf8()).object();
        QCOMPARE(tj["visits"].toArray().size(), 2);
        QCOMPARE(tj["visits"]
                     .toArray()[0]
                     .toObject()["notes"]
                     .toArray()[0]
                     .toObject()["text"]
                     .toString(),
                 QString("first"));
        auto [rc5, list, e5] = cli(conn + QStringList{"patient", "list", "--json"}, 0);
        QCOMPARE(QJsonDocument::fromJson(list.toUtf8()).array().size(), 1);
        auto [rc6, cmp, e6] = cli(conn + QStringList{"compare", v1, v2, "--json"}, 0);
        QCOMPARE(QJsonDocument::fromJson(cmp.toUtf8()).object()["days_between"].toInt(), 28);
        // Failures exit 1 with a reason, usage errors 2.
        auto [rc7, o7, err7] =
            cli(conn + QStringList{"visit", "add", "NOBODY", "--date", "2026-01-01"}, 1);
        QCOMPARE(rc7, 1);
        QVERIFY2(err7.contains("no patient"), qPrintable(err7));
        QCOMPARE(
            std::get<0>(cli(conn + QStringList{"visit", "add", "CLI-1", "--date", "5 Jan"}, 2)), 2);
        QCOMPARE(std::get<0>(cli(conn + QStringList{"frobnicate"}, 2)), 2);
        QCOMPARE(
            std::get<0>(cli(QStringList{"--pg", "nohost", "--pg-user", "u", "patient", "list"}, 2)),
            2);
        QCOMPARE(std::get<0>(cli(conn + QStringList{"series", "CLI-1", "--metric", "nope"}, 1)), 1);
        auto [rc8, help, e8] = cli(QStringList{"--help"}, 0);
        QVERIFY2(help.contains("timeline PATIENT") && help.contains("--pg HOST:PORT/DB"),
                 qPrintable(help));
        if (test::usePostgres()) {
            // The password from a libpq password file (~/.pgpass; PGPASSFILE names it here) ...
            QTemporaryDir home;
            QFile pgpass(home.filePath(".pgpass"));
            QVERIFY(pgpass.open(QIODevice::WriteOnly,
                                QFileDevice::ReadOwner | QFileDevice::WriteOwner));
            pgpass.write(
                QStringLiteral("%1:%2:%3:%4:%5\n")
                    .arg(s.host)
                    .arg(s.port)
                    .arg(s.database, s.user, qEnvironmentVariable("PEDIS_TEST_PG_PASSWORD"))
                    .toUtf8());
            pgpass.close();
            env.remove("PEDIS_PG_PASSWORD");
            env.remove("PGPASSWORD");
            env.insert("PGPASSFILE", pgpass.fileName());
            QCOMPARE(std::get<0>(cli(conn + QStringList{"patient", "list"}, 0)), 0);
            // ... and a wrong one refused with a clear message.
            env.insert("PEDIS_PG_PASSWORD", "wrong");
            auto [rc9, o9, err9] = cli(conn + QStringList{"patient", "list"}, 1);
            QCOMPARE(rc9, 1);
            QVERIFY2(err9.contains("password"), qPrintable(err9));
        }
    }
};

QTEST_GUILESS_MAIN(TestRecords)
#include "test_records.moc"
