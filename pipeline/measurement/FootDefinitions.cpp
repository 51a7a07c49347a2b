#include "measurement/FootDefinitions.h"

#include <QCoreApplication>

#include "core/Error.h"

namespace pedis::measurement {

namespace {

struct MeasurementRow {
    const char* key;
    const char* symbol;
    const char* name;
    const char* definition;
    const char* landmarks;  ///< space-separated
    bool girth;
};

// clang-format off
constexpr MeasurementRow kMeasurements[] = {
    {"foot_length", "L", QT_TRANSLATE_NOOP("FootDefinitions", "Foot length"),
     QT_TRANSLATE_NOOP("FootDefinitions",
         "From the pternion (rearmost heel point, P4) to the tip of the longest toe, parallel to "
         "the foot axis (P4 to the tip of the second toe, P3); standing, weight on both feet."),
     "P3 P4 toe", false},
    {"foot_width", "W", QT_TRANSLATE_NOOP("FootDefinitions", "Foot width"),
     QT_TRANSLATE_NOOP("FootDefinitions",
         "Distance across the foot axis between the metatarsale tibiale (P1, 1st metatarsal head) "
         "and the metatarsale fibulare (P2, 5th metatarsal head)."),
     "P1 P2 P3 P4", false},
    {"ball_girth", "C1", QT_TRANSLATE_NOOP("FootDefinitions", "Ball girth"),
     QT_TRANSLATE_NOOP("FootDefinitions",
         "Tape round the foot over the metatarsale tibiale (P1) and fibulare (P2), in the plane "
         "through P1, P2 and the dorsal point P5; the tape bridges the arch (convex hull of the "
         "section)."),
     "P1 P2 P5", true},
    {"instep_girth", "C2", QT_TRANSLATE_NOOP("FootDefinitions", "Instep girth"),
     QT_TRANSLATE_NOOP("FootDefinitions",
         "Shortest tape through the instep point (P6, dorsal prominence of the middle cuneiform) "
         "and round the sole, across the foot axis (convex hull of the section)."),
     "P3 P4 P6", true},
    {"short_heel_girth", "C3", QT_TRANSLATE_NOOP("FootDefinitions", "Short heel girth"),
     QT_TRANSLATE_NOOP("FootDefinitions",
         "Tape round the back of the heel (P4) and over the ankle-instep junction (P8), in the "
         "plane through P4 and P8 across the foot axis."),
     "P3 P4 P8", true},
    {"metatarsus_height", "H1", QT_TRANSLATE_NOOP("FootDefinitions", "Height of metatarsus"),
     QT_TRANSLATE_NOOP("FootDefinitions",
         "Height above the platform of the dorsal point over the metatarsal heads (P5)."),
     "P5", false},
    {"tarsus_height", "H2", QT_TRANSLATE_NOOP("FootDefinitions", "Height of tarsus"),
     QT_TRANSLATE_NOOP("FootDefinitions",
         "Height above the platform of the instep point (P6)."),
     "P6", false},
    {"talus_height", "H3", QT_TRANSLATE_NOOP("FootDefinitions", "Height of talus"),
     QT_TRANSLATE_NOOP("FootDefinitions",
         "Height above the platform of the highest point of the talus region (P7)."),
     "P7", false},
};

struct LandmarkRow {
    const char* key;
    const char* label;
    const char* name;
    const char* definition;
};

constexpr LandmarkRow kLandmarks[] = {
    {"P1", "P1", QT_TRANSLATE_NOOP("FootDefinitions", "Metatarsale tibiale"),
     QT_TRANSLATE_NOOP("FootDefinitions", "Most medial prominence of the 1st metatarsal head.")},
    {"P2", "P2", QT_TRANSLATE_NOOP("FootDefinitions", "Metatarsale fibulare"),
     QT_TRANSLATE_NOOP("FootDefinitions", "Most lateral prominence of the 5th metatarsal head.")},
    {"P3", "P3", QT_TRANSLATE_NOOP("FootDefinitions", "Tip of the second toe"),
     QT_TRANSLATE_NOOP("FootDefinitions", "Front end of the foot axis.")},
    {"P4", "P4", QT_TRANSLATE_NOOP("FootDefinitions", "Pternion"),
     QT_TRANSLATE_NOOP("FootDefinitions", "Rearmost point of the heel; rear end of the foot axis.")},
    {"P5", "P5", QT_TRANSLATE_NOOP("FootDefinitions", "Metatarsus point"),
     QT_TRANSLATE_NOOP("FootDefinitions", "Dorsal point over the metatarsal heads (height H1).")},
    {"P6", "P6", QT_TRANSLATE_NOOP("FootDefinitions", "Instep point"),
     QT_TRANSLATE_NOOP("FootDefinitions",
         "Dorsal prominence of the middle cuneiform (height H2, instep girth).")},
    {"P7", "P7", QT_TRANSLATE_NOOP("FootDefinitions", "Talus point"),
     QT_TRANSLATE_NOOP("FootDefinitions", "Highest point of the talus region (height H3).")},
    {"P8", "P8", QT_TRANSLATE_NOOP("FootDefinitions", "Ankle-instep junction"),
     QT_TRANSLATE_NOOP("FootDefinitions",
         "Where the instep meets the front of the leg (short heel girth).")},
    {"toe", "T", QT_TRANSLATE_NOOP("FootDefinitions", "Tip of the longest toe"),
     QT_TRANSLATE_NOOP("FootDefinitions", "Front end of the foot length.")},
};
// clang-format on

QString tr(const char* text) {
    return QCoreApplication::translate("FootDefinitions", text);
}

MeasurementDefinition fromRow(const MeasurementRow& r) {
    MeasurementDefinition d;
    d.key = QString::fromLatin1(r.key);
    d.symbol = QString::fromLatin1(r.symbol);
    d.unit = QStringLiteral("mm");
    d.name = tr(r.name);
    d.definition = tr(r.definition);
    d.landmarks = QString::fromLatin1(r.landmarks).split(' ', Qt::SkipEmptyParts);
    d.girth = r.girth;
    return d;
}

QStringList measurementKeys() {
    QStringList keys;
    for (const auto& r : kMeasurements) keys << QString::fromLatin1(r.key);
    return keys;
}

QStringList landmarkKeys() {
    QStringList keys;
    for (const auto& r : kLandmarks) keys << QString::fromLatin1(r.key);
    return keys;
}

Eigen::Vector3d* landmarkSlot(FootLandmarks& lm, const QString& key) {
    if (key == QLatin1String("P1")) return &lm.P1;
    if (key == QLatin1String("P2")) return &lm.P2;
    if (key == QLatin1String("P3")) return &lm.P3;
    if (key == QLatin1String("P4")) return &lm.P4;
    if (key == QLatin1String("P5")) return &lm.P5;
    if (key == QLatin1String("P6")) return &lm.P6;
    if (key == QLatin1String("P7")) return &lm.P7;
    if (key == QLatin1String("P8")) return &lm.P8;
    if (key == QLatin1String("toe")) return &lm.longestToeTip;
    throw Error(
        QCoreApplication::translate("Measurement", "Unknown landmark '%1'; known landmarks: %2.")
            .arg(key, landmarkKeys().join(", ")));
}

}  // namespace

QList<MeasurementDefinition> footMeasurementDefinitions() {
    QList<MeasurementDefinition> list;
    for (const auto& r : kMeasurements) list << fromRow(r);
    return list;
}

QList<LandmarkDefinition> footLandmarkDefinitions() {
    QList<LandmarkDefinition> list;
    for (const auto& r : kLandmarks)
        list << LandmarkDefinition{QString::fromLatin1(r.key), QString::fromLatin1(r.label),
                                   tr(r.name), tr(r.definition)};
    return list;
}

MeasurementDefinition footMeasurementDefinition(const QString& key) {
    for (const auto& r : kMeasurements)
        if (key == QLatin1String(r.key)) return fromRow(r);
    throw Error(QCoreApplication::translate("Measurement",
                                            "Unknown measurement '%1'; known measurements: %2.")
                    .arg(key, measurementKeys().join(", ")));
}

double measurementValue(const FootMeasurements& m, const QString& key) {
    if (key == QLatin1String("foot_length")) return m.footLength_mm;
    if (key == QLatin1String("foot_width")) return m.footWidth_mm;
    if (key == QLatin1String("metatarsus_height")) return m.metatarsusHeight_mm;
    if (key == QLatin1String("tarsus_height")) return m.tarsusHeight_mm;
    if (key == QLatin1String("talus_height")) return m.talusHeight_mm;
    if (const GirthResult* g = girthResult(m, key)) return g->convex_mm;
    footMeasurementDefinition(key);  // throws with the known keys
    return 0;
}

const GirthResult* girthResult(const FootMeasurements& m, const QString& key) {
    if (key == QLatin1String("ball_girth")) return &m.ballGirth;
    if (key == QLatin1String("instep_girth")) return &m.instepGirth;
    if (key == QLatin1String("short_heel_girth")) return &m.shortHeelGirth;
    return nullptr;
}

Eigen::Vector3d landmarkPosition(const FootLandmarks& lm, const QString& key) {
    return *landmarkSlot(const_cast<FootLandmarks&>(lm), key);
}

void setLandmarkPosition(FootLandmarks& lm, const QString& key, const Eigen::Vector3d& world_mm) {
    *landmarkSlot(lm, key) = world_mm;
}

QStringList measurementsDependingOn(const QString& landmarkKey, const MeasureOptions& options) {
    FootLandmarks probe;
    landmarkSlot(probe, landmarkKey);  // throws for unknown keys
    QStringList keys;
    for (const auto& r : kMeasurements) {
        const QStringList deps = QString::fromLatin1(r.landmarks).split(' ', Qt::SkipEmptyParts);
        const bool literalInstep = QLatin1String(r.key) == QLatin1String("instep_girth") &&
                                   options.instepRule == QLatin1String("p6_p7") &&
                                   landmarkKey == QLatin1String("P7");
        if (deps.contains(landmarkKey) || literalInstep) keys << QString::fromLatin1(r.key);
    }
    return keys;
}

}  // namespace pedis::measurement
