#include "measurement/FootMeasurement.h"

#include <Eigen/Geometry>
#include <QCoreApplication>
#include <QJsonArray>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <unordered_map>

#include "measurement/FootReview.h"
#include "measurement/MeshSection.h"
#include "core/Error.h"

namespace pedis::measurement {

using Eigen::Vector2d;
using Eigen::Vector3d;
using geometry::TriangleMesh;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Outline points this close (mm) to an extreme tie with it; a tied set is replaced by the
/// centre of its bounding box, so that a flat heel or side gives its middle, not a corner.
constexpr double kTie_mm = 1e-3;
constexpr double kDeg = M_PI / 180.0;

QString tr(const char* text) {
    return QCoreApplication::translate("Measurement", text);
}

QString mm(double v) {
    return QString::number(v, 'f', 1);
}

bool allFinite(const Vector3d& p) {
    return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

// ---------------------------------------------------------------------------------------------
// Input checks shared by detectLandmarks and measureFoot.

/// `checkSole`: also require the lowest point on y = 0 (within o.soleTolerance_mm).
void checkFootMesh(const TriangleMesh& mesh, const LandmarkOptions& o, bool checkSole = true) {
    if (mesh.triangles.empty() || mesh.vertices_mm.empty())
        throw Error(
            tr("Foot measurement: the mesh is empty (no triangles), so there is no foot "
               "to measure. Load or reconstruct a foot mesh first."));
    if (mesh.frame != QLatin1String("world"))
        throw Error(tr("Foot measurement: the mesh is in the '%1' frame, but feet are measured "
                       "in the world frame of the rig (mm, Y up, Z heel to toe, sole on y = 0). "
                       "Transform the mesh into the world frame first.")
                        .arg(mesh.frame));
    const auto nv = static_cast<long long>(mesh.vertices_mm.size());
    double minY = kInf;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const int v = mesh.triangles[t][k];
            if (v < 0 || v >= nv)
                throw Error(tr("Foot measurement: triangle %1 refers to vertex %2, but the mesh "
                               "has %3 vertices. The mesh file is corrupt: export it again.")
                                .arg(t)
                                .arg(v)
                                .arg(nv));
            const Vector3d p = mesh.vertices_mm[v].cast<double>();
            if (!allFinite(p))
                throw Error(tr("Foot measurement: vertex %1 has a non-finite coordinate (NaN or "
                               "infinity), so no length can be measured. The reconstruction "
                               "failed there: clean the mesh or reconstruct it again.")
                                .arg(v));
            minY = std::min(minY, p.y());
        }
    if (checkSole && std::abs(minY) > o.soleTolerance_mm)
        throw Error(tr("Foot measurement: the mesh does not stand on the platform: its lowest "
                       "point is at y = %1 mm, expected 0 ± %2 mm. Heights and the sole outline "
                       "are measured from y = 0: bring the mesh into the world frame of the rig "
                       "(Y up, sole on y = 0) or move it down onto the platform.")
                        .arg(mm(minY), mm(o.soleTolerance_mm)));
}

// ---------------------------------------------------------------------------------------------
// The foot frame of Step 4, written with the medial coordinate m = σ·x' (σ = +1 for the right
// foot, whose medial side is towards +x'; -1 for the left): everything computed in local
// (m, y, z') coordinates is identical for a foot and its mirror image.

struct FootFrame {
    Vector3d origin = Vector3d::Zero();   ///< on the floor
    Vector3d axis = Vector3d::UnitZ();    ///< z', horizontal unit
    Vector3d across = Vector3d::UnitX();  ///< x' = Y x z'
    double sigma = 1;

    FootFrame(const Vector3d& axisWorld, const Vector3d& originWorld, FootSide side) {
        axis = Vector3d(axisWorld.x(), 0, axisWorld.z()).normalized();
        across = Vector3d::UnitY().cross(axis);
        origin = Vector3d(originWorld.x(), 0, originWorld.z());
        sigma = side == FootSide::Right ? 1.0 : -1.0;
    }
    /// World -> local (m, y, z').
    Vector3d local(const Vector3d& p) const {
        const Vector3d d = p - origin;
        return {sigma * across.dot(d), p.y(), axis.dot(d)};
    }
    Vector3d world(const Vector3d& l) const {
        return origin + sigma * l.x() * across + l.y() * Vector3d::UnitY() + l.z() * axis;
    }
};

// ---------------------------------------------------------------------------------------------
// Step 1: the part of the mesh below the outline height, as points and segments (the edges of
// the triangles clipped at y = h). Its projection on XOZ is F_XZ; extremes of that projection,
// also within a band, are attained at these points or where segments cross the band's edges,
// so every extreme below is exact for the piecewise-linear mesh, whatever its density.

struct Outline {
    std::vector<Vector3d> pts;  ///< world mm
    std::vector<std::array<int, 2>> segs;
    std::vector<std::array<int, 3>> tris;  ///< the clipped triangles, fanned into triangles
};

Outline soleOutline(const TriangleMesh& mesh, double height_mm) {
    Outline o;
    std::vector<int> vmap(mesh.vertices_mm.size(), -1);
    std::unordered_map<std::uint64_t, int> emap;
    auto vid = [&](int v) {
        if (vmap[v] < 0) {
            vmap[v] = int(o.pts.size());
            o.pts.push_back(mesh.vertices_mm[v].cast<double>());
        }
        return vmap[v];
    };
    auto eid = [&](int u, int v) {
        if (u > v) std::swap(u, v);
        const std::uint64_t key = (std::uint64_t(std::uint32_t(u)) << 32) | std::uint32_t(v);
        auto [it, inserted] = emap.try_emplace(key, int(o.pts.size()));
        if (inserted) {
            const Vector3d a = mesh.vertices_mm[u].cast<double>();
            const Vector3d b = mesh.vertices_mm[v].cast<double>();
            const double t = (height_mm - a.y()) / (b.y() - a.y());
            o.pts.push_back(a + t * (b - a));
        }
        return it->second;
    };
    for (const auto& tri : mesh.triangles) {
        int poly[4], n = 0;
        for (int e = 0; e < 3; ++e) {
            const int a = tri[e], b = tri[(e + 1) % 3];
            const bool ina = mesh.vertices_mm[a].y() <= height_mm;
            const bool inb = mesh.vertices_mm[b].y() <= height_mm;
            if (ina) poly[n++] = vid(a);
            if (ina != inb) poly[n++] = eid(a, b);
        }
        for (int i = 0; n >= 2 && i < n; ++i) {
            if (n == 2 && i == 1) break;
            o.segs.push_back({poly[i], poly[(i + 1) % n]});
        }
        for (int i = 2; i < n; ++i) o.tris.push_back({poly[0], poly[i - 1], poly[i]});
    }
    return o;
}

Vector3d closestOnSegment(const Vector3d& p, const Vector3d& a, const Vector3d& b) {
    const Vector3d ab = b - a;
    const double len2 = ab.squaredNorm();
    return len2 > 0 ? Vector3d(a + std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) * ab) : a;
}

