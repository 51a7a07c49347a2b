#pragma once
// The one reader of JSON files holding an object (session.json, calibrations, camera files, ...).
// Messages name the file, what is wrong (the parse error and its offset) and what to do.
//
//   const QJsonObject j = core::readRequiredJsonObjectFile(path, "calibrate the rig again");
//   if (auto saved = core::readJsonObjectFile(path, "fix or remove it")) use(*saved);
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <optional>

#include "core/AtomicFile.h"
#include "core/Error.h"

namespace pedis::core {

namespace detail {
/// The JSON object in the existing file `path`; throws pedis::Error otherwise.
inline QJsonObject parseJsonObjectAt(const QString& path, const QString& whatToDo) {
    QJsonParseError err;
    const QJsonDocument doc = QJsonDocument::fromJson(readWholeFile(path), &err);
    if (err.error != QJsonParseError::NoError)
        throw Error(QStringLiteral("'%1' is not a JSON object (%2 at offset %3); %4")
                        .arg(path, err.errorString(), QString::number(err.offset), whatToDo));
    if (!doc.isObject())
        throw Error(QStringLiteral("'%1' is not a JSON object (its top level is not an object); %2")
                        .arg(path, whatToDo));
    return doc.object();
}
}  // namespace detail

/// The JSON object stored at `path`, or nothing when the file does not exist. Throws pedis::Error
/// naming the path when it cannot be read, or when it is not a JSON object ("'PATH' is not a JSON
/// object (PARSE ERROR at offset N); WHAT TO DO").
inline std::optional<QJsonObject> readJsonObjectFile(const QString& path, const QString& whatToDo) {
    if (!QFileInfo::exists(path)) return std::nullopt;
    return detail::parseJsonObjectAt(path, whatToDo);
}

/// The JSON object stored at `path`. Throws pedis::Error: "'PATH' does not exist; WHAT TO DO"
/// when there is no such file, and as readJsonObjectFile when it cannot be read or is not a
/// JSON object.
inline QJsonObject readRequiredJsonObjectFile(const QString& path, const QString& whatToDo) {
    if (!QFileInfo::exists(path))
        throw Error(QStringLiteral("'%1' does not exist; %2").arg(path, whatToDo));
    return detail::parseJsonObjectAt(path, whatToDo);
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
