// pedis-cli records: patients, visits, scans, notes and the follow-up queries.
#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSettings>

#include "CliCommands.h"
#include "core/Error.h"
#include "records/FollowUp.h"
#include "records/RecordsDb.h"
#include "records/SessionImport.h"

namespace pedis::cli {
namespace {

using namespace pedis::records;

const char* kRecordsUsage =
    "[--db FILE | --pg HOST:PORT/DB --pg-user USER [--pg-password-env VAR]] SUBCOMMAND\n"
    "  patient add --identifier ID --family NAME [--given NAME] [--birth-date YYYY-MM-DD] [--sex "
    "S] [--json]\n"
    "  patient list [--json]\n"
    "  patient update PATIENT [--identifier ID] [--family NAME] [--given NAME] [--birth-date D] "
    "[--sex S]\n"
    "  visit add PATIENT --date YYYY-MM-DD [--note TEXT] [--json]\n"
    "  scan add --visit VISIT_ID --session DIR [--results DIR] [--site TEXT] [--json]\n"
    "  note add PATIENT [--visit VISIT_ID] --text TEXT\n"
    "  timeline PATIENT [--json]\n"
    "  series PATIENT --metric NAME [--side left|right] [--site TEXT] [--json]\n"
    "  compare VISIT_A VISIT_B [--json]\n"
    "  metrics\n"
    "PATIENT is the patient's identifier or internal id. Without --db or --pg the preferences\n"
    "choose the database (default: SQLite in the user's data folder). The PostgreSQL password is\n"
    "read from $PEDIS_PG_PASSWORD (or --pg-password-env VAR), else PGPASSWORD or ~/.pgpass.";

void print(const QJsonObject& o) {
    printLine(QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Indented)).trimmed());
}
void print(const QJsonArray& a) {
    printLine(QString::fromUtf8(QJsonDocument(a).toJson(QJsonDocument::Indented)).trimmed());
}

QCommandLineParser& parse(QCommandLineParser& p, const QString& name, const QStringList& args) {
    p.addOption({"json", "Print JSON."});
    QStringList full = args;
    full.prepend(QStringLiteral("pedis-cli records ") + name);
    if (!p.parse(full))
        throw UsageError_{QStringLiteral("records %1: %2 (see 'pedis-cli records --help')")
                              .arg(name, p.errorText())};
    return p;
}

QString required(const QCommandLineParser& p, const QString& key, const QString& cmd) {
    const QString v = p.value(key);
    if (v.trimmed().isEmpty())
        throw UsageError_{QStringLiteral("records %1: give --%2").arg(cmd, key)};
    return v;
}

QString onePositional(const QCommandLineParser& p, const QString& cmd, const QString& what) {
    if (p.positionalArguments().size() != 1)
        throw UsageError_{QStringLiteral("records %1: give one %2").arg(cmd, what)};
    return p.positionalArguments().first();
}

QDate parseDate(const QString& text, const QString& cmd) {
    const QDate d = QDate::fromString(text, Qt::ISODate);
    if (!d.isValid())
        throw UsageError_{
            QStringLiteral("records %1: '%2' is not a date; write YYYY-MM-DD").arg(cmd, text)};
    return d;
}

QJsonObject patientJson(const Patient& p) {
    return {{"patient_id", p.id},          {"identifier", p.identifier},
            {"family_name", p.familyName}, {"given_name", p.givenName},
            {"birth_date", p.birthDate},   {"sex", p.sex},
            {"visit_count", p.visitCount}};
}

QString fmt(const std::optional<double>& v, int decimals = 2) {
    return v ? QString::number(*v, 'f', decimals) : QStringLiteral("-");
}

