#pragma once
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <optional>

#include "core/AtomicFile.h"
#include "core/Error.h"

namespace pedis::core {

/// The JSON object stored at `path`, or nothing when the file does not exist. Throws pedis::Error
/// naming the path and the parse error, followed by `whatToDo`, when it is not a JSON object.
inline std::optional<QJsonObject> readJsonObjectFile(const QString& path, const QString& whatToDo) {
    if (!QFileInfo::exists(path)) return std::nullopt;
    QJsonParseError err;
    const QJsonDocument doc = QJsonDocument::fromJson(readWholeFile(path), &err);
    if (err.error != QJsonParseError::NoError || !doc.isObject())
        throw Error(QStringLiteral("'%1' is not a JSON object (%2); %3")
                        .arg(path, err.errorString(), whatToDo));
    return doc.object();
}

}  // namespace pedis::core
