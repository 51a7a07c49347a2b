#include "simulation/colour/LineGrid.h"

#include <Eigen/Geometry>
#include <QJsonArray>
#include <cmath>

namespace pedis::simulation::colour {
namespace {

QJsonArray vec(const Eigen::Vector3d& v) { return QJsonArray{v.x(), v.y(), v.z()}; }
QJsonArray vec2(const Eigen::Vector2d& v) { return QJsonArray{v.x(), v.y()}; }
QJsonArray rgb(const std::array<int, 3>& c) { return QJsonArray{c[0], c[1], c[2]}; }

// Positions of the lines (and of the grid nodes) along one face axis: every `s` from the
// border, strictly inside the face (at least a quarter spacing from the far border).
std::vector<double> linePositions(double size, double s) {
    std::vector<double> out;
    for (int k = 1; k * s < size - 0.25 * s; ++k) out.push_back(k * s);
    return out;
}

void addQuad(geometry::TriangleMesh& mesh, std::vector<int>& triangleFace, int face,
             const LineGridFace& f, double a0, double a1, double b0, double b1) {
    const int base = int(mesh.vertices_mm.size());
    mesh.vertices_mm.push_back(f.at(a0, b0).cast<float>());
    mesh.vertices_mm.push_back(f.at(a1, b0).cast<float>());
    mesh.vertices_mm.push_back(f.at(a1, b1).cast<float>());
    mesh.vertices_mm.push_back(f.at(a0, b1).cast<float>());
    for (int i = 0; i < 4; ++i) mesh.normals.push_back(f.normal().cast<float>());
    mesh.triangles.emplace_back(base, base + 1, base + 2);  // counter-clockwise about the normal
    mesh.triangles.emplace_back(base, base + 2, base + 3);
    triangleFace.push_back(face);
    triangleFace.push_back(face);
}

}  // namespace

bool LineGridFace::inHole(double a, double b, double margin) const {
    if (holeMin_mm.x() > holeMax_mm.x() || holeMin_mm.y() > holeMax_mm.y()) return false;
    return a > holeMin_mm.x() - margin && a < holeMax_mm.x() + margin &&
           b > holeMin_mm.y() - margin && b < holeMax_mm.y() + margin;
}

bool LineGridPattern::onLine(int face, double a, double b) const {
    const LineGridFace& f = faces[std::size_t(face)];
    if (a < 0 || b < 0 || a > f.sizeA_mm || b > f.sizeB_mm) return false;
    const double half = 0.5 * lineWidth_mm;
    const auto near = [&](double x, double size) {
        const double k = std::round(x / spacing_mm);
        if (k < 1 || k * spacing_mm >= size - 0.25 * spacing_mm) return false;  // no border lines
        return std::abs(x - k * spacing_mm) <= half;
    };
    return near(a, f.sizeA_mm) || near(b, f.sizeB_mm);
}

LineGridPattern defaultLineGridPattern() {
    LineGridPattern p;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Eigen::Vector3d Y = Eigen::Vector3d::UnitY();
    const Eigen::Vector3d ex = R * Eigen::Vector3d::UnitX(), ez = R * Eigen::Vector3d::UnitZ();

    const auto addFace = [&](const QString& name, const Eigen::Vector3d& centre,
                             const Eigen::Vector3d& normal, const Eigen::Vector3d& axisA,
                             double sizeA, double sizeB) -> LineGridFace& {
        LineGridFace f;
        f.name = name;
        f.axisA = axisA.normalized();
        f.axisB = normal.normalized().cross(f.axisA);
        f.sizeA_mm = sizeA;
        f.sizeB_mm = sizeB;
        f.origin_mm = centre - 0.5 * sizeA * f.axisA - 0.5 * sizeB * f.axisB;
        p.faces.push_back(f);
        return p.faces.back();
    };
    // Upper box: 200 x 120 x 200 mm, y in [50, 170].
    const Eigen::Vector3d upper(0, 110, 0), base(0, 25, 0);
    const Eigen::Vector3d sides[4] = {ex, ez, -ex, -ez};
    addFace("upper_top", {0, 170, 0}, Y, ex, 200, 200);
    for (int i = 0; i < 4; ++i)
        addFace(QStringLiteral("upper_side_%1").arg(i + 1), upper + 100 * sides[i], sides[i],
                Y.cross(sides[i]), 200, 120);
    LineGridFace& under = addFace("upper_underside", {0, 50, 0}, -Y, ex, 200, 200);
    under.holeMin_mm = {50, 50};  // covered by the base's top
    under.holeMax_mm = {150, 150};
    // Base box: 100 x 50 x 100 mm, y in [0, 50] (its top is glued under the upper box).
    addFace("base_bottom", {0, 0, 0}, -Y, ex, 100, 100);
    for (int i = 0; i < 4; ++i)
        addFace(QStringLiteral("base_side_%1").arg(i + 1), base + 50 * sides[i], sides[i],
                Y.cross(sides[i]), 100, 50);

    for (int fi = 0; fi < int(p.faces.size()); ++fi) {
        const LineGridFace& f = p.faces[std::size_t(fi)];
        if (f.holeMin_mm.x() <= f.holeMax_mm.x()) {
            const double a0 = f.holeMin_mm.x(), a1 = f.holeMax_mm.x();
            const double b0 = f.holeMin_mm.y(), b1 = f.holeMax_mm.y();
            addQuad(p.mesh, p.triangleFace, fi, f, 0, f.sizeA_mm, 0, b0);
            addQuad(p.mesh, p.triangleFace, fi, f, 0, f.sizeA_mm, b1, f.sizeB_mm);
            addQuad(p.mesh, p.triangleFace, fi, f, 0, a0, b0, b1);
            addQuad(p.mesh, p.triangleFace, fi, f, a1, f.sizeA_mm, b0, b1);
        } else {
            addQuad(p.mesh, p.triangleFace, fi, f, 0, f.sizeA_mm, 0, f.sizeB_mm);
        }
        for (double b : linePositions(f.sizeB_mm, p.spacing_mm))
            for (double a : linePositions(f.sizeA_mm, p.spacing_mm)) {
                if (f.inHole(a, b, 8.0)) continue;
                LineGridPoint pt;
                pt.id = int(p.points.size());
                pt.face = fi;
                pt.face_mm = {a, b};
                pt.world_mm = f.at(a, b);
                p.points.push_back(pt);
            }
    }
    return p;
}

std::vector<GridObservation> visibleIntersections(const LineGridPattern& pattern,
                                                  const geometry::Camera& camera,
                                                  const render::RasterFrame& frame,
                                                  const VisibilityOptions& o) {
    std::vector<GridObservation> out;
    const Eigen::Matrix<double, 3, 4> P = camera.projectionMatrix();
    const Eigen::Vector3d C = camera.T_world_camera.translation();
    const Eigen::Isometry3d T_camera_world = camera.T_world_camera.inverse();
    const Eigen::Matrix3d R_world_camera = camera.T_world_camera.rotation();
    const auto& K = camera.intrinsics;
    for (const LineGridPoint& pt : pattern.points) {
        const LineGridFace& face = pattern.faces[std::size_t(pt.face)];
        const Eigen::Vector3d n = face.normal();
        const Eigen::Vector3d toCamera = C - pt.world_mm;
        if (n.dot(toCamera) < o.minCosine * toCamera.norm()) continue;
        if ((T_camera_world * pt.world_mm).z() <= 0) continue;
        const Eigen::Vector2d uv = (P * pt.world_mm.homogeneous()).hnormalized();
        const int m = o.borderMargin_px;
        if (uv.x() < m || uv.y() < m || uv.x() > K.width - 1 - m || uv.y() > K.height - 1 - m)
            continue;
        const int iu = int(std::lround(uv.x())), iv = int(std::lround(uv.y()));
        bool clear = true;
        const int r = o.clearRadius_px;
        for (int dv = -r; dv <= r && clear; ++dv)
            for (int du = -r; du <= r && clear; ++du) {
                if (du * du + dv * dv > r * r) continue;
                const int x = iu + du, y = iv + dv;
                if (x < 0 || y < 0 || x >= frame.width || y >= frame.height) {
                    clear = false;
                    break;
                }
                const int t = frame.triangle[frame.index(x, y)];
                clear = t >= 0 && pattern.triangleFace[std::size_t(t)] == pt.face;
            }
        if (!clear) continue;
        // The z-buffer holds the face itself at this pixel: compare with the plane's depth
        // along the pixel's ray.
        const Eigen::Vector3d ray = R_world_camera * Eigen::Vector3d((iu - K.cx) / K.fx, (iv - K.cy) / K.fy, 1);
        const double s = n.dot(face.origin_mm - C) / n.dot(ray);  // ray has unit camera z
        if (std::abs(float(s) - frame.depthAt(iu, iv)) > o.depthTolerance_mm) continue;
        out.push_back({pt.id, uv});
    }
    return out;
}

QJsonObject toJson(const LineGridPattern& p) {
    QJsonArray faces, points;
    for (const LineGridFace& f : p.faces) {
        QJsonObject o{{"name", f.name},
                      {"origin_mm", vec(f.origin_mm)},
                      {"axis_a", vec(f.axisA)},
                      {"axis_b", vec(f.axisB)},
                      {"normal", vec(f.normal())},
                      {"size_a_mm", f.sizeA_mm},
                      {"size_b_mm", f.sizeB_mm}};
        if (f.holeMin_mm.x() <= f.holeMax_mm.x())
            o["hidden_part_mm"] = QJsonObject{{"min", vec2(f.holeMin_mm)}, {"max", vec2(f.holeMax_mm)}};
        faces.append(o);
    }
    for (const LineGridPoint& pt : p.points)
        points.append(QJsonObject{{"id", pt.id},
                                  {"face", p.faces[std::size_t(pt.face)].name},
                                  {"face_mm", vec2(pt.face_mm)},
                                  {"world_mm", vec(pt.world_mm)}});
    return QJsonObject{
        {"description",
         "Two stacked boxes turned 45 degrees about Y: base 100 x 50 x 100 mm on the glass "
         "(y 0-50), upper 200 x 120 x 200 mm (y 50-170). White faces, dark lines parallel to "
         "the face edges; points are the line intersections (world mm). A face point is "
         "origin + a * axis_a + b * axis_b; axis_a x axis_b is the outward normal."},
        {"spacing_mm", p.spacing_mm},
        {"line_width_mm", p.lineWidth_mm},
        {"paper_srgb", rgb(p.paperSrgb)},
        {"ink_srgb", rgb(p.inkSrgb)},
        {"faces", faces},
        {"points", points},
    };
}

}  // namespace pedis::simulation::colour
