#include "ReportFollowUp.h"

#include "core/Error.h"
#include "records/SessionLink.h"

namespace pedis::report {

namespace {
QString label(const QString& metric) {
    if (metric == "wound_area_mm2") return QStringLiteral("Wound area");
    if (metric == "wound_depth_mm") return QStringLiteral("Wound depth");
    if (metric == "wound_volume_mm3") return QStringLiteral("Wound volume");
    return metric;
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
                                   "sessions first (pedis-cli records scan add)")
                        .arg(s.metric));
    return followUpFromSeries(s);
}

}  // namespace pedis::report
