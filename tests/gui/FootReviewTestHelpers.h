#pragma once
// Helpers of the foot review's GUI tests (test_document_model_gui, test_autosave_edits_gui).
#include <Eigen/Core>
#include <QJsonObject>
#include <QJsonValue>
#include <QStringList>

#include "FootReviewController.h"
#include "MainWindow.h"

namespace pedis::test {

/// The mesh vertex of `side` nearest to `p` (world mm).
inline Eigen::Vector3d nearestVertex(const app::MainWindow& w, const QString& side, const Eigen::Vector3d& p) {
    Eigen::Vector3d best = p;
    double bestD = 1e30;
    for (const Eigen::Vector3f& v : w.review()->mesh(side)->mesh.vertices_mm) {
        const double d = (v.cast<double>() - p).squaredNorm();
        if (d < bestD) {
            bestD = d;
            best = v.cast<double>();
        }
    }
    return best;
}

/// The value at `path` (keys) in `o`; undefined when a key is missing.
inline QJsonValue at(const QJsonObject& o, const QStringList& path) {
    QJsonValue v = o;
    for (const QString& k : path) v = v.toObject().value(k);
    return v;
}

}  // namespace pedis::test
