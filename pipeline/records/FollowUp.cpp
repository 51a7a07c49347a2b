#include "records/FollowUp.h"

#include <QJsonArray>
#include <QSet>
#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "core/Error.h"
#include "records/SessionImport.h"
#include "records/Sql.h"

namespace pedis::records {
namespace {

std::optional<double> pctChange(double from, double to) {
    if (from == 0) return std::nullopt;
    return 100.0 * (to - from) / from;
}

QJsonValue opt(const std::optional<double>& v) {
    return v ? QJsonValue(*v) : QJsonValue();
}

QJsonObject visitJson(const Visit& v) {
    return {{"visit_id", v.id}, {"number", v.number}, {"date", v.date.toString(Qt::ISODate)}};
}

}  // namespace

Series makeSeries(Series s) {
    std::stable_sort(s.points.begin(), s.points.end(),
                     [](const SeriesPoint& a, const SeriesPoint& b) {
                         return a.date != b.date ? a.date < b.date : a.visitNumber < b.visitNumber;
                     });
    for (qsizetype i = 0; i < s.points.size(); ++i) {
        SeriesPoint& p = s.points[i];
        p.day = int(s.points.front().date.daysTo(p.date));
        p.changeFromPreviousPct =
            i == 0 ? std::optional<double>() : pctChange(s.points[i - 1].value, p.value);
        p.changeFromBaselinePct =
            i == 0 ? std::optional<double>() : pctChange(s.points.front().value, p.value);
    }
    if (s.metric == "wound_area_mm2") s.areaReduction4w = areaReductionAt4Weeks(s);
    return s;
}

AreaReduction4w areaReductionAt4Weeks(const Series& s) {
    AreaReduction4w r;
    if (s.points.isEmpty()) {
        r.reason = QStringLiteral("no wound area recorded");
        return r;
    }
    r.baseline = s.points.front().value;
    if (r.baseline <= 0) {
        r.reason = QStringLiteral("the baseline area is zero");
        return r;
    }
    const SeriesPoint* best = nullptr;
    for (const SeriesPoint& p : s.points) {
        const int off = std::abs(p.day - AreaReduction4w::kTargetDay);
        if (p.day == 0 || off > AreaReduction4w::kWindowDays) continue;
        if (!best || off < std::abs(best->day - AreaReduction4w::kTargetDay))
            best = &p;  // tie: earlier
    }
    if (!best) {
        r.reason = QStringLiteral("no visit %1-%2 days after the baseline visit")
                       .arg(AreaReduction4w::kTargetDay - AreaReduction4w::kWindowDays)
                       .arg(AreaReduction4w::kTargetDay + AreaReduction4w::kWindowDays);
        return r;
    }
    r.available = true;
    r.value = best->value;
    r.day = best->day;
    r.visitId = best->visitId;
    r.date = best->date;
    r.reductionPct = 100.0 * (r.baseline - r.value) / r.baseline;
    r.meetsThreshold = r.reductionPct >= AreaReduction4w::kHealingThresholdPct;
    return r;
}

Series series(const RecordsDb& db, const QString& patientId, const QString& metric,
              const QString& side, const QString& site) {
    if (!knownMetrics("wound").contains(metric) && !knownMetrics("foot").contains(metric))
        throw Error(QStringLiteral("unknown metric '%1'; metrics are: %2")
                        .arg(metric, (knownMetrics("wound") + knownMetrics("foot")).join(", ")));
    if (!side.isEmpty() && side != "left" && side != "right")
        throw Error(QStringLiteral("the side must be left or right, not '%1'").arg(side));
    QString statement =
        "SELECT v.id, v.number, v.visit_date, m.value, m.unit, s.id, s.session_folder, m.side "
        "FROM measurements m JOIN scans s ON m.scan_id = s.id JOIN visits v ON s.visit_id = v.id "
        "WHERE v.patient_id = ? AND m.name = ?";
    QList<QVariant> values{patientId, metric};
    if (!side.isEmpty()) {
        statement += " AND m.side = ?";
        values << side;
    }
    if (!site.isEmpty()) {
        statement += " AND s.site = ?";
        values << site;
    }
    statement += " ORDER BY v.visit_date, v.number, s.imported_utc, s.id";
    QSqlDatabase conn = sql::database(db.connectionName());
    QSqlQuery q(conn);
    q.setForwardOnly(true);
    q.prepare(statement);
    for (const QVariant& v : values) q.addBindValue(v);
    if (!q.exec()) throw Error(QStringLiteral("records: reading the series failed; try again"));
    Series s{patientId, metric, side, site.trimmed(), {}, {}, {}};
    std::map<QString, SeriesPoint> byVisit;  // the last scan of a visit wins
    QSet<QString> sides;
    while (q.next()) {
        SeriesPoint p;
        p.visitId = q.value(0).toString();
        p.visitNumber = q.value(1).toInt();
        p.date = QDate::fromString(q.value(2).toString(), Qt::ISODate);
        p.value = q.value(3).toDouble();
        s.unit = q.value(4).toString();
        p.scanId = q.value(5).toString();
        p.sessionFolder = q.value(6).toString();
        sides.insert(q.value(7).toString());
        byVisit[p.visitId] = p;
    }
    if (sides.size() > 1)
        throw Error(QStringLiteral("%1 is measured on each foot; choose the side (left or right)")
                        .arg(metric));
    if (!sides.isEmpty()) s.side = *sides.begin();
    for (auto& [id, p] : byVisit) s.points << p;
    return makeSeries(s);
}

Timeline timeline(const RecordsDb& db, const QString& patientId) {
    Timeline t;
    t.patient = db.patient(patientId);
    const QList<Note> notes = db.notes(t.patient.id);
    for (const Visit& v : db.visits(t.patient.id)) {
        TimelineVisit tv{v, db.scans(v.id), {}};
        for (const Note& n : notes)
            if (n.visitId == v.id) tv.notes << n;
        t.visits << tv;
    }
    for (const Note& n : notes)
        if (n.visitId.isEmpty()) t.patientNotes << n;
    return t;
}

VisitComparison compareVisits(const RecordsDb& db, const QString& visitA, const QString& visitB) {
    VisitComparison c{db.visit(visitA), db.visit(visitB), {}};
    if (c.a.patientId != c.b.patientId)
        throw Error(QStringLiteral(
            "the two visits belong to different patients; compare visits of one patient"));
    using Key = std::tuple<QString, QString, QString>;  // kind, metric, side
    std::map<Key, ComparisonRow> rows;
    for (int which = 0; which < 2; ++which)
        for (const Scan& s : db.scans(which == 0 ? visitA : visitB))  // in order: the last wins
            for (const Measurement& m : s.measurements) {
                ComparisonRow& r = rows[{s.kind, m.name, m.side}];
                r.kind = s.kind;
                r.metric = m.name;
                r.side = m.side;
                r.unit = m.unit;
                (which == 0 ? r.a : r.b) = m.value;
            }
    for (auto& [key, r] : rows) {
        if (r.a && r.b) {
            r.difference = *r.b - *r.a;
            r.changePct = pctChange(*r.a, *r.b);
        }
        c.rows << r;
    }
    return c;
}

QJsonObject toJson(const Series& s) {
    QJsonArray points;
    for (const SeriesPoint& p : s.points)
        points.append(QJsonObject{{"visit_id", p.visitId},
                                  {"visit_number", p.visitNumber},
                                  {"date", p.date.toString(Qt::ISODate)},
                                  {"day", p.day},
                                  {"value", p.value},
                                  {"change_from_previous_pct", opt(p.changeFromPreviousPct)},
                                  {"change_from_baseline_pct", opt(p.changeFromBaselinePct)},
                                  {"scan_id", p.scanId},
                                  {"session_folder", p.sessionFolder}});
    QJsonObject j{{"patient_id", s.patientId},
                  {"metric", s.metric},
                  {"side", s.side},
                  {"site", s.site},
                  {"unit", s.unit},
                  {"points", points}};
    if (s.areaReduction4w) {
        const AreaReduction4w& r = *s.areaReduction4w;
        QJsonObject a{{"definition",
                       "100 (A0 - A4) / A0; A0 = area at the first visit, A4 = area at the visit "
                       "nearest to day 28 among days 21-35 (the earlier on a tie)"},
                      {"available", r.available},
                      {"threshold_pct", AreaReduction4w::kHealingThresholdPct}};
        if (r.available) {
            a["baseline"] = r.baseline;
            a["value"] = r.value;
            a["day"] = r.day;
            a["date"] = r.date.toString(Qt::ISODate);
            a["visit_id"] = r.visitId;
            a["reduction_pct"] = r.reductionPct;
            a["meets_threshold"] = r.meetsThreshold;
        } else {
            a["reason"] = r.reason;
        }
        j["area_reduction_4_weeks"] = a;
    }
    return j;
}

QJsonObject toJson(const Timeline& t, bool withNames) {
    QJsonObject patient{{"patient_id", t.patient.id}, {"visit_count", t.patient.visitCount}};
    if (withNames) {
        patient["identifier"] = t.patient.identifier;
        patient["family_name"] = t.patient.familyName;
        patient["given_name"] = t.patient.givenName;
        patient["birth_date"] = t.patient.birthDate;
        patient["sex"] = t.patient.sex;
    }
    const auto notesJson = [](const QList<Note>& notes) {
        QJsonArray a;
        for (const Note& n : notes)
            a.append(
                QJsonObject{{"note_id", n.id}, {"created_utc", n.createdUtc}, {"text", n.text}});
        return a;
    };
    QJsonArray visits;
    for (const TimelineVisit& tv : t.visits) {
        QJsonArray scans;
        for (const Scan& s : tv.scans) {
            QJsonArray ms;
            for (const Measurement& m : s.measurements)
                ms.append(QJsonObject{
                    {"side", m.side}, {"name", m.name}, {"value", m.value}, {"unit", m.unit}});
            scans.append(QJsonObject{{"scan_id", s.id},
                                     {"kind", s.kind},
                                     {"site", s.site},
                                     {"session_folder", s.sessionFolder},
                                     {"session_id", s.sessionId},
                                     {"results_file", s.resultsFile},
                                     {"imported_utc", s.importedUtc},
                                     {"measurements", ms}});
        }
        QJsonObject v = visitJson(tv.visit);
        v["scans"] = scans;
        v["notes"] = notesJson(tv.notes);
        visits.append(v);
    }
    return {{"patient", patient}, {"visits", visits}, {"notes", notesJson(t.patientNotes)}};
}

QJsonObject toJson(const VisitComparison& c) {
    QJsonArray rows;
    for (const ComparisonRow& r : c.rows)
        rows.append(QJsonObject{{"kind", r.kind},
                                {"metric", r.metric},
                                {"side", r.side},
                                {"unit", r.unit},
                                {"a", opt(r.a)},
                                {"b", opt(r.b)},
                                {"difference", opt(r.difference)},
                                {"change_pct", opt(r.changePct)}});
    return {{"a", visitJson(c.a)},
            {"b", visitJson(c.b)},
            {"days_between", int(c.a.date.daysTo(c.b.date))},
            {"rows", rows}};
}

}  // namespace pedis::records
