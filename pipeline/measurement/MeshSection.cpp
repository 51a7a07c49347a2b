#include "measurement/MeshSection.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <unordered_map>

namespace pedis::measurement {
namespace {

/// Two unit vectors spanning the plane of unit normal n, with e1 x e2 = n.
void planeBasis(const Eigen::Vector3d& n, Eigen::Vector3d& e1, Eigen::Vector3d& e2) {
    const Eigen::Vector3d helper =
        std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    e1 = n.cross(helper).normalized();
    e2 = n.cross(e1);
}

double cross2(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

/// Andrew's monotone chain.
std::vector<Eigen::Vector2d> convexHull2d(std::vector<Eigen::Vector2d> p) {
    std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
        return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
    });
    p.erase(std::unique(p.begin(), p.end()), p.end());
    if (p.size() < 3) return p;
    std::vector<Eigen::Vector2d> h(2 * p.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        while (k >= 2 && cross2(h[k - 2], h[k - 1], p[i]) <= 0) --k;
        h[k++] = p[i];
    }
    for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
        while (k >= t && cross2(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
        h[k++] = p[i - 1];
    }
    h.resize(k - 1);
    return h;
}

namespace {

/// sliceMesh over the triangles `triangles` (ascending indices; null: all of them).
std::vector<SectionCurve> sliceTriangles(const geometry::TriangleMesh& mesh,
                                         const Eigen::Vector3d& planePoint_mm,
                                         const Eigen::Vector3d& planeNormal,
                                         const std::vector<int>* triangles) {
    std::vector<SectionCurve> curves;
    const double norm = planeNormal.norm();
    if (!(norm > 1e-12) || mesh.triangles.empty()) return curves;
    const Eigen::Vector3d n = planeNormal / norm;
    const auto nv = static_cast<int>(mesh.vertices_mm.size());

    // Signed distance of every vertex; d >= 0 counts as the positive side.
    std::vector<double> d(mesh.vertices_mm.size());
    for (int i = 0; i < nv; ++i) d[i] = n.dot(mesh.vertices_mm[i].cast<double>() - planePoint_mm);

    // Nodes are the crossed mesh edges, keyed by their sorted vertex pair; a crossed triangle
    // joins its two crossed edges by one segment.
    std::unordered_map<std::uint64_t, int> nodeOfEdge;
    std::vector<Eigen::Vector3d> nodePos;
    std::vector<std::array<int, 2>> segments;
    auto nodeFor = [&](int u, int v) {
        if (u > v) std::swap(u, v);
        const std::uint64_t key = (std::uint64_t(std::uint32_t(u)) << 32) | std::uint32_t(v);
        auto [it, inserted] = nodeOfEdge.try_emplace(key, int(nodePos.size()));
        if (inserted) {
            const double t = d[u] / (d[u] - d[v]);
            const Eigen::Vector3d a = mesh.vertices_mm[u].cast<double>();
            const Eigen::Vector3d b = mesh.vertices_mm[v].cast<double>();
            nodePos.push_back(a + t * (b - a));
        }
        return it->second;
    };
    const std::size_t count = triangles ? triangles->size() : mesh.triangles.size();
    for (std::size_t i = 0; i < count; ++i) {
        const auto& tri = mesh.triangles[triangles ? std::size_t((*triangles)[i]) : i];
        const int a = tri[0], b = tri[1], c = tri[2];
        if (a < 0 || b < 0 || c < 0 || a >= nv || b >= nv || c >= nv) continue;
        const bool sa = d[a] >= 0, sb = d[b] >= 0, sc = d[c] >= 0;
        if (sa == sb && sb == sc) continue;
        int ends[2], k = 0;
        if (sa != sb) ends[k++] = nodeFor(a, b);
        if (sb != sc) ends[k++] = nodeFor(b, c);
        if (sc != sa) ends[k++] = nodeFor(c, a);
        if (k == 2 && ends[0] != ends[1]) segments.push_back({ends[0], ends[1]});
    }
    if (segments.empty()) return curves;

    // Adjacency (node -> segments) in CSR form.
    const int nn = int(nodePos.size());
    std::vector<int> start(nn + 1, 0), adj(2 * segments.size());
    for (const auto& s : segments) ++start[s[0] + 1], ++start[s[1] + 1];
    for (int i = 0; i < nn; ++i) start[i + 1] += start[i];
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int s = 0; s < int(segments.size()); ++s) {
        adj[fill[segments[s][0]]++] = s;
        adj[fill[segments[s][1]]++] = s;
    }
    std::vector<char> used(segments.size(), 0);
    auto nextSegment = [&](int node) {
        for (int i = start[node]; i < start[node + 1]; ++i)
            if (!used[adj[i]]) return adj[i];
        return -1;
    };
    auto walk = [&](int from) {
        SectionCurve c;
        c.points_mm.push_back(nodePos[from]);
        int node = from;
        for (int s = nextSegment(node); s >= 0; s = nextSegment(node)) {
            used[s] = 1;
            node = segments[s][0] == node ? segments[s][1] : segments[s][0];
            if (node == from) {
                c.closed = true;
                break;
            }
            c.points_mm.push_back(nodePos[node]);
        }
        if (c.points_mm.size() >= 2) curves.push_back(std::move(c));
    };
    // Open curves first (they start at a node of odd degree: a hole in the mesh), then loops.
    for (int i = 0; i < nn; ++i)
        if ((start[i + 1] - start[i]) % 2 == 1 && nextSegment(i) >= 0) walk(i);
    for (int i = 0; i < nn; ++i)
        while (nextSegment(i) >= 0) walk(i);
    return curves;
}

constexpr double kPi = 3.14159265358979323846;

}  // namespace

std::vector<SectionCurve> sliceMesh(const geometry::TriangleMesh& mesh,
                                    const Eigen::Vector3d& planePoint_mm,
                                    const Eigen::Vector3d& planeNormal) {
    return sliceTriangles(mesh, planePoint_mm, planeNormal, nullptr);
}

PencilSlicer::PencilSlicer(const geometry::TriangleMesh& mesh, const Eigen::Vector3d& axisPoint_mm,
                           const Eigen::Vector3d& axisDirection)
    : mesh_(mesh), point_(axisPoint_mm) {
    if (!(axisDirection.norm() > 1e-12) || !axisDirection.allFinite() || !axisPoint_mm.allFinite())
        return;  // no buckets: every slice visits all triangles
    axis_ = axisDirection.normalized();
    planeBasis(axis_, e1_, e2_);
    // Angle of each vertex round the axis; vertices on the axis have none.
    const std::size_t nv = mesh.vertices_mm.size();
    std::vector<double> angle(nv);
    std::vector<char> onAxis(nv);
    for (std::size_t i = 0; i < nv; ++i) {
        const Eigen::Vector3d w = mesh.vertices_mm[i].cast<double>() - point_;
        const double x = e1_.dot(w), y = e2_.dot(w);
        onAxis[i] = !(std::hypot(x, y) > 1e-3);
        angle[i] = std::atan2(y, x);
    }
    buckets_.assign(kBuckets, {});
    const double margin = 1e-6;  // rad, far above the rounding of the angles and distances
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto& tri = mesh.triangles[t];
        bool valid = true, always = false;
        double a[3] = {0, 0, 0};
        for (int k = 0; k < 3; ++k) {
            const int v = tri[k];
            if (v < 0 || std::size_t(v) >= nv)
                valid = false;
            else if (onAxis[std::size_t(v)])
                always = true;
            else
                a[k] = angle[std::size_t(v)];
        }
        if (!valid) continue;  // sliceMesh skips it too
        // Smallest arc holding the three angles: it starts after the largest gap between them.
        double lo = 0, length = 2 * kPi;
        if (!always) {
            std::sort(a, a + 3);
            const double gaps[3] = {a[1] - a[0], a[2] - a[1], a[0] + 2 * kPi - a[2]};
            const int g = int(std::max_element(gaps, gaps + 3) - gaps);
            lo = a[(g + 1) % 3];
            length = 2 * kPi - gaps[g];
        }
        // Over a quarter turn (a triangle close to the axis): listed for every plane.
        if (always || length > kPi / 2) {
            always_.push_back(int(t));
            continue;
        }
        // A plane of the pencil cuts the triangle only where its trace, the line at angle theta
        // (mod pi) through the axis, passes through the arc: every bucket the arc covers mod pi.
        const double from = (lo - margin) / kPi * kBuckets,
                     to = (lo + length + margin) / kPi * kBuckets;
        for (long k = long(std::floor(from)); k <= long(std::floor(to)); ++k)
            buckets_[std::size_t(((k % kBuckets) + kBuckets) % kBuckets)].push_back(int(t));
    }
}

