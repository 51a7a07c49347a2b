#pragma once
// One table of what every reported measurement means (domain.md; RGB-D document §4.6 for the
// foot, ulcer document §2.10 for the wound): its measurements.json / wound.json key, display
// name, unit and definition, and its LOINC code where one exists. The GUI's tooltips, the PDF
// report, the CSV export and the FHIR export all read it, so a definition is written once.
#include <QList>
#include <QString>
#include <QStringList>
#include <optional>

namespace pedis::measurement {

struct MeasurementDefinition {
    QString key;         ///< key in measurements.json (per foot) or wound.json
    QString name;        ///< display name, e.g. "Ball girth"
    QString unit;        ///< "mm", "cm2" or "cm3" (UCUM spelling)
    QString definition;  ///< one or two sentences for the clinician
    QString loinc;       ///< LOINC code, "" when there is none (wound volume, foot measurements)
    QString loincDisplay;  ///< LOINC's display name of that code
    int decimals = 1;    ///< decimals shown in tables (the values' resolution)
    QString symbol;      ///< the document's symbol: "L", "W", "C1".."C3", "H1".."H3"; "" for the wound
    QStringList landmarks;  ///< foot: the landmark keys it depends on (P1-P8, "toe")
    bool girth = false;     ///< foot: a girth (has a plane and a section curve)
};

/// `value` with the definition's decimals and unit, e.g. "12.34 cm2".
QString formatMeasurement(double value, const MeasurementDefinition& definition);
/// `value` with the definition's decimals, no unit.
QString formatMeasurementValue(double value, const MeasurementDefinition& definition);

/// The eight foot parameters of the RGB-D document in report order (L, W, C1-C3, H1-H3),
/// translated with the language installed when called (FootDefinitions.cpp).
QList<MeasurementDefinition> footMeasurementDefinitions();
/// The wound's 3D measurements, in report order, translated with the language installed when called.
QList<MeasurementDefinition> woundMeasurementDefinitions();
/// The definition of `key` in either table, or nothing.
std::optional<MeasurementDefinition> findMeasurementDefinition(const QString& key);

}  // namespace pedis::measurement
