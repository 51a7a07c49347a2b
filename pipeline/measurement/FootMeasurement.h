#pragma once
// Foot landmarks P1-P8 and the eight foot measurements of the RGB-D document, section 4.6
// (steps 1-8, eq. 11-12), with the anthropometric wording of domain.md ("Foot measurements").
//
//   using namespace pedis::measurement;
//   const FootLandmarks lm = detectLandmarks(foot_world, FootSide::Right, LandmarkOptions{});
//   const FootMeasurements m = measureFoot(foot_world, lm, MeasureOptions{});
//   qDebug() << m.footLength_mm << m.ballGirth.convex_mm;      // mm
//   const QJsonObject json = toJson(m);                          // measurements.json, one foot
//   const GirthResult g = girthOfSection(foot_world, point_mm, normal, near_mm);  // GUI edits
//
// Frames and units, for every function and field below unless said otherwise:
// - World frame of the foot rigs, millimetres: origin at the platform centre, Y up, Z from heel
//   to toe, X = Y x Z, which points to the subject's LEFT. A foot mesh stands with its sole on
//   y = 0. Hence the RIGHT foot has its medial side (big toe) towards +X and the LEFT foot towards
//   -X; on the platform the left foot stands on the +X half and the right foot on the -X half.
// - "Foot frame" (Step 4 of the document): the world frame turned about Y by the F-axis angle α,
//   with its origin at the pternion P4 dropped onto the floor: z' along the F-axis (heel to
//   toe), y' = Y (up), x' = y' x z' (again towards the subject's left). Foot length and width
//   (eq. 11, 12) are read in this frame.
// - Directions (normals, axes) are unit vectors in the world frame; angles are in degrees.
//
// The document's geometric definitions leave choices open (where the second toe is, what P5-P8
// are exactly); each choice is an option with a default and its reason, see LandmarkOptions.
#include <Eigen/Core>
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <functional>
#include <vector>

#include "core/Options.h"
#include "core/Progress.h"
#include "geometry/Mesh.h"

namespace pedis::measurement {

/// Which foot, by anatomy. Right foot: medial side (big toe) towards world +X; left foot: -X.
enum class FootSide { Left, Right };

/// "left" or "right".
QString footSideName(FootSide side);
/// Parses "left"/"right" (case-insensitive); throws pedis::Error for anything else.
FootSide parseFootSide(const QString& name);
/// Unit vector (world frame) pointing from the foot's centre line to its medial side for a foot
/// whose heel-to-toe axis is along world +Z: (+1, 0, 0) for the right foot, (-1, 0, 0) for the
/// left.
Eigen::Vector3d medialDirection(FootSide side);

/// Landmarks of one foot, world frame, mm (see the file comment). Names follow the document's
/// Fig. 15(b) (P1-P8); the accessors give the anthropometric names.
struct FootLandmarks {
    FootSide side = FootSide::Right;
    /// Metatarsale tibiale, the most medial prominence of the 1st metatarsal head: where the
    /// medial side of the minimum enclosing rectangle of F_XZ (Step 2) touches the sole
    /// outline within the ball band (the front bump when two touch, see
    /// LandmarkOptions::prominenceTolerance_mm).
    Eigen::Vector3d P1 = Eigen::Vector3d::Zero();
    /// Metatarsale fibulare, the most lateral prominence of the 5th metatarsal head: the same
    /// on the rectangle's lateral side.
    Eigen::Vector3d P2 = Eigen::Vector3d::Zero();
    /// Front end of the F-axis: the tip of the second toe, the frontmost outline point on the
    /// second toe's line in the rectangle's frame (the document calls it "the front end of the
    /// second metatarsal"; the foot axis of domain.md runs from the pternion to the tip of the
    /// 2nd toe).
    Eigen::Vector3d P3 = Eigen::Vector3d::Zero();
    /// Pternion: the rearmost point of the heel's outline along the F-axis (found with the axis,
    /// which it defines with P3).
    Eigen::Vector3d P4 = Eigen::Vector3d::Zero();
    /// Dorsal point over the metatarsal heads on the F-axis section; H1 = P5.y (see
    /// LandmarkOptions::metatarsusOffsetFraction for why it is not literally the 2nd toe's
    /// distal inter-phalangeal joint).
    Eigen::Vector3d P5 = Eigen::Vector3d::Zero();
    /// Instep point (dorsal prominence of the middle cuneiform); H2 = P6.y.
    Eigen::Vector3d P6 = Eigen::Vector3d::Zero();
    /// Highest point of the arch (talus) region on the dorsum; H3 = P7.y.
    Eigen::Vector3d P7 = Eigen::Vector3d::Zero();
    /// Dorsal ankle-instep junction (the crease where the instep meets the front of the leg),
    /// used with P4 for the short heel girth (Step 8; the document does not define P8).
    Eigen::Vector3d P8 = Eigen::Vector3d::Zero();
    /// Tip of the longest toe: the frontmost point of the sole outline along the F-axis
    /// (foot length runs from the pternion to it, parallel to the F-axis; domain.md).
    Eigen::Vector3d longestToeTip = Eigen::Vector3d::Zero();

