#pragma once
// Test feet for the colour rig (world mm): two closed foot-sized ellipsoids with flat soles on
// y = 0, 104 mm apart, optionally with lower legs rising far above the cameras; and the image
// helpers the suites share.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "TestMeshes.h"
#include "simulation/colour/ColourRender.h"
#include "segmentation/Hsi.h"

namespace pedis::test {

/// Area-weighted vertex normals (outward for counter-clockwise triangles).
inline void computeVertexNormals(geometry::TriangleMesh& m) {
    m.normals.assign(m.vertices_mm.size(), Eigen::Vector3f::Zero());
    for (const auto& t : m.triangles) {
        const Eigen::Vector3f n = (m.vertices_mm[t[1]] - m.vertices_mm[t[0]])
                                      .cross(m.vertices_mm[t[2]] - m.vertices_mm[t[0]]);
        for (int k = 0; k < 3; ++k) m.normals[t[k]] += n;
    }
    for (auto& n : m.normals) n.normalize();
}

inline void append(geometry::TriangleMesh& into, const geometry::TriangleMesh& m) {
    const int base = int(into.vertices_mm.size());
    into.vertices_mm.insert(into.vertices_mm.end(), m.vertices_mm.begin(), m.vertices_mm.end());
    into.normals.insert(into.normals.end(), m.normals.begin(), m.normals.end());
    for (const auto& t : m.triangles) into.triangles.emplace_back(t + Eigen::Vector3i::Constant(base));
}

/// A foot-sized ellipsoid (96 x 80 x 260 mm) centred on x = cx, its bottom flattened on y = 0.
inline geometry::TriangleMesh ellipsoidFoot(float cx) {
    geometry::TriangleMesh m = sphere(1.0f, {0, 0, 0}, 48, 96);
    for (auto& v : m.vertices_mm)
        v = Eigen::Vector3f(cx + 48 * v.x(), std::max(0.0f, 20 + 60 * v.y()), 130 * v.z());
    m.colors.clear();
    computeVertexNormals(m);
    return m;
}

/// A closed vertical cylinder (radius r, y from y0 to y1) on (x, z).
inline geometry::TriangleMesh cylinder(float x, float z, float r, float y0, float y1, int n = 48) {
    geometry::TriangleMesh m;
    for (int i = 0; i < n; ++i) {
        const double a = 2 * M_PI * i / n;
        const float px = x + r * float(std::cos(a)), pz = z + r * float(std::sin(a));
        m.vertices_mm.emplace_back(px, y0, pz);
        m.vertices_mm.emplace_back(px, y1, pz);
    }
    const int bottom = int(m.vertices_mm.size()), top = bottom + 1;
    m.vertices_mm.emplace_back(x, y0, z);
    m.vertices_mm.emplace_back(x, y1, z);
    for (int i = 0; i < n; ++i) {
        const int j = (i + 1) % n;
        m.triangles.emplace_back(2 * i, 2 * i + 1, 2 * j);  // outward: (i,bottom),(i,top),(j,bottom)
        m.triangles.emplace_back(2 * j, 2 * i + 1, 2 * j + 1);
        m.triangles.emplace_back(bottom, 2 * i, 2 * j);
        m.triangles.emplace_back(top, 2 * j + 1, 2 * i + 1);
    }
    computeVertexNormals(m);
    return m;
}

struct TestFeet {
    geometry::TriangleMesh both;  ///< left foot triangles first, then the right foot (then legs)
    int leftTriangles = 0, footTriangles = 0;
};

/// Left foot on +X, right foot on -X (centres at x = +-100 mm, medial borders 104 mm apart).
inline TestFeet testFeet(bool withLegs = false) {
    TestFeet f;
    const auto left = ellipsoidFoot(100), right = ellipsoidFoot(-100);
    append(f.both, left);
    f.leftTriangles = int(f.both.triangles.size());
    append(f.both, right);
    f.footTriangles = int(f.both.triangles.size());
    if (withLegs) {  // lower legs from inside the ankles up to 1.2 m
        append(f.both, cylinder(100, -60, 38, 50, 1200));
        append(f.both, cylinder(-100, -60, 38, 50, 1200));
    }
    return f;
}

/// The R G B values of pixel (u, v) of a 3-channel image.
inline const std::uint8_t* rgbAt(const io::RgbImage& img, int u, int v) {
    return img.pixels.data() + (std::size_t(v) * std::size_t(img.width) + std::size_t(u)) * 3;
}

/// True where every pixel within `r` (square) has the same mask value as the centre: away
/// from the silhouette boundary, where blur mixes foot and background.
inline std::vector<bool> interior(const io::GrayImage& m, int r) {
    std::vector<bool> out(m.pixels.size(), false);
    for (int v = r; v < m.height - r; ++v)
        for (int u = r; u < m.width - r; ++u) {
            const std::uint8_t c = m.at(u, v);
            bool same = true;
            for (int dv = -r; dv <= r && same; ++dv)
                for (int du = -r; du <= r && same; ++du) same = m.at(u + du, v + dv) == c;
            out[std::size_t(v) * m.width + u] = same;
        }
    return out;
}

/// Which image borders the mask touches: top, bottom, left, right.
struct Borders {
    bool top = false, bottom = false, left = false, right = false;
    bool any() const { return top || bottom || left || right; }
};
inline Borders touchedBorders(const io::GrayImage& m) {
    Borders b;
    for (int u = 0; u < m.width; ++u) {
        b.top |= m.at(u, 0) != 0;
        b.bottom |= m.at(u, m.height - 1) != 0;
    }
    for (int v = 0; v < m.height; ++v) {
        b.left |= m.at(0, v) != 0;
        b.right |= m.at(m.width - 1, v) != 0;
    }
    return b;
}

/// Smallest distance (px) from the mask's pixels to the image border; -1 for an empty mask.
inline int borderClearance(const io::GrayImage& m) {
    int best = -1;
    for (int v = 0; v < m.height; ++v)
        for (int u = 0; u < m.width; ++u)
            if (m.at(u, v)) {
                const int d = std::min({u, v, m.width - 1 - u, m.height - 1 - v});
                best = best < 0 ? d : std::min(best, d);
            }
    return best;
}

}  // namespace pedis::test
