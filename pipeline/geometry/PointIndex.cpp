#include "geometry/PointIndex.h"

#include <nanoflann.hpp>

namespace pedis::geometry {

struct PointIndex::State {
    /// nanoflann's view of the finite points.
    struct Dataset {
        const std::vector<Eigen::Vector3f>* points;
        std::size_t kdtree_get_point_count() const { return points->size(); }
        float kdtree_get_pt(std::size_t i, std::size_t dim) const { return (*points)[i][int(dim)]; }
        template <class Box>
        bool kdtree_get_bbox(Box&) const {
            return false;
        }
    };
    using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Dataset>,
                                                     Dataset, 3, int>;

    std::size_t given = 0;
    std::vector<Eigen::Vector3f> finite;
    std::vector<int> original;  ///< index given of each finite point; empty: all were finite
    Dataset dataset{&finite};
    Tree tree{3, dataset, nanoflann::KDTreeSingleIndexAdaptorParams(10)};

    explicit State(std::vector<Eigen::Vector3f> points) : given(points.size()) {
        std::size_t bad = 0;
        for (const auto& p : points) bad += p.allFinite() ? 0 : 1;
        if (bad == 0) {
            finite = std::move(points);
        } else {
            finite.reserve(points.size() - bad);
            original.reserve(points.size() - bad);
            for (std::size_t i = 0; i < points.size(); ++i)
                if (points[i].allFinite()) finite.push_back(points[i]), original.push_back(int(i));
        }
        if (!finite.empty()) tree.buildIndex();
    }
    int toOriginal(int i) const { return original.empty() ? i : original[std::size_t(i)]; }
};

PointIndex::PointIndex() : s_(std::make_unique<State>(std::vector<Eigen::Vector3f>{})) {}
PointIndex::PointIndex(std::vector<Eigen::Vector3f> points)
    : s_(std::make_unique<State>(std::move(points))) {}
PointIndex::PointIndex(PointIndex&&) noexcept = default;
PointIndex& PointIndex::operator=(PointIndex&&) noexcept = default;
PointIndex::~PointIndex() = default;

std::size_t PointIndex::size() const {
    return s_->given;
}

int PointIndex::nearest(const Eigen::Vector3f& query, float maxDistance, float* d2) const {
    int index = -1;
    float dist2 = 0;
    if (nearestK(query, 1, &index, &dist2, maxDistance) == 0) return -1;
    if (d2) *d2 = dist2;
    return index;
}

int PointIndex::nearestK(const Eigen::Vector3f& query, int k, int* indices, float* d2,
                         float maxDistance) const {
    if (k <= 0 || s_->finite.empty() || !query.allFinite()) return 0;
    nanoflann::KNNResultSet<float, int> found(static_cast<std::size_t>(k));
    found.init(indices, d2);
    // Seeded with the bound, the result set only takes points strictly closer: the search
    // prunes every branch beyond it.
    if (maxDistance > 0) d2[k - 1] = maxDistance * maxDistance;
    s_->tree.findNeighbors(found, query.data(), nanoflann::SearchParams());
    const int n = int(found.size());
    for (int i = 0; i < n; ++i) indices[i] = s_->toOriginal(indices[i]);
    return n;
}

std::size_t PointIndex::withinRadius(const Eigen::Vector3f& query, float radius,
                                     std::vector<std::pair<int, float>>& found, bool sorted) const {
    found.clear();
    if (radius <= 0 || s_->finite.empty() || !query.allFinite()) return 0;
    nanoflann::SearchParams params;
    params.sorted = sorted;
    s_->tree.radiusSearch(query.data(), radius * radius, found, params);
    for (auto& f : found) f.first = s_->toOriginal(f.first);
    return found.size();
}

namespace {
/// nanoflann result set that only counts, and ends the search at `limit`.
struct CountWithin {
    float radius2;
    std::size_t limit, count = 0;
    float worstDist() const { return radius2; }
    bool full() const { return limit > 0 && count >= limit; }
    bool addPoint(float dist2, int) {
        if (dist2 < radius2) ++count;
        return !full();
    }
};
}  // namespace

std::size_t PointIndex::countWithin(const Eigen::Vector3f& query, float radius,
                                    std::size_t atMost) const {
    if (radius <= 0 || s_->finite.empty() || !query.allFinite()) return 0;
    CountWithin counter{radius * radius, atMost};
    s_->tree.findNeighbors(counter, query.data(), nanoflann::SearchParams());
    return counter.count;
}

}  // namespace pedis::geometry
