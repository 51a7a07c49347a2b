#pragma once
// The one table of the foot measurements and landmarks: key (as in measurements.json), symbol,
// unit, translated name and definition (domain.md, "Foot measurements"; RGB-D document §4.6),
// and the landmarks each measurement depends on. The GUI's tooltips and table, the CSV export
// and reports all read it from here.
//
//   for (const auto& d : footMeasurementDefinitions())
//       qDebug() << d.symbol << d.name << measurementValue(m, d.key) << d.unit;
#include <Eigen/Core>
#include <QList>
#include <QString>
#include <QStringList>

#include "measurement/FootMeasurement.h"
#include "measurement/MeasurementDefinitions.h"

namespace pedis::measurement {

struct LandmarkDefinition {
    QString key;         ///< "P1" ... "P8", "toe" (tip of the longest toe)
    QString label;       ///< shown on the handle: "P1" ... "P8", "T"
    QString name;        ///< translated anatomical name
    QString definition;  ///< translated
};

/// The editable landmarks: P1-P8 and the tip of the longest toe.
QList<LandmarkDefinition> footLandmarkDefinitions();
/// The definition of `key`; throws pedis::Error naming the known keys for an unknown one.
MeasurementDefinition footMeasurementDefinition(const QString& key);

/// The automatic value (mm) of measurement `key` (girths: the tape, convex hull). Throws
/// pedis::Error for an unknown key.
double measurementValue(const FootMeasurements& m, const QString& key);
/// The girth result of a girth key, nullptr for the others.
const GirthResult* girthResult(const FootMeasurements& m, const QString& key);
/// Landmark `key` (world mm). Throws pedis::Error for an unknown key.
Eigen::Vector3d landmarkPosition(const FootLandmarks& lm, const QString& key);
/// Sets landmark `key` to `world_mm`. Throws pedis::Error for an unknown key.
void setLandmarkPosition(FootLandmarks& lm, const QString& key, const Eigen::Vector3d& world_mm);
/// Measurement keys that depend on landmark `landmarkKey` under `options` (the instep girth
/// also depends on P7 with the p6_p7 rule).
QStringList measurementsDependingOn(const QString& landmarkKey, const MeasureOptions& options = {});

}  // namespace pedis::measurement
