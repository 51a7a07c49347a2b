#include "measurement/FootReview.h"

#include <Eigen/Geometry>
#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/Error.h"

namespace pedis::measurement {

using Eigen::Vector3d;
using geometry::TriangleMesh;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDeg = M_PI / 180.0;
/// Interactive instep search: at most ±this from the previous plane, in 1° steps, then refined.
constexpr int kInstepWindow_deg = 12;
constexpr double kEdited_mm = 1e-3;

bool finite(const Vector3d& p) {
    return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

/// Turns the F-axis to the horizontal direction from P4 towards P3.
void axisFromP3P4(FootLandmarks& lm) {
    const Vector3d d(lm.P3.x() - lm.P4.x(), 0, lm.P3.z() - lm.P4.z());
    if (d.norm() < 1e-6)
        throw Error(QCoreApplication::translate(
            "Measurement",
            "Landmarks: P3 (second toe tip) and P4 (pternion) are on one vertical "
            "line, so they define no foot axis. Move one of them along the foot."));
    lm.footAxis = d.normalized();
    lm.axisAngle_deg = std::atan2(lm.footAxis.x(), lm.footAxis.z()) / kDeg;
}

Vector3d acrossOf(const FootLandmarks& lm) {
    return Vector3d::UnitY().cross(Vector3d(lm.footAxis.x(), 0, lm.footAxis.z()).normalized());
}

/// Step 7 near the previous plane: the planes through P6 that contain the family's axis
/// (x' for "transverse", P6-P7 for "p6_p7"), turned by up to ±kInstepWindow_deg from the
/// previous instep plane; the smallest valid girth, refined by golden-section search.
GirthResult localInstep(const TriangleMesh& mesh, const FootMeasurements& m,
                        const GirthResult& previous, const MeasureOptions& o, bool* ok) {
    const FootLandmarks& lm = m.landmarks;
    const bool literal = o.instepRule == QLatin1String("p6_p7");
    const Vector3d u = literal ? Vector3d((lm.P7 - lm.P6).normalized()) : acrossOf(lm);
    Vector3d e1 = previous.planeNormal - previous.planeNormal.dot(u) * u;
    *ok = previous.valid && finite(u) && e1.norm() > 1e-6;
    if (!*ok) return {};
    e1.normalize();
    const Vector3d e2 = u.cross(e1);
    const std::vector<Vector3d> nears =
        literal ? std::vector<Vector3d>{lm.P6, lm.P7} : std::vector<Vector3d>{lm.P6};
    auto girthAt = [&](double deg) {
        const Vector3d n = std::cos(deg * kDeg) * e1 + std::sin(deg * kDeg) * e2;
        return girthOfSection(mesh, lm.P6, n, nears, o.instepSoleReach_mm);
    };
    // Descent from the previous plane in 1° steps (the optimum moves little between two mouse
    // events), then two parabolic steps on the bracket (the tape length is smooth near its
    // minimum); the best loop seen is returned.
    GirthResult best;
    double bestValue = kInf;
    std::map<double, double> seen;  // angle (deg) -> girth (mm), each plane cut once
    auto value = [&](double deg) {
        if (const auto it = seen.find(deg); it != seen.end()) return it->second;
        GirthResult g = girthAt(deg);
        const double v = g.valid ? g.convex_mm : kInf;
        if (v < bestValue) bestValue = v, best = std::move(g);
        return seen[deg] = v;
    };
    const int dir = value(-1) < value(1) ? -1 : 1;
    int k = 0;
    while (value(k + dir) < value(k) && std::abs(k + dir) < kInstepWindow_deg) k += dir;
    if (!std::isfinite(bestValue) || value(k + dir) < value(k)) {  // none valid, or at the edge
        *ok = false;
        return {};
    }
    double centre = k;
    for (const double h : {1.0, 0.25}) {
        const double fl = value(centre - h), fc = value(centre), fr = value(centre + h);
        const double curvature = fl - 2 * fc + fr;
        if (!std::isfinite(curvature) || curvature <= 0) break;
        const double t =
            std::clamp(centre + 0.5 * h * (fl - fr) / curvature, centre - h, centre + h);
        value(t);
        centre = t;
    }
    return best;
}

QJsonObject pointsJson(const FootLandmarks& lm) {
    QJsonObject o;
    for (const auto& d : footLandmarkDefinitions()) {
        const Vector3d p = landmarkPosition(lm, d.key);
        o[d.key] = QJsonArray{p.x(), p.y(), p.z()};
    }
    return o;
}

QStringList editedKeys(const FootReview& r) {
    QStringList keys;
    for (const auto& d : footLandmarkDefinitions())
        if (r.isLandmarkEdited(d.key)) keys << d.key;
    return keys;
}

QString csvField(const QString& s) {
    if (!s.contains(',') && !s.contains('"') && !s.contains('\n')) return s;
    return '"' + QString(s).replace('"', QStringLiteral("\"\"")) + '"';
}

}  // namespace

FootLandmarks withLandmarkMoved(const FootLandmarks& landmarks, const QString& landmarkKey,
                                const Vector3d& position_mm) {
    if (!finite(position_mm))
        throw Error(QCoreApplication::translate(
                        "Measurement",
                        "Landmark %1: the new position is not a finite point. Place it on the "
                        "mesh.")
                        .arg(landmarkKey));
    FootLandmarks lm = landmarks;
    setLandmarkPosition(lm, landmarkKey, position_mm);  // throws for an unknown key
    if (landmarkKey == QLatin1String("P3") || landmarkKey == QLatin1String("P4")) axisFromP3P4(lm);
    return lm;
}

FootMeasurements remeasureWithLandmark(const TriangleMesh& mesh, const FootMeasurements& previous,
                                       const QString& landmarkKey, const Vector3d& position_mm,
                                       const MeasureOptions& options, RemeasureMode mode) {
    FootMeasurements m = previous;
    m.landmarks = withLandmarkMoved(previous.landmarks, landmarkKey, position_mm);
    FootLandmarks& lm = m.landmarks;
    const bool axisMoved = landmarkKey == QLatin1String("P3") || landmarkKey == QLatin1String("P4");
    if (mode == RemeasureMode::Exact) return measureFoot(mesh, lm, options);

    // The formulas of measureFoot (Steps 4-8), for the measurements that depend on the key.
    const QStringList deps = measurementsDependingOn(landmarkKey, options);
    const Vector3d axis = Vector3d(lm.footAxis.x(), 0, lm.footAxis.z()).normalized();
    const Vector3d across = acrossOf(lm);
    if (deps.contains(QLatin1String("foot_length")))
        m.footLength_mm = std::abs(axis.dot(lm.longestToeTip - lm.P4));
    if (deps.contains(QLatin1String("foot_width")))
        m.footWidth_mm = std::abs(across.dot(lm.P2 - lm.P1));
    if (axisMoved && !lm.soleOutline_xz.empty()) {
        double lo = kInf, hi = -kInf;
        for (const auto& p : lm.soleOutline_xz) {
            const double x = across.dot(Vector3d(p.x(), 0, p.y()));
            lo = std::min(lo, x), hi = std::max(hi, x);
        }
        m.maxBreadth_mm = hi - lo;
    }
    m.metatarsusHeight_mm = lm.P5.y();
    m.tarsusHeight_mm = lm.P6.y();
    m.talusHeight_mm = lm.P7.y();
    if (deps.contains(QLatin1String("ball_girth")))
        m.ballGirth = girthOfSection(mesh, lm.P1, (lm.P2 - lm.P1).cross(lm.P5 - lm.P1),
                                     {lm.P1, lm.P2, lm.P5}, kInf);
    if (deps.contains(QLatin1String("short_heel_girth")))
        m.shortHeelGirth =
            girthOfSection(mesh, lm.P4, across.cross(lm.P8 - lm.P4), {lm.P4, lm.P8}, kInf);
    if (deps.contains(QLatin1String("instep_girth"))) {
        bool ok = false;
        GirthResult g = localInstep(mesh, m, previous.instepGirth, options, &ok);
        m.instepGirth = ok ? g : measureFoot(mesh, lm, options).instepGirth;
    }
    return m;
}

std::vector<Vector3d> girthPlanePatch(const GirthResult& girth, double margin_mm) {
    std::vector<Vector3d> out;
    if (!girth.valid || girth.hull_mm.size() < 3) return out;
    Vector3d c = Vector3d::Zero();
    for (const auto& p : girth.hull_mm) c += p;
    c /= double(girth.hull_mm.size());
    for (const auto& p : girth.hull_mm) {
        const Vector3d d = p - c;
        const double r = d.norm();
        out.push_back(r > 0 ? Vector3d(c + d * ((r + margin_mm) / r)) : p);
    }
    return out;
}

FootReview FootReview::fromAutomatic(const FootMeasurements& m) {
    FootReview r;
    r.detected = m.landmarks;
    r.automatic = m;
    r.measurements = m;
    return r;
}

double FootReview::value(const QString& key) const {
    const auto it = overrides_mm.find(key);
    return it != overrides_mm.end() ? *it : measurementValue(measurements, key);
}

bool FootReview::isLandmarkEdited(const QString& key) const {
    return (landmarkPosition(measurements.landmarks, key) - landmarkPosition(detected, key))
               .norm() > kEdited_mm;
}

bool FootReview::isRecomputed(const QString& key) const {
    for (const QString& l : footMeasurementDefinition(key).landmarks)
        if (isLandmarkEdited(l)) return true;
    return std::abs(measurementValue(measurements, key) - measurementValue(automatic, key)) > 1e-6;
}

QByteArray landmarksJson(const QMap<QString, FootReview>& feet) {
    QJsonObject root{{"schema_version", 1}, {"units", "mm"}, {"frame", "world"}};
    for (auto it = feet.begin(); it != feet.end(); ++it)
        root[it.key()] = QJsonObject{{"detected", pointsJson(it->detected)},
                                     {"current", pointsJson(it->measurements.landmarks)},
                                     {"edited", QJsonArray::fromStringList(editedKeys(*it))}};
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

bool isEdited(const FootReview& review) {
    return !review.overrides_mm.isEmpty() || !editedKeys(review).isEmpty();
}

QJsonObject reviewFootJson(const FootReview& review) {
    QJsonObject foot = toJson(review.measurements);
    QJsonObject reported, overrides;
    for (const auto& d : footMeasurementDefinitions()) reported[d.key] = review.value(d.key);
    for (auto o = review.overrides_mm.begin(); o != review.overrides_mm.end(); ++o)
        overrides[o.key()] = *o;
    foot["reported"] = reported;
    foot["overrides"] = overrides;
    foot["edited_landmarks"] = QJsonArray::fromStringList(editedKeys(review));
    return foot;
}

QByteArray reviewMeasurementsJson(const QMap<QString, FootReview>& feet) {
    QJsonObject root{{"schema_version", 1}, {"units", "mm"}};
    for (auto it = feet.begin(); it != feet.end(); ++it) root[it.key()] = reviewFootJson(*it);
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

std::optional<FootLandmarks> savedLandmarks(const FootReview& review,
                                            const QJsonObject& landmarksFoot) {
    FootLandmarks lm = review.detected;
    bool moved = false, axisMoved = false;
    const QJsonObject current = landmarksFoot.value(QLatin1String("current")).toObject();
    for (auto it = current.begin(); it != current.end(); ++it) {
        const QJsonArray a = it.value().toArray();
        if (a.size() != 3 || !a[0].isDouble() || !a[1].isDouble() || !a[2].isDouble())
            throw Error(QCoreApplication::translate(
                            "Measurement",
                            "landmarks.json: '%1' is not an array [x, y, z] of numbers (mm). Fix "
                            "or remove the file to start from the detected landmarks.")
                            .arg(it.key()));
        const Vector3d p(a[0].toDouble(), a[1].toDouble(), a[2].toDouble());
        if ((landmarkPosition(lm, it.key()) - p).norm() <= kEdited_mm) continue;
        setLandmarkPosition(lm, it.key(), p);
        moved = true;
        axisMoved = axisMoved || it.key() == QLatin1String("P3") || it.key() == QLatin1String("P4");
    }
    if (!moved) return std::nullopt;
    if (axisMoved) axisFromP3P4(lm);
    return lm;
}

void applySavedOverrides(FootReview& review, const QJsonObject& measurementsFoot) {
    QMap<QString, double> overrides_mm;
    const QJsonObject overrides = measurementsFoot.value(QLatin1String("overrides")).toObject();
    for (auto it = overrides.begin(); it != overrides.end(); ++it) {
        footMeasurementDefinition(it.key());  // throws for an unknown key
        const double v = it.value().toDouble(-1);
        if (!it.value().isDouble() || !(v > 0) || !std::isfinite(v))
            throw Error(QCoreApplication::translate(
                            "Measurement",
                            "measurements.json: override '%1' is not a positive number of mm. "
                            "Fix or remove it.")
                            .arg(it.key()));
        overrides_mm[it.key()] = v;
    }
    review.overrides_mm = overrides_mm;
}

void applySavedReview(FootReview& review, const TriangleMesh& mesh,
                      const QJsonObject& landmarksFoot, const QJsonObject& measurementsFoot,
                      const MeasureOptions& options) {
    const std::optional<FootLandmarks> lm = savedLandmarks(review, landmarksFoot);
    applySavedOverrides(review, measurementsFoot);
    review.measurements = lm ? measureFoot(mesh, *lm, options) : review.automatic;
}

QByteArray measurementsCsv(const QMap<QString, FootReview>& feet) {
    QString out = QStringLiteral("foot,key,symbol,name,value_mm,computed_mm,source\n");
    for (auto it = feet.begin(); it != feet.end(); ++it)
        for (const auto& d : footMeasurementDefinitions()) {
            const QString source = it->isOverridden(d.key)   ? QStringLiteral("edited")
                                   : it->isRecomputed(d.key) ? QStringLiteral("recomputed")
                                                             : QStringLiteral("automatic");
            out += QStringList{it.key(),
                               d.key,
                               d.symbol,
                               csvField(d.name),
                               QString::number(it->value(d.key), 'f', 2),
                               QString::number(measurementValue(it->measurements, d.key), 'f', 2),
                               source}
                       .join(',') +
                   '\n';
        }
    return out.toUtf8();
}

}  // namespace pedis::measurement
