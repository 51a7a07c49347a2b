#pragma once
// Distance from a mesh's vertices to an exact surface (mm), for the reconstruction tests: the
// exact surface is sampled densely (a barycentric grid on every triangle), not only at its
// vertices, which lie a voxel apart.
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "geometry/Mesh.h"

namespace pedis::test {

/// 95th percentiles of the vertex-to-surface distance: over all vertices, and over those above
/// `above_mm` in Y (world frame, the platform at y = 0).
inline std::pair<double, double> p95Distance(const geometry::TriangleMesh& mesh,
                                             const geometry::TriangleMesh& exact, float above_mm,
                                             int subdivisions = 4) {
    pcl::PointCloud<pcl::PointXYZ>::Ptr ref(new pcl::PointCloud<pcl::PointXYZ>);
    const int n = subdivisions;
    for (const auto& t : exact.triangles)
        for (int i = 0; i <= n; ++i)
            for (int j = 0; i + j <= n; ++j) {
                const Eigen::Vector3f p = (float(i) * exact.vertices_mm[std::size_t(t[0])] +
                                           float(j) * exact.vertices_mm[std::size_t(t[1])] +
                                           float(n - i - j) * exact.vertices_mm[std::size_t(t[2])]) / float(n);
                ref->push_back({p.x(), p.y(), p.z()});
            }
    pcl::KdTreeFLANN<pcl::PointXYZ> tree;
    tree.setInputCloud(ref);
    std::vector<double> all, high;
    std::vector<int> idx(1);
    std::vector<float> d2(1);
    for (const auto& v : mesh.vertices_mm) {
        tree.nearestKSearch(pcl::PointXYZ{v.x(), v.y(), v.z()}, 1, idx, d2);
        all.push_back(std::sqrt(double(d2[0])));
        if (v.y() > above_mm) high.push_back(all.back());
    }
    const auto p95 = [](std::vector<double> d) {
        std::sort(d.begin(), d.end());
        return d.empty() ? 0.0 : d[std::size_t(0.95 * double(d.size() - 1))];
    };
    return {p95(all), p95(high)};
}

}  // namespace pedis::test
