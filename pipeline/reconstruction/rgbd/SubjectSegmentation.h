#pragma once
// Floor and subject found in the data, not assumed (issue 19 part 2): the steps splitFeet
// (FeetRegistration.h) runs before it hands each foot's views to the registration.
//
//  1. Floor, per view: RANSAC plane (pcl::SACSegmentation, SACMODEL_PERPENDICULAR_PLANE about
//     +Y) among the view's points within floor_search_mm of the nominal y = 0, tilted at most
//     floor_max_tilt_deg, with floor_min_points inliers covering floor_min_area_cm2. Each view is levelled onto its own floor (its height, pitch and roll
//     pose errors: 3 of 6). A view without a floor is left out (noted: its floor, tilted by its
//     pose error, would stand above the cut and join the feet); no floor in any view is refused (register.floor=nominal for clouds without a floor); the common floor
//     reported is the views' mean plane. PCL's SAC seeds
//     its generators with the fixed 12345 unless asked for a random seed, and runs single-threaded
//     here: the same clouds give the same planes.
//  2. Clutter: all views together (their remaining x/z and yaw errors are small next to a foot, so
//     the views of one foot overlap), voxel-downsampled, statistical outlier removal
//     (pcl::StatisticalOutlierRemoval) and Euclidean clusters (pcl::EuclideanClusterExtraction).
//     A foot is a cluster standing on the floor (its lowest point within standing_mm of y = 0)
//     whose sole outline is foot-long (min_foot_length_mm..max_foot_length_mm); the subject is the
//     one or two largest such clusters; every other cluster is clutter. A cluster too wide for one
//     foot (breadth over length above max_breadth_ratio) is two feet touching: when they touch at
//     one place (heels together, toes out) it is split from above: its two parts above the
//     lowest level where it is still two (searched from leg_split_height_mm down, 5 mm steps; at
//     least the legs are apart) grow down through the contact by the shorter path (multi-source
//     Dijkstra over the tolerance graph); feet in contact along more than max_contact_mm at the
//     sole (side by side) are refused.
//  3. Leg cut: at ankle_cut_fraction x the foot's own length above the floor. The length is the
//     extent of the sole outline (the points below outline_height_mm, the RGB-D document §4.6
//     step 1: 20 mm) along its own long axis (PCA in the floor plane), whatever the foot's yaw.
//     The document gives no cut height (its top surface is where its cameras stop seeing, §4.4);
//     the fraction keeps what the §4.6 measurements use with margin: its talus height H3 is
//     0.34 L (Table 1: 87.1 of 259.7 mm), the measurement's P8 fallback 0.30 L, and our phantom
//     ends at 110 mm for 260 mm (0.42 L). 0.5 L cuts above all of them (130 mm for 260 mm).
//  4. Sides. side_by=rig: the rig's convention, the left foot is the one on +X (of two, the one
//     with the larger x). side_by=anatomy: each foot votes from its medial side, in its own frame
//     (heel to toe u from the outline's long axis, the heel end being the one under the ankle;
//     w = Y x u, which is the medial direction of a right foot):
//       - hallux: the most distal toe points lie medial of the ball's mid-line;
//       - arch: along the midfoot the lateral border rests on the floor while the medial border
//         is lifted by the arch, so the lower border is lateral.
//     Each vote is signed (+: right foot) and weighted 0-1 by its offset against the foot's
//     breadth (hallux) or a few mm (arch); a = -(mean vote) is the foot's "left" evidence (-1..1).
//     Two feet also give the pair vote p (-1..1): a standing subject's medial sides face each
//     other, so the left foot lies to the left (Y x d) of the other along their mean heel-to-toe
//     direction d. The pair decision maximises a_A - a_B + 2p (A left, B right, or the swap):
//     when the two anatomies disagree with each other (both say "left"), the pair decides; a
//     foot's confidence is 0.5 + (its own evidence for its side + the pair's) / 4, clamped to
//     0..1 (one foot alone: 0.5 + |a| / 2).
//  5. Every view point goes to the foot whose cluster voxel is nearest within the cluster
//     tolerance; points of other clusters, of no cluster, or above the foot's cut are dropped
//     and counted.
//
// Frames: "world" mm as in FeetRegistration.h (Y up, Z heel to toe, X to the subject's left),
// nominal before levelling; "level" = world after a view's floor was moved onto y = 0.
#include <Eigen/Geometry>
#include <QString>
#include <QStringList>
#include <vector>

#include "core/Options.h"
#include "geometry/Mesh.h"