    /// F-axis (Step 3): unit, horizontal, from P4 towards P3, world frame.
    Eigen::Vector3d footAxis = Eigen::Vector3d::UnitZ();
    /// α of Step 4, degrees: the angle from world +Z to the F-axis about +Y (right-handed, so a
    /// positive angle turns the toes towards +X, the subject's left).
    double axisAngle_deg = 0;
    /// Convex hull of the sole outline F_XZ (Step 1) on the floor: world (x, z) in mm,
    /// counter-clockwise seen from above. Px of Step 7 moves along it.
    std::vector<Eigen::Vector2d> soleOutline_xz;
    /// Conditions that make a landmark less reliable (shown to the user, not fatal).
    QStringList warnings;

    const Eigen::Vector3d& metatarsaleTibiale() const { return P1; }
    const Eigen::Vector3d& metatarsaleFibulare() const { return P2; }
    const Eigen::Vector3d& secondToeTip() const { return P3; }
    const Eigen::Vector3d& pternion() const { return P4; }
    const Eigen::Vector3d& metatarsusPoint() const { return P5; }
    const Eigen::Vector3d& instepPoint() const { return P6; }
    const Eigen::Vector3d& talusPoint() const { return P7; }
    const Eigen::Vector3d& ankleInstepJunction() const { return P8; }

