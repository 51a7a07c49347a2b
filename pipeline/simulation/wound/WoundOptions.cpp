#include "simulation/wound/WoundOptions.h"

#include <cmath>

namespace pedis::simulation::wound {

void WoundSimOptions::describe(core::OptionBinder<WoundSimOptions>& b) {
    using O = WoundSimOptions;
    b.integer("image_width_px", &O::imageWidthPx, "px", 320, 8000, "Photo width");
    b.integer("image_height_px", &O::imageHeightPx, "px", 240, 6000, "Photo height");
    b.real("focal_px", &O::focalPx, "px", 200, 12000, "Focal length fx = fy");
    b.real("k1", &O::k1, "", -0.5, 0.5, "Radial distortion k1 (OpenCV model)");
    b.real("k2", &O::k2, "", -0.5, 0.5, "Radial distortion k2 (OpenCV model)");
    b.real("leg_width_mm", &O::legWidthMm, "mm", 80, 120, "Leg diameter, mediolateral");
    b.real("leg_depth_mm", &O::legDepthMm, "mm", 80, 120, "Leg diameter, anteroposterior");
    b.real("leg_length_mm", &O::legLengthMm, "mm", 120, 250, "Length of the leg segment");
    b.real("leg_taper_percent", &O::legTaperPercent, "%", 0, 30,
           "Diameter change from the proximal to the distal end");
    b.real("mesh_step_mm", &O::meshStepMm, "mm", 0.2, 2, "Triangle size of the skin mesh");
    b.real("wound_length_mm", &O::woundLengthMm, "mm", 20, 60, "Nominal long axis of the ulcer");
    b.real("wound_width_mm", &O::woundWidthMm, "mm", 15, 60, "Nominal short axis of the ulcer");
    b.real("wound_irregularity", &O::woundIrregularity, "", 0, 0.25,
           "Relative amplitude of the outline's harmonics");
    b.real("wound_angle_deg", &O::woundAngleDeg, "deg", -90, 90,
           "Angle of the ulcer's long axis to the leg axis");
    b.real("wound_depth_mm", &O::woundDepthMm, "mm", 2, 10,
           "Deepest point below the peri-wound skin");
    b.real("bowl_exponent", &O::bowlExponent, "", 0.3, 2, "Depth profile exponent (1 - q^2)^e");
    b.real("slough_fraction", &O::sloughFraction, "", 0, 1, "Share of yellow slough in the bed");
    b.real("necrosis_fraction", &O::necrosisFraction, "", 0, 1, "Share of black necrosis");
    b.real("maceration_fraction", &O::macerationFraction, "", 0, 1,
           "Share of white maceration (at the rim)");
    b.choice("skin_tone", &O::skinTone, {"seeded", "light", "medium", "olive", "brown", "dark"},
             "Skin tone; 'seeded' picks one from the seed");
    b.integer("marker_id", &O::markerId, "", 0, 49, "ArUco id in DICT_4X4_50");
    b.real("marker_side_mm", &O::markerSideMm, "mm", 10, 40, "Side of the printed marker");
    b.real("marker_border_mm", &O::markerBorderMm, "mm", 2, 15, "White card margin");
    b.real("marker_gap_mm", &O::markerGapMm, "mm", 3, 40, "Gap between wound edge and card");
    b.real("photo_distance_mm", &O::photoDistanceMm, "mm", 150, 300,
           "Camera to wound distance");
    b.real("photo_angle_deg", &O::photoAngleDeg, "deg", 10, 20,
           "Angle between the two photos' optical axes");
    b.integer("photo_count", &O::photoCount, "photos", 2, 6,
              "Wound photos; the first two as always, each further one photo_angle_deg/2 off the pair's "
              "axis, on alternate sides (registered to the first pair)");
    b.integer("chessboard_photos", &O::chessboardPhotos, "photos", 10, 40,
              "Calibration photos of the 9x6 chessboard");
    b.integer("jpeg_quality", &O::jpegQuality, "", 50, 100, "JPEG quality of the wound photos");
    b.real("noise_sigma_dn", &O::noiseSigmaDn, "DN", 0, 10, "Sensor read noise (8-bit)");
    b.real("blur_sigma_px", &O::blurSigmaPx, "px", 0, 3, "Optical blur before distortion");
}

QString WoundSimOptions::validate() const {
    // Ranges first (the struct may have been filled directly, not through the binder).
    for (const auto& f : core::binderOf<WoundSimOptions>().fields()) {
        QString error;
        core::coerceOption(f.spec, f.get(*this), &error);
        if (!error.isEmpty()) return error;
    }
    if (woundWidthMm > woundLengthMm)
        return QStringLiteral("wound_width_mm (%1) is larger than wound_length_mm (%2); the "
                              "width is the short axis")
            .arg(woundWidthMm)
            .arg(woundLengthMm);
    const double tissue = sloughFraction + necrosisFraction + macerationFraction;
    if (tissue > 1.0 + 1e-9)
        return QStringLiteral("slough, necrosis and maceration fractions add up to %1 (> 1); "
                              "lower them (granulation is the rest)")
            .arg(tissue);
    // The wound (at most (1 + irregularity) x its nominal half length from the centre), the gap
    // and the marker card (turned by up to 15 degrees) must fit on the leg, with room to spare.
    const double reach = 0.5 * woundLengthMm * (1 + woundIrregularity);
    const double card = 1.25 * (markerSideMm + 2 * markerBorderMm);
    const double z0 = woundCentreZMm();
    if (z0 + reach + markerGapMm + card + 5 > 0.5 * legLengthMm ||
        z0 - reach - 4 - 2 * meshStepMm < -0.5 * legLengthMm)
        return QStringLiteral("the wound and the marker card do not fit on a %1 mm leg segment; "
                              "increase leg_length_mm or reduce wound_length_mm, marker_gap_mm "
                              "or the marker size")
            .arg(legLengthMm);
    const double aspect = double(imageWidthPx) / imageHeightPx;
    if (aspect < 1.0 || aspect > 2.0)
        return QStringLiteral("image_width_px / image_height_px is %1; use a landscape photo "
                              "(1 to 2)")
            .arg(aspect);
    const double hfovDeg = 2 * std::atan(0.5 * imageWidthPx / focalPx) * 180 / M_PI;
    if (hfovDeg < 40 || hfovDeg > 90)
        return QStringLiteral("focal_px %1 gives a %2 degree field of view at %3 px; phone "
                              "cameras have 40-90 degrees (scale focal_px with the width)")
            .arg(focalPx)
            .arg(hfovDeg, 0, 'f', 1)
            .arg(imageWidthPx);
    // The distortion must stay monotonic over the image (no fold-over at the corners).
    const double xMax = 0.5 * imageWidthPx / focalPx, yMax = 0.5 * imageHeightPx / focalPx;
    const double r2 = xMax * xMax + yMax * yMax;
    if (1 + 3 * k1 * r2 + 5 * k2 * r2 * r2 <= 0.2 || 1 + k1 * r2 + k2 * r2 * r2 <= 0.5)
        return QStringLiteral("k1 = %1, k2 = %2 fold the image over at its corners; use smaller "
                              "distortion coefficients")
            .arg(k1)
            .arg(k2);
    return {};
}

}  // namespace pedis::simulation::wound
