#pragma once
// The orthotist's review of one foot: landmarks moved by hand, measurements recomputed from
// them (fast enough to follow a drag), values overridden by hand, and the files a session keeps
// (landmarks.json, measurements.json) plus the CSV export.
//
//   FootReview r = FootReview::fromAutomatic(stageResult.measurements);
//   r.measurements = remeasureWithLandmark(mesh, r.measurements, "P6", p_mm, opts,
//                                          RemeasureMode::Interactive);   // while dragging
//   r.overrides_mm["ball_girth"] = 231.0;                                // typed by the user
//   r.value("ball_girth");                                               // 231.0
//
// Frames and units: world frame of the foot rigs (mm, Y up, sole on y = 0, Z heel to toe), as in
// FootMeasurement.h.
#include <QByteArray>
#include <QJsonObject>
#include <QMap>
#include <QString>
#include <optional>

#include "measurement/FootDefinitions.h"
#include "measurement/FootMeasurement.h"

namespace pedis::measurement {

enum class RemeasureMode {
    /// While a handle is dragged: the instep girth is searched only near its previous plane
    /// (±12° about the same axis), every other measurement exactly. Under 50 ms on 200k
    /// triangles (tests/bench/bench_landmark_edit).
    Interactive,
    /// When the drag ends: measureFoot on the edited landmarks (full instep search).
    Exact,
};

/// The girth in the plane through `planePoint_mm` with normal `planeNormal` (world mm): the
/// closed section loop nearest (summed distance) to the points `near_mm`; a loop whose lowest
/// point (y, mm) is above `maxLowest_mm` is reported invalid (an instep plane that only shaves
/// the dorsum). One pass over the mesh (FootMeasurement.cpp, shared with measureFoot).
GirthResult girthOfSection(const geometry::TriangleMesh& mesh, const Eigen::Vector3d& planePoint_mm,
                           const Eigen::Vector3d& planeNormal,
                           const std::vector<Eigen::Vector3d>& near_mm, double maxLowest_mm);

/// `landmarks` with landmark `landmarkKey` at `position_mm` (world mm); moving P3 or P4 turns
/// the foot axis (horizontal, P4 towards P3). Throws pedis::Error for an unknown key, a
/// non-finite position, or P3 and P4 on one vertical line.
FootLandmarks withLandmarkMoved(const FootLandmarks& landmarks, const QString& landmarkKey,
                                const Eigen::Vector3d& position_mm);

/// Measurements after landmark `landmarkKey` (see footLandmarkDefinitions) of
/// `previous.landmarks` moved to `position_mm` (world mm, normally a point on `mesh`). Only the
/// measurements that depend on it (measurementsDependingOn) are recomputed, the others are
/// copied; moving P3 or P4 turns the foot axis (horizontal, P4 towards P3). Throws pedis::Error
/// for an unknown key, a non-finite position, or P3 and P4 on one vertical line.
FootMeasurements remeasureWithLandmark(const geometry::TriangleMesh& mesh,
                                       const FootMeasurements& previous, const QString& landmarkKey,
                                       const Eigen::Vector3d& position_mm,
                                       const MeasureOptions& options, RemeasureMode mode);

/// A polygon (world mm) in a girth's plane for drawing it: the tape path (convex hull) pushed
/// out from its centroid by `margin_mm`. Empty for an invalid girth.
std::vector<Eigen::Vector3d> girthPlanePatch(const GirthResult& girth, double margin_mm);

/// Review state of one foot.
struct FootReview {
    FootLandmarks detected;              ///< as the pipeline found them (world mm)
    FootMeasurements automatic;          ///< the pipeline's measurements (reset, isRecomputed)
    FootMeasurements measurements;       ///< from the current (possibly edited) landmarks
    QMap<QString, double> overrides_mm;  ///< measurement key -> value typed by the user (mm)

    static FootReview fromAutomatic(const FootMeasurements& m);
    /// The reported value (mm): the override when there is one, else the computed value.
    double value(const QString& key) const;
    bool isOverridden(const QString& key) const { return overrides_mm.contains(key); }
    /// True when the landmark is more than 1 µm from where the pipeline put it.
    bool isLandmarkEdited(const QString& key) const;
    /// True when the computed value differs from the pipeline's because of moved landmarks.
    bool isRecomputed(const QString& key) const;
};

/// landmarks.json for the feet given (keys "left"/"right"): schema_version, units "mm", frame
/// "world", per foot "detected" and "current" {P1: [x, y, z], ...} and the "edited" keys.
QByteArray landmarksJson(const QMap<QString, FootReview>& feet);
/// measurements.json of a reviewed session: "units", per foot the measurement object of
/// toJson() (computed values) plus "reported" {key: mm}, "overrides" {key: mm} and
/// "edited_landmarks" [keys].
QByteArray reviewMeasurementsJson(const QMap<QString, FootReview>& feet);
/// One foot of a reviewed measurements.json: toJson() of the current measurements plus
/// "reported", "overrides" and "edited_landmarks".
QJsonObject reviewFootJson(const FootReview& review);
/// True when the clinician moved a landmark or typed a value on this foot.
bool isEdited(const FootReview& review);

/// Re-applies saved landmarks and overrides onto a foot the pipeline measured again: `review`
/// starts from its automatic state; `landmarksFoot` is one foot of landmarks.json,
/// `measurementsFoot` one foot of measurements.json (either may be empty). Measurements are
/// recomputed (Exact). Throws pedis::Error naming the file's bad key.
void applySavedReview(FootReview& review, const geometry::TriangleMesh& mesh,
                      const QJsonObject& landmarksFoot, const QJsonObject& measurementsFoot,
                      const MeasureOptions& options);
/// The two cheap halves of applySavedReview, for a caller that re-measures elsewhere (the GUI,
/// on a worker): the saved landmarks (world mm) when any differs from the detected ones, else
/// nullopt; and the overrides set onto `review` (replacing its own). Throw as applySavedReview.
std::optional<FootLandmarks> savedLandmarks(const FootReview& review,
                                            const QJsonObject& landmarksFoot);
void applySavedOverrides(FootReview& review, const QJsonObject& measurementsFoot);

/// CSV (comma-separated, '.' decimals, UTF-8, header line): one row per foot and measurement:
/// foot, key, symbol, name, value_mm, computed_mm, source (automatic / recomputed / edited).
QByteArray measurementsCsv(const QMap<QString, FootReview>& feet);

}  // namespace pedis::measurement
