#pragma once
// Analytic "feet" for the measurement tests, built in the world frame of the rig (mm, Y up,
// Z heel to toe, X = Y x Z towards the subject's left, sole on y = 0). Each shape is a RIGHT
// foot (medial side towards +X) unless mirrored with mirrorX().
#include <Eigen/Geometry>
#include <QFile>
#include <QString>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <vector>

#include "geometry/Mesh.h"
#include "io/MeshIO.h"

namespace pedis::test {

/// Signed volume (mm³): positive when the triangles face outwards.
inline double signedVolume(const geometry::TriangleMesh& m) {
    double v6 = 0;
    for (const auto& t : m.triangles)
        v6 += m.vertices_mm[t[0]].cast<double>().dot(
            m.vertices_mm[t[1]].cast<double>().cross(m.vertices_mm[t[2]].cast<double>()));
    return v6 / 6.0;
}

inline void flipWinding(geometry::TriangleMesh& m) {
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
}

inline void makeOutward(geometry::TriangleMesh& m) {
    if (signedVolume(m) < 0) flipWinding(m);
}

/// Closed prism: `footprint` (x, z) polygon, star-shaped about its vertex mean, extruded from
/// y = 0 to y = height_mm.
inline geometry::TriangleMesh prism(const std::vector<Eigen::Vector2d>& footprint,
                                    double height_mm) {
    geometry::TriangleMesh m;
    const int n = int(footprint.size());
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (const auto& p : footprint) c += p;
    c /= n;
    for (double y : {0.0, height_mm})
        for (const auto& p : footprint)
            m.vertices_mm.emplace_back(float(p.x()), float(y), float(p.y()));
    const int cb = int(m.vertices_mm.size());
    m.vertices_mm.emplace_back(float(c.x()), 0.f, float(c.y()));
    m.vertices_mm.emplace_back(float(c.x()), float(height_mm), float(c.y()));
    for (int i = 0; i < n; ++i) {
        const int j = (i + 1) % n;
        m.triangles.emplace_back(i, j, n + j);
        m.triangles.emplace_back(i, n + j, n + i);
        m.triangles.emplace_back(cb, j, i);
        m.triangles.emplace_back(cb + 1, n + i, n + j);
    }
    makeOutward(m);
    return m;
}

/// Vertical elliptic cylinder: semi-axes a_mm along X and b_mm along Z, centred at (0, z0),
/// `segments` around.
inline geometry::TriangleMesh ellipticCylinder(double a_mm, double b_mm, double height_mm,
                                               int segments, double z0_mm = 0) {
    std::vector<Eigen::Vector2d> fp;
    for (int i = 0; i < segments; ++i) {
        const double t = 2 * M_PI * i / segments;
        fp.emplace_back(a_mm * std::cos(t), z0_mm + b_mm * std::sin(t));
    }
    return prism(fp, height_mm);
}

/// Ramanujan's second approximation of an ellipse's perimeter (relative error ~ h^5 / 10^4).
inline double ramanujanPerimeter(double a, double b) {
    const double h = std::pow((a - b) / (a + b), 2);
    return M_PI * (a + b) * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h)));
}

/// A lofted foot of length L_mm from z = 0 (heel) to z = L_mm (toes), a RIGHT foot: at each
/// station the cross-section is a half-ellipse over [lateral(s), medial(s)] (x, mm) of height
/// height(s) (mm) standing on y = 0, where s = z / L. Flat caps close heel and toes.
struct LoftProfile {
    std::function<double(double)> medial, lateral, height;
};

inline LoftProfile footLikeProfile() {
    auto bump = [](double s, double c, double w) { return std::exp(-std::pow((s - c) / w, 2)); };
    auto ramp = [](double s, double from, double width) {
        const double t = std::max(0.0, (s - from) / width);
        return t * t;
    };
    // Round heel: the half-width shrinks like a circle towards s = 0 (to 20 % at the cap).
    auto heel = [](double s) {
        const double t = std::max(0.0, 1 - s / 0.12);
        return std::max(0.2, std::sqrt(1 - t * t));
    };
    LoftProfile p;
    // Ball: medial prominence near 70 % of the length, lateral near 63 %; toes taper.
    auto medial = [=](double s) {
        return 18 + 22 * bump(s, 0.70, 0.40) - 14 * ramp(s, 0.85, 0.15);
    };
    auto lateral = [=](double s) {
        return -(18 + 34 * bump(s, 0.63, 0.40) - 30 * ramp(s, 0.80, 0.20));
    };
    p.medial = [=](double s) {
        const double c = 0.5 * (medial(s) + lateral(s));
        return c + heel(s) * (medial(s) - c);
    };
    p.lateral = [=](double s) {
        const double c = 0.5 * (medial(s) + lateral(s));
        return c + heel(s) * (lateral(s) - c);
    };
    // Dorsum: rises gently towards the heel, then steeply up the "leg".
    p.height = [](double s) { return 22 + 48 * (1 - s) + 60 * std::exp(-s / 0.06); };
    return p;
}

