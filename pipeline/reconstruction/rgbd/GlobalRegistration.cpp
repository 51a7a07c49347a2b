#include "reconstruction/rgbd/GlobalRegistration.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <mutex>

#include <pcl/features/fpfh.h>
#include <pcl/features/normal_3d.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/sample_consensus_prerejective.h>
#include <pcl/search/kdtree.h>

#include "core/Error.h"
#include "geometry/PclPointSearch.h"

namespace pedis::reconstruction {

namespace {

QString tr(const char* s) { return QCoreApplication::translate("Stages", s); }

using Pn = pcl::PointCloud<pcl::PointNormal>;
using Features = pcl::PointCloud<pcl::FPFHSignature33>;

/// std::rand is process-wide state: one sample consensus at a time, seeded right before.
std::mutex& randMutex() {
    static std::mutex m;
    return m;
}

/// The points, voxel-downsampled, with unit normals pointing away from `inside`, and their FPFH
/// histograms; points without a normal or a finite histogram (too few neighbours) are dropped.
void featuresOf(const std::vector<Eigen::Vector3f>& pts, const Eigen::Vector3f& inside,
                const GlobalRegistrationOptions& o, Pn& cloud, Features& features) {
    cloud.clear();
    features.clear();
    if (pts.empty()) return;
    pcl::PointCloud<pcl::PointXYZ>::Ptr raw(new pcl::PointCloud<pcl::PointXYZ>);
    raw->reserve(pts.size());
    for (const auto& p : pts) raw->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    pcl::PointCloud<pcl::PointXYZ>::Ptr down(new pcl::PointCloud<pcl::PointXYZ>);
    pcl::VoxelGrid<pcl::PointXYZ> vg;
    vg.setInputCloud(raw);
    const float leaf = float(o.voxel_mm);
    vg.setLeafSize(leaf, leaf, leaf);
    vg.filter(*down);

    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
    ne.setInputCloud(down);
    ne.setSearchMethod(std::make_shared<geometry::PclPointSearch<pcl::PointXYZ>>(false));
    ne.setRadiusSearch(o.normalRadius_mm);
    pcl::PointCloud<pcl::Normal> normals;
    ne.compute(normals);
    Pn::Ptr withNormals(new Pn);
    withNormals->reserve(down->size());
    for (std::size_t i = 0; i < down->size() && i < normals.size(); ++i) {
        Eigen::Vector3f n(normals[i].normal_x, normals[i].normal_y, normals[i].normal_z);
        if (!n.allFinite() || n.norm() < 1e-6f) continue;
        const Eigen::Vector3f p((*down)[i].x, (*down)[i].y, (*down)[i].z);
        n.normalize();
        if (n.dot(p - inside) < 0) n = -n;
        pcl::PointNormal q;
        q.x = p.x(), q.y = p.y(), q.z = p.z();
        q.normal_x = n.x(), q.normal_y = n.y(), q.normal_z = n.z();
        q.curvature = normals[i].curvature;
        withNormals->push_back(q);
    }
    if (withNormals->size() < 10) return;

    pcl::FPFHEstimation<pcl::PointNormal, pcl::PointNormal, pcl::FPFHSignature33> fpfh;
    fpfh.setInputCloud(withNormals);
    fpfh.setInputNormals(withNormals);
    fpfh.setSearchMethod(std::make_shared<geometry::PclPointSearch<pcl::PointNormal>>(false));
    fpfh.setRadiusSearch(o.featureRadius_mm);
    Features all;
    fpfh.compute(all);
    cloud.reserve(withNormals->size());
    features.reserve(withNormals->size());
    for (std::size_t i = 0; i < all.size() && i < withNormals->size(); ++i) {
        bool finite = true;
        for (const float h : all[i].histogram) finite = finite && std::isfinite(h);
        if (!finite) continue;
        cloud.push_back((*withNormals)[i]);
        features.push_back(all[i]);
    }
}

}  // namespace

PoseChange poseChange(const Eigen::Matrix4d& correction, const Eigen::Vector3d& centre_mm) {
    const Eigen::Affine3d T(correction);
    PoseChange c;
    c.shift_mm = (T * centre_mm - centre_mm).norm();
    c.turn_deg = Eigen::AngleAxisd(T.rotation()).angle() * 180 / M_PI;
    return c;
}

bool withinPoseBounds(const PoseChange& change, double max_mm, double max_deg) {
    return std::isfinite(change.shift_mm) && std::isfinite(change.turn_deg) && change.shift_mm <= max_mm &&
           change.turn_deg <= max_deg;
}

std::vector<Eigen::Matrix4d> yawStarts(const Eigen::Vector3d& centre_mm, double step_deg, int count) {
    std::vector<Eigen::Matrix4d> out;
    if (step_deg <= 0) return out;
    for (int k = 1; k <= count; ++k)
        for (const int sign : {1, -1}) {
            const Eigen::Affine3d T = Eigen::Translation3d(centre_mm) *
                                      Eigen::AngleAxisd(sign * k * step_deg * M_PI / 180, Eigen::Vector3d::UnitY()) *
                                      Eigen::Translation3d(-centre_mm);
            out.push_back(T.matrix());
        }
    return out;
}

GlobalCandidate alignGlobally(const std::vector<Eigen::Vector3f>& view_mm,
                              const std::vector<Eigen::Vector3f>& model_mm, const Eigen::Vector3f& inside_mm,
                              const GlobalRegistrationOptions& o, core::Progress& progress) {
    GlobalCandidate out;
    if (view_mm.empty() || model_mm.empty()) {
        out.reason = tr("no points to match");
        return out;
    }
    // The view's centroid and reach; the model near enough for a correction within the bounds
    // (shift of the centroid + the sweep of the farthest point at the largest turn).
    Eigen::Vector3f centre = Eigen::Vector3f::Zero(), lo = view_mm.front(), hi = view_mm.front();
    for (const auto& p : view_mm) centre += p, lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    centre /= float(view_mm.size());
    float reach = 0;
    for (const auto& p : view_mm) reach = std::max(reach, (p - centre).norm());
    const float margin = float(o.maxPoseError_mm + 2 * reach * std::sin(o.maxPoseError_deg * M_PI / 360) +
                               o.inlierDistance_mm);
    std::vector<Eigen::Vector3f> near;
    near.reserve(model_mm.size());
    for (const auto& p : model_mm)
        if ((p.array() >= lo.array() - margin).all() && (p.array() <= hi.array() + margin).all()) near.push_back(p);

    Pn::Ptr source(new Pn), target(new Pn);
    Features::Ptr sourceF(new Features), targetF(new Features);
    featuresOf(view_mm, inside_mm, o, *source, *sourceF);
    featuresOf(near, inside_mm, o, *target, *targetF);
    if (source->size() < 20 || target->size() < 20) {
        out.reason = tr("too few points for features at a %1 mm leaf (view %2, model %3)")
                         .arg(o.voxel_mm)
                         .arg(source->size())
                         .arg(target->size());
        return out;
    }

    pcl::SampleConsensusPrerejective<pcl::PointNormal, pcl::PointNormal, pcl::FPFHSignature33> sac;
    sac.setInputSource(source);
    sac.setSourceFeatures(sourceF);
    sac.setInputTarget(target);
    // Its fitness searches every view point in every iteration: in a PointIndex (PCL's FLANN
    // tree enters an OpenMP region per query, most of the time on two cores).
    sac.setSearchMethodTarget(std::make_shared<geometry::PclKdTree<pcl::PointNormal>>(false));
    sac.setTargetFeatures(targetF);
    sac.setNumberOfSamples(3);
    sac.setCorrespondenceRandomness(o.correspondenceRandomness);
    sac.setSimilarityThreshold(float(o.edgeSimilarity));
    sac.setMaxCorrespondenceDistance(o.inlierDistance_mm);
    sac.setInlierFraction(float(o.minInlierFraction));
    // PCL's own criterion, to keep the best of the chunks: at least minInlierFraction of the view
    // within inlierDistance_mm of the model, then the lowest mean squared inlier distance.
    geometry::PclPointSearch<pcl::PointNormal> targetTree(false);
    targetTree.setInputCloud(target);
    const auto score = [&](const Eigen::Matrix4f& T, std::size_t& inliers) {
        pcl::Indices idx(1);
        std::vector<float> d2(1);
        const float limit = float(o.inlierDistance_mm * o.inlierDistance_mm);
        double sum = 0;
        inliers = 0;
        for (const auto& p : *source) {
            pcl::PointNormal q = p;
            q.getVector3fMap() = T.topLeftCorner<3, 3>() * p.getVector3fMap() + T.topRightCorner<3, 1>();
            if (targetTree.nearestKSearch(q, 1, idx, d2) > 0 && d2[0] < limit) sum += d2[0], ++inliers;
        }
        return inliers ? sum / double(inliers) : std::numeric_limits<double>::infinity();
    };
    // In chunks of iterations with a cancel check between (core/Progress.h), each chunk seeded
    // from the seed and its number: the same sequence whatever runs in other threads.
    constexpr int kChunk = 1000;
    bool converged = false;
    double lowest = std::numeric_limits<double>::infinity();
    std::size_t bestInliers = 0;
    Eigen::Matrix4f best = Eigen::Matrix4f::Identity();
    for (int done = 0, chunk = 0; done < o.iterations; done += kChunk, ++chunk) {
        progress.throwIfCancelled();
        sac.setMaximumIterations(std::min(kChunk, o.iterations - done));
        Pn aligned;
        {
            const std::lock_guard<std::mutex> lock(randMutex());
            std::srand(o.seed + 7919u * unsigned(chunk));
            sac.align(aligned);
        }
        if (!sac.hasConverged()) continue;
        std::size_t inliers = 0;
        const Eigen::Matrix4f T = sac.getFinalTransformation();
        const double error = score(T, inliers);
        if (T.allFinite() && double(inliers) >= o.minInlierFraction * double(source->size()) && error < lowest)
            lowest = error, best = T, bestInliers = inliers, converged = true;
    }
    progress.throwIfCancelled();
    if (!converged) {
        out.reason = tr("no feature match puts %1 % of the view within %2 mm of the model")
                         .arg(100 * o.minInlierFraction)
                         .arg(o.inlierDistance_mm);
        return out;
    }
    out.correction = best.cast<double>();
    out.inlierFraction = double(bestInliers) / double(source->size());
    out.change = poseChange(out.correction, centre.cast<double>());
    if (!out.correction.allFinite() ||
        !withinPoseBounds(out.change, o.maxPoseError_mm, o.maxPoseError_deg)) {
        out.reason = tr("the best feature match moves the view by %1 mm and %2 degrees, beyond the "
                            "bounds (%3 mm, %4 degrees)")
                         .arg(out.change.shift_mm, 0, 'f', 1)
                         .arg(out.change.turn_deg, 0, 'f', 1)
                         .arg(o.maxPoseError_mm, 0, 'f', 0)
                         .arg(o.maxPoseError_deg);
        out.correction = Eigen::Matrix4d::Identity();
        return out;
    }
    out.found = true;
    return out;
}

}  // namespace pedis::reconstruction
