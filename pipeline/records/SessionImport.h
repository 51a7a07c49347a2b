#pragma once
// Reads a session folder's results into a Scan for the records: measurements.json (foot; both
// feet, side "left"/"right") or wound.json (wound). Values are stored in mm, mm2, mm3 and deg
// whatever the file's display units (wound.json's cm2 and cm3 are converted).
//
//   Scan s = readSessionResults("/scans/visit-1");            // results inside the session
//   Scan w = readSessionResults("/scans/w1", "/scans/w1-out"); // results written by run --out
#include <QList>
#include <QString>

#include "records/RecordsDb.h"

namespace pedis::records {

/// Metric names stored for each kind, with units: wound_area_mm2, wound_perimeter_mm,
/// wound_length_mm, wound_width_mm, wound_depth_mm, wound_volume_mm3, wound_kundin_area_mm2,
/// wound_lw_area_mm2, wound_bed_area_mm2; foot_length_mm, foot_width_mm, ball_girth_mm,
/// instep_girth_mm, short_heel_girth_mm, metatarsus_height_mm, tarsus_height_mm,
/// talus_height_mm, foot_breadth_max_mm, ball/instep/short_heel_girth_section_mm.
QStringList knownMetrics(const QString& kind);

/// The results file's key of the stored metric `metric`: wound.json's "area_cm2" for
/// wound_area_mm2, measurements.json's "foot_length" for foot_length_mm; "" for an unknown
/// metric. measurement::findMeasurementDefinition(resultsKey(m)) gives its display name and the
/// decimals the measurement panels show.
QString resultsKey(const QString& metric);

/// A Scan (no id yet) from `sessionFolder` (its session.json gives the session id and the kind:
/// "wound" is a wound scan, every other kind a foot scan) and the results in `resultsFolder`
/// (default: the session folder). `site` is stored as given. Throws pedis::Error when the folder
/// is not a session, has no results, or a wound result has no metric scale.
Scan readSessionResults(const QString& sessionFolder, const QString& resultsFolder = {},
                        const QString& site = {});

}  // namespace pedis::records
