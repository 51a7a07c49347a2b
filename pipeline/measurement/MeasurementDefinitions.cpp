#include "MeasurementDefinitions.h"

// The foot table, with its translations and landmark dependencies, is in FootDefinitions.cpp.

namespace pedis::measurement {

const QList<MeasurementDefinition>& woundMeasurementDefinitions() {
    static const QList<MeasurementDefinition> table = {
        {"area_cm2", "Wound area", "cm2",
         "Planimetric area inside the wound edge, on the reconstructed peri-wound skin surface.",
         "89260-4", "Area of wound", 2},
        {"perimeter_mm", "Wound perimeter", "mm", "Length of the wound edge on the skin surface.", ""},
        {"length_mm", "Wound length", "mm", "Longest extent between two points of the wound edge.",
         "39126-8", "Length of Wound", 1},
        {"width_mm", "Wound width", "mm",
         "Longest extent perpendicular to the length, in the skin's tangent plane.", "39125-0", "Width of Wound", 1},
        {"max_depth_mm", "Wound depth", "mm",
         "Deepest point of the wound bed below the reconstructed peri-wound skin surface.",
         "39127-6", "Depth of Wound", 1},
        {"volume_cm3", "Wound volume", "cm3",
         "Space between the peri-wound skin surface and the wound bed (no LOINC code).", "", "", 2},
        {"lw_cm2", "Length x width", "cm2",
         "Ruler estimate L x W (overestimates the area by 29-44 %).", "", "", 2},
        {"kundin_area_cm2", "Kundin area", "cm2", "Ellipse estimate L x W x pi / 4.", "", "", 2},
    };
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