int patientCmd(RecordsDb& db, const QString& action, const QStringList& args) {
    QCommandLineParser p;
    p.addOption({"identifier", "The clinic's patient identifier.", "id"});
    p.addOption({"family", "Family name.", "name"});
    p.addOption({"given", "Given name.", "name"});
    p.addOption({"birth-date", "YYYY-MM-DD.", "date"});
    p.addOption({"sex", "As the clinic records it.", "text"});
    parse(p, "patient " + action, args);
    if (action == "add") {
        const Patient pt = db.addPatient({required(p, "identifier", "patient add"),
                                          required(p, "family", "patient add"), p.value("given"),
                                          p.value("birth-date"), p.value("sex")});
        if (p.isSet("json"))
            print(patientJson(pt));
        else
            printLine(pt.id);
        return Success;
    }
    if (action == "list") {
        QJsonArray all;
        for (const Patient& pt : db.patients()) {
            if (p.isSet("json"))
                all.append(patientJson(pt));
            else
                printLine(QStringLiteral("%1  %2, %3  %4 visit(s)  %5")
                              .arg(pt.identifier, pt.familyName, pt.givenName)
                              .arg(pt.visitCount)
                              .arg(pt.id));
        }
        if (p.isSet("json")) print(all);
        return Success;
    }
    if (action == "update") {
        Patient pt = db.patient(onePositional(p, "patient update", "PATIENT"));
        if (p.isSet("identifier")) pt.identifier = p.value("identifier");
        if (p.isSet("family")) pt.familyName = p.value("family");
        if (p.isSet("given")) pt.givenName = p.value("given");
        if (p.isSet("birth-date")) pt.birthDate = p.value("birth-date");
        if (p.isSet("sex")) pt.sex = p.value("sex");
        db.updatePatient(pt);
        if (p.isSet("json")) print(patientJson(db.patient(pt.id)));
        return Success;
    }
    throw UsageError_{QStringLiteral("records patient: the action must be add, list or update")};
}

int visitCmd(RecordsDb& db, const QStringList& args) {
    QCommandLineParser p;
    p.addOption({"date", "Day of the visit, YYYY-MM-DD.", "date"});
    p.addOption({"note", "A note for the visit.", "text"});
    parse(p, "visit add", args);
    const Patient pt = db.patient(onePositional(p, "visit add", "PATIENT"));
    const Visit v = db.addVisit(pt.id, parseDate(required(p, "date", "visit add"), "visit add"));
    if (p.isSet("note")) db.addNote(pt.id, v.id, p.value("note"));
    if (p.isSet("json"))
        print(QJsonObject{
            {"visit_id", v.id}, {"number", v.number}, {"date", v.date.toString(Qt::ISODate)}});
    else
        printLine(v.id);
    return Success;
}

int scanCmd(RecordsDb& db, const QStringList& args) {
    QCommandLineParser p;
    p.addOption({"visit", "The visit's id (from 'visit add' or 'timeline').", "id"});
    p.addOption({"session", "The session folder.", "dir"});
    p.addOption(
        {"results", "Folder with measurements.json / wound.json (default: the session).", "dir"});
    p.addOption({"site", "Anatomical site, e.g. 'left heel'.", "text"});
    parse(p, "scan add", args);
    const QString visit = required(p, "visit", "scan add");
    const Scan s = db.addScan(visit, readSessionResults(required(p, "session", "scan add"),
                                                        p.value("results"), p.value("site")));
    if (p.isSet("json")) {
        QJsonArray ms;
        for (const Measurement& m : s.measurements)
            ms.append(QJsonObject{
                {"side", m.side}, {"name", m.name}, {"value", m.value}, {"unit", m.unit}});
        print(QJsonObject{{"scan_id", s.id}, {"kind", s.kind}, {"measurements", ms}});
    } else {
        printLine(s.id);
    }
    return Success;
}

int noteCmd(RecordsDb& db, const QStringList& args) {
    QCommandLineParser p;
    p.addOption({"visit", "The visit the note is about.", "id"});
    p.addOption({"text", "The note.", "text"});
    parse(p, "note add", args);
    const Patient pt = db.patient(onePositional(p, "note add", "PATIENT"));
    printLine(db.addNote(pt.id, p.value("visit"), required(p, "text", "note add")).id);
    return Success;
}

