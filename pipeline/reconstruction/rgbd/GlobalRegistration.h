#pragma once
// Global registration of one view of a foot onto the model built so far (issue 19 part 3): for
// views whose nominal pose (another rig's calibration) is off by up to 30 mm and 10 degrees,
// further than point-to-plane ICP converges from. FPFH features (pcl::FPFHEstimation, normals by
// pcl::NormalEstimation) on voxel-downsampled clouds, matched by pcl::SampleConsensusPrerejective;
// the caller then refines with ICP from this candidate and from the nominal pose and keeps the
// better fit (FeetRegistration.cpp, registerFoot).
//
// Frames: every point is in world mm (platform centre, Y up); a correction is a world -> world
// rigid transform applied to the view's points (like ViewRegistration::correction).
//
// Deterministic and thread-safe: PCL's sample consensus draws its samples with std::rand; it runs
// in chunks of 1000 iterations, each seeded (std::srand of the seed and the chunk's number) and
// run inside a process-wide mutex, so the two feet registered in parallel threads neither share
// nor reorder a sequence. (No other code of the pipeline calls std::rand.)
#include <Eigen/Geometry>
#include <QString>
#include <vector>

#include "core/Progress.h"

namespace pedis::reconstruction {

struct GlobalRegistrationOptions {
    double voxel_mm = 5;             ///< leaf of the feature clouds
    double normalRadius_mm = 10;     ///< NormalEstimation radius (about 2 leaves)
    double featureRadius_mm = 25;    ///< FPFH radius (about 5 leaves)
    int iterations = 20000;          ///< sample consensus iterations
    int correspondenceRandomness = 3;  ///< a sample's match is one of its k most similar features
    double edgeSimilarity = 0.9;     ///< prerejection: edge length ratio of a sample's triangle
    double inlierDistance_mm = 7.5;  ///< a view point is an inlier within this of the model
    double minInlierFraction = 0.2;  ///< of the view (a view overlaps the model only in part)
    double maxPoseError_mm = 40;     ///< bound on the correction's shift of the view's centroid
    double maxPoseError_deg = 15;    ///< bound on the correction's rotation angle
    unsigned seed = 19;              ///< std::srand seed of the sample consensus (per chunk: + 7919 k)
};

/// How far a correction (world -> world) moves a view: the shift of `centre_mm` (world mm, e.g.
/// the view's centroid) and the rotation angle.
struct PoseChange {
    double shift_mm = 0, turn_deg = 0;
};
PoseChange poseChange(const Eigen::Matrix4d& correction, const Eigen::Vector3d& centre_mm);

/// True when the change stays within max_mm and max_deg (a plausible calibration error).
bool withinPoseBounds(const PoseChange& change, double max_mm, double max_deg);

/// The global step's outcome for one view.
struct GlobalCandidate {
    bool found = false;  ///< a match within the bounds
    Eigen::Matrix4d correction = Eigen::Matrix4d::Identity();  ///< world -> world, applied to the view
    double inlierFraction = 0;  ///< of the view's feature points within inlierDistance_mm
    PoseChange change;          ///< of the view's centroid (also when out of bounds)
    QString reason;             ///< why no candidate (empty when found), translated ("Stages")
};

/// The best feature match of `view_mm` onto `model_mm` (both world mm). `inside_mm` is a point
/// inside the foot (e.g. the centroid of all its views): normals point away from it, on the view
/// and on the model alike, so that their FPFH histograms compare. The model is cropped to the
/// view's bounding box grown by how far the bounds can move it: a match beyond the bounds is
/// never sought. Returns found = false with a reason when either cloud is too small, no sample
/// reaches minInlierFraction, or the match leaves the bounds (a symmetric false match).
/// Cancel: polled every 1000 sample consensus iterations (core/Progress.h).
GlobalCandidate alignGlobally(const std::vector<Eigen::Vector3f>& view_mm,
                              const std::vector<Eigen::Vector3f>& model_mm, const Eigen::Vector3f& inside_mm,
                              const GlobalRegistrationOptions& options,
                              core::Progress& progress = core::Progress::none());

/// Rotations about the vertical (world Y) axis through `centre_mm` by +-step_deg, +-2 step_deg,
/// ... (`count` each way): extra ICP starts for a view turned about the vertical by its rig.
std::vector<Eigen::Matrix4d> yawStarts(const Eigen::Vector3d& centre_mm, double step_deg, int count);

}  // namespace pedis::reconstruction
