#include "MeasurementDefinitions.h"

namespace pedis::measurement {

const QList<MeasurementDefinition>& footMeasurementDefinitions() {
    static const QList<MeasurementDefinition> table = {
        {"foot_length", "Foot length", "mm",
         "Pternion (rearmost heel point) to the tip of the longest toe, parallel to the foot axis "
         "(pternion to the tip of the 2nd toe), standing.", ""},
        {"foot_width", "Foot width", "mm",
         "Breadth between metatarsale tibiale and metatarsale fibulare, perpendicular to the foot "
         "axis.", ""},
        {"ball_girth", "Ball girth", "mm",
         "Tape round the foot over metatarsale tibiale and metatarsale fibulare (the 1st and 5th "
         "metatarsal heads); perimeter of the convex hull of the section (a tape bridges the arch).",
         ""},
        {"instep_girth", "Instep girth", "mm",
         "Tape through the instep point (dorsal prominence of the middle cuneiform) and round the "
         "sole; convex-hull perimeter of the section.", ""},
        {"short_heel_girth", "Short heel girth", "mm",
         "Tape round the back of the heel (pternion) and over the ankle-instep junction; "
         "convex-hull perimeter of the section.", ""},
        {"metatarsus_height", "Height of metatarsus (H1)", "mm",
         "Height above the platform of the dorsum over the metatarsal heads (P5).", ""},
        {"tarsus_height", "Height of tarsus (H2)", "mm",
         "Height above the platform of the instep point (P6).", ""},
        {"talus_height", "Height of talus (H3)", "mm",
         "Height above the platform of the highest point of the talus region (P7).", ""},
    };
    return table;
}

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

const MeasurementDefinition* findMeasurementDefinition(const QString& key) {
    for (const auto* table : {&footMeasurementDefinitions(), &woundMeasurementDefinitions()})
        for (const auto& d : *table)
            if (d.key == key) return &d;
    return nullptr;
}

}  // namespace pedis::measurement
