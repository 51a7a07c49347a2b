#include "surface/PoissonMesh.h"

#include <pcl/conversions.h>
#include <pcl/features/normal_3d.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_types.h>

#include <vtkFillHolesFilter.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <QCoreApplication>
#include <array>
#include <map>
#include <numeric>

#include "core/Error.h"
#include "geometry/PclPointSearch.h"
#include "geometry/PointIndex.h"
#include "surface/PoissonWorker.h"
#include "render/VtkConvert.h"

namespace pedis::surface {
namespace {

// Merges vertices at identical positions (PCL's Poisson emits some twice, which would read as
// holes) and drops triangles that collapse.
geometry::TriangleMesh weld(const geometry::TriangleMesh& m) {
    std::map<std::array<float, 3>, int> index;
    geometry::TriangleMesh out;
    out.frame = m.frame;
    std::vector<int> remap(m.vertices_mm.size());
    for (std::size_t i = 0; i < m.vertices_mm.size(); ++i) {
        const auto& v = m.vertices_mm[i];
        const auto [it, added] = index.try_emplace({v.x(), v.y(), v.z()}, int(out.vertices_mm.size()));
        if (added) out.vertices_mm.push_back(v);
        remap[i] = it->second;
    }
    for (const auto& t : m.triangles) {
        const Eigen::Vector3i r(remap[std::size_t(t[0])], remap[std::size_t(t[1])], remap[std::size_t(t[2])]);
        if (r[0] != r[1] && r[1] != r[2] && r[0] != r[2]) out.triangles.push_back(r);
    }
    return out;
}

// Keeps the largest edge-connected set of triangles (Poisson can add small floating pieces).
geometry::TriangleMesh largestComponent(const geometry::TriangleMesh& m) {
    std::vector<int> parent(m.vertices_mm.size());
    std::iota(parent.begin(), parent.end(), 0);
    const auto find = [&](int x) {
        while (parent[std::size_t(x)] != x) x = parent[std::size_t(x)] = parent[std::size_t(parent[std::size_t(x)])];
        return x;
    };
    for (const auto& t : m.triangles) {
        parent[std::size_t(find(t[1]))] = find(t[0]);
        parent[std::size_t(find(t[2]))] = find(t[0]);
    }
    std::vector<int> count(m.vertices_mm.size(), 0);
    for (const auto& t : m.triangles) ++count[std::size_t(find(t[0]))];
    const int root = int(std::max_element(count.begin(), count.end()) - count.begin());
    geometry::TriangleMesh out;
    out.frame = m.frame;
    std::vector<int> remap(m.vertices_mm.size(), -1);
    for (const auto& t : m.triangles) {
        if (find(t[0]) != root) continue;
        Eigen::Vector3i nt;
        for (int k = 0; k < 3; ++k) {
            int& r = remap[std::size_t(t[k])];
            if (r < 0) {
                r = int(out.vertices_mm.size());
                out.vertices_mm.push_back(m.vertices_mm[std::size_t(t[k])]);
            }
            nt[k] = r;
        }
        out.triangles.push_back(nt);
    }
    return out;
}

// Moves every vertex along the local surface normal onto the weighted plane of its nearest
// oriented points within `radius` (Gaussian weights, sigma radius/2). Poisson's B-spline
// smoothing shrinks convex parts (the ball, the heel) by a fraction of a millimetre; the
// measured points are already smoothed (MLS), so they are the better surface where they exist.
void refineOntoPoints(geometry::TriangleMesh& mesh,
                      const pcl::PointCloud<pcl::PointNormal>::Ptr& points, double radius,
                      int neighbours, const core::Progress& progress) {
    if (radius <= 0 || points->empty()) return;
    const geometry::PointIndex tree = geometry::PointIndex::of(*points);
    std::vector<int> idx(static_cast<std::size_t>(neighbours));
    std::vector<float> d2(static_cast<std::size_t>(neighbours));
    const float r2 = float(radius * radius), s2 = float(radius * radius / 4);
    std::size_t visited = 0;
    for (auto& v : mesh.vertices_mm) {
        if ((visited++ & 4095) == 0) progress.throwIfCancelled();
        const int found = tree.nearestK(v, neighbours, idx.data(), d2.data());
        float wSum = 0, offset = 0;
        Eigen::Vector3f normal = Eigen::Vector3f::Zero();
        for (int k = 0; k < found; ++k) {
            if (d2[std::size_t(k)] > r2) break;  // sorted by distance
            const auto& p = (*points)[std::size_t(idx[std::size_t(k)])];
            const float w = std::exp(-d2[std::size_t(k)] / s2);
            const Eigen::Vector3f n = p.getNormalVector3fMap();
            offset += w * n.dot(p.getVector3fMap() - v);
            normal += w * n;
            wSum += w;
        }
        if (wSum < 1e-6f || normal.norm() < 1e-6f) continue;
        v += (offset / wSum) * normal.normalized();
    }
}

}  // namespace

geometry::TriangleMesh poissonMesh(const geometry::PointCloud& cloud, const PoissonOptions& o,
                                   std::size_t seenPoints, core::Progress& progress) {
    if (cloud.size() < 100)
        throw Error(QStringLiteral("meshing: only %1 points in the foot cloud; at least 100 are needed "
                                   "(check the capture and the filters)").arg(cloud.size()));
    pcl::PointCloud<pcl::PointNormal>::Ptr pts(new pcl::PointCloud<pcl::PointNormal>);
    pcl::PointCloud<pcl::PointNormal>::Ptr seen(new pcl::PointCloud<pcl::PointNormal>);
    const bool hasNormals = cloud.normals.size() == cloud.size();
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        pcl::PointNormal p;
        p.x = cloud.points_mm[i].x(), p.y = cloud.points_mm[i].y(), p.z = cloud.points_mm[i].z();
        const Eigen::Vector3f n = hasNormals ? cloud.normals[i] : Eigen::Vector3f::Zero();
        p.normal_x = n.x(), p.normal_y = n.y(), p.normal_z = n.z();
        pts->push_back(p);
        if (hasNormals && i < seenPoints && p.getVector3fMap().allFinite() && n.allFinite() &&
            n.norm() > 0.5f)
            seen->push_back(p);
    }
    progress.throwIfCancelled();
    pcl::PointCloud<pcl::PointNormal>::Ptr down(new pcl::PointCloud<pcl::PointNormal>);
    pcl::VoxelGrid<pcl::PointNormal> grid;
    grid.setInputCloud(pts);
    grid.setLeafSize(float(o.voxel_mm), float(o.voxel_mm), float(o.voxel_mm));
    grid.filter(*down);
    if (!hasNormals) {
        pcl::NormalEstimation<pcl::PointNormal, pcl::PointNormal> ne;
        ne.setInputCloud(down);
        ne.setSearchMethod(std::make_shared<geometry::PclPointSearch<pcl::PointNormal>>(false));
        ne.setKSearch(o.normalNeighbours);
        ne.compute(*down);
    }
    progress.throwIfCancelled();
    if (o.reorientNormals || !hasNormals) {
        // A foot is a tube along Z: normals point away from its axis, a segment at mid-height
        // between the heel and the toes (so the back of the heel and the toe tips point outwards
        // along Z); on the top and the sole (nearly horizontal faces) they point up and down.
        Eigen::Vector3f c = Eigen::Vector3f::Zero();
        float yMin = 1e30f, yMax = -1e30f, zMin = 1e30f, zMax = -1e30f;
        for (const auto& p : *down) {
            c += p.getVector3fMap();
            yMin = std::min(yMin, p.y), yMax = std::max(yMax, p.y);
            zMin = std::min(zMin, p.z), zMax = std::max(zMax, p.z);
        }
        c /= float(down->size());
        const float yMid = 0.5f * (yMin + yMax), margin = 0.15f * (zMax - zMin);
        for (auto& p : *down) {
            Eigen::Vector3f n = p.getNormalVector3fMap();
            if (!n.allFinite() || n.norm() < 1e-6f) continue;
            const float zAxis = std::clamp(p.z, zMin + margin, zMax - margin);
            Eigen::Vector3f away = p.getVector3fMap() - Eigen::Vector3f(c.x(), yMid, zAxis);
            if (std::abs(n.y()) > 0.8f) away = Eigen::Vector3f(0, p.y - yMid, 0);
            if (n.dot(away) < 0) p.getNormalVector3fMap() = -n;
        }
    }
    // Non-finite points or normals (e.g. from smoothing at sparse borders) send PCL's octree into
    // unbounded recursion: drop them.
    pcl::PointCloud<pcl::PointNormal>::Ptr clean(new pcl::PointCloud<pcl::PointNormal>);
    for (const auto& p : *down)
        if (p.getVector3fMap().allFinite() && p.getNormalVector3fMap().allFinite() &&
            p.getNormalVector3fMap().norm() > 0.5f)
            clean->push_back(p);
    if (clean->size() < 100)
        throw Error(QStringLiteral("meshing: only %1 points with valid normals; check the registration")
                        .arg(clean->size()));
    // PCL's Poisson, both feet at once: the second one in a worker process (PoissonWorker.h).
    PoissonInput input;
    input.depth = o.depth;
    input.samplesPerNode = float(o.samplesPerNode);
    for (const auto& p : *clean) input.points.push_back({p.x, p.y, p.z, p.normal_x, p.normal_y, p.normal_z});
    progress.report(0.1, QStringLiteral("Poisson reconstruction"));
    const PoissonOutput result = poissonAnywhere(input, progress);
    progress.report(0.8, QStringLiteral("closing pin-holes"));
    geometry::TriangleMesh mesh;
    mesh.frame = cloud.frame;
    for (const auto& v : result.vertices) mesh.vertices_mm.emplace_back(v[0], v[1], v[2]);
    for (const auto& t : result.triangles) mesh.triangles.emplace_back(t[0], t[1], t[2]);
    if (mesh.triangles.empty())
        throw Error(QStringLiteral("meshing: Poisson reconstruction gave no surface (%1 points); "
                                   "check the normals and the hole filling").arg(clean->size()));
    // Poisson leaves a few pin-holes where its iso-surface is ill-conditioned: close holes up to
    // a few mm (VTK), so that the foot mesh is watertight.
    vtkNew<vtkFillHolesFilter> fill;
    fill->SetInputData(render::meshToPolyData(largestComponent(weld(mesh)), false).poly);
    fill->SetHoleSize(30.0);
    fill->Update();  // one uninterruptible VTK call
    progress.throwIfCancelled();
    geometry::TriangleMesh closed = largestComponent(weld(render::toTriangleMesh(fill->GetOutput(), cloud.frame)));
    // Only clouds whose normals came with them (oriented by the registration) pull vertices.
    if (hasNormals && !o.reorientNormals && o.refineRadius_mm > 0) {
        pcl::PointCloud<pcl::PointNormal>::Ptr target(new pcl::PointCloud<pcl::PointNormal>);
        pcl::VoxelGrid<pcl::PointNormal> thin;  // the same leaf Poisson saw
        thin.setInputCloud(seen);
        thin.setLeafSize(float(o.voxel_mm), float(o.voxel_mm), float(o.voxel_mm));
        thin.filter(*target);
        for (auto& p : *target) p.getNormalVector3fMap().normalize();
        refineOntoPoints(closed, target, o.refineRadius_mm, o.refineNeighbours, progress);
    }
    if (o.clampToPlatform)
        for (auto& v : closed.vertices_mm) v.y() = std::max(v.y(), float(o.platformY_mm));
    return closed;
}

QString PoissonStage::title() const { return QCoreApplication::translate("Stages", "Poisson mesh"); }

std::shared_ptr<const geometry::MeshData> PoissonStage::compute(core::StageContext& ctx) const {
    auto in = ctx.input<geometry::CloudData>("cloud");
    ctx.throwIfCancelled();
    auto out = std::make_shared<geometry::MeshData>();
    out->mesh = poissonMesh(in->cloud, options_, in->seenPoints, ctx);
    out->source = in->source;
    ctx.report(1.0);
    return out;
}

}  // namespace pedis::surface
