#include "records/SessionLink.h"

#include <QDir>
#include <QFileInfo>

#include "core/Error.h"
#include "records/SessionImport.h"
#include "records/Sql.h"

namespace pedis::records {

std::optional<SessionLink> scanOfSession(const RecordsDb& db, const QString& folder) {
    if (folder.isEmpty()) return std::nullopt;
    // Stored as Session::folder() gives it (absolute); also match the cleaned form.
    const QString path = QFileInfo(folder).absoluteFilePath();
    QSqlQuery q = sql::exec(sql::database(db.connectionName()), "finding the session's scan",
                            "SELECT s.id, s.visit_id, v.patient_id FROM scans s JOIN visits v ON "
                            "v.id = s.visit_id WHERE s.session_folder IN (?, ?) "
                            "ORDER BY s.imported_utc DESC, s.id DESC",
                            {path, QDir::cleanPath(path)});
    if (!q.next()) return std::nullopt;
    return SessionLink{q.value(0).toString(), q.value(1).toString(), q.value(2).toString()};
}

QString resolveMetric(const QString& nameOrShort) {
    const QString m = nameOrShort.trimmed().toLower();
    if (m == "area") return QStringLiteral("wound_area_mm2");
    if (m == "depth") return QStringLiteral("wound_depth_mm");
    if (m == "volume") return QStringLiteral("wound_volume_mm3");
    const QStringList known = knownMetrics("wound") + knownMetrics("foot");
    if (known.contains(m)) return m;
    throw Error(QStringLiteral("'%1' is not a metric; use area, depth, volume or one of: %2")
                    .arg(nameOrShort, known.join(", ")));
}

}  // namespace pedis::records
