#pragma once
// Measurements of the wound on its 3D model (ulcer document §2.10 "calculation of the wound
// parameters"; clinical definitions in domain.md "Wound assessment"):
// - reference surface: a polynomial height field (degree 2 or 4) fitted, robustly, to the
//   peri-wound skin ring (ring_gap_mm .. ring_gap_mm + ring_width_mm outside the outline), in a
//   frame whose normal is the ring's mean normal. It stands for the undisturbed skin over the wound.
// - area: the reference surface inside the wound edge (the outline of photo 1 lifted onto it),
//   summed per photo pixel as |dS/du x dS/dv| (cm2);
// - perimeter: the lifted edge's length; length: the largest distance between two edge points;
//   width: the largest extent perpendicular to it in the tangent plane at the wound centre (mm);
// - depth: distance of the bed (the mesh, seen through each wound pixel) below the reference
//   surface; the maximum after a light smoothing (depth_smoothing_mm) (mm);
// - volume: between the reference surface and the bed, summed over the pixels' viewing cones:
//   a pixel of normalised area a between depths z_S (surface) and z_B (bed) holds
//   a (z_B^3 - z_S^3) / 3 (cm3);
// - L x W and Kundin's L x W x pi / 4 (cm2).
// Without a metric scale (scale_source "none") no value in mm, cm2 or cm3 is given, only the
// relative shape (length / width, depth / length) and a message saying why.
//
//   WoundMeasureOptions o;  o.outline = "masks/photo_1_outline.png";
//   WoundMeasurements m = measureWound(scaledReconstruction, mesh, o);
#include "core/Stage.h"
#include "geometry/Mesh.h"
#include "wound/WoundData.h"

namespace pedis::wound {

struct WoundMeasureOptions {
    QString session;              ///< wound session: masks/photo_1_outline.png
    QString outline;              ///< photo-1 wound mask (255 inside); overrides session and reconstruction
    double ringGap_mm = 1.5;      ///< skin ring starts this far outside the edge (edge blur, rolled rim, the matcher's smoothing of the drop)
    double ringWidth_mm = 10;     ///< width of the peri-wound skin ring
    double ringTolerance_mm = 0.3;  ///< RANSAC tolerance of the skin-ring quadric (smallest)
    double ringNoiseFactor = 3;  ///< tolerance grows to this x the ring's measured noise (0: fixed)
    double ringMaxTolerance_mm = 1.0;  ///< largest tolerance the noise may set
    double ringMaxNoise_mm = 0.6;      ///< noisier skin-ring matches are refused
    int referenceDegree = 4;      ///< polynomial degree of the reference surface (2 or 4)
    double depthSmoothing_mm = 1.5;  ///< Gaussian sigma on the depth map before taking its maximum
    double contourSmoothing_px = 1.5;  ///< Gaussian sigma along the outline (removes the pixel staircase)
    double minCoveragePercent = 80;   ///< wound pixels the mesh must cover
    int workMaxSide_px = 1600;        ///< larger photos: measured on a level reduced by an integer factor
    static void describe(core::OptionBinder<WoundMeasureOptions>& b);
};

WoundMeasurements measureWound(const TwoViewReconstruction& r, const geometry::TriangleMesh& mesh,
                               const WoundMeasureOptions& options);

class WoundMeasureStage : public core::TypedStage<WoundMeasureStage, WoundMeasureOptions, WoundMeasurements> {
public:
    QString typeName() const override { return QStringLiteral("wound.measure"); }
    QString title() const override;
    QList<core::InputPort> inputs() const override {
        return {core::port<TwoViewReconstruction>("reconstruction"), core::port<geometry::MeshData>("mesh")};
    }
    std::shared_ptr<const WoundMeasurements> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::wound