/// Closest point to p on the triangle abc (Ericson, Real-Time Collision Detection, 5.1.5).
Vector3d closestOnTriangle(const Vector3d& p, const Vector3d& a, const Vector3d& b,
                           const Vector3d& c) {
    const Vector3d ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const Vector3d bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
    const Vector3d cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
    const double denom = 1 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

/// A band on one local coordinate (0 = m, 2 = z'); axis -1 means no band.
struct Band {
    int axis = -1;
    double lo = -kInf, hi = kInf;
    bool contains(const Vector3d& l) const {
        return axis < 0 || (l[axis] >= lo - 1e-9 && l[axis] <= hi + 1e-9);
    }
};

/// The extreme of the outline (local coordinates `loc`) in the direction `dir` = (along m,
/// along z'), among points inside `band`. Ties (a flat heel, a straight border) are resolved
/// to the middle of the contact: the centre of the tied points' bounding box, moved onto the
/// nearest part of the surface that touches the supporting plane (so that the landmark lies on
/// the mesh even when two separate points tie). Returns false when the band is empty.
bool extremePoint(const Outline& o, const std::vector<Vector3d>& loc, const Vector2d& dir,
                  const Band& band, Vector3d& out) {
    std::vector<Vector3d> cand;
    for (const auto& l : loc)
        if (band.contains(l)) cand.push_back(l);
    if (band.axis >= 0)
        for (const auto& s : o.segs) {
            const Vector3d& a = loc[s[0]];
            const Vector3d& b = loc[s[1]];
            for (const double edge : {band.lo, band.hi}) {
                if (!std::isfinite(edge)) continue;
                const double da = a[band.axis] - edge, db = b[band.axis] - edge;
                if ((da < 0 && db > 0) || (da > 0 && db < 0))
                    cand.push_back(a + (da / (da - db)) * (b - a));
            }
        }
    if (cand.empty()) return false;
    auto score = [&](const Vector3d& l) { return dir.x() * l.x() + dir.y() * l.z(); };
    double best = -kInf;
    for (const auto& l : cand) best = std::max(best, score(l));
    Vector3d lo = Vector3d::Constant(kInf), hi = Vector3d::Constant(-kInf);
    std::vector<Vector3d> tiedPoints;
    for (const auto& l : cand)
        if (score(l) >= best - kTie_mm) {
            lo = lo.cwiseMin(l);
            hi = hi.cwiseMax(l);
            tiedPoints.push_back(l);
        }
    const Vector3d centre = 0.5 * (lo + hi);
    if (tiedPoints.size() == 1) {
        out = tiedPoints.front();
        return true;
    }
    // The contact region: tied points, and outline segments and triangles lying wholly in the
    // supporting plane (band or not: a flat face crossing the band edge still holds the centre).
    // Separate contacts (e.g. the rectangle's side flush with a hull edge between the two
    // bumps of the medial border) are equally near the centre: take the more anterior one for
    // a medial/lateral extreme (the metatarsal heads are the front contacts of the ball band),
    // the more medial one for a front/rear extreme. Both rules read mirror-invariant (m, z').
    auto tied = [&](int i) { return score(loc[i]) >= best - kTie_mm; };
    const int secondary = std::abs(dir.x()) >= std::abs(dir.y()) ? 2 : 0;
    std::vector<std::pair<double, Vector3d>> near;  // (distance to the centre, point)
    auto consider = [&](const Vector3d& q) { near.emplace_back((q - centre).norm(), q); };
    for (const auto& q : tiedPoints) consider(q);
    for (const auto& s : o.segs)
        if (tied(s[0]) && tied(s[1])) consider(closestOnSegment(centre, loc[s[0]], loc[s[1]]));
    for (const auto& t : o.tris)
        if (tied(t[0]) && tied(t[1]) && tied(t[2]))
            consider(closestOnTriangle(centre, loc[t[0]], loc[t[1]], loc[t[2]]));
    double dMin = kInf;
    for (const auto& [d, q] : near) dMin = std::min(dMin, d);
    double key = -kInf;
    for (const auto& [d, q] : near)
        if (d <= dMin + kTie_mm && q[secondary] > key) key = q[secondary], out = q;
    return true;
}

/// P1 or P2 (Step 2): where the rectangle's medial (`sign` +1) or lateral (-1) side touches the
/// outline within the ball band (local coordinates of the rectangle frame). The forefoot border
/// often has two bumps of almost equal prominence, and a side of the minimum rectangle is flush
/// with a hull edge, so it often touches both: the slightest rotation would move the contact by
/// centimetres. Bumps within `tolerance_mm` of the most prominent count as equal, and the most
/// anterior one is taken (the metatarsal heads are the front of the ball region; the shafts lie
/// behind them). The border is read every millimetre, then the chosen bump's top found exactly.
bool ballContact(const Outline& o, const std::vector<Vector3d>& loc, double sign, const Band& band,
                 double tolerance_mm, Vector3d& out) {
    // Only the part of the outline overlapping the band matters: copy it once (the border is
    // read at a hundred stations).
    Outline sub;
    std::vector<Vector3d> subLoc;
    {
        std::vector<int> remap(loc.size(), -1);
        auto keep = [&](int i) {
            if (remap[i] < 0) {
                remap[i] = int(subLoc.size());
                subLoc.push_back(loc[i]);
                sub.pts.push_back(o.pts[i]);
            }
            return remap[i];
        };
        auto overlaps = [&](std::initializer_list<int> ids) {
            double lo = kInf, hi = -kInf;
            for (int i : ids) lo = std::min(lo, loc[i].z()), hi = std::max(hi, loc[i].z());
            return hi >= band.lo - 1e-9 && lo <= band.hi + 1e-9;
        };
        for (const auto& s : o.segs)
            if (overlaps({s[0], s[1]})) sub.segs.push_back({keep(s[0]), keep(s[1])});
        for (const auto& t : o.tris)
            if (overlaps({t[0], t[1], t[2]}))
                sub.tris.push_back({keep(t[0]), keep(t[1]), keep(t[2])});
    }
    const Vector2d dir(sign, 0);
    const int n = std::max(2, int(std::ceil(band.hi - band.lo)) + 1);
    std::vector<double> z(n), f(n, -kInf);
    double best = -kInf;
    for (int k = 0; k < n; ++k) {
        z[k] = band.lo + (band.hi - band.lo) * k / (n - 1);
        Vector3d p;
        if (extremePoint(sub, subLoc, dir, {2, z[k], z[k]}, p)) f[k] = sign * p.x();
        best = std::max(best, f[k]);
    }
    if (!std::isfinite(best)) return false;
    int from = -1, to = -1;  // the most anterior qualifying local maximum (a plateau run)
    for (int k = 0; k < n;) {
        int j = k;
        while (j + 1 < n && std::abs(f[j + 1] - f[k]) <= kTie_mm) ++j;
        const bool rise = k == 0 || f[k - 1] < f[k];
        const bool fall = j == n - 1 || f[j + 1] < f[k];
        if (rise && fall && f[k] >= best - tolerance_mm) from = k, to = j;
        k = j + 1;
    }
    if (from < 0) return extremePoint(sub, subLoc, dir, band, out);
    return extremePoint(sub, subLoc, dir, {2, z[std::max(from - 1, 0)], z[std::min(to + 1, n - 1)]},
                        out);
}

// ---------------------------------------------------------------------------------------------
// Step 5: the dorsal profile, i.e. the top of the section of the mesh by the vertical plane
// containing the F-axis, as a function of z'.

struct DorsalProfile {
    std::vector<std::array<Vector3d, 2>> local, world;
    /// Highest section point at z' = z (local and world); false when the plane has no
    /// surface there.
    bool top(double z, Vector3d* world_out = nullptr) const {
        double bestY = -kInf;
        Vector3d bestW = Vector3d::Zero();
        for (std::size_t i = 0; i < local.size(); ++i) {
            const Vector3d& a = local[i][0];
            const Vector3d& b = local[i][1];
            if ((a.z() - z) * (b.z() - z) > 0 || a.z() == b.z()) continue;
            const double t = (z - a.z()) / (b.z() - a.z());
            const double y = a.y() + t * (b.y() - a.y());
            if (y > bestY) {
                bestY = y;
                bestW = world[i][0] + t * (world[i][1] - world[i][0]);
            }
        }
        if (!std::isfinite(bestY)) return false;
        if (world_out) *world_out = bestW;
        return true;
    }
    double height(double z) const {
        Vector3d w;
        return top(z, &w) ? w.y() : std::numeric_limits<double>::quiet_NaN();
    }
};

DorsalProfile dorsalProfile(const TriangleMesh& mesh, const FootFrame& frame) {
    DorsalProfile p;
    for (const auto& c : sliceMesh(mesh, frame.origin, frame.across)) {
        const std::size_t n = c.points_mm.size();
        const std::size_t nseg = c.closed ? n : n - 1;
        for (std::size_t i = 0; i < nseg; ++i) {
            const Vector3d& a = c.points_mm[i];
            const Vector3d& b = c.points_mm[(i + 1) % n];
            p.world.push_back({a, b});
            p.local.push_back({frame.local(a), frame.local(b)});
        }
    }
    return p;
}

// ---------------------------------------------------------------------------------------------
// Steps 2-4 without Step 5: the outline, the rectangle and the fixed point of the F-axis.

struct AxisResult {
    FootLandmarks lm;  ///< P1-P4, longest toe tip, axis, outline
    double length_mm = 0, width_mm = 0;
    Outline outline;
};

/// Direction of the long side of the minimum-area rectangle round F_XZ (Step 2), turned to
/// point along +Z, and that side's length.
Vector3d rectangleAxis(const Outline& o, double* longSide_mm) {
    Vector2d c = Vector2d::Zero();
    for (const auto& p : o.pts) c += Vector2d(p.x(), p.z());
    c /= double(o.pts.size());
    std::vector<cv::Point2f> pts;
    pts.reserve(o.pts.size());
    for (const auto& p : o.pts) pts.emplace_back(float(p.x() - c.x()), float(p.z() - c.y()));
    const cv::RotatedRect rect = cv::minAreaRect(pts);
    cv::Point2f corner[4];
    rect.points(corner);
    const Vector2d e1(corner[1].x - corner[0].x, corner[1].y - corner[0].y);
    const Vector2d e2(corner[2].x - corner[1].x, corner[2].y - corner[1].y);
    const Vector2d side = e1.norm() >= e2.norm() ? e1 : e2;
    *longSide_mm = side.norm();
    Vector3d axis(side.x(), 0, side.y());
    if (axis.z() < 0) axis = -axis;
    return axis.norm() > 0 ? Vector3d(axis.normalized()) : Vector3d(Vector3d::UnitZ());
}

AxisResult footAxis(const TriangleMesh& mesh, FootSide side, const LandmarkOptions& o) {
    checkFootMesh(mesh, o);
    AxisResult r;
    r.lm.side = side;
    // Step 1: F_XZ, the outline of the points below outline_height_mm.
    r.outline = soleOutline(mesh, o.outlineHeight_mm);
    const Outline& outline = r.outline;
    if (outline.pts.size() < 3)
        throw Error(tr("Foot measurement: fewer than three mesh points lie below %1 mm, so the "
                       "sole outline cannot be drawn. Check that the mesh is a foot standing on "
                       "the platform.")
                        .arg(mm(o.outlineHeight_mm)));

    // Step 2: the minimum enclosing rectangle gives the first foot axis and a size check.
    double longSide_mm = 0;
    Vector3d axis = rectangleAxis(outline, &longSide_mm);
    auto checkLength = [&](double length_mm) {
        if (length_mm < o.minFootLength_mm || length_mm > o.maxFootLength_mm)
            throw Error(tr("Foot measurement: the mesh is %1 mm long, outside the %2-%3 mm of a "
                           "foot. Check that it holds one foot in millimetres (a mesh in metres "
                           "needs a scale of 1000), not both feet or other objects, or widen "
                           "min_foot_length_mm/max_foot_length_mm.")
                            .arg(mm(length_mm), mm(o.minFootLength_mm), mm(o.maxFootLength_mm)));
    };
    checkLength(longSide_mm);
    const double angle0_deg = std::atan2(axis.x(), axis.z()) / kDeg;
    if (std::abs(angle0_deg) > o.maxAxisAngle_deg)
        throw Error(tr("Foot measurement: the foot's long axis is %1 degrees from the platform's "
                       "heel-to-toe axis (Z), more than %2. Place or rotate the mesh so that the "
                       "foot points along +Z (world frame: Y up, Z heel to toe).")
                        .arg(mm(angle0_deg), mm(o.maxAxisAngle_deg)));

    // Step 2 in the rectangle's frame (axis along its long side, origin at the outline's
    // centroid): P1/P2 are where the medial/lateral sides of the rectangle touch the outline
    // within the ball band, P3 the frontmost outline point on the second toe's line (a fixed
    // fraction of the rectangle frame's width from the medial border). These are read in the
    // rectangle frame, not in the F-axis frame, on purpose: in a frame turned towards the
    // medial side the medial border of the forefoot (at 55-75 % of L) moves outwards while the
    // toes move inwards, so "35 % of the width from the medial border" drifts onto the hallux
    // and a fixed point of that rule ends on the big toe, not the second.
    std::vector<Vector3d> loc(outline.pts.size());
    Vector3d centroid = Vector3d::Zero();
    for (const auto& p : outline.pts) centroid += p;
    centroid /= double(outline.pts.size());
    Vector3d l1, l2, l3, l4, lt;
    {
        const FootFrame rect(axis, centroid, side);
        for (std::size_t i = 0; i < loc.size(); ++i) loc[i] = rect.local(outline.pts[i]);
        extremePoint(outline, loc, {0, -1}, {}, l4);
        extremePoint(outline, loc, {0, 1}, {}, lt);
        const double length_mm = lt.z() - l4.z();
        const Band ball{2, l4.z() + o.ballFromFraction * length_mm,
                        l4.z() + o.ballToFraction * length_mm};
        if (!ballContact(outline, loc, +1, ball, o.prominenceTolerance_mm, l1) ||
            !ballContact(outline, loc, -1, ball, o.prominenceTolerance_mm, l2))
            throw Error(tr("Foot measurement: no sole outline point lies in the ball band "
                           "(%1-%2 of the foot length). Check ball_from_fraction and "
                           "ball_to_fraction.")
                            .arg(o.ballFromFraction)
                            .arg(o.ballToFraction));
        const double width_mm = l1.x() - l2.x();
        const double line = l1.x() - o.secondToeFraction * width_mm;
        const double half = o.secondToeWindowFraction * width_mm;
        if (!extremePoint(outline, loc, {0, 1}, {0, line - half, line + half}, l3))
            throw Error(tr("Foot measurement: the sole outline has no point on the second toe's "
                           "line (%1 of the foot width from the medial border). Check "
                           "second_toe_fraction.")
                            .arg(o.secondToeFraction));
        r.lm.P1 = rect.world(l1);
        r.lm.P2 = rect.world(l2);
        r.lm.P3 = rect.world(l3);
        r.lm.P4 = rect.world(l4);
    }

    // Steps 3-4: the F-axis runs from P4 to P3. The pternion is the rearmost heel point along
    // that axis (domain.md), which moves a little with the axis: iterate P4 alone (the heel is
    // round, so this contracts fast). The longest toe tip is the frontmost point along it.
    bool converged = false;
    for (int it = 0; it < o.axisIterations; ++it) {
        Vector3d next(r.lm.P3.x() - r.lm.P4.x(), 0, r.lm.P3.z() - r.lm.P4.z());
        if (next.norm() < 1e-9) break;
        next.normalize();
        const double change = std::atan2(axis.cross(next).norm(), axis.dot(next));
        axis = next;
        const FootFrame frame(axis, r.lm.P4, side);
        for (std::size_t i = 0; i < loc.size(); ++i) loc[i] = frame.local(outline.pts[i]);
        extremePoint(outline, loc, {0, -1}, {}, l4);
        r.lm.P4 = frame.world(l4);
        if (change < 1e-10 && it > 0) {
            converged = true;
            break;
        }
    }
    if (!converged)
        r.lm.warnings << tr("the foot axis (pternion to second toe) did not settle in %1 "
                            "iterations; foot length and width may be off by a fraction of a mm")
                             .arg(o.axisIterations);
    axis = Vector3d(r.lm.P3.x() - r.lm.P4.x(), 0, r.lm.P3.z() - r.lm.P4.z()).normalized();
    {
        const FootFrame frame(axis, r.lm.P4, side);
        for (std::size_t i = 0; i < loc.size(); ++i) loc[i] = frame.local(outline.pts[i]);
        extremePoint(outline, loc, {0, 1}, {}, lt);
        r.lm.longestToeTip = frame.world(lt);
        // Eq. 11 and 12 in the F-axis frame (the P4 found last is on the axis: z' = 0).
        r.length_mm = lt.z() - frame.local(r.lm.P4).z();
        r.width_mm = std::abs(frame.local(r.lm.P1).x() - frame.local(r.lm.P2).x());
    }
    r.lm.footAxis = axis;
    r.lm.axisAngle_deg = std::atan2(axis.x(), axis.z()) / kDeg;
    checkLength(r.length_mm);
    if (std::abs(r.lm.axisAngle_deg) > o.maxAxisAngle_deg)
        throw Error(tr("Foot measurement: the foot axis is %1 degrees from the platform's "
                       "heel-to-toe axis (Z), more than %2. Rotate the mesh so that the foot "
                       "points along +Z.")
                        .arg(mm(r.lm.axisAngle_deg), mm(o.maxAxisAngle_deg)));

    // A foot is much wider at the ball than at the heel (about 100 vs 65 mm): if the "heel"
    // end is clearly the wider one, heel and toes are swapped.
    {
        const FootFrame frame(axis, r.lm.P4, side);
        for (std::size_t i = 0; i < loc.size(); ++i) loc[i] = frame.local(outline.pts[i]);
        const Band heel{2, 0.05 * r.length_mm, 0.25 * r.length_mm};
        Vector3d hm, hl;
        if (extremePoint(outline, loc, {1, 0}, heel, hm) &&
            extremePoint(outline, loc, {-1, 0}, heel, hl) && hm.x() - hl.x() > 1.05 * r.width_mm)
            throw Error(tr("Foot measurement: the foot is wider near its -Z end (%1 mm) than at "
                           "the ball (%2 mm), so its heel seems to point towards +Z. Turn the "
                           "mesh so that the toes point along +Z (world frame: Z heel to toe).")
                            .arg(mm(hm.x() - hl.x()), mm(r.width_mm)));
    }

    std::vector<Vector2d> xz;
    xz.reserve(outline.pts.size());
    for (const auto& p : outline.pts) xz.emplace_back(p.x(), p.z());
    // Counter-clockwise in (x, z) is clockwise seen from +Y (x = y cross z): reverse.
    r.lm.soleOutline_xz = convexHull2d(std::move(xz));
    std::reverse(r.lm.soleOutline_xz.begin(), r.lm.soleOutline_xz.end());
    return r;
}

// ---------------------------------------------------------------------------------------------
// Girths.

/// The closed loop of the section nearest (summed distance) to `nears`, with its lengths;
/// invalid when that loop's lowest point is above `maxLowest_mm` (y, mm).
GirthResult girthNear(const TriangleMesh& mesh, const Vector3d& point, const Vector3d& normal,
                      const std::vector<Vector3d>& nears, double maxLowest_mm = kInf,
                      const PencilSlicer* pencil = nullptr) {
    GirthResult g;
    g.planePoint_mm = point;
    if (!(normal.norm() > 1e-12) || !allFinite(normal) || !allFinite(point)) return g;
    g.planeNormal = normal.normalized();
    const auto curves =
        pencil ? pencil->slice(g.planeNormal) : sliceMesh(mesh, point, g.planeNormal);
    const SectionCurve* best = nullptr;
    double bestDistance = kInf;
    for (const auto& c : curves) {
        if (!c.closed || c.points_mm.size() < 3) continue;
        double d = 0;
        for (const auto& p : nears) d += distanceToCurve(c, p);
        if (d < bestDistance) bestDistance = d, best = &c;
    }
    if (!best) return g;
    double lowest = kInf;
    for (const auto& p : best->points_mm) lowest = std::min(lowest, p.y());
    if (lowest > maxLowest_mm) return g;
    g.valid = true;
    g.curve_mm = best->points_mm;
    g.section_mm = polylineLength(*best);
    g.convex_mm = convexPerimeterInPlane(best->points_mm, g.planeNormal, &g.hull_mm);
    return g;
}

/// Step 7: the smallest girth over the planes through P6 (and P7, or the foot frame's x' axis)
/// and a point Px moving along the sole outline: sampled every `step` mm of outline, then the
/// best interval refined by golden-section search.
GirthResult instepSearch(const TriangleMesh& mesh, const FootLandmarks& lm, const FootFrame& frame,
                         const MeasureOptions& o, core::Progress& progress,
                         QStringList& warnings) {
    const bool literal = o.instepRule == QLatin1String("p6_p7");
    if (!literal && o.instepRule != QLatin1String("transverse"))
        throw Error(tr("Foot measurement: instep_rule '%1' is not known: use 'transverse' or "
                       "'p6_p7'.")
                        .arg(o.instepRule));
    // The outline in local (m, z') so that a foot and its mirror image are sampled alike:
    // counter-clockwise from the rearmost vertex, i.e. round the medial side first.
    std::vector<Vector2d> mz;
    for (const auto& p : lm.soleOutline_xz) {
        const Vector3d l = frame.local(Vector3d(p.x(), 0, p.y()));
        mz.emplace_back(l.x(), l.z());
    }
    mz = convexHull2d(std::move(mz));
    if (mz.size() < 3) {
        warnings << tr("instep girth: the sole outline is degenerate");
        return {};
    }
    std::size_t first = 0;
    for (std::size_t i = 1; i < mz.size(); ++i)
        if (mz[i].y() < mz[first].y() ||
            (mz[i].y() == mz[first].y() && std::abs(mz[i].x()) < std::abs(mz[first].x())))
            first = i;
    std::rotate(mz.begin(), mz.begin() + std::ptrdiff_t(first), mz.end());
    std::vector<double> at(mz.size() + 1, 0.0);  // arc length at each vertex
    for (std::size_t i = 0; i < mz.size(); ++i)
        at[i + 1] = at[i] + (mz[(i + 1) % mz.size()] - mz[i]).norm();
    const double perimeter_mm = at.back();
    auto pointAt = [&](double s) {
        s = std::fmod(s, perimeter_mm);
        if (s < 0) s += perimeter_mm;
        const auto i = std::size_t(std::upper_bound(at.begin(), at.end(), s) - at.begin()) - 1;
        const std::size_t k = std::min(i, mz.size() - 1);
        const double len = at[k + 1] - at[k];
        const double t = len > 0 ? (s - at[k]) / len : 0.0;
        const Vector2d q = mz[k] + t * (mz[(k + 1) % mz.size()] - mz[k]);
        return frame.world(Vector3d(q.x(), 0, q.y()));
    };
    // Every plane of the search contains the line through P6 along P6-P7 (or x').
    const PencilSlicer pencil(mesh, lm.P6, literal ? Vector3d(lm.P7 - lm.P6) : frame.across);
    auto girthAt = [&](double s) {
        const Vector3d px = pointAt(s);
        const Vector3d n = literal ? Vector3d((lm.P7 - lm.P6).cross(px - lm.P6))
                                   : Vector3d(frame.across.cross(px - lm.P6));
        if (n.norm() < 1e-9) return GirthResult{};
        // The tape goes round the sole: a plane that only shaves a cap off the dorsum (nearly
        // tangent to it at P6) cuts a small loop that is no instep girth.
        return literal ? girthNear(mesh, lm.P6, n, {lm.P6, lm.P7}, o.instepSoleReach_mm, &pencil)
                       : girthNear(mesh, lm.P6, n, {lm.P6}, o.instepSoleReach_mm, &pencil);
    };
    auto value = [](const GirthResult& g) { return g.valid ? g.convex_mm : kInf; };

    const int samples = std::max(8, int(std::ceil(perimeter_mm / o.instepStep_mm)));
    const double h = perimeter_mm / samples;
    int bestK = -1;
    double bestValue = kInf;
    for (int k = 0; k < samples; ++k) {
        const double v = value(girthAt(k * h));
        if (v < bestValue) bestValue = v, bestK = k;
        if (k % 16 == 0) {
            progress.throwIfCancelled();
            progress.report(0.9 * k / samples);
        }
    }
    if (bestK < 0) {
        warnings << tr(
            "instep girth: no plane through the instep point cuts a closed loop; "
            "check P6 (and P7) and that the mesh is closed");
        return {};
    }
    // Golden-section refinement on [s(k-1), s(k+1)].
    const double g = (std::sqrt(5.0) - 1) / 2;
    double a = (bestK - 1) * h, b = (bestK + 1) * h;
    double c = b - g * (b - a), d = a + g * (b - a);
    double fc = value(girthAt(c)), fd = value(girthAt(d));
    while (b - a > o.instepTolerance_mm) {
        if (fc < fd) {
            b = d, d = c, fd = fc;
            c = b - g * (b - a);
            fc = value(girthAt(c));
        } else {
            a = c, c = d, fc = fd;
            d = a + g * (b - a);
            fd = value(girthAt(d));
        }
    }
    GirthResult refined = girthAt(0.5 * (a + b));
    GirthResult sampled = girthAt(bestK * h);
    progress.throwIfCancelled();
    progress.report(1.0);
    return value(refined) <= value(sampled) ? refined : sampled;
}

QJsonArray toArray(const Vector3d& p) {
    return QJsonArray{p.x(), p.y(), p.z()};
}

}  // namespace