int timelineCmd(RecordsDb& db, const QStringList& args) {
    QCommandLineParser p;
    parse(p, "timeline", args);
    const Timeline t = timeline(db, onePositional(p, "timeline", "PATIENT"));
    if (p.isSet("json")) {
        print(toJson(t));
        return Success;
    }
    printLine(QStringLiteral("%1, %2 (%3): %4 visit(s)")
                  .arg(t.patient.familyName, t.patient.givenName, t.patient.identifier)
                  .arg(t.visits.size()));
    for (const TimelineVisit& v : t.visits) {
        printLine(QStringLiteral("visit %1  %2  %3")
                      .arg(v.visit.number)
                      .arg(v.visit.date.toString(Qt::ISODate), v.visit.id));
        for (const Scan& s : v.scans)
            printLine(QStringLiteral("  %1 scan%2: %3 measurement(s), %4")
                          .arg(s.kind, s.site.isEmpty() ? QString() : " (" + s.site + ")")
                          .arg(s.measurements.size())
                          .arg(s.sessionFolder));
        for (const Note& n : v.notes) printLine(QStringLiteral("  note: %1").arg(n.text));
    }
    for (const Note& n : t.patientNotes) printLine(QStringLiteral("note: %1").arg(n.text));
    return Success;
}

int seriesCmd(RecordsDb& db, const QStringList& args) {
    QCommandLineParser p;
    p.addOption({"metric", "Metric name ('records metrics' lists them).", "name"});
    p.addOption({"side", "left or right (foot metrics).", "side"});
    p.addOption({"site", "Only wound scans of this site.", "text"});
    parse(p, "series", args);
    const Patient pt = db.patient(onePositional(p, "series", "PATIENT"));
    const Series s =
        series(db, pt.id, required(p, "metric", "series"), p.value("side"), p.value("site"));
    if (p.isSet("json")) {
        print(toJson(s));
        return Success;
    }
    printLine(QStringLiteral("%1%2 (%3), %4 visit(s)")
                  .arg(s.metric, s.side.isEmpty() ? QString() : " " + s.side, s.unit)
                  .arg(s.points.size()));
    for (const SeriesPoint& pt2 : s.points)
        printLine(QStringLiteral("visit %1  %2  day %3  %4  vs previous %5 %  vs baseline %6 %")
                      .arg(pt2.visitNumber)
                      .arg(pt2.date.toString(Qt::ISODate))
                      .arg(pt2.day)
                      .arg(pt2.value, 0, 'f', 2)
                      .arg(fmt(pt2.changeFromPreviousPct, 1), fmt(pt2.changeFromBaselinePct, 1)));
    if (s.areaReduction4w) {
        const AreaReduction4w& r = *s.areaReduction4w;
        printLine(
            r.available
                ? QStringLiteral(
                      "area reduction at 4 weeks (day %1): %2 % (%3 the %4 % healing predictor)")
                      .arg(r.day)
                      .arg(r.reductionPct, 0, 'f', 1)
                      .arg(r.meetsThreshold ? QStringLiteral("meets") : QStringLiteral("below"))
                      .arg(AreaReduction4w::kHealingThresholdPct)
                : QStringLiteral("area reduction at 4 weeks: not available (%1)").arg(r.reason));
    }
    return Success;
}

int compareCmd(RecordsDb& db, const QStringList& args) {
    QCommandLineParser p;
    parse(p, "compare", args);
    if (p.positionalArguments().size() != 2)
        throw UsageError_{QStringLiteral("records compare: give VISIT_A VISIT_B")};
    const VisitComparison c =
        compareVisits(db, p.positionalArguments()[0], p.positionalArguments()[1]);
    if (p.isSet("json")) {
        print(toJson(c));
        return Success;
    }
    printLine(QStringLiteral("visit %1 (%2) -> visit %3 (%4), %5 days")
                  .arg(c.a.number)
                  .arg(c.a.date.toString(Qt::ISODate))
                  .arg(c.b.number)
                  .arg(c.b.date.toString(Qt::ISODate))
                  .arg(c.a.date.daysTo(c.b.date)));
    for (const ComparisonRow& r : c.rows)
        printLine(QStringLiteral("%1 %2%3  %4 -> %5 %6  (%7 %)")
                      .arg(r.kind, r.metric, r.side.isEmpty() ? QString() : " " + r.side, fmt(r.a),
                           fmt(r.b), r.unit, fmt(r.changePct, 1)));
    return Success;
}

