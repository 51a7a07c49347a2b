#pragma once
// Metric scale from a printed ArUco marker beside the wound. Two-view SfM is defined up to scale
// (ulcer document §2; the document never fixes it). The marker's four corners are detected in
// both photos (cv::aruco, sub-pixel corners).
// - pose "marker" (default): the marker is a square of known side, so each photo's pose relative
//   to it follows by PnP (cv::SOLVEPNP_IPPE_SQUARE); their composition is the metric
//   T_camera2_camera1, and every match is triangulated again with it (eq. 2.51). On a wound photo
//   pair the scene is shallow and seen in a narrow cone, where the epipolar pose suffers from the
//   bas-relief ambiguity (rotation traded against translation, which scales the relief): on the
//   simulated captures the epipolar rotation was 1-3 degrees off, the marker's within 0.1 degree.
// - pose "epipolar": the two-view pose is kept; the corners are triangulated with it and the
//   model is scaled so that their mean side equals the printed side.
//
//   MarkerScaleOptions o;  o.side_mm = 20;       // DICT_4X4_50, id 0
//   TwoViewReconstruction mm = applyMarkerScale(relative, o);   // points and t2 now in mm
//
// source "auto": the marker when it is seen in both photos, otherwise relative shape only
// (scale_source "none"); "marker": refuse without it; "none": relative shape only.
#include "core/Stage.h"
#include "wound/WoundData.h"

namespace pedis::wound {

struct MarkerScaleOptions {
    QString session;            ///< wound session: the marker's dictionary, id and side
    QString source = QStringLiteral("auto");
    QString dictionary;         ///< "": the session's, else DICT_4X4_50
    int markerId = -1;          ///< -1: the session's (0 without a session)
    double side_mm = 0;         ///< printed side of the black square; 0: the session's
    double maxSideSpreadPercent = 3;  ///< sides of the triangulated marker differing more: refused
    QString pose = QStringLiteral("marker");  ///< "marker" (PnP of both photos) or "epipolar"
    bool jointRefinement = false;     ///< pose "marker": refine with the matches' epipolar distances (off: the matches can be biased by the moving flash)
    double maxReprojection_px = 1.5;  ///< pose "marker": matches reprojecting farther are dropped
    double maxPoseDifferenceDeg = 10; ///< pose "marker": farther from the epipolar pose: refused
    static void describe(core::OptionBinder<MarkerScaleOptions>& b);
};

/// Scales `r` (baseline units) to mm. Throws pedis::Error when source is "marker" and the marker
/// is missing, when it is seen in one photo only (partly hidden), or when its triangulated sides
/// disagree (a bent or occluded marker).
TwoViewReconstruction applyMarkerScale(const TwoViewReconstruction& r, const MarkerScaleOptions& options,
                                       QString* message = nullptr);

class MarkerScaleStage : public core::TypedStage<MarkerScaleStage, MarkerScaleOptions, TwoViewReconstruction> {
public:
    QString typeName() const override { return QStringLiteral("wound.marker_scale"); }
    QString title() const override;
    QList<core::InputPort> inputs() const override { return {core::port<TwoViewReconstruction>("reconstruction")}; }
    std::shared_ptr<const TwoViewReconstruction> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::wound
