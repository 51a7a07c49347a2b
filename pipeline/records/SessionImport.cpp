#include "records/SessionImport.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/JsonFile.h"
#include "core/Session.h"
#include "core/SessionFiles.h"

namespace pedis::records {
namespace {

struct Field {
    const char* key;     ///< key in the results file
    const char* metric;  ///< stored name
    double factor;       ///< file unit -> stored unit
    const char* unit;
};

// wound.json (pipeline/wound/WoundData.cpp, WoundMeasurements::toJson).
const Field kWound[] = {
    {"area_cm2", "wound_area_mm2", 100.0, "mm2"},
    {"perimeter_mm", "wound_perimeter_mm", 1.0, "mm"},
    {"length_mm", "wound_length_mm", 1.0, "mm"},
    {"width_mm", "wound_width_mm", 1.0, "mm"},
    {"max_depth_mm", "wound_depth_mm", 1.0, "mm"},
    {"volume_cm3", "wound_volume_mm3", 1000.0, "mm3"},
    {"kundin_area_cm2", "wound_kundin_area_mm2", 100.0, "mm2"},
    {"lw_cm2", "wound_lw_area_mm2", 100.0, "mm2"},
    {"bed_area_cm2", "wound_bed_area_mm2", 100.0, "mm2"},
};

// measurements.json, per foot (pipeline/measurement/FootMeasurement.cpp, toJson).
const Field kFoot[] = {
    {"foot_length", "foot_length_mm", 1.0, "mm"},
    {"foot_width", "foot_width_mm", 1.0, "mm"},
    {"ball_girth", "ball_girth_mm", 1.0, "mm"},
    {"instep_girth", "instep_girth_mm", 1.0, "mm"},
    {"short_heel_girth", "short_heel_girth_mm", 1.0, "mm"},
    {"metatarsus_height", "metatarsus_height_mm", 1.0, "mm"},
    {"tarsus_height", "tarsus_height_mm", 1.0, "mm"},
    {"talus_height", "talus_height_mm", 1.0, "mm"},
    {"foot_breadth_max", "foot_breadth_max_mm", 1.0, "mm"},
    {"ball_girth_section_length", "ball_girth_section_mm", 1.0, "mm"},
    {"instep_girth_section_length", "instep_girth_section_mm", 1.0, "mm"},
    {"short_heel_girth_section_length", "short_heel_girth_section_mm", 1.0, "mm"},
};

QJsonObject readJson(const QString& path) {
    return core::readRequiredJsonObjectFile(path, QStringLiteral("run the pipeline again to rewrite it"));
}

void take(const QJsonObject& o, const Field& f, const QString& side, QList<Measurement>& out) {
    const QJsonValue v = o.value(QLatin1String(f.key));
    if (v.isDouble())
        out << Measurement{side, QString::fromLatin1(f.metric), v.toDouble() * f.factor,
                           QString::fromLatin1(f.unit)};
}

}  // namespace

QStringList knownMetrics(const QString& kind) {
    QStringList names;
    if (kind == "wound")
        for (const Field& f : kWound) names << QString::fromLatin1(f.metric);
    else
        for (const Field& f : kFoot) names << QString::fromLatin1(f.metric);
    return names;
}

QString resultsKey(const QString& metric) {
    for (const Field& f : kWound)
        if (metric == QLatin1String(f.metric)) return QString::fromLatin1(f.key);
    for (const Field& f : kFoot)
        if (metric == QLatin1String(f.metric)) return QString::fromLatin1(f.key);
    return {};
}

Scan readSessionResults(const QString& sessionFolder, const QString& resultsFolder,
                        const QString& site) {
    const core::Session session = core::Session::load(sessionFolder);  // clear errors if not one
    Scan scan;
    scan.kind = session.kind() == "wound" ? QStringLiteral("wound") : QStringLiteral("foot");
    scan.site = site.trimmed();
    scan.sessionFolder = session.folder();
    scan.sessionId = session.id();
    const QDir results(resultsFolder.isEmpty() ? core::files::resultsFolderOf(sessionFolder)
                                               : resultsFolder);
    const QString file = results.absoluteFilePath(scan.kind == "wound" ? core::files::kWound
                                                                       : core::files::kMeasurements);
    if (!QFileInfo::exists(file))
        throw Error(
            QStringLiteral("'%1' is missing: run the %2 pipeline on the session first "
                           "('pedis-cli run SESSION --out DIR'), then give DIR as the results "
                           "folder (scan add --results DIR)")
                .arg(file, scan.kind));
    scan.resultsFile = file;
    const QJsonObject json = readJson(file);
    if (scan.kind == "wound") {
        if (json.value("scale_source").toString() == "none")
            throw Error(
                QStringLiteral("'%1' has no metric scale (no marker was found), so it holds no "
                               "area, depth or volume to record; retake the photos with the marker")
                    .arg(file));
        for (const Field& f : kWound) take(json, f, QString(), scan.measurements);
    } else {
        for (const QString side : {QStringLiteral("left"), QStringLiteral("right")})
            if (json.value(side).isObject())
                for (const Field& f : kFoot)  // a reviewed foot: the values the clinician saw
                    take(core::files::reportedFootValues(json.value(side).toObject()), f, side,
                         scan.measurements);
    }
    if (scan.measurements.isEmpty())
        throw Error(QStringLiteral("'%1' holds no measurements; run the %2 pipeline again")
                        .arg(file, scan.kind));
    return scan;
}

}  // namespace pedis::records
