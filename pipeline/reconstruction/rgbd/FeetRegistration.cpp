#include "reconstruction/rgbd/FeetRegistration.h"

#include <QCoreApplication>
#include <QStringList>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <numeric>

#include <pcl/common/transforms.h>
#include <pcl/features/normal_3d.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/correspondence_estimation.h>
#include <pcl/registration/icp.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/mls.h>

#include "core/Progress.h"
#include "geometry/PclPointSearch.h"
#include "geometry/PointIndex.h"
#include "reconstruction/rgbd/GlobalRegistration.h"

namespace pedis::reconstruction {

namespace {

QString tr(const char* s) { return QCoreApplication::translate("Stages", s); }

using Xyz = pcl::PointCloud<pcl::PointXYZ>;
using Pn = pcl::PointCloud<pcl::PointNormal>;

Xyz::Ptr toPcl(const std::vector<Eigen::Vector3f>& pts) {
    Xyz::Ptr c(new Xyz);
    c->reserve(pts.size());
    for (const auto& p : pts) c->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    return c;
}

Xyz::Ptr voxel(const Xyz::ConstPtr& in, double leaf) {
    Xyz::Ptr out(new Xyz);
    if (leaf <= 0 || in->empty()) {
        *out = *in;
        return out;
    }
    pcl::VoxelGrid<pcl::PointXYZ> vg;
    vg.setInputCloud(in);
    vg.setLeafSize(float(leaf), float(leaf), float(leaf));
    vg.filter(*out);
    return out;
}

Pn::Ptr withNormals(const Xyz::ConstPtr& in, double radius) {
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
    ne.setInputCloud(in);
    ne.setSearchMethod(std::make_shared<geometry::PclPointSearch<pcl::PointXYZ>>(false));
    ne.setRadiusSearch(radius);
    pcl::PointCloud<pcl::Normal> normals;
    ne.compute(normals);
    Pn::Ptr out(new Pn);
    out->reserve(in->size());
    for (std::size_t i = 0; i < in->size(); ++i) {
        const auto& n = normals[i];
        if (!std::isfinite(n.normal_x)) continue;  // too few neighbours
        pcl::PointNormal p;
        p.x = (*in)[i].x, p.y = (*in)[i].y, p.z = (*in)[i].z;
        p.normal_x = n.normal_x, p.normal_y = n.normal_y, p.normal_z = n.normal_z;
        p.curvature = n.curvature;
        out->push_back(p);
    }
    return out;
}

/// Fraction of `source` within `dist` of `target`. A search bounded by `dist` (the nearest point
/// within it, or none) gives up early on points far from the target, where an unbounded nearest
/// neighbour search visits much of the tree: most of a view's points when views overlap little.
double overlapOf(const Xyz& source, const geometry::PointIndex& target, double dist) {
    if (source.empty()) return 0;
    std::size_t close = 0;
    for (const auto& p : source)
        if (target.nearest({p.x, p.y, p.z}, float(dist)) >= 0) ++close;
    return double(close) / double(source.size());
}

/// PCL's nearest-point correspondences, each searched only within the round's correspondence
/// distance (same pairs as PCL's unbounded search followed by its distance test; much faster
/// for the points of a view that the model does not cover), in a PointIndex of the target built
/// once per target (the ICP is given an empty search it must not rebuild: see
/// alignCoarseThenFine).
///
/// The search runs once per ICP iteration: it is also where the cancel is polled (one iteration
/// takes a few ms), by throwing CancelledError out of PCL's align().
template <class Point>
class BoundedCorrespondences
    : public pcl::registration::CorrespondenceEstimation<Point, Point, float> {
  public:
    explicit BoundedCorrespondences(const core::Progress* progress = nullptr) : progress_(progress) {}
    void determineCorrespondences(pcl::Correspondences& pairs, double maxDistance) override {
        if (progress_) progress_->throwIfCancelled();
        pairs.clear();
        if (!this->target_ || !pcl::PCLBase<Point>::initCompute()) return;
        if (!index_ || indexed_ != this->target_.get() || indexedSize_ != this->target_->size()) {
            index_ = std::make_shared<geometry::PointIndex>(geometry::PointIndex::of(*this->target_));
            indexed_ = this->target_.get(), indexedSize_ = this->target_->size();
        }
        pairs.reserve(this->indices_->size());
        float d2 = 0;
        for (const auto i : *this->indices_) {
            const auto& p = (*this->input_)[std::size_t(i)];
            const int j = index_->nearest({p.x, p.y, p.z}, float(maxDistance), &d2);
            if (j >= 0) pairs.emplace_back(i, j, d2);
        }
        pcl::PCLBase<Point>::deinitCompute();
    }
    typename pcl::registration::CorrespondenceEstimationBase<Point, Point, float>::Ptr clone()
        const override {
        return std::make_shared<BoundedCorrespondences>(*this);
    }

  private:
    const core::Progress* progress_ = nullptr;
    std::shared_ptr<const geometry::PointIndex> index_;
    const void* indexed_ = nullptr;
    std::size_t indexedSize_ = 0;
};

/// PclPointSearch that keeps its index when given the same cloud again (no indices): MLS run in
/// chunks of points calls setInputCloud with its whole input once per chunk.
template <class PointT>
class IndexedOnce : public geometry::PclPointSearch<PointT> {
    using Base = geometry::PclPointSearch<PointT>;
    using Search = pcl::search::Search<PointT>;

