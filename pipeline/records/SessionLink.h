#pragma once
// Which patient and visit a session folder was attached to (its scan in the records), and the
// short metric names of the report's follow-up plot. Read-only queries on a RecordsDb.
//
//   if (auto link = scanOfSession(db, "/scans/wound-2"))
//       Series s = series(db, link->patientId, resolveMetric("area"));
#include <QString>
#include <optional>

#include "records/RecordsDb.h"

namespace pedis::records {

struct SessionLink {
    QString scanId, visitId, patientId;
};

/// The scan recorded last for the session folder `folder` (compared as an absolute path), or none
/// when the session was never attached.
std::optional<SessionLink> scanOfSession(const RecordsDb& db, const QString& folder);

/// "area", "depth", "volume" (wound_area_mm2, wound_depth_mm, wound_volume_mm3) or any stored
/// metric name (knownMetrics). Throws pedis::Error listing the accepted names.
QString resolveMetric(const QString& nameOrShort);

}  // namespace pedis::records
