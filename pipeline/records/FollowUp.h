#pragma once
// Follow-up over visits: a patient's timeline, one metric's series with the percentage changes,
// the wound area reduction at 4 weeks, and two visits side by side. Read-only queries on a
// RecordsDb; the arithmetic is in pure functions (makeSeries, areaReductionAt4Weeks).
//
//   Series s = series(db, patient.id, "wound_area_mm2");
//   for (const SeriesPoint& p : s.points) plot(p.day, p.value);
//   if (s.areaReduction4w && s.areaReduction4w->available) ... s.areaReduction4w->reductionPct
#include <QDate>
#include <QJsonObject>
#include <QList>
#include <QString>
#include <optional>

#include "records/RecordsDb.h"

namespace pedis::records {

struct SeriesPoint {
    QString visitId;
    int visitNumber = 0;
    QDate date;
    int day = 0;       ///< days since the series' first visit (the baseline)
    double value = 0;  ///< in the series' unit
    QString scanId;    ///< the scan the value comes from (the last one recorded that visit)
    QString sessionFolder;
    std::optional<double>
        changeFromPreviousPct;  ///< 100 (v - v_prev) / v_prev; none when v_prev = 0
    std::optional<double> changeFromBaselinePct;  ///< 100 (v - v_0) / v_0; none when v_0 = 0
};

/// Percentage area reduction at 4 weeks (PAR4), as defined here:
///   baseline A0 = the area at the series' first visit (day 0);
///   the 4-week visit = the visit whose day is nearest to 28, among visits on days 21-35 (28 +/- 7
///   days); on a tie the earlier one;
///   PAR4 = 100 (A0 - A4) / A0: positive when the wound shrank.
/// A reduction of at least 40 % (kHealingThresholdPct) is the usual predictor of healing.
struct AreaReduction4w {
    static constexpr int kTargetDay = 28;
    static constexpr int kWindowDays = 7;
    static constexpr double kHealingThresholdPct = 40.0;
    bool available = false;
    QString reason;  ///< why not available
    double baseline = 0, value = 0;
    int day = 0;  ///< day of the 4-week visit
    QString visitId;
    QDate date;
    double reductionPct = 0;
    bool meetsThreshold = false;  ///< reductionPct >= kHealingThresholdPct
};

struct Series {
    QString patientId;
    QString metric;  ///< e.g. wound_area_mm2
    QString side;    ///< "", "left" or "right"
    QString site;    ///< filter used ("" = every site)
    QString unit;
    QList<SeriesPoint> points;                       ///< one per visit with the metric, by date
    std::optional<AreaReduction4w> areaReduction4w;  ///< only for wound_area_mm2
};

/// Orders `points` by date (then visit number), fills day, and the percentage changes.
Series makeSeries(Series s);
AreaReduction4w areaReductionAt4Weeks(const Series& s);

/// `metric` over the patient's visits. Foot metrics need `side` ("left"/"right") when both feet
/// were measured; `site` limits wound scans to one anatomical site. Throws pedis::Error for an
/// unknown metric.
Series series(const RecordsDb& db, const QString& patientId, const QString& metric,
              const QString& side = {}, const QString& site = {});

struct TimelineVisit {
    Visit visit;
    QList<Scan> scans;
    QList<Note> notes;
};
struct Timeline {
    Patient patient;
    QList<TimelineVisit> visits;  ///< by date
    QList<Note> patientNotes;     ///< notes not tied to a visit
};
Timeline timeline(const RecordsDb& db, const QString& patientId);

/// Two visits side by side: every (side, metric) measured at either, value at each (the last
/// scan of each kind that visit), difference b - a and 100 (b - a) / a.
struct ComparisonRow {
    QString kind, side, metric, unit;
    std::optional<double> a, b, difference, changePct;
};
struct VisitComparison {
    Visit a, b;
    QList<ComparisonRow> rows;  ///< by kind, metric, side
};
VisitComparison compareVisits(const RecordsDb& db, const QString& visitA, const QString& visitB);

/// JSON forms (units in keys or in "unit"; dates YYYY-MM-DD). The timeline includes the
/// patient's names only when `withNames` (an anonymised export leaves them out).
QJsonObject toJson(const Series& s);
QJsonObject toJson(const Timeline& t, bool withNames = true);
QJsonObject toJson(const VisitComparison& c);

}  // namespace pedis::records
