#include "measurement/FootPlacement.h"

#include <Eigen/Eigenvalues>
#include <QJsonArray>
#include <algorithm>
#include <cmath>

#include <pcl/point_types.h>
#include <pcl/surface/convex_hull.h>

#include "core/Error.h"
#include "geometry/Camera.h"
#include "measurement/FootMeasurement.h"

namespace pedis::measurement {

using Eigen::Vector3d;

// Keeps triangles counter-clockwise seen from outside: flips all when the volume is negative.
void orientOutward(geometry::TriangleMesh& m) {
    double v6 = 0;
    for (const auto& t : m.triangles)
        v6 += m.vertices_mm[t[0]].cast<double>().dot(
            m.vertices_mm[t[1]].cast<double>().cross(m.vertices_mm[t[2]].cast<double>()));
    if (v6 < 0)
        for (auto& t : m.triangles) std::swap(t[1], t[2]);
}

void computeVertexNormals(geometry::TriangleMesh& m) {
    m.normals.assign(m.vertices_mm.size(), Eigen::Vector3f::Zero());
    for (const auto& t : m.triangles) {
        const Eigen::Vector3f n = (m.vertices_mm[t[1]] - m.vertices_mm[t[0]])
                                      .cross(m.vertices_mm[t[2]] - m.vertices_mm[t[0]]);
        for (int k = 0; k < 3; ++k) m.normals[t[k]] += n;  // area-weighted
    }
    for (auto& n : m.normals) n.normalize();
}

QString footName(Foot foot) { return foot == Foot::Left ? "left" : "right"; }

geometry::TriangleMesh mirrorX(const geometry::TriangleMesh& mesh) {
    geometry::TriangleMesh m = mesh;
    for (auto& p : m.vertices_mm) p.x() = -p.x();
    for (auto& n : m.normals) n.x() = -n.x();
    for (auto& t : m.triangles) std::swap(t[1], t[2]);  // a mirror flips the winding
    return m;
}

// Places a right-foot-local mesh (medial +X, heel at z = 0) and its mirror on the platform.
FootPair placeFootPair(const geometry::TriangleMesh& rightLocal, double gap_mm) {
    const geometry::Bounds b = geometry::boundsOf(rightLocal.vertices_mm);
    const float length = b.max_mm.z() - b.min_mm.z();
    FootPair pair;
    pair.right = rightLocal;
    // Right foot on -X: its medial border (max x) at -gap/2; heel at z = -L/2.
    const Eigen::Vector3f shift(float(-0.5 * gap_mm) - b.max_mm.x(), -b.min_mm.y(),
                                -0.5f * length - b.min_mm.z());
    for (auto& p : pair.right.vertices_mm) p += shift;
    pair.left = mirrorX(pair.right);
    pair.right.frame = pair.left.frame = QStringLiteral("world");
    return pair;
}

Placement findFootPlacement(const geometry::TriangleMesh& mesh) {
    const std::size_t n = mesh.vertices_mm.size();
    if (mesh.triangles.size() < 100)
        throw Error(QStringLiteral("the foot mesh has only %1 triangles; give a full foot surface")
                        .arg(mesh.triangles.size()));
    // Area-weighted centroid and covariance of the surface.
    Vector3d centroid = Vector3d::Zero();
    double area = 0;
    for (const auto& t : mesh.triangles) {
        const Vector3d a = mesh.vertices_mm[t[0]].cast<double>(), b = mesh.vertices_mm[t[1]].cast<double>(),
                       c = mesh.vertices_mm[t[2]].cast<double>();
        const double w = 0.5 * (b - a).cross(c - a).norm();
        centroid += w * (a + b + c) / 3;
        area += w;
    }
    if (!(area > 0) || !centroid.allFinite())
        throw Error(QStringLiteral("the foot mesh has no area or invalid coordinates"));
    centroid /= area;
    // The sole: a foot stands on the largest face of its convex hull (the hull bridges the arch
    // between heel and ball; the ankle's cut face and the sides are much smaller). Qhull (through
    // PCL) gives the hull as triangles; coplanar ones are grouped into faces.
    const Vector3d down = [&] {
        pcl::PointCloud<pcl::PointXYZ>::Ptr pts(new pcl::PointCloud<pcl::PointXYZ>);
        pts->reserve(n);
        for (const auto& p : mesh.vertices_mm) pts->push_back({p.x(), p.y(), p.z()});
        pcl::ConvexHull<pcl::PointXYZ> hull;
        hull.setInputCloud(pts);
        hull.setDimension(3);
        pcl::PointCloud<pcl::PointXYZ> hullPoints;
        std::vector<pcl::Vertices> facets;
        hull.reconstruct(hullPoints, facets);
        struct Face { Vector3d normalSum = Vector3d::Zero(); double area = 0, offset = 0; };
        std::vector<Face> faces;
        const Vector3d centre = centroid;
        for (const auto& f : facets) {
            if (f.vertices.size() < 3) continue;
            const auto P = [&](int k) { const auto& q = hullPoints[f.vertices[std::size_t(k)]]; return Vector3d(q.x, q.y, q.z); };
            Vector3d nrm = (P(1) - P(0)).cross(P(2) - P(0));
            const double area = 0.5 * nrm.norm();
            if (area <= 0) continue;
            nrm.normalize();
            if (nrm.dot(P(0) - centre) < 0) nrm = -nrm;  // outward
            const double offset = nrm.dot(P(0));
            auto it = std::find_if(faces.begin(), faces.end(), [&](const Face& g) {
                const Vector3d gn = g.normalSum.normalized();
                return gn.dot(nrm) > std::cos(2 * M_PI / 180) && std::abs(g.offset - offset) < 1.0;
            });
            if (it == faces.end()) faces.push_back({area * nrm, area, offset});
            else it->normalSum += area * nrm, it->area += area;
        }
        if (faces.empty()) throw Error(QStringLiteral("the foot mesh is flat or degenerate; give a closed foot surface"));
        const auto largest = std::max_element(faces.begin(), faces.end(),
                                              [](const Face& a, const Face& b) { return a.area < b.area; });
        return Vector3d(largest->normalSum.normalized());
    }();
    // Long axis: principal direction of the surface seen from above.
    const Vector3d upDir = -down;
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < n; ++i) {
        Vector3d d = mesh.vertices_mm[i].cast<double>() - centroid;
        d -= d.dot(upDir) * upDir;
        cov += d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    const Vector3d longAxis = eig.eigenvectors().col(2);
    const Vector3d up = -down;
    // Heel to toe: the ankle (the high part) stands over the heel.
    double minL = 1e18, maxL = -1e18, maxUp = -1e18, minUp = 1e18;
    for (const auto& p : mesh.vertices_mm) {
        const Vector3d q = p.cast<double>() - centroid;
        minL = std::min(minL, q.dot(longAxis));
        maxL = std::max(maxL, q.dot(longAxis));
        maxUp = std::max(maxUp, q.dot(up));
        minUp = std::min(minUp, q.dot(up));
    }
    double highAlong = 0;
    int highCount = 0;
    for (const auto& p : mesh.vertices_mm) {
        const Vector3d q = p.cast<double>() - centroid;
        if (q.dot(up) > minUp + 0.7 * (maxUp - minUp)) {
            highAlong += q.dot(longAxis);
            ++highCount;
        }
    }
    const double length = maxL - minL, height = maxUp - minUp;
    if (length < 150 || length > 350 || height > length)
        throw Error(QStringLiteral("the mesh is %1 mm long and %2 mm high: not one adult foot in "
                                   "millimetres (use the scale option for metres)")
                        .arg(length, 0, 'f', 0)
                        .arg(height, 0, 'f', 0));
    const double midL = 0.5 * (minL + maxL);
    const Vector3d toe = (highCount > 0 && highAlong / highCount > midL) ? Vector3d(-longAxis) : longAxis;
    const Vector3d across = up.cross(toe);  // X = Y x Z
    Placement pl;
    pl.R.row(0) = across.transpose();
    pl.R.row(1) = up.transpose();
    pl.R.row(2) = toe.transpose();
    // The principal axis leans towards the wide forefoot; the foot axis is the long side of the
    // footprint's minimum-area rectangle (as in the RGB-D document §4.6 step 2): refine the yaw.
    double bestYaw = 0, bestArea = 1e18;
    for (int step = -200; step <= 200; ++step) {
        const double yaw = step * 0.1 * M_PI / 180;
        const double c = std::cos(yaw), sn = std::sin(yaw);
        double x0 = 1e18, x1 = -1e18, z0 = 1e18, z1 = -1e18;
        for (const auto& p : mesh.vertices_mm) {
            const Vector3d q = pl.R * p.cast<double>();
            const double x = c * q.x() - sn * q.z(), z = sn * q.x() + c * q.z();
            x0 = std::min(x0, x), x1 = std::max(x1, x), z0 = std::min(z0, z), z1 = std::max(z1, z);
        }
        if ((x1 - x0) * (z1 - z0) < bestArea) bestArea = (x1 - x0) * (z1 - z0), bestYaw = yaw;
    }
    pl.R = Eigen::AngleAxisd(-bestYaw, Vector3d::UnitY()).toRotationMatrix().transpose() * pl.R;
    // Translation: sole on y = 0, heel at z = 0, centre line x = 0 (placePair moves it again).
    double meanX = 0, minY = 1e18, minZ = 1e18;
    for (const auto& p : mesh.vertices_mm) {
        const Vector3d q = pl.R * p.cast<double>();
        meanX += q.x() / double(n);
        minY = std::min(minY, q.y());
        minZ = std::min(minZ, q.z());
    }
    pl.t = Vector3d(-meanX, -minY, -minZ);
    // Side, by anatomy (the longest toe is medial): the measurement stage's own rule.
    geometry::TriangleMesh standing = mesh;
    for (auto& p : standing.vertices_mm) p = (pl.R * p.cast<double>() + pl.t).cast<float>();
    pl.side = measurement::decideFootSide(standing, 1e9) == measurement::FootSide::Left ? Foot::Left
                                                                                         : Foot::Right;
    return pl;
}

FootPair placeFootMesh(const geometry::TriangleMesh& mesh, const QString& source, double gap_mm) {
    const Placement pl = findFootPlacement(mesh);
    geometry::TriangleMesh local = mesh;
    for (auto& p : local.vertices_mm) p = (pl.R * p.cast<double>() + pl.t).cast<float>();
    if (pl.R.determinant() < 0)
        for (auto& t : local.triangles) std::swap(t[1], t[2]);
    if (pl.side == Foot::Left) local = mirrorX(local);  // work on it as a right foot
    orientOutward(local);
    computeVertexNormals(local);
    local.colors.clear();
    FootPair pair = placeFootPair(local, gap_mm);
    pair.source = source;
    QJsonArray R;
    for (int r = 0; r < 3; ++r) R.append(QJsonArray{pl.R(r, 0), pl.R(r, 1), pl.R(r, 2)});
    pair.description = QJsonObject{{"kind", "mesh"},
                                   {"file", source},
                                   {"given_foot", footName(pl.side)},
                                   {"R_world_file", R},
                                   {"other_foot", "mirror image"}};
    return pair;
}

FootPair placeFootMesh(const geometry::TriangleMesh& mesh, const QString& source,
                       const Eigen::Matrix4d& T_world_file) {
    geometry::TriangleMesh placed = mesh;
    placed.frame = QStringLiteral("world");
    const Eigen::Matrix3d R = T_world_file.topLeftCorner<3, 3>();
    const Vector3d t = T_world_file.topRightCorner<3, 1>();
    for (auto& p : placed.vertices_mm) p = (R * p.cast<double>() + t).cast<float>();
    const geometry::Bounds b = geometry::boundsOf(placed.vertices_mm);
    if (std::abs(b.min_mm.y()) > 3)
        throw Error(QStringLiteral("with the given pose the foot's lowest point is at y = %1 mm; the "
                                   "pose must stand the sole on the platform (y = 0)")
                        .arg(b.min_mm.y(), 0, 'f', 1));
    if (b.min_mm.x() < 0 && b.max_mm.x() > 0)
        throw Error(QStringLiteral("with the given pose the foot crosses the platform's mid-plane "
                                   "x = 0; place it on one side so that its mirror image is the other foot"));
    orientOutward(placed);
    computeVertexNormals(placed);
    placed.colors.clear();
    const Foot side = measurement::decideFootSide(placed, 1e9) == measurement::FootSide::Left
                          ? Foot::Left
                          : Foot::Right;
    FootPair pair;
    (side == Foot::Left ? pair.left : pair.right) = placed;
    (side == Foot::Left ? pair.right : pair.left) = mirrorX(placed);
    pair.source = source;
    pair.description = QJsonObject{{"kind", "mesh"},
                                   {"file", source},
                                   {"given_foot", footName(side)},
                                   {"T_world_file_mm", geometry::matrixToJson(T_world_file)},
                                   {"other_foot", "mirror image across x = 0"}};
    return pair;
}

}  // namespace pedis::measurement
