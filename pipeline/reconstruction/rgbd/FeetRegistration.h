#pragma once
// From the four coarse-aligned camera clouds to one cloud per foot (RGB-D document §4.3, Fig. 12):
// split each view into the two feet by the platform's mid-plane x = 0, fine alignment of the
// views of each foot by ICP, then moving-least-squares smoothing of the merged foot.
//
// Frames: world mm (platform centre, Y up, Z heel to toe, X = Y x Z pointing to the subject's
// LEFT): the left foot stands on +X, the right foot on -X. Before the split each view is levelled
// onto its own floor and the feet are found as clusters standing on it (issue 19 part 2,
// SubjectSegmentation.h); the split views are in that levelled world frame.
#include <Eigen/Geometry>
#include <vector>

#include "reconstruction/rgbd/DepthClouds.h"
#include "reconstruction/rgbd/SubjectSegmentation.h"

namespace pedis::reconstruction {

/// The floor and subject options (SubjectOptions) plus the rig's own.
struct SplitFeetOptions : SubjectOptions {
    double minHeight_mm = 1.5;      ///< points below are the platform or its reflection
    double effectiveArea_mm = 360;  ///< side of the square effective area, centred on the platform
    double areaMargin_mm = 30;      ///< points farther outside the area are background (dropped)
    double midGap_mm = 10;          ///< band |x| < gap/2 around the mid-plane that must be empty
    double maxMidFraction = 0.01;   ///< fraction of the points tolerated inside that band
    double maxOutsideFraction = 0.01;  ///< fraction of a foot tolerated in the margin band
    int minFootPoints = 500;        ///< fewer points on one side: that foot is missing
    /// side_by=anatomy (another rig): the subject stands within this of the vertical axis through
    /// the rig's centre; farther points are background (side_by=rig: the effective area)
    double subjectRadius_mm = 350;
    /// "both": the two feet (the two largest clusters standing on the floor); "left" or "right":
    /// the largest is that foot (clouds of one foot from another rig); no mid-line check.
    QString feet = QStringLiteral("both");

    /// The split's options, for SplitFeetOptions::describe and RegisterFeetOptions::describe.
    template <class O>
    static void describeSplit(core::OptionBinder<O>& b) {
        b.choice("feet", &O::feet,
                 {QStringLiteral("both"), QStringLiteral("left"), QStringLiteral("right")},
                 "both: the two feet standing on the floor (side_by tells them apart); left or "
                 "right: the clouds hold that foot only (e.g. from another rig)");
        b.real("min_height_mm", &O::minHeight_mm, "mm", -50, 50,
               "Points below this height are the platform or its reflection and are dropped");
        b.real("effective_area_mm", &O::effectiveArea_mm, "mm", 100, 1000,
               "Side of the platform's square effective area (RGB-D document: 360 mm; side_by=rig)");
        b.real("area_margin_mm", &O::areaMargin_mm, "mm", 0, 500,
               "Points farther than this outside the effective area are background and dropped");
        b.real("mid_gap_mm", &O::midGap_mm, "mm", 0, 100,
               "Width of the band around the mid-plane x = 0 that must be free (feet apart; side_by=rig)");
        b.real("max_mid_fraction", &O::maxMidFraction, "", 0, 1,
               "Fraction of the points tolerated in the mid-plane band before the feet count as touching");
        b.real("max_outside_fraction", &O::maxOutsideFraction, "", 0, 1,
               "Fraction of a foot's points tolerated in the margin outside the effective area");
        b.integer("min_foot_points", &O::minFootPoints, "points", 1, 10000000,
                  "Fewest points a foot needs (fewer: the foot is missing)");
        b.real("subject_radius_mm", &O::subjectRadius_mm, "mm", 50, 5000,
               "side_by=anatomy: the subject stands within this distance of the vertical axis "
               "through the rig's centre; farther points are background and dropped");
        // Floor and subject (issue 19 part 2, SubjectSegmentation.h).
        SubjectOptions::describeSubject(b);
    }
    static void describe(core::OptionBinder<SplitFeetOptions>& b) { describeSplit(b); }
};

/// The views of each foot (same order as the input cameras; a view may be empty).
struct SplitFeet {
    std::vector<geometry::PointCloud> left, right;  ///< world mm; left on +X
    std::vector<QString> cameras;
    std::size_t droppedBelow = 0, droppedOutside = 0;
    SubjectDiagnostics subject;  ///< floors per view, clutter and leg dropped, the feet's sides
    std::vector<Eigen::Isometry3f> T_level_world;  ///< per view (floor=fit; empty: identity)
};

/// Input: the cameras' clouds in the nominal world frame (mm). Output views: levelled world mm.
/// Throws pedis::Error (sentences saying what to do) for: no clouds or no points at all, a
/// non-finite point, no floor in any view (floor=fit), no foot, one foot only (feet=both), feet
/// touching, and with side_by=rig the mid-plane band populated or a foot reaching outside the
/// effective area.
SplitFeet splitFeet(const geometry::CameraClouds& clouds, const SplitFeetOptions& options);

/// The split options plus the registration's own (one flat option list for the stage).
struct RegisterFeetOptions : SplitFeetOptions {
    int referenceCamera = 1;         ///< camera number whose view anchors each foot
    double voxel_mm = 2.0;           ///< VoxelGrid leaf for ICP
    bool pointToPlane = true;        ///< IterativeClosestPointWithNormals instead of point-to-point
    double maxCorrespondence_mm = 10;  ///< first ICP round
    double fineCorrespondence_mm = 3;  ///< second ICP round
    int coarseIterations = 10;       ///< first round (calibration already close)
    int maxIterations = 50;          ///< second (fine) round
    double convergedStep_mm = 0.05;  ///< an ICP round ends when a step moves the view less
    double minOverlap = 0.1;         ///< fraction of a view within fine distance of the model after ICP (less: refused)
    double outputVoxel_mm = 1.5;     ///< merged cloud leaf before MLS (0: none): the mesh's leaf
    double outlierRadius_mm = 3;     ///< isolated points: fewer neighbours than this within it
    int outlierMinNeighbours = 6;    ///< (0: keep every point)
    bool smooth = true;              ///< MLS smoothing of the merged foot
    double mlsRadius_mm = 5.0;       ///< MLS search radius
    int mlsOrder = 2;                ///< MLS polynomial order
    // Registration from rough poses (issue 19 part 3; GlobalRegistration.h).
    bool global = false;             ///< global step (FPFH + sample consensus) before ICP
    double maxPoseError_mm = 40;     ///< a correction moves a view's centroid by at most this (the subject step: plus the turn's reach)
    double maxPoseError_deg = 15;    ///< and turns it by at most this
    double globalVoxel_mm = 5;       ///< leaf of the feature clouds
    int globalIterations = 10000;    ///< sample consensus iterations per view
    int globalSeed = 19;             ///< seed of the sample consensus (deterministic)
    int wideIterations = 20;         ///< ICP round at max_pose_error_mm before the coarse one (global only)
    double yawStep_deg = 8;          ///< fallback ICP starts turned by +-this about the vertical (global only)
    double minGain = 0.02;           ///< a start other than the nominal pose must raise the overlap by this
    double maxRms_mm = 2.0;          ///< a view fitting worse after ICP is refused
    int minViews = 3;                ///< fewer fitting views of a foot: error
    double alignHeight_mm = 250;     ///< with global: the subject aligned up to this height first

