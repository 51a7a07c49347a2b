#pragma once
// A simulated capture with a real rig's and a real sensor's faults (issue 19 part 5), so that the
// foot pipeline is tested on what other rigs deliver: an 8-station D435 turntable, rough nominal
// poses, feet yawed and apart, legs up to the knee, clutter and a backdrop, a subject that sways
// between views, and the D435's depth faults (RgbdSensorFaults in RgbdRig.h).
//
// Frames and units: world (mm) as in FootPhantom.h. "Canonical" feet are those of
// makeFootPair / placeFootMesh (heels at z = -L/2, axes along +Z); the TRUE feet are the canonical
// ones posed by T_world_canonical (yaw, gap, stance offset); view k renders them moved rigidly by
// its sway S_k (p_view = S_k p_true). The truth of the feet is VIEW 1's: S_1 = identity.
//
//   RgbdRealism r;
//   applyRealismPreset("d435", r, noise);        // everything on
//   RealisticScene s = makeRealisticScene(canonicalFeet, r, 8, seed);
//   RgbdSimulator sim(realismRig(r), realisticScenes(s, realismRig(r), r), noise, r.sensor);
#include <Eigen/Geometry>
#include <QJsonArray>
#include <QJsonObject>
#include <QString>
#include <cstdint>
#include <vector>

#include "core/Options.h"
#include "measurement/FootPlacement.h"
#include "simulation/RgbdRig.h"

namespace pedis::simulation {

/// The rig and subject faults; every default is "off" (today's simulator). The sensor faults
/// are `sensor` (their own options, RgbdSensorFaults::describe).
struct RgbdRealism {
    QString rig = QStringLiteral("four");  ///< "four" (the document's rig) or "turntable8"
    int turntableWidth_px = 848;           ///< D435 depth stream 848 x 480 (or 640 x 480)
    int turntableHeight_px = 480;
    double turntableRadius_mm = 490;
    double turntableCameraHeight_mm = 400;
    /// Nominal poses off by a distance in [min, max] mm and an angle in [min, max] degrees
    /// (random direction and axis per view). max = 0: the rig drawing's tolerance as today.
    double poseErrorMin_mm = 0, poseErrorMax_mm = 0;
    double poseErrorMin_deg = 0, poseErrorMax_deg = 0;
    double footYawMax_deg = 0;  ///< each foot turned about its own centre by uniform ±max
    /// The gap between the feet (smallest X distance over 1 mm Z slices) uniform in [min, max];
    /// max = 0: the phantom's feet_gap_mm.
    double feetGapMin_mm = 0, feetGapMax_mm = 0;
    double stanceOffsetMax_mm = 0;  ///< the pair moved by uniform ±max along X and along Z
    double legHeight_mm = 0;        ///< legs continue the ankles up to this height (0: none)
    int backgroundObjects = 0;      ///< boxes and cylinders on the floor 0.7-1.0 m from the centre
    bool backdrop = false;          ///< a wall 1.5 m behind the heels
    double swayMax_mm = 0;          ///< per view, the feet move rigidly by up to this (view 1: 0)
    RgbdSensorFaults sensor;

    bool turntable() const { return rig == QLatin1String("turntable8"); }
    /// True when anything differs from today's simulator.
    bool any() const;