int cmdRecords(const QStringList& argsIn) {
    QStringList args = argsIn;
    std::optional<ConnectionSettings> conn;
    QString pgSpec, pgUser, pgPasswordEnv;
    while (!args.isEmpty() && args.first().startsWith("--")) {
        const QString opt = args.takeFirst();
        if (args.isEmpty()) throw UsageError_{QStringLiteral("records: %1 needs a value").arg(opt)};
        const QString value = args.takeFirst();
        if (opt == "--db")
            conn = ConnectionSettings::sqlite(value);
        else if (opt == "--pg")
            pgSpec = value;
        else if (opt == "--pg-user")
            pgUser = value;
        else if (opt == "--pg-password-env")
            pgPasswordEnv = value;
        else
            throw UsageError_{
                QStringLiteral("records: unknown option %1 (see 'pedis-cli records --help')")
                    .arg(opt)};
    }
    if (conn && !pgSpec.isEmpty())
        throw UsageError_{QStringLiteral("records: give --db or --pg, not both")};
    if (!pgSpec.isEmpty()) {
        if (pgUser.isEmpty())
            throw UsageError_{QStringLiteral("records: --pg needs --pg-user USER")};
        try {
            conn = ConnectionSettings::parsePostgres(pgSpec, pgUser);
        } catch (const Error& e) {
            throw UsageError_{QStringLiteral("records: ") + e.message()};
        }
        if (!pgPasswordEnv.isEmpty()) conn->passwordEnv = pgPasswordEnv;
    } else if (!pgUser.isEmpty() || !pgPasswordEnv.isEmpty()) {
        throw UsageError_{QStringLiteral("records: --pg-user and --pg-password-env go with --pg")};
    }
    if (args.isEmpty())
        throw UsageError_{
            QStringLiteral("records: give a subcommand (see 'pedis-cli records --help')")};
    const QString sub = args.takeFirst();
    if (sub == "metrics") {
        for (const QString& m : knownMetrics("wound") + knownMetrics("foot")) printLine(m);
        return Success;
    }
    const QStringList withAction = {"patient", "visit", "scan", "note"};
    QString action;
    if (withAction.contains(sub)) {
        if (args.isEmpty())
            throw UsageError_{QStringLiteral("records %1: give the action (add%2)")
                                  .arg(sub, sub == "patient" ? ", list, update" : "")};
        action = args.takeFirst();
        if (sub != "patient" && action != "add")
            throw UsageError_{QStringLiteral("records %1: the action must be add").arg(sub)};
    } else if (!QStringList{"timeline", "series", "compare"}.contains(sub)) {
        throw UsageError_{
            QStringLiteral("records: unknown subcommand '%1'; they are patient, visit, scan, "
                           "note, timeline, series, compare, metrics")
                .arg(sub)};
    }
    if (!conn) {
        QSettings settings;
        conn = ConnectionSettings::fromSettings(settings);
    }
    RecordsDb db(*conn);
    if (sub == "patient") return patientCmd(db, action, args);
    if (sub == "visit") return visitCmd(db, args);
    if (sub == "scan") return scanCmd(db, args);
    if (sub == "note") return noteCmd(db, args);
    if (sub == "timeline") return timelineCmd(db, args);
    if (sub == "series") return seriesCmd(db, args);
    return compareCmd(db, args);
}

}  // namespace

QList<Command> recordsCommands() {
    return {
        {"records",
         "Patient records: patients, visits, scans of session folders, notes, follow-up series.",
         QString::fromLatin1(kRecordsUsage), cmdRecords}};
}

}  // namespace pedis::cli
