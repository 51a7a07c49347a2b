#pragma once
// PCL's search interface over geometry::PointIndex, for PCL's normal estimation, moving least
// squares and outlier removal: the same neighbours as pcl::search::KdTree (strictly within the
// radius; the k nearest; max_nn keeps the nearest), without its per-query OpenMP region.
// Include only from .cpp files that already use PCL (PCL stays out of the public headers).
// Coordinates: those of the cloud given, unchanged (mm in Pedis).
#include <pcl/search/kdtree.h>
#include <pcl/search/search.h>

#include <algorithm>
#include <type_traits>

#include "geometry/PointIndex.h"

namespace pedis::geometry {

template <class PointT>
class PclPointSearch : public pcl::search::Search<PointT> {
    using Base = pcl::search::Search<PointT>;

  public:
    using Ptr = pcl::shared_ptr<PclPointSearch>;
    using Base::nearestKSearch;
    using Base::radiusSearch;

    explicit PclPointSearch(bool sorted = true) : Base("PedisPointIndex", sorted) {}

    void setInputCloud(const typename Base::PointCloudConstPtr& cloud,
                       const typename Base::IndicesConstPtr& indices = {}) override {
        this->input_ = cloud;
        this->indices_ = indices;
        std::vector<Eigen::Vector3f> pts;
        subset_.clear();
        if (indices) {
            pts.reserve(indices->size());
            for (const auto i : *indices) {
                const auto& p = (*cloud)[std::size_t(i)];
                pts.emplace_back(p.x, p.y, p.z);
            }
            subset_.assign(indices->begin(), indices->end());
        } else {
            pts.reserve(cloud->size());
            for (const auto& p : *cloud) pts.emplace_back(p.x, p.y, p.z);
        }
        index_ = PointIndex(std::move(pts));
    }

    int nearestKSearch(const PointT& point, int k, pcl::Indices& indices,
                       std::vector<float>& d2) const override {
        return nearestWithin({point.x, point.y, point.z}, k, 0, indices, d2);
    }

    int radiusSearch(const PointT& point, double radius, pcl::Indices& indices,
                     std::vector<float>& d2, unsigned int maxCount = 0) const override {
        const Eigen::Vector3f q(point.x, point.y, point.z);
        indices.clear();
        d2.clear();
        if (maxCount > 0 && maxCount < index_.size())  // the nearest maxCount within radius
            return nearestWithin(q, int(maxCount), float(radius), indices, d2);
        thread_local std::vector<std::pair<int, float>> pairs;  // PCL may search from threads
        index_.withinRadius(q, float(radius), pairs, this->sorted_results_);
        indices.reserve(pairs.size());
        d2.reserve(pairs.size());
        for (const auto& [i, dist2] : pairs) indices.push_back(toCloud(i)), d2.push_back(dist2);
        return int(indices.size());
    }

  private:
    // PointIndex writes int indices; PCL's are the same type (its default 32-bit index_t).
    static_assert(std::is_same_v<pcl::index_t, int>);

    /// The k nearest (strictly within maxDistance when > 0), written straight into PCL's arrays.
    int nearestWithin(const Eigen::Vector3f& q, int k, float maxDistance, pcl::Indices& indices,
                      std::vector<float>& d2) const {
        indices.resize(std::size_t(std::max(k, 0)));
        d2.resize(indices.size());
        const int n = index_.nearestK(q, k, indices.data(), d2.data(), maxDistance);
        indices.resize(std::size_t(n));
        d2.resize(std::size_t(n));
        if (!subset_.empty())
            for (auto& i : indices) i = toCloud(i);
        return n;
    }

    pcl::index_t toCloud(int i) const { return subset_.empty() ? i : subset_[std::size_t(i)]; }

    PointIndex index_;
    pcl::Indices subset_;  ///< cloud index of each indexed point; empty: the whole cloud
};

/// The same over geometry::PointIndex, for the PCL classes that can only be given a
/// pcl::search::KdTree (the registrations' setSearchMethodTarget, e.g. SampleConsensusPrerejective,
/// which searches every view point in every iteration): its FLANN tree is never built.
template <class PointT>
class PclKdTree : public pcl::search::KdTree<PointT> {
    using Base = pcl::search::KdTree<PointT>;

  public:
    using Ptr = pcl::shared_ptr<PclKdTree>;
    using Base::nearestKSearch;
    using Base::radiusSearch;

    explicit PclKdTree(bool sorted = true) : Base(sorted), search_(sorted) {}

    void setInputCloud(const typename Base::PointCloudConstPtr& cloud,
                       const typename Base::IndicesConstPtr& indices = {}) override {
        this->input_ = cloud;
        this->indices_ = indices;
        search_.setInputCloud(cloud, indices);
    }
    int nearestKSearch(const PointT& point, int k, pcl::Indices& indices,
                       std::vector<float>& d2) const override {
        return search_.nearestKSearch(point, k, indices, d2);
    }
    int radiusSearch(const PointT& point, double radius, pcl::Indices& indices,
                     std::vector<float>& d2, unsigned int maxCount = 0) const override {
        return search_.radiusSearch(point, radius, indices, d2, maxCount);
    }

  private:
    PclPointSearch<PointT> search_;
};

}  // namespace pedis::geometry