// ---------------------------------------------------------------------------------------------

QString footSideName(FootSide side) {
    return side == FootSide::Left ? QStringLiteral("left") : QStringLiteral("right");
}

FootSide parseFootSide(const QString& name) {
    if (name.compare(QLatin1String("left"), Qt::CaseInsensitive) == 0) return FootSide::Left;
    if (name.compare(QLatin1String("right"), Qt::CaseInsensitive) == 0) return FootSide::Right;
    throw Error(tr("Foot side '%1' is not known: use 'left' or 'right'.").arg(name));
}

Eigen::Vector3d medialDirection(FootSide side) {
    return side == FootSide::Right ? Vector3d::UnitX() : Vector3d(-Vector3d::UnitX());
}

Eigen::Vector3d FootLandmarks::toFootFrame(const Eigen::Vector3d& world_mm) const {
    const FootFrame f(footAxis, P4, FootSide::Right);  // σ = 1: plain x'
    return f.local(world_mm);
}

Eigen::Vector3d FootLandmarks::toWorld(const Eigen::Vector3d& foot_mm) const {
    const FootFrame f(footAxis, P4, FootSide::Right);
    return f.world(foot_mm);
}

FootLandmarks detectLandmarks(const TriangleMesh& foot_world, FootSide side,
                              const LandmarkOptions& o) {
    AxisResult r = footAxis(foot_world, side, o);
    FootLandmarks& lm = r.lm;
    const double L = r.length_mm;
    const FootFrame frame(lm.footAxis, lm.P4, side);

    // Step 5: P5-P8 on the dorsal profile of the F-axis section.
    const DorsalProfile profile = dorsalProfile(foot_world, frame);
    auto dorsal = [&](double z, const char* name) {
        Vector3d p;
        if (!profile.top(z, &p))
            throw Error(tr("Foot measurement: the vertical plane through the foot axis does not "
                           "meet the top of the foot at %1 (%2 mm from the heel). The mesh has a "
                           "hole there or is not a whole foot: repair the mesh or adjust the "
                           "option.")
                            .arg(QString::fromLatin1(name), mm(z)));
        return p;
    };
    // P5 over the crossing of the ball line P1-P2 with the F-axis (m = 0 in the foot frame).
    const Vector3d l1 = frame.local(lm.P1), l2 = frame.local(lm.P2);
    const double t = l1.x() != l2.x() ? l1.x() / (l1.x() - l2.x()) : 0.5;
    const double zBall = l1.z() + t * (l2.z() - l1.z());
    lm.P5 = dorsal(zBall + o.metatarsusOffsetFraction * L, "P5 (metatarsus_offset_fraction)");
    lm.P6 = dorsal(o.instepFraction * L, "P6 (instep_fraction)");
    lm.P7 = dorsal(o.talusFraction * L, "P7 (talus_fraction)");

    // P8: walking from P6 towards the heel, the first point where the dorsum is steeper than
    // ankle_slope_deg over a chord of profile_chord_mm.
    const double tanLimit = std::tan(o.ankleSlope_deg * kDeg);
    const double c = o.profileChord_mm;
    auto slopeAt = [&](double z) {  // rise towards the heel per mm; NaN where the profile ends
        return (profile.height(z - 0.5 * c) - profile.height(z + 0.5 * c)) / c;
    };
    const double step_mm = std::min(0.5, 0.5 * c);
    double zFound = std::numeric_limits<double>::quiet_NaN();
    for (double z = o.instepFraction * L; z > 0.5 * c; z -= step_mm) {
        const double s = slopeAt(z);
        if (!std::isfinite(s)) break;
        if (s >= tanLimit) {
            double hi = z + step_mm, lo = z;  // slope < limit at hi, >= at lo
            for (int i = 0; i < 40; ++i) {
                const double mid = 0.5 * (lo + hi);
                const double sm = slopeAt(mid);
                (std::isfinite(sm) && sm >= tanLimit ? lo : hi) = mid;
            }
            zFound = lo;
            break;
        }
    }
    if (std::isfinite(zFound)) {
        lm.P8 = dorsal(zFound, "P8");
    } else {
        lm.P8 = dorsal(o.ankleFallbackFraction * L, "P8 (ankle_fallback_fraction)");
        lm.warnings << tr("the dorsum never gets steeper than %1 degrees (no ankle in the mesh?): "
                          "P8 for the short heel girth is taken at %2 of the foot length")
                           .arg(o.ankleSlope_deg)
                           .arg(o.ankleFallbackFraction);
    }
    if (!(lm.P7.y() > lm.P6.y() && lm.P6.y() > lm.P5.y()))
        lm.warnings << tr("the heights do not rise from the metatarsus to the talus "
                          "(H1 %1, H2 %2, H3 %3 mm): check P5-P7")
                           .arg(mm(lm.P5.y()), mm(lm.P6.y()), mm(lm.P7.y()));
    return lm;
}

