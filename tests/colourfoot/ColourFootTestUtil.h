#pragma once
// Shared helpers of the colour-foot suites: simulated sessions (through pedis-cli simulate, the
// same writer users run) and their ground truth.
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "geometry/ProjectionMatrix.h"

namespace pedis::test {

inline QJsonObject readJsonObject(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    return QJsonDocument::fromJson(f.readAll()).object();
}

/// Runs `pedis-cli simulate foot-color` into `dir` with extra --set options; true on success.
inline bool simulateColourSession(const QString& dir, int seed, const QStringList& sets = {}) {
    QStringList args{"simulate", "foot-color", "--out", dir, "--seed", QString::number(seed)};
    for (const QString& s : sets) args << "--set" << s;
    QProcess p;
    p.start(PEDIS_CLI, args);
    if (!p.waitForFinished(120000) || p.exitCode() != 0) {
        qWarning() << "simulate failed:" << p.readAllStandardError();
        return false;
    }
    return true;
}

/// Exact P of `camera` from ground_truth/projection_matrices.json.
inline geometry::Matrix34 exactProjection(const QString& session, const QString& camera) {
    const QJsonObject gt = readJsonObject(session + "/ground_truth/projection_matrices.json");
    geometry::Matrix34 P = geometry::Matrix34::Zero();
    for (const QJsonValue& v : gt.value("cameras").toArray())
        if (v.toObject().value("camera").toString() == camera) {
            const QJsonArray rows = v.toObject().value("P").toArray();
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 4; ++c) P(r, c) = rows[r].toArray()[c].toDouble();
        }
    return P;
}

}  // namespace pedis::test
