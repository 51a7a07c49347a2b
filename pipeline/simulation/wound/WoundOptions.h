#pragma once
// Options of the simulated wound capture (ulcer document ch. 2-3): the leg phantom with its ulcer,
// the printed ArUco marker, the phone camera and the photos. Every field has a default, a unit,
// a range and a doc line (describe()), so `pedis-cli --set key=value` and the GUI can set them.
//
//   WoundSimOptions o;                  // a 44 x 30 mm, 5 mm deep ulcer, 4000x3000 photos
//   o.imageWidthPx = 1000; o.imageHeightPx = 750; o.focalPx = 750;   // small photos for tests
//   if (QString why = o.validate(); !why.isEmpty()) ...            // cross-field checks
//   core::applyVariantMap(o, {{"wound_depth_mm", "8"}});            // from the command line
#include <QString>

#include "core/Options.h"

namespace pedis::simulation::wound {

struct WoundSimOptions {
    // --- Phone camera (one camera for the wound photos and the chessboard photos) ---
    int imageWidthPx = 4000;    ///< px; photo width (a 12 MP phone photo)
    int imageHeightPx = 3000;   ///< px
    double focalPx = 3000;      ///< px; fx = fy (67 degree horizontal field of view at 4000 px)
    double k1 = -0.10;          ///< radial distortion (OpenCV model), barrel when negative
    double k2 = 0.05;           ///< radial distortion, r^4 term
    // The principal point is the image centre shifted by +0.15 % of the width and -0.1 % of the
    // height (phone lenses are never exactly centred); p1 = p2 = k3 = 0.

    // --- Leg phantom: a tapered elliptic cylinder lying on a drape ---
    double legWidthMm = 100;       ///< mm; mediolateral diameter at mid-length (X)
    double legDepthMm = 92;        ///< mm; anteroposterior diameter at mid-length (Y)
    double legLengthMm = 150;      ///< mm; along Z, proximal (knee) to distal (ankle)
    double legTaperPercent = 12;   ///< %; diameter change from the proximal to the distal end
    double meshStepMm = 0.5;       ///< mm; triangle size of the skin mesh (the wound bed is finer)

    // --- Ulcer ---
    double woundLengthMm = 44;      ///< mm; nominal long axis of the outline before irregularity
    double woundWidthMm = 30;       ///< mm; nominal short axis
    double woundIrregularity = 0.10;  ///< relative amplitude of the outline's harmonics 2-5
    double woundAngleDeg = 20;      ///< degrees between the wound's long axis and the leg axis
    double woundDepthMm = 5;        ///< mm; deepest point below the peri-wound skin surface
    double bowlExponent = 0.6;      ///< depth profile D (1 - q^2)^e; < 1 gives steep walls
    double sloughFraction = 0.25;   ///< share of the bed's surface that is yellow slough/fibrin
    double necrosisFraction = 0.10; ///< share that is black necrosis (eschar)
    double macerationFraction = 0.05;  ///< share that is white maceration (at the rim)
    // Granulation (red) is the rest: 1 - slough - necrosis - maceration.
    QString skinTone = QStringLiteral("seeded");  ///< light, medium, olive, brown, dark or seeded

    // --- Printed marker (cv::aruco DICT_4X4_50) on a flat card lying on the skin ---
    int markerId = 0;               ///< id in DICT_4X4_50
    double markerSideMm = 20;       ///< mm; outer side of the black square
    double markerBorderMm = 5;      ///< mm; white card margin around the black square
    double markerGapMm = 12;        ///< mm; from the wound's distal edge to the card

    // --- Photos ---
    double photoDistanceMm = 220;   ///< mm; camera to wound centre (each photo varies +-6 %)
    double photoAngleDeg = 15;      ///< degrees between the optical axes of the two photos
    int photoCount = 2;             ///< photos; the 3rd, 4th ... look from across the first pair's axis
    int chessboardPhotos = 12;      ///< calibration photos of the 9x6 chessboard (10 mm squares)
    int jpegQuality = 95;           ///< JPEG quality of the wound photos (fixed: reproducible)
    double noiseSigmaDn = 1.2;      ///< DN (8-bit); read noise; shot noise adds sqrt(0.02 value)
    double blurSigmaPx = 0.6;       ///< px; optical blur (Gaussian) before lens distortion

    /// Axial position (world Z, mm) of the wound centre: proximal of the segment's middle so that
    /// the wound and the marker card (distal of it) are centred on the leg.
    double woundCentreZMm() const { return -0.5 * (markerGapMm + 1.25 * (markerSideMm + 2 * markerBorderMm)); }

    /// Cross-field checks and ranges; empty when the options are usable, otherwise a message
    /// naming the option and what to change.
    QString validate() const;

    static void describe(core::OptionBinder<WoundSimOptions>& b);
};

}  // namespace pedis::simulation::wound