FootSide decideFootSide(const TriangleMesh& foot_world, double centreMargin_mm,
                        const LandmarkOptions& o, QString* reason) {
    checkFootMesh(foot_world, o);
    // Centroid of the surface (area-weighted), so that vertex density does not matter.
    Vector3d sum = Vector3d::Zero();
    double area = 0;
    for (const auto& t : foot_world.triangles) {
        const Vector3d a = foot_world.vertices_mm[t[0]].cast<double>();
        const Vector3d b = foot_world.vertices_mm[t[1]].cast<double>();
        const Vector3d c = foot_world.vertices_mm[t[2]].cast<double>();
        const double w = 0.5 * (b - a).cross(c - a).norm();
        sum += w * (a + b + c) / 3.0;
        area += w;
    }
    const double x_mm = area > 0 ? sum.x() / area : 0.0;
    if (std::abs(x_mm) > centreMargin_mm) {
        // X points to the subject's left: the left foot stands on the +X half.
        const FootSide side = x_mm > 0 ? FootSide::Left : FootSide::Right;
        if (reason)
            *reason = tr("%1 foot: it stands on the %2 half of the platform (centroid x = %3 mm)")
                          .arg(footSideName(side),
                               x_mm > 0 ? QStringLiteral("+X (subject's left)")
                                        : QStringLiteral("-X (subject's right)"),
                               mm(x_mm));
        return side;
    }
    // Near the centre line: by anatomy. The longest toe (normally the hallux) is on the medial
    // side of the ball's mid-line; the right foot's medial side is +x'.
    const AxisResult r = footAxis(foot_world, FootSide::Right, o);
    const FootFrame frame(r.lm.footAxis, r.lm.P4, FootSide::Right);
    const double mid = 0.5 * (frame.local(r.lm.P1).x() + frame.local(r.lm.P2).x());
    const double toe = frame.local(r.lm.longestToeTip).x();
    const FootSide side = toe >= mid ? FootSide::Right : FootSide::Left;
    if (reason)
        *reason = tr("%1 foot: it stands across the platform's centre line (centroid x = %2 mm), "
                     "so the side was taken from the longest toe, %3 mm to the %4 of the ball's "
                     "mid-line")
                      .arg(footSideName(side), mm(x_mm), mm(std::abs(toe - mid)),
                           toe >= mid ? QStringLiteral("+X") : QStringLiteral("-X"));
    return side;
}