std::vector<SectionCurve> PencilSlicer::slice(const Eigen::Vector3d& planeNormal) const {
    const double norm = planeNormal.norm();
    if (buckets_.empty() || !(norm > 1e-12) || std::abs(axis_.dot(planeNormal / norm)) > 1e-9)
        return sliceMesh(mesh_, point_, planeNormal);  // not a plane of the pencil
    const Eigen::Vector3d trace = axis_.cross(planeNormal / norm);
    double theta = std::atan2(e2_.dot(trace), e1_.dot(trace));
    if (theta < 0) theta += kPi;
    const auto k = std::min(std::size_t(theta / kPi * kBuckets), std::size_t(kBuckets - 1));
    std::vector<int> visit;
    visit.reserve(buckets_[k].size() + always_.size());
    std::merge(buckets_[k].begin(), buckets_[k].end(), always_.begin(), always_.end(),
               std::back_inserter(visit));
    return sliceTriangles(mesh_, point_, planeNormal, &visit);
}

double polylineLength(const SectionCurve& curve) {
    const auto& p = curve.points_mm;
    double length_mm = 0;
    for (std::size_t i = 1; i < p.size(); ++i) length_mm += (p[i] - p[i - 1]).norm();
    if (curve.closed && p.size() > 2) length_mm += (p.front() - p.back()).norm();
    return length_mm;
}

