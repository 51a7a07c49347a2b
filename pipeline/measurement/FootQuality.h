#pragma once
// Plausibility checks on every foot result (issue 19 part 6): a flagged result is still written,
// but never silently. Pure functions of the measured (or reviewed) values, the foot mesh and the
// registration's per-view fits; workflows/FootQualityChecks.h gathers them from a pipeline.
//
//   FootQualityOptions o;                                     // defaults: see the sources below
//   QList<QualityFlag> f = ratioFlags("left", footValues(review), o);
//   if (auto a = lengthAsymmetryFlag(262.0, 271.5, o)) f << *a;  // 9.5 mm > 8 mm
//   QJsonObject j = toJson(QualityReport{f});                 // {"ok": false, "flags": [...]}
//
// Flags (stable codes, severity "warning"):
//   length_asymmetry    |L_left - L_right| > max_length_asymmetry_mm (pair)
//   ratio_out_of_range  W/L, C1/L, C2/L or C3/L outside its adult range widened by the margin
//   few_views           fewer than min_views views converged with overlap >= min_overlap
//   high_residual       a kept view's registration rms above max_view_rms_mm
//   sole_missing        too little near-horizontal surface near the floor under the foot
// Frames and units: world frame of the foot rigs (mm, Y up, sole on y = 0), as FootMeasurement.h.
#include <QJsonObject>
#include <QList>
#include <QString>
#include <QStringList>
#include <optional>
#include <vector>

#include "core/Options.h"
#include "geometry/Mesh.h"
#include "measurement/FootMeasurement.h"

namespace pedis::measurement {

struct FootReview;

/// Thresholds of the checks. Ratio ranges are of adults, before the margin:
/// - W/L: 0.33-0.43. ANSUR II (Gordon et al. 2014, "2012 Anthropometric Survey of U.S. Army
///   Personnel", NATICK/TR-15/007): horizontal foot breadth over foot length of men and women
///   has means of about 0.37-0.38 with an SD of about 0.02; the range is their mean +-3 SD. W
///   here is the ball width P1-P2 (eq. 12), at most the maximum breadth.
/// - C1/L (ball girth): 0.80-1.10. ANSUR II's ball-of-foot circumference and the AIST Japanese
///   foot data give adult means of about 0.9-1.0 L; the range is wide around them.
/// - C2/L (instep girth): 0.75-1.15. Published instep circumferences are about the ball girth
///   (AIST); this product's transverse instep (MeasureOptions::instepRule) reads 0.82 L on the
///   parametric phantom and on the shared average foot (228/270 = 0.84): the range spans both.
/// - C3/L (short heel girth): 1.00-1.45. No public standard (domain.md); the plane through P4
///   and P8 reads 1.12 L on the parametric phantom; the bounds are deliberately wide.
/// A ratio is flagged outside [min·(1 - margin), max·(1 + margin)].
struct FootQualityOptions {
    double maxLengthAsymmetry_mm = 8;
    double widthRatioMin = 0.33, widthRatioMax = 0.43;
    double ballRatioMin = 0.80, ballRatioMax = 1.10;
    double instepRatioMin = 0.75, instepRatioMax = 1.15;
    double heelRatioMin = 1.00, heelRatioMax = 1.45;
    double ratioMargin = 0.03;  ///< relative widening of every range
    int minViews = 3;           ///< views covering the foot (issue 19 part 3: at least 3)
    /// Registration rms of a kept view; multi-RealSense foot rigs reach a median of 1.0 ± 0.6 mm
    /// (domain.md, FootMorph), so 2 mm is well outside a good fit.
    double maxViewRms_mm = 2.0;
    /// Sole test (soleCoverage): near-horizontal surface within this height of the floor ...
    double soleBand_mm = 5;
    /// ... must cover at least this fraction of L x W seen from above. A weight-bearing
    /// footprint (heel, lateral border, forefoot, toes) covers roughly half of L x W, a
    /// high-arched or unloaded foot less (the parametric phantom's flat contact alone: 0.30); a
    /// mesh open or domed underneath covers almost nothing. The default keeps far from both.
    double minSoleFraction = 0.15;
    double soleCell_mm = 2;  ///< grid of the coverage raster