    /// World point (mm) -> foot frame (mm): x' towards the subject's left, y' up, z' along the
    /// F-axis, origin at P4 on the floor.
    Eigen::Vector3d toFootFrame(const Eigen::Vector3d& world_mm) const;
    /// Foot frame (mm) -> world (mm); inverse of toFootFrame.
    Eigen::Vector3d toWorld(const Eigen::Vector3d& foot_mm) const;
};

/// Options of detectLandmarks (Steps 1-5). Fractions are of foot length L from the pternion
/// along the F-axis, or of foot width W from the medial border across it.
struct LandmarkOptions {
    /// Step 1: points below this height form the sole outline F_XZ.
    double outlineHeight_mm = 20;
    /// The lowest point of the mesh must lie within ±this of y = 0 (the platform).
    double soleTolerance_mm = 3;
    /// Plausible foot lengths; outside them the input is not one foot in mm.
    double minFootLength_mm = 150;
    double maxFootLength_mm = 350;
    /// The foot must point along +Z within this angle (the rigs place the feet along Z).
    double maxAxisAngle_deg = 45;
    /// P1 and P2 are searched between these fractions of L: the 1st metatarsal head lies at
    /// about 70-75 % and the 5th at about 62-66 % of foot length from the pternion; the band
    /// excludes the heel, the styloid process of the 5th metatarsal (about 45 %) and the toes.
    double ballFromFraction = 0.55;
    double ballToFraction = 0.85;
    /// Two bumps of the medial (lateral) border whose prominence differs by less than this
    /// count as equal, and the more anterior one is P1 (P2): without it, a rotation of a
    /// hundredth of a degree can move P1 from one bump to the other.
    double prominenceTolerance_mm = 0.5;
    /// Centre line of the second toe, as a fraction of the ball width from the medial border
    /// (the hallux is about a third of the forefoot wide), read in the rectangle's frame. P3 is
    /// the frontmost outline point within ±secondToeWindowFraction·width of that line (the
    /// window bridges gaps between toes).
    double secondToeFraction = 0.35;
    double secondToeWindowFraction = 0.02;
    /// P5 lies on the dorsal profile (the F-axis section) above the point where the ball line
    /// P1-P2 crosses the F-axis, moved towards the toes by this fraction of L. The document
    /// calls P5 "the top of the distal inter-phalangeal joint of the 2nd toe", but its H1 is
    /// the "height of metatarsus" (34 mm in Table 1, well above a toe joint) and its ball girth
    /// plane (Step 6) passes through P1, P2 and P5: with P5 on a toe that plane would lie almost
    /// flat along the foot. Over the metatarsal heads both hold; set about 0.25 for the literal
    /// toe joint.
    double metatarsusOffsetFraction = 0.0;
    /// P6, the instep point (dorsal prominence of the middle cuneiform), on the dorsal profile
    /// at this fraction of L (the cuneiforms span about 48-56 % of foot length).
    double instepFraction = 0.55;
    /// P7, the highest point of the arch (talus) region, on the dorsal profile at this fraction
    /// of L (talar head and neck). The dorsum keeps rising towards the ankle, so the highest
    /// point of a band is its rear edge: the band is reduced to that edge.
    double talusFraction = 0.40;
    /// P8, the ankle-instep junction: walking from P6 towards the heel along the dorsal
    /// profile, the first point where the profile is steeper than this (the instep slopes at
    /// 20-30 degrees, the front of the leg at 70-90).
    double ankleSlope_deg = 45;
    /// Chord over which that slope is measured (smooths scan noise).
    double profileChord_mm = 4;
    /// P8 when the profile never gets that steep (a mesh cut below the ankle): this fraction
    /// of L, with a warning.
    double ankleFallbackFraction = 0.30;
    /// Fixed-point iterations of Steps 2-4 (pternion and 2nd toe tip depend on the axis).
    int axisIterations = 30;

