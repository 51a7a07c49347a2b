#pragma once
// Parametric left and right foot phantoms (our own construction, no third-party mesh); their
// placement on the platform is measurement/FootPlacement.h.
//
// World frame (mm): origin at the platform centre, Y up, Z from heel to toe, X = Y x Z (to the
// subject's left). The sole stands on y = 0. The right foot is on the -X side of the platform
// with its medial border (big toe) towards +X; the left foot mirrors it.
//
//   FootPhantomParams p;            // adult defaults
//   p.footLength_mm = 255;
//   FootPair feet = makeFootPair(p);  // both feet placed on the platform
#include <QJsonObject>
#include <QString>

#include "core/Options.h"
#include "geometry/Mesh.h"
#include "measurement/FootPlacement.h"

namespace pedis::simulation {

/// Shape parameters of the parametric foot. Foot length and width are met exactly as the
/// measurement stage reads them (within 0.05 mm); ball girth, instep height and arch height are
/// reached by construction, approximately. The ground truth is always what the exact surface
/// measures (feetGroundTruth() in RgbdSession.h).
struct FootPhantomParams {
    double footLength_mm = 260;   ///< pternion to the tip of the longest toe (220-300)
    double footWidth_mm = 100;    ///< largest breadth across the metatarsal heads
    double ballGirth_mm = 245;    ///< target tape girth over the metatarsal heads
    double instepHeight_mm = 65;  ///< dorsal height at the instep point (tarsus height)
    double archHeight_mm = 14;    ///< plantar surface height at the medial arch point
    double ankleCutHeight_mm = 110;  ///< where the phantom ends above the floor (start of ankle)
    double voxel_mm = 1.0;        ///< grid step of the implicit surface (surface error << step)
    double feetGap_mm = 100;      ///< distance between the two feet's medial borders

    static void describe(core::OptionBinder<FootPhantomParams>& b) {
        b.real("foot_length_mm", &FootPhantomParams::footLength_mm, "mm", 220, 300,
               "Pternion to the tip of the longest toe");
        b.real("foot_width_mm", &FootPhantomParams::footWidth_mm, "mm", 75, 125,
               "Largest breadth across the metatarsal heads");
        b.real("ball_girth_mm", &FootPhantomParams::ballGirth_mm, "mm", 180, 300,
               "Target ball girth (tape over the metatarsal heads)");
        b.real("instep_height_mm", &FootPhantomParams::instepHeight_mm, "mm", 45, 90,
               "Target dorsal height at the instep point");
        b.real("arch_height_mm", &FootPhantomParams::archHeight_mm, "mm", 0, 30,
               "Target height of the medial arch above the floor");
        b.real("ankle_cut_height_mm", &FootPhantomParams::ankleCutHeight_mm, "mm", 90, 160,
               "Height at which the phantom's ankle is cut");
        b.real("voxel_mm", &FootPhantomParams::voxel_mm, "mm", 0.3, 3,
               "Grid step of the implicit surface");
        b.real("feet_gap_mm", &FootPhantomParams::feetGap_mm, "mm", 0, 250,
               "Gap between the two feet's medial borders");
    }
};

/// One right foot in its own frame: pternion at z = 0 on x = 0, sole on y = 0, the foot axis
/// (pternion to the 2nd toe tip) along +Z, medial side towards +X. Watertight, outward normals.
geometry::TriangleMesh makeRightFootLocal(const FootPhantomParams& params);

/// Both parametric feet placed on the platform: heels at z = -L/2, medial borders feet_gap apart.
measurement::FootPair makeFootPair(const FootPhantomParams& params);

}  // namespace pedis::simulation
