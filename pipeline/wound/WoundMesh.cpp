#include "wound/WoundMesh.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <pcl/common/io.h>
#include <pcl/features/normal_3d.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/gp3.h>
#include <unordered_map>

#include "core/Error.h"

namespace pedis::wound {
namespace {

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
    return v[v.size() / 2];
}

/// Median distance to the nearest other point (2D or 3D), via a kd-tree.
template <class Get>
double medianSpacing(std::size_t n, Get get) {
    pcl::PointCloud<pcl::PointXYZ>::Ptr c(new pcl::PointCloud<pcl::PointXYZ>);
    for (std::size_t i = 0; i < n; ++i) c->push_back(get(i));
    pcl::KdTreeFLANN<pcl::PointXYZ> tree;
    tree.setInputCloud(c);
    std::vector<double> d;
    pcl::Indices idx(2);
    std::vector<float> dist(2);
    for (std::size_t i = 0; i < n; i += std::max<std::size_t>(1, n / 5000))
        if (tree.nearestKSearch(c->points[i], 2, idx, dist) == 2) d.push_back(std::sqrt(dist[1]));
    return median(d);
}

void vertexNormals(geometry::TriangleMesh& m) {
    m.normals.assign(m.vertices_mm.size(), Eigen::Vector3f::Zero());
    for (const auto& t : m.triangles) {
        const Eigen::Vector3f n = (m.vertices_mm[t[1]] - m.vertices_mm[t[0]]).cross(m.vertices_mm[t[2]] - m.vertices_mm[t[0]]);
        for (int k = 0; k < 3; ++k) m.normals[t[k]] += n;  // area weighted
    }
    for (auto& n : m.normals) n = n.norm() > 0 ? Eigen::Vector3f(n.normalized()) : Eigen::Vector3f(0, 0, -1);
}

}  // namespace

