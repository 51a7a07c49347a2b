#pragma once
// Helpers of the fusion suites: a simulated session with both rigs, pipeline runs, distances.
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include "ColourFootTestUtil.h"
#include "geometry/Mesh.h"

namespace pedis::test {

/// `pedis-cli simulate foot-color-rgbd` into `dir` (both rigs, same phantom, same world frame).
inline bool simulateFusionSession(const QString& dir, int seed, int frames) {
    QProcess p;
    p.start(PEDIS_CLI, {"simulate", "foot-color-rgbd", "--out", dir, "--seed",
                        QString::number(seed), "--frames", QString::number(frames)});
    if (!p.waitForFinished(200000) || p.exitCode() != 0) {
        qWarning() << "simulate failed:" << p.readAllStandardError();
        return false;
    }
    return true;
}

/// `pedis-cli run SESSION --pipeline foot-color --out OUT [--set ...]`; the log (stdout) in *log.
inline bool runColour(const QString& session, const QString& out, const QStringList& sets,
                      QString* log = nullptr) {
    QStringList args{"run", session, "--pipeline", "foot-color", "--out", out};
    for (const QString& s : sets) args << "--set" << s;
    QProcess p;
    p.start(PEDIS_CLI, args);
    const bool finished = p.waitForFinished(280000);
    if (log) *log = QString::fromUtf8(p.readAllStandardOutput() + p.readAllStandardError());
    if (!finished || p.exitCode() != 0) {
        qWarning() << "run failed:" << (log ? *log : QString());
        return false;
    }
    return true;
}

struct Distances {
    double p95 = 0, max = 0;
    double p95Above = 0;  ///< over the vertices above `above_mm` (world Y)
};

/// Vertex-to-surface distances (mm) of `mesh` to `exact`, the exact surface sampled densely.
inline Distances surfaceDistances(const geometry::TriangleMesh& mesh,
                                  const geometry::TriangleMesh& exact, float above_mm = 15) {
    pcl::PointCloud<pcl::PointXYZ>::Ptr ref(new pcl::PointCloud<pcl::PointXYZ>);
    const int n = 4;
    for (const auto& t : exact.triangles)
        for (int i = 0; i <= n; ++i)
            for (int j = 0; i + j <= n; ++j) {
                const Eigen::Vector3f p =
                    (float(i) * exact.vertices_mm[std::size_t(t[0])] +
                     float(j) * exact.vertices_mm[std::size_t(t[1])] +
                     float(n - i - j) * exact.vertices_mm[std::size_t(t[2])]) /
                    float(n);
                ref->push_back({p.x(), p.y(), p.z()});
            }
    pcl::KdTreeFLANN<pcl::PointXYZ> tree;
    tree.setInputCloud(ref);
    std::vector<double> d, high;
    std::vector<int> idx(1);
    std::vector<float> d2(1);
    for (const auto& v : mesh.vertices_mm) {
        tree.nearestKSearch(pcl::PointXYZ{v.x(), v.y(), v.z()}, 1, idx, d2);
        d.push_back(std::sqrt(double(d2[0])));
        if (v.y() > above_mm) high.push_back(d.back());
    }
    std::sort(d.begin(), d.end());
    std::sort(high.begin(), high.end());
    if (d.empty()) return {};
    return {d[std::size_t(0.95 * double(d.size() - 1))], d.back(),
            high.empty() ? 0.0 : high[std::size_t(0.95 * double(high.size() - 1))]};
}

}  // namespace pedis::test
