#include "ReportFollowUp.h"

#include "core/Error.h"
#include "records/SessionImport.h"
#include "records/SessionLink.h"

namespace pedis::report {

namespace {
QString label(const QString& metric) {
    if (metric == "wound_area_mm2") return QStringLiteral("Wound area");
    if (metric == "wound_depth_mm") return QStringLiteral("Wound depth");
    if (metric == "wound_volume_mm3") return QStringLiteral("Wound volume");
    QString name = metric.section('_', 0, -2).replace('_', ' ');  // "ball_girth_mm": "ball girth"
    return name.isEmpty() ? metric : name.left(1).toUpper() + name.mid(1);
}
}  // namespace

exports::FollowUpSeries followUpFromSeries(const records::Series& s) {
    exports::FollowUpSeries out;
    double factor = 1.0;
    out.unit = s.unit;
    if (s.unit == "mm2") {
        out.unit = QStringLiteral("cm²");
        factor = 0.01;
    } else if (s.unit == "mm3") {
        out.unit = QStringLiteral("cm³");
        factor = 0.001;
    }
    out.label = label(s.metric) + (s.side.isEmpty() ? QString() : QStringLiteral(", ") + s.side);
    QStringList notes;
    if (!s.points.isEmpty() && s.points.last().changeFromBaselinePct)
        notes << QStringLiteral("%1 % since the first visit")
                     .arg(*s.points.last().changeFromBaselinePct, 0, 'f', 1);
    if (s.areaReduction4w) {
        const records::AreaReduction4w& r = *s.areaReduction4w;
        notes << (r.available ? QStringLiteral("area reduction at 4 weeks %1 %")
                                    .arg(r.reductionPct, 0, 'f', 1)
                              : QStringLiteral("area reduction at 4 weeks not available"));
    }
    if (!notes.isEmpty()) out.label += QStringLiteral("; ") + notes.join(QStringLiteral("; "));
    for (const records::SeriesPoint& p : s.points) {
        out.dates.push_back(p.date);
        out.values.push_back(p.value * factor);
    }
    return out;
}

exports::FollowUpSeries followUpFromRecords(const records::RecordsDb& db, const QString& patient,
                                            const QString& metric, const QString& side) {
    const records::Patient p = db.patient(patient);
    const records::Series s = records::series(db, p.id, records::resolveMetric(metric), side);
    if (s.points.isEmpty())
        throw Error(QStringLiteral("the patient's records hold no %1 yet; attach the visits' "
                                   "sessions to the patient's visits first")
                        .arg(s.metric));
    return followUpFromSeries(s);
}

ReportFollowUps followUpsForKind(const records::RecordsDb& db, const QString& patient,
                                 const QString& kind) {
    const records::Patient p = db.patient(patient);
    ReportFollowUps out;
    const bool wound = kind == QLatin1String("wound");
    out.asTable = !wound;
    const QStringList sides = wound ? QStringList{QString()}
                                    : QStringList{QStringLiteral("left"), QStringLiteral("right")};
    // The wound's size and the eight foot measurements of the orthosis.
    const QStringList metrics =
        wound ? QStringList{"wound_area_mm2", "wound_depth_mm", "wound_volume_mm3"}
              : QStringList{"foot_length_mm",   "foot_width_mm",       "ball_girth_mm",
                            "instep_girth_mm",  "short_heel_girth_mm", "metatarsus_height_mm",
                            "tarsus_height_mm", "talus_height_mm"};
    for (const QString& metric : metrics)
        for (const QString& side : sides) {
            const records::Series s = records::series(db, p.id, metric, side);
            if (s.points.isEmpty()) continue;
            exports::FollowUpSeries f = followUpFromSeries(s);
            if (out.asTable)  // the table has its own change column
                f.label = label(s.metric) + QStringLiteral(", ") + s.side;
            out.series.append(f);
        }
    if (out.series.isEmpty())
        throw Error(QStringLiteral("the patient's records hold no %1 measurements yet; attach the "
                                   "visits' sessions to the patient's visits first")
                        .arg(wound ? QStringLiteral("wound") : QStringLiteral("foot")));
    return out;
}

}  // namespace pedis::report