FootMeasurements measureFoot(const TriangleMesh& foot_world, const FootLandmarks& lm,
                             const MeasureOptions& o, core::Progress& progress) {
    // The sole was checked by detectLandmarks with its own tolerance; edited or stored
    // landmarks come with the mesh they were placed on.
    checkFootMesh(foot_world, LandmarkOptions{}, false);
    for (const Vector3d* p : {&lm.P1, &lm.P2, &lm.P3, &lm.P4, &lm.P5, &lm.P6, &lm.P7, &lm.P8,
                              &lm.longestToeTip, &lm.footAxis})
        if (!allFinite(*p))
            throw Error(
                tr("Foot measurement: a landmark has a non-finite coordinate. Detect "
                   "the landmarks again or place them on the mesh."));
    if (Vector2d(lm.footAxis.x(), lm.footAxis.z()).norm() < 1e-9)
        throw Error(
            tr("Foot measurement: the foot axis is vertical or zero. Detect the "
               "landmarks again."));
    FootMeasurements m;
    m.landmarks = lm;
    if (m.landmarks.soleOutline_xz.empty()) {  // e.g. landmarks read from measurements.json
        const Outline outline = soleOutline(foot_world, LandmarkOptions{}.outlineHeight_mm);
        std::vector<Vector2d> xz;
        for (const auto& p : outline.pts) xz.emplace_back(p.x(), p.z());
        m.landmarks.soleOutline_xz = convexHull2d(std::move(xz));
        std::reverse(m.landmarks.soleOutline_xz.begin(), m.landmarks.soleOutline_xz.end());
    }
    m.warnings = lm.warnings;
    const FootFrame frame(lm.footAxis, lm.P4, lm.side);

    // Step 4: eq. 11 and 12 in the foot frame.
    m.footLength_mm = std::abs(frame.local(lm.longestToeTip).z() - frame.local(lm.P4).z());
    m.footWidth_mm = std::abs(frame.local(lm.P2).x() - frame.local(lm.P1).x());
    {
        double lo = kInf, hi = -kInf;
        for (const auto& p : m.landmarks.soleOutline_xz) {
            const double x = frame.local(Vector3d(p.x(), 0, p.y())).x();
            lo = std::min(lo, x), hi = std::max(hi, x);
        }
        m.maxBreadth_mm = hi - lo;
    }
    // Step 5: the sole is on y = 0, so heights are y.
    m.metatarsusHeight_mm = lm.P5.y();
    m.tarsusHeight_mm = lm.P6.y();
    m.talusHeight_mm = lm.P7.y();

    // Step 6: ball girth in the plane P1 P2 P5.
    m.ballGirth =
        girthNear(foot_world, lm.P1, (lm.P2 - lm.P1).cross(lm.P5 - lm.P1), {lm.P1, lm.P2, lm.P5});
    // Step 8: short heel girth in the plane through P4 and P8 perpendicular to the foot
    // frame's YOZ plane, i.e. containing x'.
    m.shortHeelGirth =
        girthNear(foot_world, lm.P4, frame.across.cross(lm.P8 - lm.P4), {lm.P4, lm.P8});
    progress.throwIfCancelled();
    progress.report(0.05);
    // Step 7: instep girth.
    m.instepGirth = instepSearch(foot_world, m.landmarks, frame, o, progress, m.warnings);

    const std::pair<const GirthResult*, const char*> girths[] = {
        {&m.ballGirth, "ball girth (P1 P2 P5)"},
        {&m.instepGirth, "instep girth (P6)"},
        {&m.shortHeelGirth, "short heel girth (P4 P8)"}};
    for (const auto& [g, name] : girths)
        if (!g->valid)
            m.warnings << tr("%1: the plane cuts no closed loop of the mesh (hole or landmark off "
                             "the surface); the girth is not measured")
                              .arg(QString::fromLatin1(name));
    return m;
}