    static void describe(core::OptionBinder<RegisterFeetOptions>& b) {
        describeSplit(b);
        b.integer("reference_camera", &RegisterFeetOptions::referenceCamera, "", 1, 16,
                  "Camera number whose view anchors each foot; the other views are aligned to it");
        b.real("voxel_mm", &RegisterFeetOptions::voxel_mm, "mm", 0.2, 20,
               "Voxel-grid leaf of the clouds ICP works on (speed)");
        b.flag("point_to_plane", &RegisterFeetOptions::pointToPlane,
               "Point-to-plane ICP (with normals) instead of point-to-point");
        b.real("max_correspondence_mm", &RegisterFeetOptions::maxCorrespondence_mm, "mm", 0.5, 100,
               "Largest point pair distance in the first ICP round");
        b.real("fine_correspondence_mm", &RegisterFeetOptions::fineCorrespondence_mm, "mm", 0.2, 100,
               "Largest point pair distance in the second ICP round and for the fitness");
        b.integer("coarse_iterations", &RegisterFeetOptions::coarseIterations, "", 0, 1000,
                  "ICP iterations of the first round at max_correspondence_mm (the calibration "
                  "already places the views within a few mm; 0: skip the round)");
        b.integer("max_iterations", &RegisterFeetOptions::maxIterations, "", 1, 1000,
                  "ICP iterations of the second round at fine_correspondence_mm");
        b.real("converged_step_mm", &RegisterFeetOptions::convergedStep_mm, "mm", 1e-4, 1,
               "An ICP round ends when an iteration moves the view by less than this");
        b.real("min_overlap", &RegisterFeetOptions::minOverlap, "", 0, 1,
               "Fewer of a view's points close to the model after ICP: the view is refused (not merged)");
        b.real("output_voxel_mm", &RegisterFeetOptions::outputVoxel_mm, "mm", 0, 10,
               "Voxel-grid leaf of the merged foot before smoothing (0: none)");
        b.real("outlier_radius_mm", &RegisterFeetOptions::outlierRadius_mm, "mm", 0.5, 50,
               "Neighbourhood radius of the isolated-point removal on the merged foot");
        b.integer("outlier_min_neighbours", &RegisterFeetOptions::outlierMinNeighbours, "points", 0, 1000,
                  "Merged points with fewer neighbours within outlier_radius_mm are dropped (stray "
                  "reflections would otherwise set the top and the sole of the hole filling; 0: off)");
        b.flag("smooth", &RegisterFeetOptions::smooth, "Moving-least-squares smoothing of the merged foot");
        b.real("mls_radius_mm", &RegisterFeetOptions::mlsRadius_mm, "mm", 0.5, 50,
               "Search radius of the moving least squares");
        b.integer("mls_order", &RegisterFeetOptions::mlsOrder, "", 0, 4,
                  "Polynomial order of the moving least squares");
        // Registration from rough poses (issue 19 part 3).
        b.flag("global", &RegisterFeetOptions::global,
               "Global step before ICP: FPFH features matched by sample consensus, for views whose "
               "poses are off by more than ICP converges from (clouds from another rig)");
        b.real("max_pose_error_mm", &RegisterFeetOptions::maxPoseError_mm, "mm", 1, 200,
               "Largest shift of a view's centroid a correction may make (a false match cannot move a view farther)");
        b.real("max_pose_error_deg", &RegisterFeetOptions::maxPoseError_deg, "deg", 0.5, 90,
               "Largest rotation a correction may make");
        b.real("global_voxel_mm", &RegisterFeetOptions::globalVoxel_mm, "mm", 1, 20,
               "Voxel-grid leaf of the clouds the features are computed on (normals within 2 leaves, "
               "FPFH within 5)");
        b.integer("global_iterations", &RegisterFeetOptions::globalIterations, "", 100, 1000000,
                  "Sample consensus iterations of the global step per view");
        b.integer("global_seed", &RegisterFeetOptions::globalSeed, "", 0, 2147483647,
                  "Seed of the global step's sample consensus (the same seed gives the same result)");
        b.integer("wide_iterations", &RegisterFeetOptions::wideIterations, "", 0, 1000,
                  "With global: ICP iterations at max_pose_error_mm before the first round, from "
                  "the nominal pose (0: none)");
        b.real("yaw_step_deg", &RegisterFeetOptions::yawStep_deg, "deg", 0, 45,
               "With global: when the global step finds no match or no start fits, ICP again from "
               "the nominal pose turned by +-this and +-twice this about the vertical (0: none)");
        b.real("min_gain", &RegisterFeetOptions::minGain, "", 0, 1,
               "The nominal pose is kept unless another start raises the overlap by this much");
        b.real("max_rms_mm", &RegisterFeetOptions::maxRms_mm, "mm", 0.05, 100,
               "A view whose rms distance to the model after ICP (pairs within fine_correspondence_mm) "
               "is larger is refused (not merged)");
        b.integer("min_views", &RegisterFeetOptions::minViews, "", 1, 64,
                  "Fewest views that must fit for a foot (fewer: the registration fails, naming the refused views)");
        b.real("align_height_mm", &RegisterFeetOptions::alignHeight_mm, "mm", 20, 2000,
               "With global: before the feet are told apart, each view's subject (both feet and the "
               "legs up to this height above the floor) is registered onto the other views'");
    }
};

/// ICP outcome of one view of one foot.
struct ViewRegistration {
    QString foot;      ///< "left" or "right"
    QString camera;
    QString registeredTo;        ///< cameras already merged when this view was registered
    Eigen::Matrix4d correction = Eigen::Matrix4d::Identity();  ///< world -> world, applied to the (levelled) view; with global the foot's after the subject's
    double rms_mm = 0;           ///< sqrt of PCL's fitness score within fine_correspondence_mm
    double overlap = 0;          ///< fraction of the view's points within fine_correspondence_mm
    bool converged = true;
    std::size_t points = 0;
    bool refused = false;        ///< did not fit: not merged, not part of the model (issue 19)
    QString reason;              ///< why it was refused (one sentence)
    QString start;               ///< the ICP start kept: nominal, wide, global or yaw +-deg
};

struct FeetClouds : core::Data {
    geometry::PointCloud left, right;  ///< merged, smoothed, with unit normals, world mm
    std::vector<ViewRegistration> diagnostics;
    std::vector<ViewRegistration> subjectAlignment;  ///< with global: the whole subject's views (foot "subject")
    SubjectDiagnostics subject;  ///< the split's floors, dropped points and sides
    QString summary() const override;
};

/// Both feet at once when progress.pool() has a free thread (core::parallelFor). Cancel: polled
/// per view, per ICP iteration and per chunk of 1000 points of the MLS (core/Progress.h).
FeetClouds registerFeet(const geometry::CameraClouds& clouds, const RegisterFeetOptions& options,
                        core::Progress& progress = core::Progress::none());

/// Stage "reconstruction.register_feet": input "clouds" (geometry::CameraClouds), output FeetClouds.
class RegisterFeetStage : public core::TypedStage<RegisterFeetStage, RegisterFeetOptions, FeetClouds> {
public:
    QString typeName() const override { return QStringLiteral("reconstruction.register_feet"); }
    QString title() const override;
    QString validate() const override;
    QList<core::InputPort> inputs() const override { return {core::port<geometry::CameraClouds>("clouds")}; }
    std::shared_ptr<const FeetClouds> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::reconstruction