namespace pedis::reconstruction {

/// Options of the floor and subject steps (issue 19 part 2); SplitFeetOptions derives from it.
struct SubjectOptions {
    /// key "floor": "fit": RANSAC per view; "nominal": y = 0 as given. Nominal by default (clouds
    /// of our rig have no floor: the IR mask removes the platform); the "clouds" workflow and
    /// `pedis-cli reconstruct` (another rig's captures, floor included) set fit.
    QString floorMode = QStringLiteral("nominal");
    double floorSearch_mm = 60;       ///< floor searched within this of the nominal y = 0
    double floorMaxTilt_deg = 15;     ///< and tilted at most this from the nominal floor
    double floorDistance_mm = 3;      ///< RANSAC inlier distance
    int floorMinPoints = 500;         ///< fewer inliers: that view has no floor
    double floorMinArea_cm2 = 500;    ///< inliers covering less (1 cm cells): no floor (a sole's rim)
    QString sideBy = QStringLiteral("rig");  ///< "rig": left foot on +X; "anatomy": medial side
    double clusterVoxel_mm = 3;       ///< voxel leaf of the clustered cloud (all views)
    double clusterTolerance_mm = 7;   ///< Euclidean cluster tolerance on that cloud
    int outlierNeighbours = 16;       ///< statistical outlier removal: neighbours (0: off)
    double outlierStddev = 2.5;       ///< ... and the distance threshold in standard deviations
    double standing_mm = 8;           ///< a foot's lowest point lies within this of the floor
    double outlineHeight_mm = 20;     ///< sole outline: points below (RGB-D document §4.6 step 1)
    double ankleCutFraction = 0.5;    ///< legs cut at this fraction of the foot length
    double minFootLength_mm = 150;    ///< sole outlines shorter than this are not a foot
    double maxFootLength_mm = 380;    ///< nor longer (two feet one behind the other, a box)
    double maxBreadthRatio = 0.62;    ///< outline breadth / length above: two feet touching
    double legSplitHeight_mm = 90;    ///< two feet in one cluster: apart above this (the legs)
    double maxContact_mm = 40;        ///< ... unless they touch along more than this at the sole