double convexPerimeterInPlane(const std::vector<Eigen::Vector3d>& points_mm,
                              const Eigen::Vector3d& planeNormal,
                              std::vector<Eigen::Vector3d>* hull_mm) {
    if (hull_mm) hull_mm->clear();
    if (points_mm.size() < 2 || !(planeNormal.norm() > 1e-12)) return 0.0;
    const Eigen::Vector3d n = planeNormal.normalized();
    Eigen::Vector3d e1, e2;
    planeBasis(n, e1, e2);
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const auto& p : points_mm) centroid += p;
    centroid /= double(points_mm.size());
    std::vector<Eigen::Vector2d> uv;
    uv.reserve(points_mm.size());
    for (const auto& p : points_mm) uv.emplace_back(e1.dot(p - centroid), e2.dot(p - centroid));
    const auto hull = convexHull2d(std::move(uv));
    double perimeter_mm = 0;
    for (std::size_t i = 0; i < hull.size(); ++i)
        perimeter_mm += (hull[(i + 1) % hull.size()] - hull[i]).norm();
    if (hull.size() == 2) perimeter_mm = 2 * (hull[1] - hull[0]).norm();
    if (hull_mm)
        for (const auto& h : hull) hull_mm->push_back(centroid + h.x() * e1 + h.y() * e2);
    return perimeter_mm;
}

double distanceToCurve(const SectionCurve& curve, const Eigen::Vector3d& p_mm) {
    const auto& pts = curve.points_mm;
    if (pts.empty()) return std::numeric_limits<double>::infinity();
    double best = (pts.front() - p_mm).norm();
    const std::size_t nseg = curve.closed ? pts.size() : pts.size() - 1;
    for (std::size_t i = 0; i < nseg; ++i) {
        const Eigen::Vector3d& a = pts[i];
        const Eigen::Vector3d& b = pts[(i + 1) % pts.size()];
        const Eigen::Vector3d ab = b - a;
        const double len2 = ab.squaredNorm();
        const double t = len2 > 0 ? std::clamp((p_mm - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
        best = std::min(best, (a + t * ab - p_mm).norm());
    }
    return best;
}

}  // namespace pedis::measurement
