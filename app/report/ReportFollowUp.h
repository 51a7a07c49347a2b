#pragma once
// The report's follow-up plot fed from the records: a patient's series of one metric over
// visits (records::series) as the exports::FollowUpSeries the report draws. Wound area and
// volume are plotted in cm² / cm³ (as FollowUpChart shows them), other metrics in their stored
// unit (mm, deg). The label carries the change since the first visit and, for the wound area,
// the area reduction at 4 weeks.
//
//   RecordsDb db(ConnectionSettings::sqlite("records.sqlite"));
//   options.followUp = followUpFromRecords(db, "MRN-1", "area");
#include <QString>

#include "io/export/SessionRecord.h"
#include "records/FollowUp.h"

namespace pedis::report {

/// `s` as a plot: one point per visit (its date and value in the display unit).
exports::FollowUpSeries followUpFromSeries(const records::Series& s);

/// The series of `metric` ("area", "depth", "volume" or a stored metric name) of the patient
/// `patient` (internal id or the clinic's identifier). Throws pedis::Error when the patient is
/// unknown, the metric is unknown or no visit has a value for it.
exports::FollowUpSeries followUpFromRecords(const records::RecordsDb& db, const QString& patient,
                                            const QString& metric, const QString& side = {});

/// The follow-up a report of a `kind` scan ("wound" or a foot kind) shows for the patient
/// `patient`: for a wound the area, depth and volume plots (those with values), for a foot
/// every foot measurement of each side over the visits, as a table. Throws pedis::Error when the
/// patient is unknown or no visit has any of these values.
struct ReportFollowUps {
    QList<exports::FollowUpSeries> series;
    bool asTable = false;
};
ReportFollowUps followUpsForKind(const records::RecordsDb& db, const QString& patient,
                                 const QString& kind);

}  // namespace pedis::report