GirthResult girthOfSection(const TriangleMesh& mesh, const Eigen::Vector3d& planePoint_mm,
                           const Eigen::Vector3d& planeNormal, const Eigen::Vector3d& near_mm) {
    return girthNear(mesh, planePoint_mm, planeNormal, std::vector<Vector3d>{near_mm});
}

GirthResult girthOfSection(const TriangleMesh& mesh, const Eigen::Vector3d& planePoint_mm,
                           const Eigen::Vector3d& planeNormal,
                           const std::vector<Eigen::Vector3d>& near_mm, double maxLowest_mm) {
    return girthNear(mesh, planePoint_mm, planeNormal, near_mm, maxLowest_mm);
}

QString FootMeasurements::summary() const {
    auto girth = [](const GirthResult& g) {
        return g.valid ? mm(g.convex_mm) : QStringLiteral("-");
    };
    QString s = tr("%1 foot: L %2 mm, W %3 mm, girths (tape) ball %4, instep %5, short heel %6 "
                   "mm, heights H1 %7, H2 %8, H3 %9 mm")
                    .arg(footSideName(landmarks.side), mm(footLength_mm), mm(footWidth_mm),
                         girth(ballGirth), girth(instepGirth), girth(shortHeelGirth),
                         mm(metatarsusHeight_mm), mm(tarsusHeight_mm), mm(talusHeight_mm));
    if (!warnings.isEmpty())
        s += QCoreApplication::translate("Measurement", " (%n warning(s))", nullptr,
                                         int(warnings.size()));
    return s;
}