    static void describe(core::OptionBinder<RgbdRealism>& b) {
        b.choice("rig", &RgbdRealism::rig, {"four", "turntable8"},
                 "Rig: the document's four SR300s or one D435 at eight turntable stations");
        b.integer("turntable_width_px", &RgbdRealism::turntableWidth_px, "px", 64, 1280,
                  "Depth image width of the turntable camera");
        b.integer("turntable_height_px", &RgbdRealism::turntableHeight_px, "px", 48, 800,
                  "Depth image height of the turntable camera");
        b.real("turntable_radius_mm", &RgbdRealism::turntableRadius_mm, "mm", 300, 1500,
               "Radius of the turntable circle");
        b.real("turntable_camera_height_mm", &RgbdRealism::turntableCameraHeight_mm, "mm", 100, 1000,
               "Height of the turntable camera above the floor");
        b.real("pose_error_min_mm", &RgbdRealism::poseErrorMin_mm, "mm", 0, 100,
               "Smallest offset of a nominal pose");
        b.real("pose_error_max_mm", &RgbdRealism::poseErrorMax_mm, "mm", 0, 100,
               "Largest offset of a nominal pose (0: the rig drawing's tolerance)");
        b.real("pose_error_min_deg", &RgbdRealism::poseErrorMin_deg, "deg", 0, 30,
               "Smallest rotation error of a nominal pose");
        b.real("pose_error_max_deg", &RgbdRealism::poseErrorMax_deg, "deg", 0, 30,
               "Largest rotation error of a nominal pose");
        b.real("foot_yaw_max_deg", &RgbdRealism::footYawMax_deg, "deg", 0, 45,
               "Each foot turned about the vertical by up to this (independently)");
        b.real("feet_gap_min_mm", &RgbdRealism::feetGapMin_mm, "mm", 0, 300, "Smallest gap between the feet");
        b.real("feet_gap_max_mm", &RgbdRealism::feetGapMax_mm, "mm", 0, 300,
               "Largest gap between the feet (0: the phantom's feet_gap_mm)");
        b.real("stance_offset_max_mm", &RgbdRealism::stanceOffsetMax_mm, "mm", 0, 200,
               "The feet stand off the centre by up to this along X and Z");
        b.real("leg_height_mm", &RgbdRealism::legHeight_mm, "mm", 0, 700,
               "Legs up to this height above the floor, e.g. the knee (0: none)");
        b.integer("background_objects", &RgbdRealism::backgroundObjects, "", 0, 12,
                  "Boxes and cylinders on the floor beyond the feet");
        b.flag("backdrop", &RgbdRealism::backdrop, "A wall 1.5 m behind the heels");
        b.real("sway_max_mm", &RgbdRealism::swayMax_mm, "mm", 0, 20,
               "Largest rigid displacement of the feet between views");
    }
};

/// Sets the named preset onto `r` and `noise`: "none" (today's simulator, all faults off) or
/// "d435" (all faults on: turntable, D435 depth faults, pose errors, yaw, gap and offset, legs,
/// clutter, backdrop, sway). Throws pedis::Error naming the presets for any other name.
void applyRealismPreset(const QString& name, RgbdRealism& r, RgbdNoiseModel& noise);

/// The rig of `r`: defaultRgbdRig() or turntableRig(...) (exact poses).
RgbdRig realismRig(const RgbdRealism& r);

struct SwayOfView {
    Eigen::Isometry3d S = Eigen::Isometry3d::Identity();  ///< p_view = S p_true (world, mm)
    Eigen::Vector3d translation_mm = Eigen::Vector3d::Zero();
    double yaw_deg = 0;                ///< about the vertical through the feet's centre
    double maxDisplacement_mm = 0;     ///< largest displacement of a foot vertex
};

struct RealisticScene {
    measurement::FootPair feet;            ///< the TRUE feet (world mm, as view 1 sees them)
    Eigen::Isometry3d T_world_canonical[2] = {Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};  ///< left, right: true = T canonical
    double yaw_deg[2] = {0, 0};            ///< left, right: about +Y (world)
    double gap_mm = 0;                     ///< smallest X gap over 1 mm Z slices
    Eigen::Vector2d stanceOffset_mm = Eigen::Vector2d::Zero();  ///< (x, z)
    geometry::TriangleMesh legs;           ///< true legs (world mm); empty when none
    geometry::TriangleMesh background;     ///< objects and backdrop (world mm); fixed
    QJsonArray objects;                    ///< what `background` holds
    std::vector<SwayOfView> sway;          ///< one per view; sway[0] is the identity
};

/// Poses the canonical feet and draws the faults of `r` for `views` views; deterministic in seed.
/// Throws pedis::Error when the feet cannot keep the requested gap.
RealisticScene makeRealisticScene(const measurement::FootPair& canonical, const RgbdRealism& r, int views,
                                  std::uint64_t seed);
/// The scene of each camera of `rig`: the environment (the platform and rig of RgbdScene::withFeet,
/// or a floor for the turntable), the background, and the feet and legs moved by the view's sway.
std::vector<RgbdScene> realisticScenes(const RealisticScene& s, const RgbdRig& rig, const RgbdRealism& r);
/// The tower block for calibration in the environment of `r` (a floor for the turntable).
RgbdScene realisticTowerScene(const RgbdRig& rig, const RgbdRealism& r);

/// The smallest gap along X between the right foot (-X side) and the left foot (+X side) over
/// 1 mm Z slices of their vertices (mm; negative when they overlap); +inf without common slices.
double feetGapAlongX(const geometry::TriangleMesh& left, const geometry::TriangleMesh& right);

/// The "realism" part of ground_truth.json: the options, the feet's poses, gap, offset, legs,
/// objects and the per-view sway; `views` adds the per-view pose errors.
QJsonObject realismTruth(const RealisticScene& s, const RgbdRealism& r, const QJsonArray& views);

/// One foot's truth (the measurements.json schema of feetGroundTruth) measured on the canonical
/// foot, carried to the true foot p = T p_canonical: landmarks, girth planes and the F-axis angle
/// (+ yaw_deg about +Y); the lengths, widths, girths and heights do not change.
QJsonObject posedFootTruth(const QJsonObject& canonicalTruth, const Eigen::Isometry3d& T, double yaw_deg);

/// An Open3D-style point cloud (binary little-endian PLY: double x y z in METRES, uchar red
/// green blue; header as Open3D writes it). `points_m` in the caller's frame, metres. Throws
/// pedis::Error when the file cannot be written; never overwrites an existing file.
void writeOpen3dPly(const QString& path, const std::vector<Eigen::Vector3d>& points_m,
                    const std::vector<std::uint8_t>& grey);

}  // namespace pedis::simulation
