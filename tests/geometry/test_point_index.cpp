// geometry::PointIndex and its PCL adapter against brute force and against PCL's own k-d tree:
// the nearest point within a bound, the k nearest in order, every point within a radius,
// non-finite points left out, indices in the caller's order.
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include <QtTest>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "geometry/PclPointSearch.h"
#include "geometry/PointIndex.h"

using namespace pedis;

namespace {

std::vector<Eigen::Vector3f> randomPoints(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-50.f, 50.f);
    std::vector<Eigen::Vector3f> pts;
    for (int i = 0; i < n; ++i) pts.emplace_back(u(rng), u(rng), u(rng));
    return pts;
}

/// Brute force: (squared distance, index) of every finite point, nearest first.
std::vector<std::pair<float, int>> byDistance(const std::vector<Eigen::Vector3f>& pts,
                                              const Eigen::Vector3f& q) {
    std::vector<std::pair<float, int>> all;
    for (int i = 0; i < int(pts.size()); ++i)
        if (pts[std::size_t(i)].allFinite())
            all.emplace_back((pts[std::size_t(i)] - q).squaredNorm(), i);
    std::sort(all.begin(), all.end());
    return all;
}

}  // namespace

class TestPointIndex : public QObject {
    Q_OBJECT
  private slots:
    void matchesBruteForce() {
        auto pts = randomPoints(3000, 7);
        const float nan = std::numeric_limits<float>::quiet_NaN();
        pts[10] = Eigen::Vector3f(nan, 0, 0);  // left out, and the indices after it unchanged
        pts[20] = Eigen::Vector3f(0, std::numeric_limits<float>::infinity(), 0);
        const geometry::PointIndex index(pts);
        QCOMPARE(index.size(), pts.size());
        for (const auto& q : randomPoints(200, 8)) {
            const auto truth = byDistance(pts, q);
            // nearest within a bound: the nearest if closer than the bound, else none
            for (const float bound : {1.0f, 4.0f, 100.0f}) {
                float d2 = -1;
                const int i = index.nearest(q, bound, &d2);
                if (truth[0].first < bound * bound) {
                    QCOMPARE(i, truth[0].second);
                    QCOMPARE(d2, truth[0].first);
                } else {
                    QCOMPARE(i, -1);
                }
            }
            // the 8 nearest, nearest first
            int idx[8];
            float d2[8];
            QCOMPARE(index.nearestK(q, 8, idx, d2), 8);
            for (int k = 0; k < 8; ++k) QCOMPARE(idx[k], truth[std::size_t(k)].second);
            // within a radius: exactly the points strictly inside, sorted
            std::vector<std::pair<int, float>> found;
            index.withinRadius(q, 6.f, found);
            std::size_t inside = 0;
            while (inside < truth.size() && truth[inside].first < 36.f) ++inside;
            QCOMPARE(found.size(), inside);
            for (std::size_t k = 0; k < found.size(); ++k)
                QCOMPARE(found[k].first, truth[k].second);
            // counting: all of them, or up to a limit
            QCOMPARE(index.countWithin(q, 6.f), inside);
            QCOMPARE(index.countWithin(q, 6.f, 3), std::min<std::size_t>(inside, 3));
            // the k nearest within a bound: no farther point
            const int n = index.nearestK(q, 8, idx, d2, 6.f);
            QCOMPARE(n, int(std::min<std::size_t>(inside, 8)));
        }
        float d2 = 0;
        QCOMPARE(index.nearest(pts[10], 1000.f, &d2), -1);  // a non-finite query finds nothing
    }
    void emptyIndexFindsNothing() {
        const geometry::PointIndex none;
        int idx[2];
        float d2[2];
        QCOMPARE(none.nearest({0, 0, 0}, 10.f), -1);
        QCOMPARE(none.nearestK({0, 0, 0}, 2, idx, d2), 0);
        QCOMPARE(none.countWithin({0, 0, 0}, 10.f), std::size_t(0));
        std::vector<std::pair<int, float>> found{{1, 1.f}};
        QCOMPARE(none.withinRadius({0, 0, 0}, 10.f, found), std::size_t(0));
        QVERIFY(found.empty());
    }
    // The adapter answers as pcl::search::KdTree does, on a subset of a cloud too.
    void pclAdapterMatchesPclKdTree() {
        pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
        for (const auto& p : randomPoints(2000, 9))
            cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
        pcl::IndicesPtr subset(new pcl::Indices);
        for (int i = 0; i < int(cloud->size()); i += 3) subset->push_back(i);
        for (const bool withSubset : {false, true}) {
            pcl::search::KdTree<pcl::PointXYZ> pclTree(true);
            geometry::PclPointSearch<pcl::PointXYZ> ours(true);
            pclTree.setInputCloud(cloud, withSubset ? subset : pcl::IndicesPtr());
            ours.setInputCloud(cloud, withSubset ? subset : pcl::IndicesPtr());
            for (const auto& q : randomPoints(100, 10)) {
                const pcl::PointXYZ p(q.x(), q.y(), q.z());
                pcl::Indices a, b;
                std::vector<float> da, db;
                QCOMPARE(ours.nearestKSearch(p, 6, a, da), pclTree.nearestKSearch(p, 6, b, db));
                QCOMPARE(a, b);
                QCOMPARE(ours.radiusSearch(p, 7.0, a, da), pclTree.radiusSearch(p, 7.0, b, db));
                QCOMPARE(a, b);
                QCOMPARE(ours.radiusSearch(p, 7.0, a, da, 3),
                         pclTree.radiusSearch(p, 7.0, b, db, 3));
                QCOMPARE(a, b);
            }
        }
    }
};

QTEST_APPLESS_MAIN(TestPointIndex)
#include "test_point_index.moc"