/// footLikeProfile() with a hump of `hump_mm` on the instep at 55 % of the length: planes
/// through its top that slope down to the floor far away leave the dorsum and cut a cap.
inline LoftProfile humpedProfile(double hump_mm) {
    LoftProfile p = footLikeProfile();
    const auto base = p.height;
    p.height = [=](double s) {
        return base(s) + hump_mm * std::exp(-std::pow((s - 0.55) / 0.05, 2));
    };
    return p;
}

inline geometry::TriangleMesh loftFoot(double L_mm, const LoftProfile& p, int stations = 130,
                                       int arcPoints = 48, int chordPoints = 16) {
    geometry::TriangleMesh m;
    const int ring = arcPoints + chordPoints;
    for (int k = 0; k <= stations; ++k) {
        const double s = double(k) / stations, z = s * L_mm;
        const double xm = p.medial(s), xl = p.lateral(s), h = p.height(s);
        const double xc = 0.5 * (xm + xl), hw = 0.5 * (xm - xl);
        for (int j = 0; j < arcPoints; ++j) {  // medial bottom, over the top, to lateral bottom
            const double psi = M_PI * j / (arcPoints - 1);
            m.vertices_mm.emplace_back(float(xc + hw * std::cos(psi)), float(h * std::sin(psi)),
                                       float(z));
        }
        for (int j = 1; j <= chordPoints; ++j) {  // along the sole, lateral to medial
            const double t = double(j) / (chordPoints + 1);
            m.vertices_mm.emplace_back(float(xl + t * (xm - xl)), 0.f, float(z));
        }
    }
    auto id = [&](int k, int j) { return k * ring + (j % ring); };
    for (int k = 0; k < stations; ++k)
        for (int j = 0; j < ring; ++j) {
            m.triangles.emplace_back(id(k, j), id(k + 1, j), id(k + 1, j + 1));
            m.triangles.emplace_back(id(k, j), id(k + 1, j + 1), id(k, j + 1));
        }
    for (int k : {0, stations}) {  // caps: fan from the ring's centroid
        Eigen::Vector3f c = Eigen::Vector3f::Zero();
        for (int j = 0; j < ring; ++j) c += m.vertices_mm[id(k, j)];
        c /= float(ring);
        const int ci = int(m.vertices_mm.size());
        m.vertices_mm.push_back(c);
        for (int j = 0; j < ring; ++j)  // same (inward) orientation as the sides
            if (k == 0)
                m.triangles.emplace_back(ci, id(k, j), id(k, j + 1));
            else
                m.triangles.emplace_back(ci, id(k, j + 1), id(k, j));
    }
    makeOutward(m);
    return m;
}

/// Turns the mesh by angle_deg about +Y (toes towards +X for a positive angle), then moves it.
inline geometry::TriangleMesh rotatedY(geometry::TriangleMesh m, double angle_deg,
                                       const Eigen::Vector3d& shift_mm = Eigen::Vector3d::Zero()) {
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(angle_deg * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
    for (auto& v : m.vertices_mm) v = (R * v.cast<double>() + shift_mm).cast<float>();
    return m;
}

/// Mirror image in the plane x = 0 (a right foot becomes a left foot), still facing outwards.
inline geometry::TriangleMesh mirrorX(geometry::TriangleMesh m) {
    for (auto& v : m.vertices_mm) v.x() = -v.x();
    flipWinding(m);
    return m;
}

/// Splits every triangle into four at its edge midpoints.
inline geometry::TriangleMesh subdivide(const geometry::TriangleMesh& m) {
    geometry::TriangleMesh out;
    out.vertices_mm = m.vertices_mm;
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
        const auto key = std::minmax(a, b);
        auto [it, inserted] = mid.try_emplace(key, int(out.vertices_mm.size()));
        if (inserted) out.vertices_mm.push_back(0.5f * (m.vertices_mm[a] + m.vertices_mm[b]));
        return it->second;
    };
    for (const auto& t : m.triangles) {
        const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
        out.triangles.emplace_back(t[0], ab, ca);
        out.triangles.emplace_back(ab, t[1], bc);
        out.triangles.emplace_back(ca, bc, t[2]);
        out.triangles.emplace_back(ab, bc, ca);
    }
    return out;
}

/// The benchmarks' foot of about 200k triangles: `sharedAverageFootStl` (the shared average
/// foot, turned into the rig's frame) subdivided twice, or a lofted foot when that file is
/// absent. `what` says which.
inline geometry::TriangleMesh benchmarkFoot(const QString& sharedAverageFootStl, QString* what) {
    if (QFile::exists(sharedAverageFootStl)) {
        geometry::TriangleMesh foot = io::readMesh(sharedAverageFootStl);
        for (auto& v : foot.vertices_mm) v = Eigen::Vector3f(-v.x(), v.z(), v.y());
        *what = QStringLiteral("average foot subdivided twice");
        return subdivide(subdivide(foot));
    }
    *what = QStringLiteral("lofted foot (no shared data)");
    return loftFoot(260, footLikeProfile(), 800, 112, 16);
}

}  // namespace pedis::test
