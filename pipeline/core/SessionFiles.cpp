#include "core/SessionFiles.h"

#include <QDir>
#include <QFileInfo>

namespace pedis::core::files {

QString calibrationFile(const QString& method) {
    return QStringLiteral("%1/%2_calibration.json").arg(QLatin1String(kCalibrationFolder), method);
}
QString lineGridImage(const QString& camera) {
    return QStringLiteral("%1/linegrid_%2.png").arg(QLatin1String(kCalibrationFolder), camera);
}
QString colourFrame(const QString& camera) {
    return QStringLiteral("%1/%2.png").arg(QLatin1String(kFramesFolder), camera);
}
QString woundPhoto(int number, const QString& extension) {
    return QStringLiteral("%1/photo_%2.%3").arg(QLatin1String(kPhotosFolder)).arg(number).arg(extension);
}
QString outlineMask(int number) {
    return QStringLiteral("%1/photo_%2_outline.png").arg(QLatin1String(kMasksFolder)).arg(number);
}
QString tissueMask(int number) {
    return QStringLiteral("%1/photo_%2_tissue.png").arg(QLatin1String(kMasksFolder)).arg(number);
}
QString chessboardPhoto(int number) {
    return QStringLiteral("%1/chessboard_%2.jpg").arg(QLatin1String(kCalibrationFolder)).arg(number, 2, 10, QLatin1Char('0'));
}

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
