#include "core/SessionFiles.h"

#include <QDir>
#include <QFileInfo>

namespace pedis::core::files {

QString footMeshFile(const QString& side, const QString& extension) {
    return side + QLatin1Char('.') + extension;
}

bool holdsResults(const QString& folder) {
    const QDir d(folder);
    return d.exists(QString::fromLatin1(kMeasurements)) || d.exists(QString::fromLatin1(kWound));
}

QString resultsFolderOf(const QString& sessionFolder) {
    const QString sub = QDir(sessionFolder).filePath(QString::fromLatin1(kResultsFolder));
    return holdsResults(sub) ? sub : sessionFolder;
}

QJsonObject reportedFootValues(const QJsonObject& foot) {
    QJsonObject values = foot;
    const QJsonObject reported = foot.value(QStringLiteral("reported")).toObject();
    for (auto it = reported.begin(); it != reported.end(); ++it)
        if (it.value().isDouble()) values[it.key()] = it.value();
    return values;
}

}  // namespace pedis::core::files
