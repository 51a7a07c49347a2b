#pragma once
// The one owner of a session's result files (file names in core/SessionFiles.h). The CLI
// (`run --out`, `reconstruct --out`, `measure-wound --out`) and the GUI (Save) write them through
// the functions below, so that the same session gives the same bytes from either, timings
// aside; the reports, the exports and the records import read them back through
// core::files::reportedFootValues and readFootReviewFiles / readWoundReview.
//
// measurements.json (foot pipelines "foot", "clouds", "foot-color"):
//   "units": "mm"; "left", "right": measurement::toJson() of each measured foot (world frame,
//   mm); a foot the clinician changed (moved landmarks, typed values) also carries "reported"
//   {key: mm}, "overrides" {key: mm} and "edited_landmarks" [P1..P8]; "calibration" (tower or
//   line grid), "hull", "fusion", "surface", "silhouettes", "ir_masks" when the pipeline has
//   them; "input_units" {"units": "m"|"mm", "inferred": bool} for clouds or a mesh read from
//   files (--units); "timings_ms" and "timeline_ms" (stage times, ms); "quality" {"ok", "flags"}: the
//   plausibility checks (workflows/FootQualityChecks.h, issue 19 part 6) of the pair and both
//   feet, each foot's own flags also in its object's "quality".
// wound.json (pipeline "wound"): wound::WoundMeasurements::toJson() (cm², cm³, mm; or relative
//   only), "camera", "frame" (camera 1, mm), "tissue" shares, "wbp_tissue", "exudate_score"
//   (0 = not assessed) and, for an outline the clinician edited, "review" {"outline_mask",
//   "edited"}.
#include <QJsonObject>
#include <QMap>
#include <QString>
#include <QStringList>
#include <memory>
#include <optional>

#include "core/Pipeline.h"
#include "measurement/FootReview.h"

namespace pedis::wound {
struct WoundReviewResult;
}

namespace pedis::workflows {

/// The feet as the clinician reviewed them (keys "left"/"right"), or nothing: the pipeline's.
using FootReviews = QMap<QString, measurement::FootReview>;

/// What the GUI's wound review adds to the pipeline's results.
struct WoundReviewState {
    /// The re-measure of the edited outline (measurements and tissue); used when `edited`.
    std::shared_ptr<const wound::WoundReviewResult> remeasured;
    bool edited = false;    ///< the outline differs from the automatic one
    QString outlineMask;    ///< the edited outline, relative to the results folder
    int exudateScore = 0;   ///< entered by the clinician, 0 = not assessed
};

/// measurements.json of a foot pipeline (see above); `review` replaces each reviewed foot's
/// values with the review's.
QJsonObject footMeasurementsJson(const core::Pipeline& pipeline, const FootReviews* review = nullptr);
/// wound.json of the wound pipeline; empty when stage "measure" has no result.
QJsonObject woundJson(const core::Pipeline& pipeline, const WoundReviewState* review = nullptr);

struct ResultFileOptions {
    /// wound_points_overlay.png (photo 1 with the points: a 12 MP PNG, about a second to encode).
    bool woundPointsOverlay = true;
};

/// Writes the foot results into `dir`: measurements.json, each foot's mesh as <side>.ply and
/// .stl (world frame, mm), the silhouettes and IR overlays the measurements name, and with a
/// review landmarks.json. Returns the files written; throws pedis::Error naming the folder.
QStringList writeFootResults(const core::Pipeline& pipeline, const QString& dir,
                             const FootReviews* review = nullptr);
/// Writes the wound results into `dir`: wound.json, wound_mesh.ply (camera-1 frame, mm),
/// wound_cloud.ply, wound_tissue.png and wound_points_overlay.png, from the stages that have a
/// result. Returns the files written; throws pedis::Error naming the folder.
QStringList writeWoundResults(const core::Pipeline& pipeline, const QString& dir,
                              const WoundReviewState* review = nullptr,
                              const ResultFileOptions& options = {});
/// The results of pipeline `pipelineId` into `dir` (writeWoundResults for "wound", else
/// writeFootResults).
QStringList writeResults(const QString& pipelineId, const core::Pipeline& pipeline, const QString& dir,
                         const FootReviews* footReview = nullptr,
                         const WoundReviewState* woundReview = nullptr,
                         const ResultFileOptions& options = {});

/// landmarks.json and measurements.json of a results folder (empty objects for missing files).
/// Throws pedis::Error naming a damaged file and what to do.
struct FootReviewFiles {
    QJsonObject landmarks, measurements;
};
FootReviewFiles readFootReviewFiles(const QString& dir);

/// What wound.json in a results folder holds of the clinician's review; nothing when there is
/// no wound.json. Throws pedis::Error naming a damaged file and what to do.
struct SavedWoundReview {
    bool exudateSet = false;
    int exudateScore = 0;   ///< 0-3
    bool edited = false;
    QString outlineMask;    ///< absolute path of the edited outline, when edited
};
std::optional<SavedWoundReview> readWoundReview(const QString& dir);

}  // namespace pedis::workflows
