#pragma once
// The plausibility checks of issue 19 part 6 on a foot pipeline's result ("foot", "clouds",
// "foot-color", "foot-mesh"): measurement/FootQuality.h's pure checks fed with what the
// pipeline has. measurements.json ("quality"), the CLI's warnings and --json, and the GUI's
// banner beside the measurement table all come from footQuality(), so they agree.
#include "measurement/FootQuality.h"
#include "workflows/Results.h"

namespace pedis::workflows {

/// The checks of every measured foot and of the pair:
/// - ratios on the reported values (the review's when `review` has the foot, so that a moved
///   landmark or a typed value is checked as shown), else the pipeline's;
/// - sole_missing on the measured mesh (the "<side>_mesh" or "place" stage);
/// - few_views / high_residual from the "register" stage's per-view fits ("foot", "clouds"),
///   a view kept when converged with overlap >= that stage's min_overlap;
/// - length_asymmetry when both feet are measured.
/// Thresholds: each foot's measure stage options (MeasureFootOptions); the pair's, the smaller
/// of the two feet's max_length_asymmetry_mm. `feet` of the report lists the feet checked
/// (empty: the pipeline measured no foot).
measurement::QualityReport footQuality(const core::Pipeline& pipeline, const FootReviews* review = nullptr);

}  // namespace pedis::workflows
