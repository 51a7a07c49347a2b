#pragma once
// Fusion of the RGB-D clouds with the carved surface (line-grid document §4): the depth points
// are metric and see concavities a visual hull cannot (arch, around the ankle); the hull sees
// what the depth cameras missed (sole, toes' fronts, grazing sides). Per foot:
//   1. the session's RGB-D clouds, registered per foot by the RGB-D pipeline (split, ICP, MLS);
//   2. point-to-plane ICP of the foot's depth points onto the hull's surface points (both rigs
//      are calibrated to the platform, so only a small correction is expected; a large one, a
//      small overlap or a large residual means the clouds are in another frame: hull only);
//   3. every depth point kept; a hull point kept only when it is farther than gap_mm from every
//      depth point;
//   4. the merged cloud (outward normals) meshed by the RGB-D issue's Poisson path.
//
// Frames and units: world frame of the rigs (platform centre, Y up, the left foot on +X), mm.
#include <Eigen/Geometry>
#include <QJsonObject>
#include <QString>

#include "core/Stage.h"
#include "geometry/Mesh.h"
#include "reconstruction/rgbd/FeetRegistration.h"

namespace pedis::reconstruction {

/// What one RGB-D camera saw: its cloud's depth re-projected into its image (pinhole K).
struct DepthView {
    geometry::Camera camera;  ///< world pose (mm)
    std::vector<float> z_mm;  ///< camera-frame depth per pixel, row-major; 0 = no return
};

/// The session's RGB-D feet, or why there are none (then the workflow meshes the hull only).
struct RgbdFeetData : core::Data {
    bool available = false;
    reconstruction::FeetClouds feet;    ///< world mm, valid when available
    std::vector<DepthView> depthViews;  ///< per camera, for the free-space test
    std::size_t views = 0, points = 0;
    QString message;  ///< what was loaded, or why nothing is fused
    QString summary() const override { return message; }
};

struct SessionRgbdOptions {
    QString session;   ///< the colour session's folder (set by the workflow)
    bool fuse = true;  ///< off: ignore the session's RGB-D clouds (hull only)
    static void describe(core::OptionBinder<SessionRgbdOptions>& b) {
        b.text("session", &SessionRgbdOptions::session,
               "Session folder (its session.json lists the RGB-D clouds)");
        b.flag("fuse", &SessionRgbdOptions::fuse,
               "Fuse the session's RGB-D clouds with the visual hull when it has any (off: hull "
               "only)");
    }
};

/// Reads the clouds named in session.json "rgbd"."clouds" ({camera: PLY/PCD file in the world
/// frame, mm}) and registers them per foot with the RGB-D pipeline's defaults. No clouds, fusion
/// off, or clouds that the registration rejects (e.g. one foot only, outside the platform) give
/// available = false and a message saying so; only an unreadable session.json throws.
RgbdFeetData loadSessionRgbdFeet(const SessionRgbdOptions& options,
                                 core::Progress& progress = core::Progress::none());

/// Stage "reconstruction.session_rgbd": no input, output RgbdFeetData.
class SessionRgbdStage
    : public core::TypedStage<SessionRgbdStage, SessionRgbdOptions, RgbdFeetData> {
  public:
    QString typeName() const override { return QStringLiteral("reconstruction.session_rgbd"); }
    QString title() const override;
    std::shared_ptr<const RgbdFeetData> compute(core::StageContext& ctx) const override;
};

struct FusionOptions {
    QString foot = QStringLiteral("left");
    /// "planar": rotation about the vertical and translation in the platform plane (both rigs are
    /// calibrated to the platform; a hull, larger than the foot where no camera sees a concavity
    /// and seen only from above by the depth cameras, would lift the depth points otherwise);
    /// "rigid": all six degrees of freedom; "none": keep the calibrations as they are.
    QString registration = QStringLiteral("planar");
    double coarseCorrespondence_mm = 6;  ///< first ICP round
    double fineCorrespondence_mm = 2.5;  ///< second round, overlap and residual
    int iterations = 30;                 ///< per round
    double minOverlap = 0.5;      ///< fraction of depth points within fine distance of the hull
    double maxResidual_mm = 1.5;  ///< point-to-plane RMS over those points
    double maxShift_mm = 15;      ///< largest ICP translation accepted
    double maxRotation_deg = 5;   ///< largest ICP rotation accepted
    double gap_mm = 4;            ///< hull points within this of a depth point are dropped
    double freeSpaceMargin_mm =
        3;  ///< hull points this far in front of what a depth camera saw are dropped
    static void describe(core::OptionBinder<FusionOptions>& b) {
        b.choice("foot", &FusionOptions::foot, {QStringLiteral("left"), QStringLiteral("right")},
                 "Which foot (the left foot stands on +X)");
        b.choice("registration", &FusionOptions::registration,
                 {QStringLiteral("planar"), QStringLiteral("rigid"), QStringLiteral("none")},
                 "ICP of the depth points onto the hull: planar (rotation about the vertical, "
                 "shift in the "
                 "platform plane; the rigs share the platform), rigid (6 degrees of freedom; "
                 "biased upwards by "
                 "the hull's excess volume) or none");
        b.real("coarse_correspondence_mm", &FusionOptions::coarseCorrespondence_mm, "mm", 0.5, 50,
               "Largest depth-to-hull pair distance in the first ICP round");
        b.real("fine_correspondence_mm", &FusionOptions::fineCorrespondence_mm, "mm", 0.2, 20,
               "Largest pair distance in the second ICP round, for the overlap and the residual");
        b.integer("iterations", &FusionOptions::iterations, "", 1, 500, "ICP iterations per round");
        b.real("min_overlap", &FusionOptions::minOverlap, "", 0, 1,
               "Fewer depth points than this fraction within fine_correspondence_mm of the hull "
               "after ICP: "
               "registration failed, hull only");
        b.real("max_residual_mm", &FusionOptions::maxResidual_mm, "mm", 0.05, 20,
               "Point-to-plane RMS after ICP above this: registration failed, hull only");
        b.real(
            "max_shift_mm", &FusionOptions::maxShift_mm, "mm", 0, 500,
            "An ICP translation larger than this means the clouds are in another frame: hull only");
        b.real("max_rotation_deg", &FusionOptions::maxRotation_deg, "deg", 0, 180,
               "An ICP rotation larger than this means the clouds are in another frame: hull only");
        b.real("gap_mm", &FusionOptions::gap_mm, "mm", 0, 50,
               "Hull points closer than this to a depth point are replaced by the depth points");
        b.real("free_space_margin_mm", &FusionOptions::freeSpaceMargin_mm, "mm", 0, 100,
               "Hull points at least this much nearer an RGB-D camera than the depth it measured "
               "around "
               "their pixel (3 x 3) lie in seen free space (a concavity the hull bridges) and are "
               "dropped");
    }
};

/// One foot's fused cloud (or the hull's, when nothing was fused) and how it was made.
struct FusionData : core::Data {
    geometry::PointCloud cloud;  ///< world mm, outward unit normals
    bool fused = false;
    std::size_t depthPoints = 0, hullPoints = 0, hullPointsTotal = 0;
    std::size_t hullFreeSpace = 0;  ///< hull points dropped as seen free space
    double residual_mm = 0;         ///< point-to-plane RMS of the depth points within fine distance
    double overlap = 0;             ///< fraction of depth points within fine distance of the hull
    double shift_mm = 0, rotation_deg = 0;
    Eigen::Matrix4d correction =
        Eigen::Matrix4d::Identity();  ///< world -> world, applied to the depth points
    QString message;
    QString summary() const override { return message; }
    QJsonObject toJson() const;  ///< {"fused", "points_depth", "points_hull", "residual_mm", ...}
};

/// Fuses `depth` (world mm, unit normals) with `hull` (the hull's surface points, outward
/// normals). Hull points in the free space seen by `views` (the depth cameras, in the frame of
/// `depth` before the ICP correction) or within gap_mm of a depth point are dropped. Falls back
/// to the hull (fused = false, message saying why) when the registration fails the options'
/// checks. Deterministic.
FusionData fuseHullAndDepth(const geometry::PointCloud& hull, const geometry::PointCloud& depth,
                            const FusionOptions& options, const std::vector<DepthView>& views = {});

/// The depth image of `camera` rebuilt from its world-frame cloud (nearest point per pixel).
DepthView depthViewOf(const geometry::Camera& camera, const geometry::PointCloud& cloud_world);

/// Stage "reconstruction.fuse_rgbd": inputs "hull" (the foot's hull surface points, CloudData)
/// and "rgbd" (RgbdFeetData), output FusionData.
class FuseRgbdStage : public core::TypedStage<FuseRgbdStage, FusionOptions, FusionData> {
  public:
    QString typeName() const override { return QStringLiteral("reconstruction.fuse_rgbd"); }
    QString title() const override;
    QString validate() const override;
    QList<core::InputPort> inputs() const override;
    std::shared_ptr<const FusionData> compute(core::StageContext& ctx) const override;
};

struct FusedMeshOptions {
    QString method = QStringLiteral("hoppe");         ///< hull only: the colour pipeline's surface
    QString fusedMethod = QStringLiteral("poisson");  ///< fused clouds: the RGB-D issue's Poisson
    int neighbourhoodSize = 20;
    double sampleSpacing_mm = 2.0;
    bool clampToPlatform = true;
    double platformY_mm = 0;
    static void describe(core::OptionBinder<FusedMeshOptions>& b) {
        b.choice(
            "method", &FusedMeshOptions::method,
            {QStringLiteral("hoppe"), QStringLiteral("poisson")},
            "Surface of a hull-only cloud: Hoppe's signed distance (§2.4.3) or Poisson (depth 8)");
        b.choice("fused_method", &FusedMeshOptions::fusedMethod,
                 {QStringLiteral("poisson"), QStringLiteral("hoppe")},
                 "Surface of a fused cloud: Poisson (depth 8, the RGB-D pipeline's) or Hoppe's "
                 "signed distance");
        b.integer("neighbourhood_size", &FusedMeshOptions::neighbourhoodSize, "points", 4, 200,
                  "Hoppe: points of each tangent-plane neighbourhood");
        b.real("sample_spacing_mm", &FusedMeshOptions::sampleSpacing_mm, "mm", 0, 20,
               "Hoppe: spacing of the signed-distance grid (0: estimated)");
        b.flag("clamp_to_platform", &FusedMeshOptions::clampToPlatform,
               "Move vertices below the platform onto it (the foot stands on the glass)");
        b.real("platform_y_mm", &FusedMeshOptions::platformY_mm, "mm", -1000, 1000,
               "Height of the platform plane (world frame)");
    }
};

/// Stage "reconstruction.fused_mesh": input "cloud" (FusionData), output the foot's mesh: Poisson for a
/// fused cloud, Hoppe for the hull alone (by default).
class FusedMeshStage
    : public core::TypedStage<FusedMeshStage, FusedMeshOptions, geometry::MeshData> {
  public:
    QString typeName() const override { return QStringLiteral("reconstruction.fused_mesh"); }
    QString title() const override;
    QList<core::InputPort> inputs() const override { return {core::port<FusionData>("cloud")}; }
    std::shared_ptr<const geometry::MeshData> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::reconstruction