  public:
    using Base::Base;
    void setInputCloud(const typename Search::PointCloudConstPtr& cloud,
                       const typename Search::IndicesConstPtr& indices = {}) override {
        if (cloud && cloud == this->input_ && !indices && !this->indices_) return;
        Base::setInputCloud(cloud, indices);
    }
};

std::vector<Eigen::Vector3f> transformed(const std::vector<Eigen::Vector3f>& pts, const Eigen::Matrix4d& T) {
    const Eigen::Matrix4f Tf = T.cast<float>();
    std::vector<Eigen::Vector3f> out;
    out.reserve(pts.size());
    for (const auto& p : pts) out.push_back(Tf.topLeftCorner<3, 3>() * p + Tf.topRightCorner<3, 1>());
    return out;
}

/// Registers the views of one foot and merges them.
// ICP at the coarse, then the fine correspondence distance, starting from and updating T.
// With wideIterations > 0, a first round at max_pose_error_mm (rough poses, issue 19).
template <class Icp, class CloudPtr>
bool alignCoarseThenFine(Icp& icp, const CloudPtr& source, const CloudPtr& target,
                         const RegisterFeetOptions& o, Eigen::Matrix4f& T,
                         const core::Progress& progress, int wideIterations = 0) {
    using Point = typename std::remove_reference_t<decltype(*source)>::PointType;
    icp.setCorrespondenceEstimation(std::make_shared<BoundedCorrespondences<Point>>(&progress));
    icp.setInputSource(source);
    icp.setInputTarget(target);
    // The correspondences search their own index: PCL must not build its k-d tree of the target.
    icp.setSearchMethodTarget(std::make_shared<pcl::search::KdTree<Point>>(), true);

    // Converged when a step moves the view by less than converged_step_mm (the epsilon is
    // squared, mm^2) and turns it by less than 0.8 degrees, or the mean squared pair distance
    // changes by less than 1e-6 mm^2: below the depth noise.
    icp.setTransformationEpsilon(o.convergedStep_mm * o.convergedStep_mm);
    icp.setTransformationRotationEpsilon(1 - 1e-4);
    icp.setEuclideanFitnessEpsilon(1e-6);
    bool converged = true;
    int round = 0;
    for (const auto& [d, iterations] : {std::pair{o.maxPoseError_mm, wideIterations},
                                        std::pair{o.maxCorrespondence_mm, o.coarseIterations},
                                        std::pair{o.fineCorrespondence_mm, o.maxIterations}}) {
        const bool wide = round++ == 0;
        if (iterations <= 0) continue;
        icp.setMaximumIterations(iterations);
        icp.setMaxCorrespondenceDistance(d);
        typename std::remove_reference_t<decltype(*source)> aligned;
        icp.align(aligned, T);
        if (!wide) converged = converged && icp.hasConverged();  // the wide round only brings it near
        T = icp.getFinalTransformation();
    }
    return converged;
}

/// The views registered into one model: the reference view first, then, one at a time, the
/// unregistered view overlapping the model most (ICP from the nominal pose; with `global` also
/// from the global step's match, a wide round and turns about the vertical). A view that does not
/// fit is refused (identity correction, not in the model). `maxShift_mm` bounds each view's
/// centroid shift (empty: max_pose_error_mm for every view).
struct AlignedViews {
    std::vector<Eigen::Matrix4d> corr;  ///< world -> world, per view (identity when refused)
    std::vector<bool> refused;
    QStringList merged;                 ///< cameras in the model, the reference first
    QStringList refusals;               ///< "camera_3 (why)"
};

AlignedViews alignViews(const std::vector<geometry::PointCloud>& views, const std::vector<QString>& cameras,
                        const QString& foot, const RegisterFeetOptions& options,
                        const std::vector<double>& maxShift_mm, std::vector<ViewRegistration>& diag,
                        core::Progress& progress) {
    const std::size_t n = views.size();
    const auto& o = options;
    std::size_t ref = std::size_t(std::max(0, o.referenceCamera - 1));
    if (ref >= n || views[ref].size() < std::size_t(o.minFootPoints)) {
        // The configured reference does not see this foot well: take the view with most points.
        ref = 0;
        for (std::size_t i = 1; i < n; ++i)
            if (views[i].size() > views[ref].size()) ref = i;
    }
    std::vector<Xyz::Ptr> down(n);
    for (std::size_t i = 0; i < n; ++i) {
        progress.throwIfCancelled();
        down[i] = voxel(toPcl(views[i].points_mm), o.voxel_mm);
    }

    std::vector<Eigen::Matrix4d> corr(n, Eigen::Matrix4d::Identity());
    std::vector<bool> done(n, false);
    Xyz::Ptr model(new Xyz(*down[ref]));
    // Point-to-plane: every view's normals once (they move with the view), the model's as the
    // union of its aligned views' (no re-estimation as the model grows).
    const double normalRadius = std::max(3.0 * o.voxel_mm, 4.0);
    std::vector<Pn::Ptr> downN(n);
    Pn::Ptr modelN(new Pn);
    if (o.pointToPlane) {
        for (std::size_t i = 0; i < n; ++i) {
            progress.throwIfCancelled();
            downN[i] = withNormals(down[i], normalRadius);
        }
        *modelN = *downN[ref];
    }
    done[ref] = true;
    QStringList merged{cameras[ref]};
    {
        ViewRegistration r;
        r.foot = foot, r.camera = cameras[ref], r.registeredTo = tr("reference");
        r.points = views[ref].size(), r.overlap = 1, r.start = QStringLiteral("reference");
        diag.push_back(r);
    }
    // Rough poses (issue 19 part 3): the features' normals point away from the centroid of all
    // of the foot's views (inside the foot even with poses 30 mm off).
    Eigen::Vector3f inside = Eigen::Vector3f::Zero();
    std::size_t insideCount = 0;
    if (o.global)
        for (const auto& d : down)
            for (const auto& p : *d) inside += Eigen::Vector3f(p.x, p.y, p.z), ++insideCount;
    if (insideCount > 0) inside /= float(insideCount);
    std::vector<bool> refused(n, false);
    QStringList refusals;  // "camera_3 (why)", for the error when too few views fit
    for (std::size_t step = 1; step < n; ++step) {
        progress.throwIfCancelled();
        const geometry::PointIndex modelTree = geometry::PointIndex::of(*model);
        // The adjacent view: the unregistered one overlapping the model most.
        std::size_t next = n;
        double best = -1;
        for (std::size_t i = 0; i < n; ++i) {
            if (done[i]) continue;
            const double ov = down[i]->empty() ? 0 : overlapOf(*down[i], modelTree, o.maxCorrespondence_mm);
            if (ov > best) best = ov, next = i;
        }
        done[next] = true;
        RegisterFeetOptions ov = options;  // this view's bounds
        if (next < maxShift_mm.size()) ov.maxPoseError_mm = maxShift_mm[next];
        ViewRegistration r;
        r.foot = foot, r.camera = cameras[next], r.registeredTo = merged.join(QLatin1Char('+'));
        r.points = views[next].size();
        const auto refuse = [&](const QString& why) {
            r.refused = true, r.reason = why, refused[next] = true;  // not merged, not in the model
            r.correction = Eigen::Matrix4d::Identity();
            refusals << QStringLiteral("%1 (%2)").arg(r.camera, why);
            diag.push_back(r);
        };
        if (down[next]->size() < 10) {
            r.converged = false;
            refuse(down[next]->empty() ? tr("no points of this foot")
                                       : tr("only %1 points at the %2 mm voxel grid").arg(down[next]->size()).arg(o.voxel_mm));
            continue;
        }
        // ICP from a start; the fit is scored by the overlap and rms within fine_correspondence_mm.
        Eigen::Vector3f centre = Eigen::Vector3f::Zero();
        for (const auto& p : *down[next]) centre += Eigen::Vector3f(p.x, p.y, p.z);
        centre /= float(down[next]->size());
        struct Fit {
            Eigen::Matrix4f T = Eigen::Matrix4f::Identity();
            bool converged = false, inBounds = false;
            double overlap = 0, rms_mm = 0;
            PoseChange change;
            QString start;
        };
        const auto fitFrom = [&](const Eigen::Matrix4f& start, int wideIterations, const QString& name) {
            Fit f;
            f.T = start, f.start = name;
            if (o.pointToPlane) {
                pcl::IterativeClosestPointWithNormals<pcl::PointNormal, pcl::PointNormal> icp;
                f.converged = alignCoarseThenFine(icp, downN[next], modelN, ov, f.T, progress, wideIterations);
            } else {
                pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;
                f.converged = alignCoarseThenFine(icp, down[next], model, ov, f.T, progress, wideIterations);
            }
            if (!f.T.allFinite()) {
                f.converged = false;
                return f;
            }
            Xyz moved;
            pcl::transformPointCloud(*down[next], moved, f.T);
            f.overlap = overlapOf(moved, modelTree, o.fineCorrespondence_mm);
            double sum = 0;
            std::size_t k = 0;
            float d2 = 0;
            for (const auto& p : moved)
                if (modelTree.nearest({p.x, p.y, p.z}, float(o.fineCorrespondence_mm), &d2) >= 0) sum += d2, ++k;
            f.rms_mm = k ? std::sqrt(sum / double(k)) : 0;
            f.change = poseChange(f.T.cast<double>(), centre.cast<double>());
            // Without the global step ICP cannot move a view far (calibrated rig): no bound.
            f.inBounds = !o.global || withinPoseBounds(f.change, ov.maxPoseError_mm, o.maxPoseError_deg);
            return f;
        };
        const auto fits = [&](const Fit& f) {
            return f.T.allFinite() && f.inBounds && f.overlap >= o.minOverlap && f.rms_mm <= o.maxRms_mm;
        };
        Fit kept = fitFrom(Eigen::Matrix4f::Identity(), 0, QStringLiteral("nominal"));
        QString globalWhy;
        if (o.global) {
            // Other starts: the nominal pose with a wide first round, the global step's match, and
            // when the global step finds no match or nothing fits, the nominal pose turned about
            // the vertical. The best of them replaces the nominal fit only when it fits and the
            // nominal does not, or raises the overlap by min_gain: a calibrated rig keeps exactly
            // its ICP result.
            std::vector<Fit> others;
            if (o.wideIterations > 0) others.push_back(fitFrom(Eigen::Matrix4f::Identity(), o.wideIterations, QStringLiteral("wide")));
            GlobalRegistrationOptions g;
            g.voxel_mm = o.globalVoxel_mm;
            g.normalRadius_mm = 2 * o.globalVoxel_mm, g.featureRadius_mm = 5 * o.globalVoxel_mm;
            g.inlierDistance_mm = 1.5 * o.globalVoxel_mm;
            g.iterations = o.globalIterations;
            g.maxPoseError_mm = ov.maxPoseError_mm, g.maxPoseError_deg = o.maxPoseError_deg;
            g.seed = unsigned(o.globalSeed);
            std::vector<Eigen::Vector3f> viewPts, modelPts;
            viewPts.reserve(down[next]->size());
            for (const auto& p : *down[next]) viewPts.emplace_back(p.x, p.y, p.z);
            modelPts.reserve(model->size());
            for (const auto& p : *model) modelPts.emplace_back(p.x, p.y, p.z);
            progress.throwIfCancelled();
            const GlobalCandidate gc = alignGlobally(viewPts, modelPts, inside, g, progress);
            if (gc.found) others.push_back(fitFrom(gc.correction.cast<float>(), 0, QStringLiteral("global")));
            else globalWhy = gc.reason;
            const auto anyFits = [&] {
                if (fits(kept)) return true;
                for (const Fit& f : others)
                    if (fits(f)) return true;
                return false;
            };
            if (!gc.found || !anyFits())
                for (const Eigen::Matrix4d& yaw : yawStarts(centre.cast<double>(), o.yawStep_deg, 2)) {
                    const double deg = std::copysign(poseChange(yaw, centre.cast<double>()).turn_deg, yaw(0, 2));
                    others.push_back(fitFrom(yaw.cast<float>(), o.wideIterations,
                                             QStringLiteral("yaw %1").arg(deg, 0, 'f', 0)));
                }
            const Fit* challenger = nullptr;
            for (const Fit& f : others)
                if (fits(f) && (!challenger || f.overlap > challenger->overlap)) challenger = &f;
            if (challenger && (!fits(kept) || challenger->overlap >= kept.overlap + o.minGain)) kept = *challenger;
        }
        r.overlap = kept.overlap, r.rms_mm = kept.rms_mm, r.start = kept.start;
        r.converged = kept.converged;
        if (!fits(kept)) {
            QString why;
            if (!kept.T.allFinite())
                why = tr("ICP diverged");
            else if (!kept.inBounds)
                why = tr("its best fit moves it by %1 mm and %2 degrees, beyond max_pose_error_mm %3 and "
                         "max_pose_error_deg %4")
                          .arg(kept.change.shift_mm, 0, 'f', 1)
                          .arg(kept.change.turn_deg, 0, 'f', 1)
                          .arg(ov.maxPoseError_mm, 0, 'f', 0)
                          .arg(o.maxPoseError_deg);
            else if (kept.overlap < o.minOverlap)
                why = tr("overlap %1 after ICP, below min_overlap %2").arg(kept.overlap, 0, 'f', 2).arg(o.minOverlap);
            else
                why = tr("rms %1 mm after ICP, above max_rms_mm %2").arg(kept.rms_mm, 0, 'f', 2).arg(o.maxRms_mm);
            if (!globalWhy.isEmpty()) why += tr("; global step: %1").arg(globalWhy);
            refuse(why);
            continue;
        }
        corr[next] = kept.T.cast<double>();
        Xyz moved;
        pcl::transformPointCloud(*down[next], moved, kept.T);
        *model += moved;
        if (o.pointToPlane) {
            Pn movedN;
            pcl::transformPointCloudWithNormals(*downN[next], movedN, kept.T);
            *modelN += movedN;
        }
        r.correction = corr[next];
        merged << cameras[next];
        diag.push_back(r);
    }
    return {corr, refused, merged, refusals};
}

geometry::PointCloud registerFoot(const std::vector<geometry::PointCloud>& views,
                                  const std::vector<QString>& cameras, const QString& foot,
                                  const RegisterFeetOptions& o, std::vector<ViewRegistration>& diag,
                                  const std::vector<Eigen::Vector3f>& viewpoints_mm,
                                  core::Progress& progress) {
    const std::size_t n = views.size();
    const AlignedViews aligned = alignViews(views, cameras, foot, o, {}, diag, progress);
    const std::vector<Eigen::Matrix4d>& corr = aligned.corr;
    const std::vector<bool>& refused = aligned.refused;
    const QStringList& merged = aligned.merged;
    const QStringList& refusals = aligned.refusals;
    // Issue 19: the foot needs min_views fitting views (the reference included).
    if (std::size_t(merged.size()) < std::size_t(std::max(1, o.minViews)))
        throw Error(tr("Register the %1 foot: only %2 of its %3 views fit (at least %4 needed; refused: "
                       "%5). Check the clouds' poses and units, raise max_pose_error_mm or "
                       "max_pose_error_deg with register.global on, or lower register.min_views.")
                        .arg(foot == QLatin1String("left") ? tr("left") : tr("right"))
                        .arg(merged.size())
                        .arg(n)
                        .arg(o.minViews)
                        .arg(refusals.isEmpty() ? tr("none") : refusals.join(QStringLiteral(", "))));

    // Merge the full-resolution views with their corrections; the platform and reflections
    // are cut again in the corrected (reference) frame.
    progress.throwIfCancelled();
    Xyz::Ptr all(new Xyz);
    std::vector<int> viewOf;  // which view each merged point came from (normal orientation)
    for (std::size_t i = 0; i < n; ++i) {
        if (refused[i]) continue;  // a view that does not fit would smear the foot (issue 19)
        for (const auto& p : transformed(views[i].points_mm, corr[i]))
            if (p.y() >= o.minHeight_mm) {
                all->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
                viewOf.push_back(int(i));
            }
    }
    Xyz::Ptr thin = voxel(all, o.outputVoxel_mm);
    progress.throwIfCancelled();
    if (o.outlierMinNeighbours > 0 && !thin->empty()) {
        // Stray points (reflections the IR mask missed, mixed pixels) are isolated: the hole
        // filling takes the top and the sole from the extreme points, so drop them first.
        // pcl::RadiusOutlierRemoval's rule (a point counts itself: kept with more than
        // min_neighbours points within the radius), counted in a PointIndex: PCL's filter can
        // only search with its own k-d tree, at three times the cost here.
        const geometry::PointIndex index = geometry::PointIndex::of(*thin);
        const auto atLeast = std::size_t(o.outlierMinNeighbours) + 1;
        Xyz::Ptr kept(new Xyz);
        kept->reserve(thin->size());
        for (const auto& p : *thin)
            if (index.countWithin({p.x, p.y, p.z}, float(o.outlierRadius_mm), atLeast) >= atLeast)
                kept->push_back(p);
        thin = kept;
    }
    progress.throwIfCancelled();

    geometry::PointCloud out;
    out.frame = QStringLiteral("world");
    Pn result;
    if (o.smooth && thin->size() > 10) {
        pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointNormal> mls;
        mls.setInputCloud(thin);
        mls.setSearchMethod(std::make_shared<IndexedOnce<pcl::PointXYZ>>(false));
        mls.setSearchRadius(o.mlsRadius_mm);
        mls.setPolynomialOrder(o.mlsOrder);
        mls.setComputeNormals(true);
        mls.setNumberOfThreads(1);
        // In chunks of points with a cancel check between (~20-50 ms each): every point's fit
        // reads the whole input cloud (searched in full, the index built once), and process()
        // appends the points of its indices in their order, so the chunks' outputs joined in
        // order are one process() call's output, point for point.
        constexpr int kMlsChunk = 1000;
        const int total = int(thin->size());
        // A message without a fraction (NaN: the receiver keeps its fraction; the feet run at
        // once and share the 0.1-1.0 span).
        progress.report(std::numeric_limits<double>::quiet_NaN(),
                        foot == QLatin1String("left") ? tr("Smoothing the left foot (MLS)")
                                                      : tr("Smoothing the right foot (MLS)"));
        for (int begin = 0; begin < total; begin += kMlsChunk) {
            progress.throwIfCancelled();
            pcl::IndicesPtr chunk(new pcl::Indices(std::size_t(std::min(kMlsChunk, total - begin))));
            std::iota(chunk->begin(), chunk->end(), begin);
            mls.setIndices(chunk);
            Pn part;
            mls.process(part);
            result += part;
        }
    } else if (!thin->empty()) {
        result = *withNormals(thin, std::max(3.0 * o.outputVoxel_mm, 4.0));
    }
    progress.throwIfCancelled();
    // Outward normals. A camera sees only surface that faces it, so the true normal of a point
    // makes a positive cosine with the direction to the (registered) centre of the camera whose
    // view it came from. After merging and smoothing a point has no single view: its nearest
    // merged input points vote, each with the cosine towards its own camera. Where there are no
    // camera centres (clouds from elsewhere), normals point away from the foot's centroid,
    // downwards near the sole.
    std::vector<Eigen::Vector3f> centres;
    for (std::size_t i = 0; i < viewpoints_mm.size() && i < n; ++i)
        centres.push_back((corr[i].cast<float>() * viewpoints_mm[i].homogeneous()).head<3>());
    const bool byCamera = centres.size() == n && !all->empty();
    const geometry::PointIndex origin = byCamera ? geometry::PointIndex::of(*all) : geometry::PointIndex();
    Eigen::Vector3f c = Eigen::Vector3f::Zero();
    for (const auto& p : result) c += Eigen::Vector3f(p.x, p.y, p.z);
    if (!result.empty()) c /= float(result.size());
    constexpr int kVoters = 8;
    std::vector<int> idx(kVoters);
    std::vector<float> d2(kVoters);
    for (const auto& p : result) {
        Eigen::Vector3f q(p.x, p.y, p.z), nrm(p.normal_x, p.normal_y, p.normal_z);
        if (!q.allFinite() || !nrm.allFinite() || nrm.norm() < 1e-6) continue;
        nrm.normalize();
        float vote = 0;
        if (byCamera) {
            const int found = origin.nearestK(q, kVoters, idx.data(), d2.data());
            for (int k = 0; k < found; ++k)
                vote += nrm.dot((centres[std::size_t(viewOf[std::size_t(idx[std::size_t(k)])])] - q).normalized());
        } else {
            const Eigen::Vector3f away = q.y() < 3 * o.minHeight_mm + 3 ? Eigen::Vector3f(-Eigen::Vector3f::UnitY())
                                                                        : Eigen::Vector3f(q - c);
            vote = nrm.dot(away);
        }
        if (vote < 0) nrm = -nrm;
        out.points_mm.push_back(q);
        out.normals.push_back(nrm);
    }
    return out;
}

}  // namespace

namespace {

/// splitFeet's first half: the views levelled onto their floors (or as given), floor and
/// background dropped (level frame mm); fills out's cameras, floors and dropped counts.
std::vector<geometry::PointCloud> levelViews(const geometry::CameraClouds& clouds, const SplitFeetOptions& o,
                                             SplitFeet& out) {
    if (clouds.clouds.empty())
        throw Error(tr("Split into feet: there are no camera clouds; run the depth-to-clouds stage "
                       "on a capture first."));
    out.subject.floorMode = o.floorMode, out.subject.sideBy = o.sideBy;
    const bool rig = o.sideBy == QLatin1String("rig");
    const std::size_t n = clouds.clouds.size();
    std::size_t total = 0;
    for (std::size_t c = 0; c < n; ++c) {
        const auto& cloud = clouds.clouds[c];
        out.cameras.push_back(c < clouds.cameras.size() ? clouds.cameras[c] : QStringLiteral("camera_%1").arg(c + 1));
        for (std::size_t i = 0; i < cloud.size(); ++i)
            if (!cloud.points_mm[i].allFinite())
                throw Error(tr("Split into feet: the cloud of %1 holds a point that is not a number "
                               "(point %2); check the depth images and the camera calibration.")
                                .arg(out.cameras[c]).arg(i));
        total += cloud.size();
    }
    if (total == 0)
        throw Error(tr("Split into feet: the camera clouds are empty; check that the cameras see "
                       "the platform and that the band-pass range suits the rig."));

    // Floor per view (issue 19 part 2): levelled onto its own floor, or y = 0 as given.
    std::vector<Eigen::Isometry3f> T_level_world(n, Eigen::Isometry3f::Identity());
    out.subject.floors.resize(n);
    if (o.floorMode == QLatin1String("fit")) {
        bool any = false;
        for (std::size_t c = 0; c < n; ++c) {
            FloorPlane& f = out.subject.floors[c];
            f = fitFloor(clouds.clouds[c].points_mm, o);
            if (f.found) {
                any = true;
                T_level_world[c] = levelling(f);
            } else {
                out.subject.notes << tr("%1: no floor found (%2); the view is left out (its floor "
                                        "could not be told from the feet)")
                                         .arg(out.cameras[c], f.note);
            }
        }
        if (!any)
            throw Error(tr("Split into feet: no floor found in any view within %1 mm and %2 degrees of "
                           "the nominal floor y = 0; for clouds without a floor set "
                           "register.floor=nominal (the floor is then y = 0 as given).")
                            .arg(o.floorSearch_mm).arg(o.floorMaxTilt_deg));
        out.subject.common = commonFloor(out.subject.floors);
        out.T_level_world = T_level_world;
    } else {
        for (auto& f : out.subject.floors) f.note = tr("nominal (y = 0 as given)");
    }

    // Levelled points above the floor (a fitted floor: above three times its noise, at least
    // min_height_mm); the rig's effective area (side_by=anatomy: subject_radius_mm) keeps its background out.
    std::vector<double> floorCut_mm(n, o.minHeight_mm);
    for (std::size_t c = 0; c < n; ++c)
        if (out.subject.floors[c].found) floorCut_mm[c] = std::max(o.minHeight_mm, 3 * out.subject.floors[c].noise_mm);
    const double half = o.effectiveArea_mm / 2, outer = half + o.areaMargin_mm;
    std::vector<geometry::PointCloud> level(n);
    std::size_t kept = 0;
    for (std::size_t c = 0; c < n; ++c) {
        const auto& cloud = clouds.clouds[c];
        if (o.floorMode == QLatin1String("fit") && !out.subject.floors[c].found) {
            out.droppedBelow += cloud.size();
            continue;
        }
        const bool colours = cloud.colors.size() == cloud.size();
        for (std::size_t i = 0; i < cloud.size(); ++i) {
            const Eigen::Vector3f p = T_level_world[c] * cloud.points_mm[i];
            if (p.y() < floorCut_mm[c]) { ++out.droppedBelow; continue; }
            if (rig ? std::abs(p.x()) > outer || std::abs(p.z()) > outer : std::hypot(p.x(), p.z()) > o.subjectRadius_mm) {
                ++out.droppedOutside;
                continue;
            }
            ++kept;
            level[c].points_mm.push_back(p);
            if (colours) level[c].colors.push_back(cloud.colors[i]);
        }
    }
    out.subject.droppedFloor = out.droppedBelow;
    if (kept < std::size_t(o.minFootPoints))
        throw Error(tr("Split into feet: no foot found on the platform (%1 points above it inside "
                       "the effective area); ask the subject to stand on the platform's centre.")
                        .arg(kept));
    return level;
}

/// splitFeet's second half: clutter, feet, leg cut, sides (SubjectSegmentation.h) of the
/// levelled views, and the checks of the result.
void segmentLevelled(const std::vector<geometry::PointCloud>& level, const SplitFeetOptions& o, SplitFeet& out) {
    const bool rig = o.sideBy == QLatin1String("rig");
    segmentFeet(level, o.feet, o, o.minFootPoints, out.left, out.right, out.subject);

    std::size_t nl = 0, nr = 0;
    for (const auto& c : out.left) nl += c.size();
    for (const auto& c : out.right) nr += c.size();
    if (o.feet != QLatin1String("both")) {
        if (std::max(nl, nr) < std::size_t(o.minFootPoints))
            throw Error(tr("Split into feet: the %1 foot has only %2 points (at least %3 needed); "
                           "check the clouds and their units.")
                            .arg(o.feet).arg(std::max(nl, nr)).arg(o.minFootPoints));
        return;
    }
    if (nl < std::size_t(o.minFootPoints) || nr < std::size_t(o.minFootPoints))
        throw Error(tr("Split into feet: only one foot found - the %1 foot has %2 points (at least "
                       "%3 needed); ask the subject to stand with both feet on the platform, the "
                       "left foot on the +X half.")
                        .arg(nl < nr ? tr("left") : tr("right"))
                        .arg(std::min(nl, nr))
                        .arg(o.minFootPoints));
    if (!rig) return;  // another rig: no platform mid-line, no effective area

    // Our rig's convention (side_by=rig): the feet on their halves, inside the effective area.
    const double half = o.effectiveArea_mm / 2;
    std::size_t mid = 0, leftOutside = 0, rightOutside = 0, assigned = nl + nr;
    for (int side = 0; side < 2; ++side)
        for (const auto& c : side == 0 ? out.left : out.right)
            for (const auto& p : c.points_mm) {
                if (std::abs(p.x()) < o.midGap_mm / 2) ++mid;
                if (std::abs(p.x()) > half || std::abs(p.z()) > half) ++(side == 0 ? leftOutside : rightOutside);
            }
    if (double(mid) > o.maxMidFraction * double(assigned))
        throw Error(tr("Split into feet: the feet touch or cross the platform's mid-line (%1 of %2 "
                       "points within %3 mm of x = 0); ask the subject to stand with the feet apart, "
                       "one on each side of the mid-line.")
                        .arg(mid).arg(assigned).arg(o.midGap_mm / 2));
    const auto checkOutside = [&](std::size_t outside, std::size_t count, const QString& foot) {
        if (double(outside) > o.maxOutsideFraction * double(count))
            throw Error(tr("Split into feet: the %1 foot reaches outside the %2 mm effective area "
                           "(%3 of its %4 points); ask the subject to stand on the platform's centre.")
                            .arg(foot).arg(o.effectiveArea_mm).arg(outside).arg(count));
    };
    checkOutside(leftOutside, nl, tr("left"));
    checkOutside(rightOutside, nr, tr("right"));
}

/// The camera centres in the order of split.cameras, in the level frame (empty when the clouds
/// have none for some view).
std::vector<Eigen::Vector3f> levelledViewpoints(const geometry::CameraClouds& clouds, const SplitFeet& split) {
    std::vector<Eigen::Vector3f> viewpoints;
    for (std::size_t v = 0; v < split.cameras.size(); ++v)
        for (std::size_t i = 0; i < clouds.cameras.size() && i < clouds.viewpoints_mm.size(); ++i)
            if (clouds.cameras[i] == split.cameras[v])  // levelled with its view
                viewpoints.push_back(v < split.T_level_world.size() ? Eigen::Vector3f(split.T_level_world[v] * clouds.viewpoints_mm[i])
                                                                     : clouds.viewpoints_mm[i]);
    if (viewpoints.size() != split.cameras.size()) viewpoints.clear();
    return viewpoints;
}

/// Rough poses (issue 19 part 3): the whole subject of each levelled view - both feet and the
/// legs up to align_height_mm (background already dropped by levelViews) - is registered onto
/// the other views' before the feet are told apart. A pose 10 degrees off moves the feet of a
/// view seen from 0.6 m by up to 100 mm, as far as the feet stand apart: clustered together,
/// such views merge the feet or mix them. The feet and legs as one rigid body is the camera's
/// error alone (a foot's sway between views is left to the per-foot step). A view's centroid
/// may move by max_pose_error_mm plus what max_pose_error_deg turns it by about its camera
/// (2 r sin(deg / 2) at r from the camera). The corrections move `level` and are composed into
/// split.T_level_world; refused views are emptied (left out).
/// Returns the views it left out, "camera (why); ..." (empty when every view fits).
QString alignSubject(const geometry::CameraClouds& clouds, std::vector<geometry::PointCloud>& level, SplitFeet& split,
                     const RegisterFeetOptions& o, std::vector<ViewRegistration>& diag, core::Progress& progress) {
    const std::size_t n = level.size();
    std::vector<geometry::PointCloud> subject(n);
    for (std::size_t c = 0; c < n; ++c)
        for (const Eigen::Vector3f& p : level[c].points_mm)
            if (p.y() <= o.alignHeight_mm) subject[c].points_mm.push_back(p);
    const std::vector<Eigen::Vector3f> viewpoints = levelledViewpoints(clouds, split);
    std::vector<double> maxShift_mm(n, o.maxPoseError_mm);
    const double turn = 2 * std::sin(o.maxPoseError_deg * M_PI / 360);
    for (std::size_t c = 0; c < n && c < viewpoints.size(); ++c) {
        if (subject[c].points_mm.empty()) continue;
        Eigen::Vector3f centre = Eigen::Vector3f::Zero();
        for (const auto& p : subject[c].points_mm) centre += p;
        centre /= float(subject[c].size());
        maxShift_mm[c] += double((centre - viewpoints[c]).norm()) * turn;
    }
    const AlignedViews a = alignViews(subject, split.cameras, QStringLiteral("subject"), o, maxShift_mm, diag, progress);
    if (split.T_level_world.size() != n) split.T_level_world.assign(n, Eigen::Isometry3f::Identity());
    for (std::size_t c = 0; c < n; ++c) {
        if (a.refused[c]) {
            // A view that does not fit keeps its rough pose: its feet would land beside the
            // others' and merge them. It is left out (its foot views stay empty, refused there).
            level[c] = geometry::PointCloud();
            continue;
        }
        if (a.corr[c].isIdentity()) continue;
        const Eigen::Isometry3f T(a.corr[c].cast<float>());
        for (Eigen::Vector3f& p : level[c].points_mm) p = T * p;
        split.T_level_world[c] = T * split.T_level_world[c];
    }
    split.subject.notes << (a.refusals.isEmpty()
                                ? tr("subject aligned before the split: %1 of %2 views").arg(a.merged.size()).arg(n)
                                : tr("subject aligned before the split: %1 of %2 views (refused and left out: %3)")
                                      .arg(a.merged.size())
                                      .arg(n)
                                      .arg(a.refusals.join(QStringLiteral("; "))));
    return a.refusals.isEmpty() ? QString() : split.subject.notes.last();
}

}  // namespace

SplitFeet splitFeet(const geometry::CameraClouds& clouds, const SplitFeetOptions& o) {
    SplitFeet out;
    const std::vector<geometry::PointCloud> level = levelViews(clouds, o, out);
    segmentLevelled(level, o, out);
    return out;
}

FeetClouds registerFeet(const geometry::CameraClouds& clouds, const RegisterFeetOptions& o,
                        core::Progress& progress) {
    FeetClouds out;
    SplitFeet split;
    std::vector<geometry::PointCloud> level = levelViews(clouds, o, split);
    const QString leftOut = o.global ? alignSubject(clouds, level, split, o, out.subjectAlignment, progress) : QString();
    try {
        segmentLevelled(level, o, split);
    } catch (const Error& e) {
        // Say which views the subject step left out (fewer views may be why no foot is found).
        if (!leftOut.isEmpty()) throw Error(tr("%1 (%2)").arg(e.message(), leftOut));
        throw;
    }
    // Views the subject step aligned are close: each foot's views are refined by ICP alone (the
    // foot's own sway); the rough-pose starts are for views it refused.
    RegisterFeetOptions perFoot = o;
    if (o.global) {
        std::size_t aligned = 0;
        for (const auto& d : out.subjectAlignment) aligned += d.refused ? 0 : 1;
        perFoot.global = aligned < out.subjectAlignment.size();
    }
    level.clear();
    progress.report(0.1);
    out.subject = split.subject;
    // Camera centres in the order of split.cameras (for normal orientation), levelled and aligned.
    const std::vector<Eigen::Vector3f> viewpoints = levelledViewpoints(clouds, split);
    // The two feet are independent: one chunk each of parallelFor (both at once when the pool
    // has a free thread), each writing only its own results. A foot left out by the `feet`
    // option stays empty. A foot's error is rethrown after both ended, the left foot's first.
    const bool withLeft = o.feet != QLatin1String("right"), withRight = o.feet != QLatin1String("left");
    std::vector<ViewRegistration> rightDiagnostics;
    std::exception_ptr failed[2];
    std::atomic<int> feetDone{0};
    core::parallelFor(progress, 2, [&](int begin, int end) {
        for (int foot = begin; foot < end; ++foot) {
            try {
                if (foot == 0 && withLeft)
                    out.left = registerFoot(split.left, split.cameras, QStringLiteral("left"), perFoot,
                                            out.diagnostics, viewpoints, progress);
                else if (foot == 1 && withRight)
                    out.right = registerFoot(split.right, split.cameras, QStringLiteral("right"), perFoot,
                                             rightDiagnostics, viewpoints, progress);
            } catch (...) {
                failed[foot] = std::current_exception();
                continue;
            }
            progress.report(0.1 + 0.45 * (feetDone.fetch_add(1) + 1));
        }
    });
    for (const std::exception_ptr& e : failed)
        if (e) std::rethrow_exception(e);
    out.diagnostics.insert(out.diagnostics.end(), rightDiagnostics.begin(), rightDiagnostics.end());
    // A merged view's correction is the whole one, from its levelled nominal pose: the foot's
    // after the subject's.
    for (ViewRegistration& d : out.diagnostics)
        for (const ViewRegistration& s : out.subjectAlignment)
            if (!d.refused && !s.refused && s.camera == d.camera) d.correction = d.correction * s.correction;
    progress.report(1.0);
    return out;
}

QString FeetClouds::summary() const {
    double worst = 0;
    QStringList refused;
    for (const auto& d : diagnostics) {
        if (d.refused) {
            refused << QStringLiteral("%1 %2 (%3)").arg(d.foot == QLatin1String("left") ? tr("left") : tr("right"), d.camera, d.reason);
            continue;
        }
        worst = std::max(worst, d.rms_mm);
    }
    QString text = tr("left foot %1 points, right foot %2 points, ICP rms up to %3 mm")
                       .arg(left.size())
                       .arg(right.size())
                       .arg(worst, 0, 'f', 2);
    if (!refused.isEmpty()) text += tr("; views refused (not merged): %1").arg(refused.join(QStringLiteral("; ")));
    if (!subjectAlignment.empty()) {
        QStringList kept;
        for (const auto& d : subjectAlignment)
            if (!d.refused) kept << d.camera;
        text += tr("; subject aligned before the split in %1 of %2 views").arg(kept.size()).arg(subjectAlignment.size());
    }
    // The floor and the sides (issue 19 part 2), briefly.
    int found = 0;
    double tilt = 0, height = 0;
    for (const auto& f : subject.floors)
        if (f.found) ++found, tilt = std::max(tilt, f.tilt_deg), height = std::max(height, std::abs(f.height_mm));
    if (subject.floorMode == QLatin1String("fit"))
        text += tr("; floor fitted in %1 of %2 views (tilt up to %3 deg, height up to %4 mm)")
                    .arg(found)
                    .arg(subject.floors.size())
                    .arg(tilt, 0, 'f', 1)
                    .arg(height, 0, 'f', 1);
    else if (!subject.floorMode.isEmpty())
        text += tr("; floor y = 0 as given");
    for (const auto& f : subject.feet)
        text += tr("; %1 foot by %2 (confidence %3)").arg(f.side, subject.sideBy).arg(f.sideConfidence, 0, 'f', 2);
    return text;
}

QString RegisterFeetStage::title() const { return tr("Split and register the feet (ICP, MLS)"); }

QString RegisterFeetStage::validate() const {
    if (options_.fineCorrespondence_mm > options_.maxCorrespondence_mm)
        return tr("fine_correspondence_mm must not exceed max_correspondence_mm");
    if (options_.smooth && options_.mlsRadius_mm < 2 * options_.outputVoxel_mm)
        return tr("mls_radius_mm must be at least twice output_voxel_mm");
    return {};
}

std::shared_ptr<const FeetClouds> RegisterFeetStage::compute(core::StageContext& ctx) const {
    auto clouds = ctx.input<geometry::CameraClouds>("clouds");
    ctx.throwIfCancelled();
    return std::make_shared<FeetClouds>(registerFeet(*clouds, options_, ctx));
}

}  // namespace pedis::reconstruction
