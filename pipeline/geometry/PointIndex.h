#pragma once
// A k-d tree over 3D points (nanoflann, header-only: Debian libnanoflann-dev) for the per-point
// search loops of registration and meshing: the nearest point within a distance, the k nearest,
// every point within a radius. PCL's KdTreeFLANN enters an OpenMP region and allocates on every
// single query; in those loops that overhead cost as much as the searches (queries 2-3x slower
// measured here, same results). `PclPointSearch` (PclPointSearch.h) gives PCL's filters the same
// tree.
//
// Coordinates and distances are in the caller's frame and unit (mm throughout Pedis); squared
// distances are returned in that unit squared. Points that are not finite are left out of the
// tree (as PCL does); indices always refer to the caller's original order.
#include <Eigen/Core>
#include <memory>
#include <utility>
#include <vector>

namespace pedis::geometry {

class PointIndex {
  public:
    PointIndex();
    /// Indexes `points` (a copy is kept).
    explicit PointIndex(std::vector<Eigen::Vector3f> points);
    /// Indexes any range of points with float members x, y, z (e.g. a PCL cloud).
    template <class Cloud>
    static PointIndex of(const Cloud& cloud) {
        std::vector<Eigen::Vector3f> pts;
        pts.reserve(cloud.size());
        for (const auto& p : cloud) pts.emplace_back(p.x, p.y, p.z);
        return PointIndex(std::move(pts));
    }
    PointIndex(PointIndex&&) noexcept;
    PointIndex& operator=(PointIndex&&) noexcept;
    ~PointIndex();

    /// Number of points given (finite or not).
    std::size_t size() const;

    /// The nearest point at a distance strictly below maxDistance: its index (its squared
    /// distance in *d2 when given), or -1 when there is none.
    int nearest(const Eigen::Vector3f& query, float maxDistance, float* d2 = nullptr) const;
    /// The k nearest points (fewer when the tree has fewer), nearest first, optionally only those
    /// strictly closer than maxDistance (<= 0: no bound). Writes indices and squared distances
    /// (each array at least k long) and returns how many were found.
    int nearestK(const Eigen::Vector3f& query, int k, int* indices, float* d2,
                 float maxDistance = 0) const;
    /// Every point strictly within `radius` as (index, squared distance), nearest first when
    /// `sorted`; the previous content of `found` is replaced. Returns found.size().
    std::size_t withinRadius(const Eigen::Vector3f& query, float radius,
                             std::vector<std::pair<int, float>>& found, bool sorted = true) const;

    /// How many points lie strictly within `radius` of `query`, counting up to `atMost` (the
    /// search stops there; 0: count them all).
    std::size_t countWithin(const Eigen::Vector3f& query, float radius,
                            std::size_t atMost = 0) const;

  private:
    struct State;
    std::unique_ptr<State> s_;
};

}  // namespace pedis::geometry
