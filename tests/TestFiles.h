#pragma once
// Helpers the tests share for the files a run writes.
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>

namespace pedis::test {

/// The JSON object in the file at `path`; empty when the file is missing, unreadable or not a
/// JSON object (the caller's assertions on its keys then fail with the key's name).
inline QJsonObject readJson(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    return QJsonDocument::fromJson(f.readAll()).object();
}

}  // namespace pedis::test