geometry::TriangleMesh meshWound(const TwoViewReconstruction& r, const WoundMeshOptions& o) {
    const std::size_t n = r.points_camera1.size();
    if (n < 10)
        throw Error(QStringLiteral("wound mesh: only %1 reconstructed points; the reconstruction failed to densify "
                                   "the wound region").arg(n));
    geometry::TriangleMesh m;
    m.frame = QStringLiteral("camera_1");
    for (std::size_t i = 0; i < n; ++i) {
        m.vertices_mm.push_back(r.points_camera1[i].cast<float>());
        m.colors.push_back(r.colours.size() == n ? r.colours[i] : geometry::Rgb8{200, 160, 150});
    }
    if (o.method == QLatin1String("greedy_projection")) {
        pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
        for (const auto& p : m.vertices_mm) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
        const double spacing = medianSpacing(n, [&](std::size_t i) { return cloud->points[i]; });
        pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
        pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
        pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
        ne.setInputCloud(cloud);
        ne.setSearchMethod(tree);
        ne.setKSearch(16);
        ne.setViewPoint(0, 0, 0);  // camera 1: normals face the camera
        ne.compute(*normals);
        pcl::PointCloud<pcl::PointNormal>::Ptr withNormals(new pcl::PointCloud<pcl::PointNormal>);
        pcl::concatenateFields(*cloud, *normals, *withNormals);
        pcl::search::KdTree<pcl::PointNormal>::Ptr tree2(new pcl::search::KdTree<pcl::PointNormal>);
        tree2->setInputCloud(withNormals);
        pcl::GreedyProjectionTriangulation<pcl::PointNormal> gp3;
        gp3.setSearchRadius(o.searchRadiusFactor * spacing);
        gp3.setMu(2.5);
        gp3.setMaximumNearestNeighbors(o.greedyNeighbours);
        gp3.setMaximumSurfaceAngle(M_PI / 4);
        gp3.setMinimumAngle(M_PI / 18);
        gp3.setMaximumAngle(2 * M_PI / 3);
        gp3.setNormalConsistency(false);
        gp3.setInputCloud(withNormals);
        gp3.setSearchMethod(tree2);
        std::vector<pcl::Vertices> polygons;
        gp3.reconstruct(polygons);
        for (const auto& poly : polygons)
            if (poly.vertices.size() == 3)
                m.triangles.emplace_back(int(poly.vertices[0]), int(poly.vertices[1]), int(poly.vertices[2]));
    } else {
        // Delaunay in the undistorted first photo (cv::Subdiv2D), vertex ids through the positions.
        double minX = 1e30, minY = 1e30, maxX = -1e30, maxY = -1e30;
        for (const auto& p : r.pixels1) {
            minX = std::min(minX, p.x()); maxX = std::max(maxX, p.x());
            minY = std::min(minY, p.y()); maxY = std::max(maxY, p.y());
        }
        cv::Subdiv2D subdiv(cv::Rect(int(std::floor(minX)) - 2, int(std::floor(minY)) - 2,
                                     int(std::ceil(maxX - minX)) + 5, int(std::ceil(maxY - minY)) + 5));
        std::unordered_map<int, int> vertexOf;  // Subdiv2D vertex id -> point index
        for (std::size_t i = 0; i < n; ++i) {
            const int id = subdiv.insert(cv::Point2f(float(r.pixels1[i].x()), float(r.pixels1[i].y())));
            vertexOf.emplace(id, int(i));
        }
        const double spacing = medianSpacing(n, [&](std::size_t i) {
            return pcl::PointXYZ(float(r.pixels1[i].x()), float(r.pixels1[i].y()), 0.f);
        });
        const double maxEdge2 = std::pow(o.maxEdgeFactor * std::max(spacing, 0.5), 2);
        std::vector<cv::Vec6f> tris;
        subdiv.getTriangleList(tris);
        // Map positions back to ids (positions are unique after the duplicate removal).
        std::unordered_map<long long, int> byPos;
        const auto key = [](float x, float y) {
            return (long long)(std::lround(double(x) * 64)) * 4000037LL + std::lround(double(y) * 64);
        };
        for (std::size_t i = 0; i < n; ++i) byPos.emplace(key(float(r.pixels1[i].x()), float(r.pixels1[i].y())), int(i));
        for (const auto& t : tris) {
            int id[3];
            bool ok = true;
            for (int k = 0; k < 3 && ok; ++k) {
                const auto it = byPos.find(key(t[2 * k], t[2 * k + 1]));
                ok = it != byPos.end();
                if (ok) id[k] = it->second;
            }
            if (!ok) continue;  // a corner of Subdiv2D's outer triangle
            bool small = true;
            for (int k = 0; k < 3; ++k)
                small = small && (r.pixels1[id[k]] - r.pixels1[id[(k + 1) % 3]]).squaredNorm() <= maxEdge2;
            if (!small) continue;
            // Counter-clockwise seen from camera 1 (outside of the skin): the image's y points down,
            // so a clockwise image triangle faces the camera.
            const Eigen::Vector2d a = r.pixels1[id[1]] - r.pixels1[id[0]], b = r.pixels1[id[2]] - r.pixels1[id[0]];
            if (a.x() * b.y() - a.y() * b.x() > 0) std::swap(id[1], id[2]);
            m.triangles.emplace_back(id[0], id[1], id[2]);
        }
    }
    if (m.triangles.empty())
        throw Error(QStringLiteral("wound mesh: no triangles from %1 points (method %2); try the other method").arg(n).arg(o.method));
    vertexNormals(m);
    return m;
}

QString WoundMeshStage::title() const {
    return QCoreApplication::translate("Stages", "Mesh the wound region");
}

std::shared_ptr<const geometry::MeshData> WoundMeshStage::compute(core::StageContext& ctx) const {
    auto r = ctx.input<TwoViewReconstruction>("reconstruction");
    auto out = std::make_shared<geometry::MeshData>();
    out->mesh = meshWound(*r, options_);
    out->source = typeName();
    ctx.report(1.0, QStringLiteral("%1 vertices, %2 triangles (%3)")
                        .arg(out->mesh.vertices_mm.size()).arg(out->mesh.triangles.size()).arg(options_.method));
    return out;
}

}  // namespace pedis::wound
