#include "measurement/MeasurementDefinitions.h"

#include <QCoreApplication>

// The foot table, with its translations and landmark dependencies, is in FootDefinitions.cpp.

namespace pedis::measurement {

namespace {
#define W(text) QT_TRANSLATE_NOOP("WoundDefinitions", text)
struct WoundRow {
    const char *key, *name, *unit, *definition, *loinc, *loincDisplay;
    int decimals;
};
// clang-format off
const WoundRow kWoundRows[] = {
    {"area_cm2", W("Wound area"), "cm2",
     W("Planimetric area inside the wound edge, on the reconstructed peri-wound skin surface."),
     "89260-4", "Area of wound", 2},
    {"perimeter_mm", W("Wound perimeter"), "mm", W("Length of the wound edge on the skin surface."), "", "", 1},
    {"length_mm", W("Wound length"), "mm", W("Longest extent between two points of the wound edge."),
     "39126-8", "Length of Wound", 1},
    {"width_mm", W("Wound width"), "mm",
     W("Longest extent perpendicular to the length, in the skin's tangent plane."), "39125-0", "Width of Wound", 1},
    {"max_depth_mm", W("Wound depth"), "mm",
     W("Deepest point of the wound bed below the reconstructed peri-wound skin surface."),
     "39127-6", "Depth of Wound", 1},
    {"volume_cm3", W("Wound volume"), "cm3",
     W("Space between the peri-wound skin surface and the wound bed (no LOINC code)."), "", "", 2},
    {"lw_cm2", W("Length x width"), "cm2",
     W("Ruler estimate L x W (overestimates the area by 29-44 %)."), "", "", 2},
    {"kundin_area_cm2", W("Kundin area"), "cm2", W("Ellipse estimate L x W x pi / 4."), "", "", 2},
};
// clang-format on
#undef W
}  // namespace

QList<MeasurementDefinition> woundMeasurementDefinitions() {
    // Names and definitions in the installed language; the LOINC display stays LOINC's (English).
    QList<MeasurementDefinition> table;
    for (const WoundRow& r : kWoundRows) {
        MeasurementDefinition d;
        d.key = QString::fromLatin1(r.key);
        d.name = QCoreApplication::translate("WoundDefinitions", r.name);
        d.unit = QString::fromLatin1(r.unit);
        d.definition = QCoreApplication::translate("WoundDefinitions", r.definition);
        d.loinc = QString::fromLatin1(r.loinc);
        d.loincDisplay = QString::fromLatin1(r.loincDisplay);
        d.decimals = r.decimals;
        table << d;
    }
    return table;
}

QString formatMeasurementValue(double value, const MeasurementDefinition& definition) {
    return QString::number(value, 'f', definition.decimals);
}

QString formatMeasurement(double value, const MeasurementDefinition& definition) {
    return formatMeasurementValue(value, definition) + QLatin1Char(' ') + definition.unit;
}

std::optional<MeasurementDefinition> findMeasurementDefinition(const QString& key) {
    for (const auto& table : {footMeasurementDefinitions(), woundMeasurementDefinitions()})
        for (const auto& d : table)
            if (d.key == key) return d;
    return std::nullopt;
}

}  // namespace pedis::measurement