    template <class O>
    static void describe(core::OptionBinder<O>& b) {
        b.real("outline_height_mm", &LandmarkOptions::outlineHeight_mm, "mm", 1, 100,
               "Points below this height form the sole outline (RGB-D document step 1: 20 mm)");
        b.real("sole_tolerance_mm", &LandmarkOptions::soleTolerance_mm, "mm", 0.01, 50,
               "The mesh's lowest point must be this close to the platform (y = 0)");
        b.real("min_foot_length_mm", &LandmarkOptions::minFootLength_mm, "mm", 10, 1000,
               "Shortest foot accepted");
        b.real("max_foot_length_mm", &LandmarkOptions::maxFootLength_mm, "mm", 10, 1000,
               "Longest foot accepted");
        b.real("max_axis_angle_deg", &LandmarkOptions::maxAxisAngle_deg, "deg", 0, 90,
               "Largest angle between the foot axis and the platform's heel-to-toe axis (Z)");
        b.real("ball_from_fraction", &LandmarkOptions::ballFromFraction, "", 0, 1,
               "Rear end of the band searched for the metatarsal heads P1, P2 (fraction of "
               "foot length from the heel)");
        b.real("ball_to_fraction", &LandmarkOptions::ballToFraction, "", 0, 1,
               "Front end of that band (fraction of foot length from the heel)");
        b.real("prominence_tolerance_mm", &LandmarkOptions::prominenceTolerance_mm, "mm", 0, 10,
               "Bumps of the ball's border this close in prominence count as equal; the front "
               "one is the metatarsal head");
        b.real("second_toe_fraction", &LandmarkOptions::secondToeFraction, "", 0, 1,
               "Second toe's centre line, as a fraction of foot width from the medial border");
        b.real("second_toe_window_fraction", &LandmarkOptions::secondToeWindowFraction, "", 0, 0.5,
               "Half-width of the window searched for the second toe tip (fraction of width)");
        b.real("metatarsus_offset_fraction", &LandmarkOptions::metatarsusOffsetFraction, "", -0.3,
               0.4, "P5 (H1): offset towards the toes from the ball line, fraction of foot length");
        b.real("instep_fraction", &LandmarkOptions::instepFraction, "", 0.2, 0.9,
               "P6, instep point (H2): position along the foot axis, fraction of foot length");
        b.real("talus_fraction", &LandmarkOptions::talusFraction, "", 0.1, 0.8,
               "P7, talus point (H3): position along the foot axis, fraction of foot length");
        b.real("ankle_slope_deg", &LandmarkOptions::ankleSlope_deg, "deg", 10, 85,
               "P8, ankle-instep junction: where the dorsum gets steeper than this");
        b.real("profile_chord_mm", &LandmarkOptions::profileChord_mm, "mm", 0.5, 30,
               "Chord over which the dorsal slope is measured");
        b.real("ankle_fallback_fraction", &LandmarkOptions::ankleFallbackFraction, "", 0.05, 0.8,
               "P8 when the mesh has no ankle: position, fraction of foot length");
        b.integer("axis_iterations", &LandmarkOptions::axisIterations, "", 1, 200,
                  "Iterations refining the foot axis (pternion to second toe)");
    }
};

/// Options of measureFoot (Steps 6-8).
struct MeasureOptions {
    /// Step 7 plane family. "transverse" (default): planes through P6 containing the foot
    /// frame's x' axis, tilted by Px moving along the sole outline - the shortest tape through
    /// the instep point and round the sole (domain.md). "p6_p7": the document's literal planes
    /// through P6, P7 and Px. P6 and P7 both lie on the dorsal centre line, 35-40 mm apart, so
    /// every such plane contains a lengthwise line and cuts the foot obliquely along its length
    /// (410 mm on the shared average foot, whose ball and transverse instep girths are 228 mm).
    QString instepRule = QStringLiteral("transverse");
    /// Step 7: Px is sampled along the sole outline at this spacing, then refined.
    double instepStep_mm = 1.0;
    /// Refinement stops when Px is known within this arc length.
    double instepTolerance_mm = 0.01;
    /// An instep loop must come down this close to the floor (the tape goes round the sole);
    /// planes nearly tangent to the dorsum at P6 cut a small cap off it, which is skipped.
    double instepSoleReach_mm = 20;

    template <class O>
    static void describe(core::OptionBinder<O>& b) {
        b.choice("instep_rule", &MeasureOptions::instepRule,
                 {QStringLiteral("transverse"), QStringLiteral("p6_p7")},
                 "Instep girth planes: through P6 across the foot (tape), or through P6 and P7");
        b.real("instep_step_mm", &MeasureOptions::instepStep_mm, "mm", 0.05, 20,
               "Spacing of the moving sole point Px in the instep girth search");
        b.real("instep_tolerance_mm", &MeasureOptions::instepTolerance_mm, "mm", 1e-4, 5,
               "Precision of the moving sole point after refinement");
        b.real("instep_sole_reach_mm", &MeasureOptions::instepSoleReach_mm, "mm", 0, 200,
               "An instep loop must reach this close to the floor (round the sole)");
    }
};

/// One girth: the planar section of the mesh and the tape length round it. World frame, mm.
struct GirthResult {
    bool valid = false;     ///< a closed section loop was found near the defining points
    double convex_mm = 0;   ///< perimeter of the loop's convex hull in its plane: what a tape
                            ///< measures (bridges the arch); the reported girth
    double section_mm = 0;  ///< raw length of the section loop
    Eigen::Vector3d planePoint_mm = Eigen::Vector3d::Zero();
    Eigen::Vector3d planeNormal = Eigen::Vector3d::UnitZ();  ///< unit
    std::vector<Eigen::Vector3d> curve_mm;  ///< the loop, in order, first point not repeated
    std::vector<Eigen::Vector3d> hull_mm;   ///< corners of the convex hull (tape path), in order
};

/// The eight measurements of §4.6 with their landmarks. Girths report the convex hull length
/// (tape) in convex_mm and the raw section in section_mm.
struct FootMeasurements {
    FootLandmarks landmarks;
    double footLength_mm = 0;  ///< L, eq. 11: pternion to longest toe tip along the F-axis
    double footWidth_mm = 0;   ///< W, eq. 12: |x'(P2) - x'(P1)| across the F-axis
    /// Foot breadth as domain.md words it: the maximum breadth of the sole outline
    /// perpendicular to the F-axis, wherever found. Equals W when the ball line P1-P2 is
    /// perpendicular to the F-axis; otherwise slightly larger (for information).
    double maxBreadth_mm = 0;
    double metatarsusHeight_mm = 0;  ///< H1 = y of P5
    double tarsusHeight_mm = 0;      ///< H2 = y of P6
    double talusHeight_mm = 0;       ///< H3 = y of P7
    GirthResult ballGirth;           ///< C1, Step 6: plane P1 P2 P5
    GirthResult instepGirth;         ///< C2, Step 7: smallest girth over the plane family
    GirthResult shortHeelGirth;      ///< C3, Step 8: plane through P4 and P8 containing x'
    QStringList warnings;            ///< landmark warnings plus measurement ones

