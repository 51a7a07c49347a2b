#include "measurement/FootQuality.h"

#include <Eigen/Geometry>
#include <QCoreApplication>
#include <QJsonArray>
#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "measurement/FootDefinitions.h"
#include "measurement/FootReview.h"

namespace pedis::measurement {

namespace {

/// A warning flag with its figures; the caller adds the message.
QualityFlag flagOf(const char* code, const QString& foot, const QString& quantity, double value, double limit) {
    QualityFlag f;
    f.code = QString::fromLatin1(code);
    f.foot = foot;
    f.quantity = quantity;
    f.value = value;
    f.limit = limit;
    return f;
}

QString sideWord(const QString& foot) {
    return foot == QLatin1String("left")    ? QCoreApplication::translate("Stages", "left")
           : foot == QLatin1String("right") ? QCoreApplication::translate("Stages", "right")
                                            : foot;
}

QString number(double v, int decimals) { return QString::number(v, 'f', decimals); }

}  // namespace

QJsonObject QualityFlag::toJson() const {
    QJsonObject o{{"code", code},         {"severity", severity}, {"foot", foot},
                  {"quantity", quantity}, {"value", value},       {"limit", limit},
                  {"message", message}};
    if (!detail.isEmpty()) o["detail"] = detail;
    return o;
}

QString QualityFlag::figures() const {
    const bool mm = quantity.endsWith(QLatin1String("_mm"));
    const bool count = quantity == QLatin1String("views");
    const int decimals = count ? 0 : mm ? 1 : 3;
    const QString unit = mm ? QStringLiteral(" mm") : QString();
    return QCoreApplication::translate("Stages", "%1: value %2%4, limit %3%4")
        .arg(quantity, number(value, decimals), number(limit, decimals), unit);
}

QList<QualityFlag> QualityReport::flagsOf(const QString& foot) const {
    QList<QualityFlag> out;
    for (const QualityFlag& f : flags)
        if (f.foot == foot) out << f;
    return out;
}

QJsonObject toJson(const QList<QualityFlag>& flags) {
    QJsonArray a;
    for (const QualityFlag& f : flags) a.append(f.toJson());
    return QJsonObject{{"ok", flags.isEmpty()}, {"flags", a}};
}

FootValues footValues(const FootMeasurements& m) {
    FootValues v;
    v.length_mm = m.footLength_mm;
    v.width_mm = m.footWidth_mm;
    v.ballGirth_mm = m.ballGirth.valid ? m.ballGirth.convex_mm : 0;
    v.instepGirth_mm = m.instepGirth.valid ? m.instepGirth.convex_mm : 0;
    v.shortHeelGirth_mm = m.shortHeelGirth.valid ? m.shortHeelGirth.convex_mm : 0;
    return v;
}

FootValues footValues(const FootReview& r) {
    // The reported values: what the screen, the saved file and the report show.
    FootValues v;
    v.length_mm = r.value(QStringLiteral("foot_length"));
    v.width_mm = r.value(QStringLiteral("foot_width"));
    v.ballGirth_mm = r.value(QStringLiteral("ball_girth"));
    v.instepGirth_mm = r.value(QStringLiteral("instep_girth"));
    v.shortHeelGirth_mm = r.value(QStringLiteral("short_heel_girth"));
    return v;
}

std::optional<QualityFlag> lengthAsymmetryFlag(double leftLength_mm, double rightLength_mm,
                                               const FootQualityOptions& o) {
    if (!(leftLength_mm > 0) || !(rightLength_mm > 0)) return std::nullopt;
    const double d = std::abs(leftLength_mm - rightLength_mm);
    if (!(d > o.maxLengthAsymmetry_mm)) return std::nullopt;
    QualityFlag f = flagOf("length_asymmetry", QStringLiteral("both"), QStringLiteral("length_difference_mm"), d, o.maxLengthAsymmetry_mm);
    f.message = QCoreApplication::translate(
                    "Stages",
                    "The left and right foot lengths differ by %1 mm (more than %2 mm): check "
                    "the capture or the landmarks of both feet")
                    .arg(number(d, 1), number(o.maxLengthAsymmetry_mm, 1));
    return f;
}

QList<QualityFlag> ratioFlags(const QString& foot, const FootValues& v, const FootQualityOptions& o) {
    QList<QualityFlag> flags;
    if (!(v.length_mm > 0)) return flags;
    struct Ratio {
        const char* quantity;
        const char* key;  // footMeasurementDefinitions
        double value_mm, min, max;
    };
    const Ratio ratios[] = {
        {"width_length_ratio", "foot_width", v.width_mm, o.widthRatioMin, o.widthRatioMax},
        {"ball_girth_length_ratio", "ball_girth", v.ballGirth_mm, o.ballRatioMin, o.ballRatioMax},
        {"instep_girth_length_ratio", "instep_girth", v.instepGirth_mm, o.instepRatioMin, o.instepRatioMax},
        {"short_heel_girth_length_ratio", "short_heel_girth", v.shortHeelGirth_mm, o.heelRatioMin,
         o.heelRatioMax},
    };
    for (const Ratio& r : ratios) {
        if (!(r.value_mm > 0)) continue;  // not found: the measurement reports that itself
        const double ratio = r.value_mm / v.length_mm;
        const double lo = r.min * (1 - o.ratioMargin), hi = r.max * (1 + o.ratioMargin);
        if (ratio >= lo && ratio <= hi) continue;
        QualityFlag f = flagOf("ratio_out_of_range", foot, QString::fromLatin1(r.quantity), ratio, ratio < lo ? lo : hi);
        const QString name = footMeasurementDefinition(QString::fromLatin1(r.key)).name;
        f.message = (ratio < lo ? QCoreApplication::translate(
                                      "Stages",
                                      "%1 foot: %2 / foot length is %3, below the adult range "
                                      "(at least %4): check the mesh and the landmarks")
                                : QCoreApplication::translate(
                                      "Stages",
                                      "%1 foot: %2 / foot length is %3, above the adult range "
                                      "(at most %4): check the mesh and the landmarks"))
                        .arg(sideWord(foot), name, number(ratio, 3), number(f.limit, 3));
        flags << f;
    }
    return flags;
}

QList<QualityFlag> registrationFlags(const QString& foot, const std::vector<ViewFit>& views,
                                     double minOverlap, const FootQualityOptions& o) {
    QList<QualityFlag> flags;
    int kept = 0;
    const ViewFit* worst = nullptr;
    for (const ViewFit& v : views) {
        if (v.refused || !v.converged || !(v.overlap >= minOverlap)) continue;
        ++kept;
        if (!worst || v.rms_mm > worst->rms_mm) worst = &v;
    }
    if (kept < o.minViews) {
        QualityFlag f = flagOf("few_views", foot, QStringLiteral("views"), kept, o.minViews);
        f.message = QCoreApplication::translate(
                        "Stages",
                        "%1 foot: only %2 of %3 views registered (at least %4 must cover the "
                        "foot): parts of the surface are guessed; capture again")
                        .arg(sideWord(foot))
                        .arg(kept)
                        .arg(views.size())
                        .arg(o.minViews);
        flags << f;
    } else if (2 * std::size_t(kept) <= views.size()) {
        // A turntable's views each see the foot from their side: most of them refused leaves
        // the foot seen from one side.
        QualityFlag f = flagOf("few_views", foot, QStringLiteral("views"), kept, double(views.size() / 2 + 1));
        f.message = QCoreApplication::translate(
                        "Stages",
                        "%1 foot: only %2 of its %3 views registered: the foot may be seen from one "
                        "side only and the other guessed; capture again")
                        .arg(sideWord(foot))
                        .arg(kept)
                        .arg(views.size());
        flags << f;
    }
    if (worst && worst->rms_mm > o.maxViewRms_mm) {
        QualityFlag f = flagOf("high_residual", foot, QStringLiteral("rms_mm"), worst->rms_mm, o.maxViewRms_mm);
        f.detail = worst->camera;
        f.message = QCoreApplication::translate(
                        "Stages",
                        "%1 foot: view %2 fits the others with a residual of %3 mm (more than "
                        "%4 mm): the foot may have moved or the calibration is off")
                        .arg(sideWord(foot), worst->camera, number(worst->rms_mm, 2),
                             number(o.maxViewRms_mm, 2));
        flags << f;
    }
    return flags;
}

double soleCoverage_mm2(const geometry::TriangleMesh& mesh, double band_mm, double cell_mm) {
    if (!(cell_mm > 0)) return 0;
    const float band = float(band_mm);
    const double cosMax = 0.5;  // normal within 60° of vertical
    std::unordered_set<long long> cells;
    const auto cellKey = [](long long i, long long k) { return (i << 32) ^ (k & 0xffffffffLL); };
    const std::size_t nv = mesh.vertices_mm.size();
    for (const Eigen::Vector3i& t : mesh.triangles) {
        if (t.minCoeff() < 0 || std::size_t(t.maxCoeff()) >= nv) continue;
        const Eigen::Vector3f& a = mesh.vertices_mm[std::size_t(t[0])];
        const Eigen::Vector3f& b = mesh.vertices_mm[std::size_t(t[1])];
        const Eigen::Vector3f& c = mesh.vertices_mm[std::size_t(t[2])];
        if (!(a.y() < band && b.y() < band && c.y() < band)) continue;
        const Eigen::Vector3d n = (b - a).cast<double>().cross((c - a).cast<double>());
        const double len = n.norm();
        if (!(len > 0) || std::abs(n.y()) < cosMax * len) continue;
        // Cell centres ((i + 0.5) cell, (k + 0.5) cell) inside the triangle's x-z projection.
        const double ax = a.x(), az = a.z(), bx = b.x(), bz = b.z(), cx = c.x(), cz = c.z();
        const double area2 = (bx - ax) * (cz - az) - (cx - ax) * (bz - az);
        if (area2 == 0) continue;
        const long long i0 = (long long)std::floor(std::min({ax, bx, cx}) / cell_mm);
        const long long i1 = (long long)std::floor(std::max({ax, bx, cx}) / cell_mm);
        const long long k0 = (long long)std::floor(std::min({az, bz, cz}) / cell_mm);
        const long long k1 = (long long)std::floor(std::max({az, bz, cz}) / cell_mm);
        for (long long i = i0; i <= i1; ++i)
            for (long long k = k0; k <= k1; ++k) {
                const double px = (double(i) + 0.5) * cell_mm, pz = (double(k) + 0.5) * cell_mm;
                // Barycentric signs relative to the triangle's orientation in x-z.
                const double w0 = ((bx - px) * (cz - pz) - (cx - px) * (bz - pz)) / area2;
                const double w1 = ((cx - px) * (az - pz) - (ax - px) * (cz - pz)) / area2;
                const double w2 = 1 - w0 - w1;
                if (w0 >= 0 && w1 >= 0 && w2 >= 0) cells.insert(cellKey(i, k));
            }
    }
    return double(cells.size()) * cell_mm * cell_mm;
}

std::optional<QualityFlag> soleFlag(const QString& foot, const geometry::TriangleMesh& mesh,
                                    const FootValues& v, const FootQualityOptions& o) {
    if (!(v.length_mm > 0) || !(v.width_mm > 0)) return std::nullopt;
    const double fraction =
        soleCoverage_mm2(mesh, o.soleBand_mm, o.soleCell_mm) / (v.length_mm * v.width_mm);
    if (fraction >= o.minSoleFraction) return std::nullopt;
    QualityFlag f = flagOf("sole_missing", foot, QStringLiteral("sole_fraction"), fraction, o.minSoleFraction);
    f.message = QCoreApplication::translate(
                    "Stages",
                    "%1 foot: the sole is missing (floor contact covers %2 % of length x width, "
                    "at least %3 % expected): the girths round the sole are not reliable")
                    .arg(sideWord(foot), number(100 * fraction, 0), number(100 * o.minSoleFraction, 0));
    return f;
}

}  // namespace pedis::measurement