// ---------------------------------------------------------------------------------------------
// measurements.json

namespace {
// A girth's section plane (point in mm, unit normal; world frame), for drawing and for checks.
QJsonObject planeJson(const GirthResult& g) {
    return QJsonObject{{"point", toArray(g.planePoint_mm)}, {"normal", toArray(g.planeNormal)}};
}
}  // namespace

QJsonObject toJson(const FootMeasurements& m) {
    const FootLandmarks& l = m.landmarks;
    QJsonObject landmarks{
        {"P1", toArray(l.P1)},
        {"P2", toArray(l.P2)},
        {"P3", toArray(l.P3)},
        {"P4", toArray(l.P4)},
        {"P5", toArray(l.P5)},
        {"P6", toArray(l.P6)},
        {"P7", toArray(l.P7)},
        {"P8", toArray(l.P8)},
        {"pternion", toArray(l.P4)},
        {"longest_toe_tip", toArray(l.longestToeTip)},
        {"metatarsale_tibiale", toArray(l.P1)},
        {"metatarsale_fibulare", toArray(l.P2)},
        {"instep_point", toArray(l.P6)},
    };
    return QJsonObject{
        {"foot_length", m.footLength_mm},
        {"foot_width", m.footWidth_mm},
        {"ball_girth", m.ballGirth.convex_mm},
        {"instep_girth", m.instepGirth.convex_mm},
        {"short_heel_girth", m.shortHeelGirth.convex_mm},
        {"metatarsus_height", m.metatarsusHeight_mm},
        {"tarsus_height", m.tarsusHeight_mm},
        {"talus_height", m.talusHeight_mm},
        {"ball_girth_section_length", m.ballGirth.section_mm},
        {"instep_girth_section_length", m.instepGirth.section_mm},
        {"short_heel_girth_section_length", m.shortHeelGirth.section_mm},
        {"landmarks", landmarks},
        {"side", footSideName(l.side)},
        {"foot_axis_angle_deg", l.axisAngle_deg},
        {"foot_breadth_max", m.maxBreadth_mm},
        {"girth_planes",
         QJsonObject{{"ball_girth", planeJson(m.ballGirth)},
                     {"instep_girth", planeJson(m.instepGirth)},
                     {"short_heel_girth", planeJson(m.shortHeelGirth)}}},
        {"warnings", QJsonArray::fromStringList(m.warnings)},
    };
}