    /// The options' keys, for SplitFeetOptions::describe and RegisterFeetOptions::describe.
    template <class O>
    static void describeSubject(core::OptionBinder<O>& b) {
        b.choice("floor", &O::floorMode, {QStringLiteral("fit"), QStringLiteral("nominal")},
                 "fit: each view's floor found by RANSAC near y = 0 and the view levelled onto it; "
                 "nominal: the floor is y = 0 as given (clouds without a floor)");
        b.real("floor_search_mm", &O::floorSearch_mm, "mm", 1, 500,
               "The floor is searched within this distance of the nominal y = 0");
        b.real("floor_max_tilt_deg", &O::floorMaxTilt_deg, "deg", 0.5, 45,
               "Largest tilt of a view's floor from the nominal floor");
        b.real("floor_distance_mm", &O::floorDistance_mm, "mm", 0.2, 50,
               "Points within this distance of the floor plane are its inliers (sensor noise)");
        b.integer("floor_min_points", &O::floorMinPoints, "points", 3, 10000000,
                  "Fewest inliers a view's floor needs (fewer: the view keeps its nominal pose)");
        b.real("floor_min_area_cm2", &O::floorMinArea_cm2, "cm2", 0, 100000,
               "Least floor area a view's floor inliers cover, counted in 1 cm cells (the rim of "
               "the soles alone is a plane too, but a thin one)");
        b.choice("side_by", &O::sideBy, {QStringLiteral("rig"), QStringLiteral("anatomy")},
                 "rig: the left foot stands on +X (our rig's convention); anatomy: each foot's "
                 "medial side (arch and hallux) and the pair decide");
        b.real("cluster_voxel_mm", &O::clusterVoxel_mm, "mm", 0.5, 20,
               "Voxel leaf of the cloud that is clustered into subject and clutter");
        b.real("cluster_tolerance_mm", &O::clusterTolerance_mm, "mm", 1, 100,
               "Points closer than this belong to the same cluster (more than the voxel leaf, "
               "less than the gap between the feet)");
        b.integer("outlier_neighbours", &O::outlierNeighbours, "points", 0, 1000,
                  "Statistical outlier removal before clustering: neighbours considered (0: off)");
        b.real("outlier_stddev", &O::outlierStddev, "", 0.1, 10,
                "Statistical outlier removal: mean neighbour distance threshold in standard deviations");
        b.real("standing_mm", &O::standing_mm, "mm", 0, 100,
               "A foot's lowest point lies within this distance of the floor");
        b.real("outline_height_mm", &O::outlineHeight_mm, "mm", 2, 100,
               "Points below this height form the sole outline (RGB-D document §4.6: 20 mm)");
        b.real("ankle_cut_fraction", &O::ankleCutFraction, "", 0.2, 3,
               "The legs are cut at this fraction of the foot's own length above the floor");
        b.real("min_foot_length_mm", &O::minFootLength_mm, "mm", 10, 1000,
               "Clusters whose sole outline is shorter are not a foot");
        b.real("max_foot_length_mm", &O::maxFootLength_mm, "mm", 10, 2000,
               "Clusters whose sole outline is longer are not one foot");
        b.real("max_breadth_ratio", &O::maxBreadthRatio, "", 0.1, 2,
               "Sole outline breadth over length above this: two feet in one cluster");
        b.real("leg_split_height_mm", &O::legSplitHeight_mm, "mm", 20, 500,
               "Two feet in one cluster (touching at one place) are split by their legs, which "
               "are apart above this height");
        b.real("max_contact_mm", &O::maxContact_mm, "mm", 0, 500,
               "Feet touching along more than this at the sole are refused (stand apart)");
    }
};

/// One view's floor: the plane n . p + d = 0 (world mm, n unit with n.y > 0).
struct FloorPlane {
    bool found = false;
    Eigen::Vector3d normal = Eigen::Vector3d::UnitY();
    double d_mm = 0;
    double tilt_deg = 0;     ///< angle between n and +Y
    double height_mm = 0;    ///< the plane's y at x = z = 0
    std::size_t inliers = 0;
    double noise_mm = 0;     ///< robust SD (1.4826 MAD) of the floor points about the plane
    QString note;            ///< why not found (empty when found)
};

/// RANSAC floor among `points_world_mm` (world mm, nominal) within the options' tolerance of y = 0.
/// Deterministic. Not found (with a note) when too few points or inliers.
FloorPlane fitFloor(const std::vector<Eigen::Vector3f>& points_world_mm, const SubjectOptions& o);

/// The views' common floor: the mean of the found planes' unit normals and heights (world mm,
/// nominal); not found when no view has a floor.
FloorPlane commonFloor(const std::vector<FloorPlane>& floors);

/// The levelling T_level_world of a floor: the smallest rotation taking n to +Y, then a shift
/// along Y putting the floor at y = 0 (identity for a floor not found).
Eigen::Isometry3f levelling(const FloorPlane& floor);

/// One foot as segmented.
struct FootSegment {
    QString side;               ///< "left" or "right"
    double sideConfidence = 0;  ///< 0..1 (rig convention: 1)
    QString sideReason;         ///< one line: which cues decided
    double length_mm = 0;       ///< sole outline along its own axis
    double breadth_mm = 0;      ///< across it
    double yaw_deg = 0;         ///< heel-to-toe axis from +Z towards +X
    double ankleCut_mm = 0;     ///< legs cut at this height (level frame)
    std::size_t points = 0;     ///< view points kept for this foot (all views)
};

/// What the floor and subject steps did (reported in SplitFeet and FeetClouds).
struct SubjectDiagnostics {
    QString floorMode, sideBy;
    std::vector<FloorPlane> floors;  ///< per view (input order)
    FloorPlane common;               ///< the views' mean floor (commonFloor(), nominal frame)
    std::size_t droppedFloor = 0, droppedClutter = 0, droppedLeg = 0;
    int clustersDropped = 0;
    std::vector<FootSegment> feet;   ///< the kept feet (left first)
    QStringList notes;               ///< e.g. a view that kept its nominal pose
};

/// Segments the levelled views (level frame mm, floor and below-floor points already dropped)
/// into the subject's feet: `feet` is "both", "left" or "right" (which feet the clouds hold).
/// Returns the points of each view per foot in `left` and `right` (one cloud per view; colours
/// follow when the views have them) and fills `diag` (clutter, leg, feet). Throws pedis::Error:
/// no foot, only one foot for "both" (naming the missing foot), feet touching.
void segmentFeet(const std::vector<geometry::PointCloud>& views_level, const QString& feet,
                 const SubjectOptions& o, int minFootPoints, std::vector<geometry::PointCloud>& left,
                 std::vector<geometry::PointCloud>& right, SubjectDiagnostics& diag);

}  // namespace pedis::reconstruction