    template <class O>
    static void describe(core::OptionBinder<O>& b) {
        b.real("quality_max_length_asymmetry_mm", &FootQualityOptions::maxLengthAsymmetry_mm, "mm", 0, 100,
               "Plausibility: flag the pair when the left and right foot lengths differ by more");
        b.real("quality_width_ratio_min", &FootQualityOptions::widthRatioMin, "", 0, 2,
               "Plausibility: lowest adult width/length (ANSUR II)");
        b.real("quality_width_ratio_max", &FootQualityOptions::widthRatioMax, "", 0, 2,
               "Plausibility: highest adult width/length (ANSUR II)");
        b.real("quality_ball_ratio_min", &FootQualityOptions::ballRatioMin, "", 0, 3,
               "Plausibility: lowest adult ball girth/length");
        b.real("quality_ball_ratio_max", &FootQualityOptions::ballRatioMax, "", 0, 3,
               "Plausibility: highest adult ball girth/length");
        b.real("quality_instep_ratio_min", &FootQualityOptions::instepRatioMin, "", 0, 3,
               "Plausibility: lowest adult instep girth/length");
        b.real("quality_instep_ratio_max", &FootQualityOptions::instepRatioMax, "", 0, 3,
               "Plausibility: highest adult instep girth/length");
        b.real("quality_heel_ratio_min", &FootQualityOptions::heelRatioMin, "", 0, 3,
               "Plausibility: lowest adult short heel girth/length");
        b.real("quality_heel_ratio_max", &FootQualityOptions::heelRatioMax, "", 0, 3,
               "Plausibility: highest adult short heel girth/length");
        b.real("quality_ratio_margin", &FootQualityOptions::ratioMargin, "", 0, 1,
               "Plausibility: relative margin added on both sides of every ratio range");
        b.integer("quality_min_views", &FootQualityOptions::minViews, "views", 1, 64,
                  "Plausibility: fewest registered views that must cover the foot");
        b.real("quality_max_view_rms_mm", &FootQualityOptions::maxViewRms_mm, "mm", 0.01, 100,
               "Plausibility: highest registration residual of a kept view");
        b.real("quality_sole_band_mm", &FootQualityOptions::soleBand_mm, "mm", 0.1, 50,
               "Plausibility: height above the floor counted as sole");
        b.real("quality_min_sole_fraction", &FootQualityOptions::minSoleFraction, "", 0, 1,
               "Plausibility: least sole area seen from above, as a fraction of length x width");
        b.real("quality_sole_cell_mm", &FootQualityOptions::soleCell_mm, "mm", 0.2, 20,
               "Plausibility: grid step of the sole coverage");
    }
};

/// One plausibility warning.
struct QualityFlag {
    QString code;      ///< length_asymmetry, ratio_out_of_range, few_views, high_residual, sole_missing
    QString severity = QStringLiteral("warning");
    QString foot;      ///< "left", "right", or "both" for a pair-level flag
    QString quantity;  ///< what value is: e.g. "width_length_ratio", "views", "rms_mm"
    double value = 0;  ///< the figure found
    double limit = 0;  ///< the bound it passed
    QString message;   ///< one translated line for the user
    /// Also the view, for high_residual ("camera_2").
    QString detail;

    /// {"code", "severity", "foot", "quantity", "value", "limit", "message"[, "detail"]}
    QJsonObject toJson() const;
    /// "value 0.452, limit 0.443" with the quantity's unit: the tooltip's figures.
    QString figures() const;
};

/// Flags of a result: one or two feet and the pair.
struct QualityReport {
    QList<QualityFlag> flags;
    QStringList feet;  ///< the feet checked ("left", "right"); empty: no foot measured
    bool ok() const { return flags.isEmpty(); }
    /// The flags of one foot ("left"/"right"; "both": the pair's).
    QList<QualityFlag> flagsOf(const QString& foot) const;
};
/// {"ok": bool, "flags": [QualityFlag::toJson()...]}
QJsonObject toJson(const QList<QualityFlag>& flags);
inline QJsonObject toJson(const QualityReport& r) { return toJson(r.flags); }

/// The values the ratio checks read (mm): reported ones (overrides included) of a review, or
/// the pipeline's.
struct FootValues {
    double length_mm = 0, width_mm = 0, ballGirth_mm = 0, instepGirth_mm = 0, shortHeelGirth_mm = 0;
};
FootValues footValues(const FootMeasurements& m);
FootValues footValues(const FootReview& review);

/// The pair check: nothing when |left - right| <= max_length_asymmetry_mm (lengths in mm).
std::optional<QualityFlag> lengthAsymmetryFlag(double leftLength_mm, double rightLength_mm,
                                               const FootQualityOptions& options);
/// W/L, C1/L, C2/L, C3/L of `foot` against their ranges; a girth of 0 (not found) is skipped.
/// Nothing for a non-positive length.
QList<QualityFlag> ratioFlags(const QString& foot, const FootValues& values,
                              const FootQualityOptions& options);

/// One view's registration outcome (reconstruction::ViewRegistration, without the layer above).
struct ViewFit {
    QString camera;
    bool converged = true;
    double overlap = 0;  ///< fraction of the view within the fine correspondence distance
    double rms_mm = 0;
    bool refused = false;  ///< the registration did not merge it (whatever its overlap)
};
/// few_views (fewer than min_views views converged with overlap >= minOverlap and not refused,
/// or at most half the foot's views: one side of the foot may be missing) and
/// high_residual (the worst such kept view's rms above max_view_rms_mm; one flag per foot).
QList<QualityFlag> registrationFlags(const QString& foot, const std::vector<ViewFit>& views,
                                     double minOverlap, const FootQualityOptions& options);

/// Area (mm²) seen from above of the mesh's near-horizontal surface near the floor: the
/// triangles whose three vertices lie below y = band_mm and whose normal is within 60° of
/// vertical (either way up: the winding of a foreign mesh is not trusted), rasterised on a
/// cell_mm grid in x-z (a cell counts once however many triangles cover its centre), so that
/// the figure depends neither on the tessellation nor on doubled surfaces. World frame, mm.
double soleCoverage_mm2(const geometry::TriangleMesh& mesh_world, double band_mm, double cell_mm);
/// sole_missing when soleCoverage_mm2 / (L x W) < min_sole_fraction. Nothing for L or W <= 0.
std::optional<QualityFlag> soleFlag(const QString& foot, const geometry::TriangleMesh& mesh_world,
                                    const FootValues& values, const FootQualityOptions& options);

}  // namespace pedis::measurement