FootMeasurements fromJson(const QJsonObject& json) {
    auto missing = [](const QString& key, const char* what) {
        return Error(tr("measurements.json: key '%1' is missing or is not %2. Write the file "
                        "again from the foot measurement, or add the key.")
                         .arg(key, QString::fromLatin1(what)));
    };
    auto number = [&](const QJsonObject& o, const char* key) {
        const QJsonValue v = o.value(QLatin1String(key));
        if (!v.isDouble()) throw missing(QString::fromLatin1(key), "a number (mm)");
        return v.toDouble();
    };
    auto point = [&](const QJsonObject& o, const char* key) {
        const QJsonValue v = o.value(QLatin1String(key));
        const QJsonArray a = v.toArray();
        if (!v.isArray() || a.size() != 3 || !a[0].isDouble() || !a[1].isDouble() ||
            !a[2].isDouble())
            throw missing(QStringLiteral("landmarks.") + QLatin1String(key),
                          "an array [x, y, z] of numbers (mm)");
        return Vector3d(a[0].toDouble(), a[1].toDouble(), a[2].toDouble());
    };
    FootMeasurements m;
    m.footLength_mm = number(json, "foot_length");
    m.footWidth_mm = number(json, "foot_width");
    m.ballGirth.convex_mm = number(json, "ball_girth");
    m.instepGirth.convex_mm = number(json, "instep_girth");
    m.shortHeelGirth.convex_mm = number(json, "short_heel_girth");
    m.metatarsusHeight_mm = number(json, "metatarsus_height");
    m.tarsusHeight_mm = number(json, "tarsus_height");
    m.talusHeight_mm = number(json, "talus_height");
    m.ballGirth.section_mm = number(json, "ball_girth_section_length");
    m.instepGirth.section_mm = number(json, "instep_girth_section_length");
    m.shortHeelGirth.section_mm = number(json, "short_heel_girth_section_length");
    for (GirthResult* g : {&m.ballGirth, &m.instepGirth, &m.shortHeelGirth})
        g->valid = g->convex_mm > 0;
    if (!json.value(QLatin1String("landmarks")).isObject())
        throw missing(QStringLiteral("landmarks"), "an object");
    const QJsonObject lj = json.value(QLatin1String("landmarks")).toObject();
    FootLandmarks& l = m.landmarks;
    l.P1 = point(lj, "P1");
    l.P2 = point(lj, "P2");
    l.P3 = point(lj, "P3");
    l.P4 = point(lj, "P4");
    l.P5 = point(lj, "P5");
    l.P6 = point(lj, "P6");
    l.P7 = point(lj, "P7");
    l.P8 = point(lj, "P8");
    l.longestToeTip = point(lj, "longest_toe_tip");
    for (const char* alias :
         {"pternion", "metatarsale_tibiale", "metatarsale_fibulare", "instep_point"})
        point(lj, alias);
    if (json.contains(QLatin1String("side")))
        l.side = parseFootSide(json.value(QLatin1String("side")).toString());
    if (json.value(QLatin1String("foot_axis_angle_deg")).isDouble()) {
        l.axisAngle_deg = json.value(QLatin1String("foot_axis_angle_deg")).toDouble();
        l.footAxis =
            Vector3d(std::sin(l.axisAngle_deg * kDeg), 0, std::cos(l.axisAngle_deg * kDeg));
    } else {
        const Vector3d d(l.P3.x() - l.P4.x(), 0, l.P3.z() - l.P4.z());
        l.footAxis = d.norm() > 0 ? Vector3d(d.normalized()) : Vector3d(Vector3d::UnitZ());
        l.axisAngle_deg = std::atan2(l.footAxis.x(), l.footAxis.z()) / kDeg;
    }
    m.maxBreadth_mm = json.value(QLatin1String("foot_breadth_max")).toDouble();
    for (const auto& w : json.value(QLatin1String("warnings")).toArray())
        m.warnings << w.toString();
    l.warnings = m.warnings;
    return m;
}

}  // namespace pedis::measurement
