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

/// `parse(object)` of the JSON object stored at `path`, or nothing when the file does not exist.
/// A pedis::Error thrown by `parse` is thrown again naming the path, followed by `whatToDo`.
template <class Parse>
auto parseJsonObjectFile(const QString& path, const QString& whatToDo, Parse parse)
    -> std::optional<decltype(parse(QJsonObject()))> {
    const std::optional<QJsonObject> saved = readJsonObjectFile(path, whatToDo);
    if (!saved) return std::nullopt;
    try {
        return parse(*saved);
    } catch (const Error& e) {
        throw Error(QStringLiteral("'%1': %2; %3").arg(path, e.message(), whatToDo));
    }
}

}  // namespace pedis::core