    /// One line, e.g. "right foot: L 268.4 mm, W 90.8 mm, girths (tape) ball 224.0 ...".
    QString summary() const;
};

/// Steps 1-5 of §4.6 on one foot mesh in the world frame (mm, sole on y = 0, see the file
/// comment); `side` says which foot it is (by anatomy). Returns P1-P8 (world mm), the longest
/// toe tip, the F-axis and its angle α (degrees). Throws pedis::Error with what to do for an
/// empty mesh, a mesh in another frame, non-finite coordinates, a mesh not standing on y = 0,
/// a foot length outside [minFootLength_mm, maxFootLength_mm], a foot not pointing along +Z.
FootLandmarks detectLandmarks(const geometry::TriangleMesh& foot_world, FootSide side,
                              const LandmarkOptions& options = {});

/// Decides which foot a world-frame mesh (mm) is. The document splits the two feet by the sign
/// of X: with X towards the subject's left, a foot standing on the +X half is the LEFT foot,
/// on the -X half the RIGHT foot. A foot whose centroid is within ±centreMargin_mm of x = 0 is
/// decided by anatomy instead: the longest toe (normally the hallux) lies on the medial side.
/// `reason` (optional) receives a sentence saying which rule decided. Throws like
/// detectLandmarks for unusable meshes.
FootSide decideFootSide(const geometry::TriangleMesh& foot_world, double centreMargin_mm,
                        const LandmarkOptions& options = {}, QString* reason = nullptr);

/// Steps 4-8 of §4.6: L, W, H1-H3 and the girths C1-C3 of a world-frame mesh (mm) from its
/// landmarks (world mm; e.g. from detectLandmarks, possibly edited). Progress is reported and
/// the cancel polled (CancelledError) during the instep search, every 16 planes.
/// Throws pedis::Error for an empty, corrupt or non-finite mesh, a mesh in another frame, or
/// non-finite landmarks (the sole height is not checked again: detectLandmarks did).
FootMeasurements measureFoot(const geometry::TriangleMesh& foot_world,
                             const FootLandmarks& landmarks, const MeasureOptions& options = {},
                             core::Progress& progress = core::Progress::none());

/// The girth in the plane through `planePoint_mm` with normal `planeNormal` (world frame, mm;
/// the normal needs no unit length): the closed section loop passing nearest to `near_mm`, its
/// raw length and its convex hull length (tape). `valid` is false when the plane cuts no closed
/// loop. One pass over the mesh, nothing rebuilt: well under 50 ms on 200k triangles.
GirthResult girthOfSection(const geometry::TriangleMesh& mesh, const Eigen::Vector3d& planePoint_mm,
                           const Eigen::Vector3d& planeNormal, const Eigen::Vector3d& near_mm);

/// measurements.json for one foot: lengths and girths in mm (girths = convex hull, tape;
/// *_section_length = raw section), landmarks as [x, y, z] world mm; also "side",
/// "foot_axis_angle_deg", "foot_breadth_max" (mm) and "warnings".
QJsonObject toJson(const FootMeasurements& m);
/// Reads toJson's object back (curves and planes are not stored). Throws pedis::Error naming
/// the first missing or malformed key.
FootMeasurements fromJson(const QJsonObject& json);

}  // namespace pedis::measurement
