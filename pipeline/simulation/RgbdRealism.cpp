#include "simulation/RgbdRealism.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QtEndian>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "geometry/MeshBuilders.h"
#include "simulation/Random.h"

namespace pedis::simulation {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;
using Eigen::Vector3f;

// Streams of the scene draws (signedUnit(seed, stream)): one block per purpose.
enum Stream : std::uint64_t { kYaw = 100, kGap = 110, kOffset = 120, kObjects = 200, kSway = 1000 };

double between(double lo, double hi, double u) { return lo + (hi - lo) * 0.5 * (u + 1); }  // u in [-1, 1]

void transform(geometry::TriangleMesh& m, const Isometry3d& T) {
    const Eigen::Matrix3f R = T.linear().cast<float>();
    const Vector3f t = T.translation().cast<float>();
    for (auto& v : m.vertices_mm) v = R * v + t;
    for (auto& n : m.normals) n = R * n;
}

Isometry3d yawAbout(const Vector3d& centre, double yaw_deg) {
    Isometry3d T = Isometry3d::Identity();
    T.translate(centre);
    T.rotate(Eigen::AngleAxisd(yaw_deg * M_PI / 180, Vector3d::UnitY()));
    T.translate(-centre);
    return T;
}

// Horizontal centre of a mesh's bounding box, on the floor.
Vector3d floorCentre(const geometry::TriangleMesh& m) {
    Vector3f lo = Vector3f::Constant(1e9f), hi = Vector3f::Constant(-1e9f);
    for (const auto& v : m.vertices_mm) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    return Vector3d(0.5 * (lo.x() + hi.x()), 0, 0.5 * (lo.z() + hi.z()));
}

// A leg continuing the ankle of `foot` (world mm) from just below its cut up to `top_mm`: rings
// whose outline is the ankle's own (polar radius per direction, +0.2 mm so that the cut cap is
// covered), widening to the calf (x1.6 at 60 %) and narrowing to x1.3 at the knee.
geometry::TriangleMesh legOver(const geometry::TriangleMesh& foot, double top_mm) {
    float cut = -1e9f;
    for (const auto& v : foot.vertices_mm) cut = std::max(cut, v.y());
    if (top_mm < cut + 20)
        throw Error(QStringLiteral("leg_height_mm %1 is not above the foot's ankle cut at %2 mm; give at least %3 mm, or 0 for no legs")
                        .arg(top_mm)
                        .arg(double(cut), 0, 'f', 0)
                        .arg(std::ceil(cut + 20)));
    constexpr int kSectors = 48;
    Eigen::Vector2d c(0, 0);
    int count = 0;
    for (const auto& v : foot.vertices_mm)
        if (v.y() > cut - 6 && v.y() < cut - 1) c += Eigen::Vector2d(v.x(), v.z()), ++count;
    if (count < 8) throw Error(QStringLiteral("foot phantom: no ankle wall below its cut to continue as a leg"));
    c /= count;
    std::vector<double> radius(kSectors, 0);
    for (const auto& v : foot.vertices_mm) {
        if (!(v.y() > cut - 6 && v.y() < cut - 1)) continue;
        const Eigen::Vector2d d = Eigen::Vector2d(v.x(), v.z()) - c;
        const int k = int(std::floor((std::atan2(d.y(), d.x()) + M_PI) / (2 * M_PI) * kSectors)) % kSectors;
        radius[std::size_t(k)] = std::max(radius[std::size_t(k)], d.norm());
    }
    for (int pass = 0; pass < kSectors; ++pass)  // sectors without a vertex take a neighbour's
        for (int k = 0; k < kSectors; ++k)
            if (radius[std::size_t(k)] == 0) radius[std::size_t(k)] = radius[std::size_t((k + 1) % kSectors)];
    geometry::TriangleMesh leg;
    std::vector<double> ys{cut - 5.0};
    const int rings = std::max(2, int(std::ceil((top_mm - cut) / 10)));
    for (int j = 0; j <= rings; ++j) ys.push_back(cut + (top_mm - cut) * j / rings);
    for (const double y : ys) {
        const double t = std::clamp((y - cut) / (top_mm - cut), 0.0, 1.0);
        const double s = 1 + 0.6 * std::sin(M_PI * t / 1.2);
        for (int k = 0; k < kSectors; ++k) {
            const double a = -M_PI + 2 * M_PI * (k + 0.5) / kSectors;
            const double r = s * (radius[std::size_t(k)] + 0.2);
            leg.vertices_mm.emplace_back(float(c.x() + r * std::cos(a)), float(y), float(c.y() + r * std::sin(a)));
        }
    }
    const int nRings = int(ys.size());
    for (int j = 0; j + 1 < nRings; ++j)
        for (int k = 0; k < kSectors; ++k) {
            const int a = j * kSectors + k, b = j * kSectors + (k + 1) % kSectors;
            const int a2 = a + kSectors, b2 = b + kSectors;
            leg.triangles.emplace_back(a, a2, b);  // outward (see the winding of the rings)
            leg.triangles.emplace_back(b, a2, b2);
        }
    const int centre = int(leg.vertices_mm.size());
    leg.vertices_mm.emplace_back(float(c.x()), float(top_mm), float(c.y()));
    for (int k = 0; k < kSectors; ++k)
        leg.triangles.emplace_back(centre, (nRings - 1) * kSectors + (k + 1) % kSectors, (nRings - 1) * kSectors + k);
    return leg;
}

// A flat, upward-facing grid on y = `y` over [x0, x1] x [z0, z1] in `tile` mm squares (small
// triangles: the rasteriser drops a triangle with a vertex behind the camera).
geometry::TriangleMesh floorGrid(double x0, double x1, double z0, double z1, double tile) {
    geometry::TriangleMesh m;
    const int nx = int(std::ceil((x1 - x0) / tile)), nz = int(std::ceil((z1 - z0) / tile));
    for (int j = 0; j <= nz; ++j)
        for (int i = 0; i <= nx; ++i)
            m.vertices_mm.emplace_back(float(x0 + (x1 - x0) * i / nx), 0.f, float(z0 + (z1 - z0) * j / nz));
    for (int j = 0; j < nz; ++j)
        for (int i = 0; i < nx; ++i) {
            const int a = j * (nx + 1) + i, b = a + 1, c = a + nx + 1, d = c + 1;
            m.triangles.emplace_back(a, c, b);  // normal +Y
            m.triangles.emplace_back(b, c, d);
        }
    return m;
}

// A vertical wall facing +Z at z = `z` over [x0, x1] x [0, height], in tiles.
geometry::TriangleMesh wall(double x0, double x1, double height, double z, double tile) {
    geometry::TriangleMesh m = floorGrid(x0, x1, 0, height, tile);
    for (auto& v : m.vertices_mm) v = Vector3f(v.x(), v.z(), float(z));  // (x, 0, h) -> (x, h, z)
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
    return m;
}

// An upright cylinder of radius r and height h on the floor at (x, z), 32 sides, closed on top.
geometry::TriangleMesh cylinder(double x, double z, double r, double h) {
    geometry::TriangleMesh m;
    constexpr int n = 32;
    const int rings = std::max(1, int(std::ceil(h / 50)));
    for (int j = 0; j <= rings; ++j)
        for (int k = 0; k < n; ++k) {
            const double a = 2 * M_PI * k / n;
            m.vertices_mm.emplace_back(float(x + r * std::cos(a)), float(h * j / rings), float(z + r * std::sin(a)));
        }
    for (int j = 0; j < rings; ++j)
        for (int k = 0; k < n; ++k) {
            const int a = j * n + k, b = j * n + (k + 1) % n;
            m.triangles.emplace_back(a, a + n, b);
            m.triangles.emplace_back(b, a + n, b + n);
        }
    const int top = int(m.vertices_mm.size());
    m.vertices_mm.emplace_back(float(x), float(h), float(z));
    for (int k = 0; k < n; ++k) m.triangles.emplace_back(top, rings * n + (k + 1) % n, rings * n + k);
    return m;
}

QJsonArray matrixJson(const Isometry3d& T) {
    QJsonArray rows;
    for (int r = 0; r < 4; ++r) rows.append(QJsonArray{T(r, 0), T(r, 1), T(r, 2), T(r, 3)});
    return rows;
}
QJsonArray vecJson(const Vector3d& v) { return QJsonArray{v.x(), v.y(), v.z()}; }

}  // namespace

bool RgbdRealism::any() const {
    const RgbdRealism none;
    return rig != none.rig || poseErrorMax_mm > 0 || poseErrorMax_deg > 0 || footYawMax_deg > 0 ||
           feetGapMax_mm > 0 || stanceOffsetMax_mm > 0 || legHeight_mm > 0 || backgroundObjects > 0 ||
           backdrop || swayMax_mm > 0 || sensor.any();
}

void applyRealismPreset(const QString& name, RgbdRealism& r, RgbdNoiseModel& noise) {
    if (name == QLatin1String("none")) {
        r = RgbdRealism{};
        noise = RgbdNoiseModel{};
        return;
    }
    if (name != QLatin1String("d435"))
        throw Error(QStringLiteral("unknown realism '%1'; choose none or d435").arg(name));
    r = RgbdRealism{};
    r.rig = QStringLiteral("turntable8");
    r.poseErrorMin_mm = 10, r.poseErrorMax_mm = 30;  // issue 19: "10-20 mm and a few degrees off"
    r.poseErrorMin_deg = 3, r.poseErrorMax_deg = 10;
    r.footYawMax_deg = 25;
    // 0-150 mm apart in the issue; 15 mm at least, since feet that touch are a bad input the
    // pipeline must refuse (issue 19, the bad-input matrix), not a realistic capture.
    r.feetGapMin_mm = 15, r.feetGapMax_mm = 150;
    r.stanceOffsetMax_mm = 50;
    r.legHeight_mm = 450;  // up to the knee
    r.backgroundObjects = 4;
    r.backdrop = true;
    r.swayMax_mm = 5;
    r.sensor.depthSigmaAt1m_mm = 10;  // D435: RMS about 1 % of the depth at 1 m (2 % at 2 m)
    r.sensor.disparitySubpixel_px = 0.08;
    r.sensor.stereoBaseline_mm = 50;
    r.sensor.stereoFocal_px = 0;  // the depth stream's own fx (447 px at 848 x 480, 87° HFOV)
    r.sensor.speckleHolesPer100kPixels = 3;
    r.sensor.speckleHoleRadius_px = 4;
    r.sensor.multipath_mm = 3;
    r.sensor.multipathDecay_mm = 10;
    noise = RgbdNoiseModel{};
    noise.maxRange_mm = 3000;        // the floor and the backdrop are far
    noise.reflectionHeight_mm = 0;   // a floor, not the rig's glossy mat
}

RgbdRig realismRig(const RgbdRealism& r) {
    return r.turntable() ? turntableRig(r.turntableWidth_px, r.turntableHeight_px, r.turntableRadius_mm,
                                        r.turntableCameraHeight_mm)
                         : defaultRgbdRig();
}

double feetGapAlongX(const geometry::TriangleMesh& left, const geometry::TriangleMesh& right) {
    std::map<int, float> rightMax, leftMin;  // per 1 mm Z slice
    for (const auto& v : right.vertices_mm) {
        const int k = int(std::floor(v.z()));
        auto it = rightMax.find(k);
        if (it == rightMax.end()) rightMax.emplace(k, v.x());
        else it->second = std::max(it->second, v.x());
    }
    for (const auto& v : left.vertices_mm) {
        const int k = int(std::floor(v.z()));
        auto it = leftMin.find(k);
        if (it == leftMin.end()) leftMin.emplace(k, v.x());
        else it->second = std::min(it->second, v.x());
    }
    double gap = std::numeric_limits<double>::infinity();
    for (const auto& [k, x] : rightMax) {
        const auto it = leftMin.find(k);
        if (it != leftMin.end()) gap = std::min(gap, double(it->second - x));
    }
    return gap;
}

RealisticScene makeRealisticScene(const measurement::FootPair& canonical, const RgbdRealism& r, int views,
                                  std::uint64_t seed) {
    RealisticScene s;
    s.feet = canonical;
    const double gapCanonical = feetGapAlongX(canonical.left, canonical.right);
    const auto u = [&](std::uint64_t stream) { return signedUnit(seed, stream); };
    // Yaw of each foot about its own centre: uniform ±max, independent (0: left, 1: right).
    Isometry3d T[2] = {Isometry3d::Identity(), Isometry3d::Identity()};
    geometry::TriangleMesh* mesh[2] = {&s.feet.left, &s.feet.right};
    for (int f = 0; f < 2; ++f) {
        s.yaw_deg[f] = r.footYawMax_deg * u(kYaw + std::uint64_t(f));
        T[f] = yawAbout(floorCentre(*mesh[f]), s.yaw_deg[f]);
        transform(*mesh[f], T[f]);
    }
    // The gap: both feet moved apart (or together) symmetrically along X until it is met.
    const double gap0 = feetGapAlongX(s.feet.left, s.feet.right);
    if (!std::isfinite(gap0))
        throw Error(QStringLiteral("simulator: the two feet share no Z slice; they cannot stand side by side"));
    // Without a gap range the phantom's own gap stays (the yaw alone would change it).
    const double target = r.feetGapMax_mm > 0
                              ? between(std::min(r.feetGapMin_mm, r.feetGapMax_mm), r.feetGapMax_mm, u(kGap))
                              : gapCanonical;
    const double shift = 0.5 * (target - gap0);
    for (int f = 0; f < 2; ++f) {
        Isometry3d M = Isometry3d::Identity();
        M.translate(Vector3d(f == 0 ? shift : -shift, 0, 0));
        transform(*mesh[f], M);
        T[f] = M * T[f];
    }
    // Stance offset: the pair off the centre.
    s.stanceOffset_mm = r.stanceOffsetMax_mm * Eigen::Vector2d(u(kOffset), u(kOffset + 1));
    Isometry3d O = Isometry3d::Identity();
    O.translate(Vector3d(s.stanceOffset_mm.x(), 0, s.stanceOffset_mm.y()));
    for (int f = 0; f < 2; ++f) {
        transform(*mesh[f], O);
        T[f] = O * T[f];
        s.T_world_canonical[f] = T[f];
    }
    s.gap_mm = feetGapAlongX(s.feet.left, s.feet.right);  // of the true feet (the Z shift re-slices)
    if (r.legHeight_mm > 0) {
        s.legs = legOver(s.feet.left, r.legHeight_mm);
        geometry::appendMesh(s.legs, legOver(s.feet.right, r.legHeight_mm));
    }
    // Background: boxes and cylinders on the floor 0.7-1.0 m from the centre, and a backdrop.
    for (int k = 0; k < r.backgroundObjects; ++k) {
        const auto b = [&](int i) { return u(kObjects + std::uint64_t(k) * 8 + std::uint64_t(i)); };
        const double a = M_PI * b(0), dist = between(700, 1000, b(1));
        const double x = dist * std::sin(a), z = dist * std::cos(a);
        const double size = between(80, 250, b(2)), height = between(60, 400, b(3));
        const bool box = b(4) < 0;
        geometry::TriangleMesh m;
        if (box) {
            m = geometry::boxMesh(Vector3f(float(-size / 2), 0.f, float(-size / 2)),
                                  Vector3f(float(size / 2), float(height), float(size / 2)));
            transform(m, yawAbout(Vector3d::Zero(), 90 * b(5)));
            Isometry3d M = Isometry3d::Identity();
            M.translate(Vector3d(x, 0, z));
            transform(m, M);
        } else {
            m = cylinder(x, z, size / 2, height);
        }
        geometry::appendMesh(s.background, m);
        s.objects.append(QJsonObject{{"kind", box ? "box" : "cylinder"},
                                     {"centre_mm", vecJson(Vector3d(x, 0, z))},
                                     {"size_mm", size},
                                     {"height_mm", height}});
    }
    if (r.backdrop) {
        geometry::appendMesh(s.background, wall(-1500, 1500, 2000, -1500, 100));
        s.objects.append(QJsonObject{{"kind", "backdrop"},
                                     {"plane", "z = -1500 mm, facing +Z"},
                                     {"x_mm", QJsonArray{-1500, 1500}},
                                     {"height_mm", 2000}});
    }
    // Sway: per view a horizontal translation and a yaw about the vertical through the feet's
    // centre, together moving no foot vertex by more than sway_max_mm; view 1 is the truth.
    Vector3d centre = Vector3d::Zero();
    {
        geometry::TriangleMesh both = s.feet.left;
        geometry::appendMesh(both, s.feet.right);
        centre = floorCentre(both);
    }
    double reach = 1;  // largest horizontal distance of a foot vertex from the centre
    for (const auto* m : {&s.feet.left, &s.feet.right})
        for (const auto& v : m->vertices_mm)
            reach = std::max(reach, std::hypot(v.x() - centre.x(), v.z() - centre.z()));
    s.sway.resize(std::size_t(std::max(1, views)));
    for (int v = 1; v < views; ++v) {
        const auto b = [&](int i) { return u(kSway + std::uint64_t(v) * 8 + std::uint64_t(i)); };
        const double budget = r.swayMax_mm * 0.5 * (b(0) + 1);  // total in [0, max]
        const double share = 0.5 * (b(1) + 1);                  // of the budget for the translation
        const double dir = M_PI * b(2);
        SwayOfView& w = s.sway[std::size_t(v)];
        w.translation_mm = budget * share * Vector3d(std::cos(dir), 0, std::sin(dir));
        w.yaw_deg = (b(3) < 0 ? -1 : 1) * budget * (1 - share) / reach * 180 / M_PI;
        w.S = Isometry3d::Identity();
        w.S.translate(w.translation_mm);
        w.S = w.S * yawAbout(centre, w.yaw_deg);
        for (const auto* m : {&s.feet.left, &s.feet.right})
            for (const auto& p : m->vertices_mm)
                w.maxDisplacement_mm = std::max(w.maxDisplacement_mm, (w.S * p.cast<double>() - p.cast<double>()).norm());
    }
    return s;
}

namespace {

// The environment of `r` without the subject: the rig's platform and brackets (four cameras) or a
// 3 x 3 m floor (turntable), and the background.
RgbdScene environment(const RealisticScene* s, const RgbdRig& rig, const RgbdRealism& r) {
    RgbdScene e;
    if (r.turntable()) {
        e.mesh = floorGrid(-1500, 1500, -1500, 1500, 100);
        e.part.assign(e.mesh.triangles.size(), RgbdScene::Platform);
    } else {
        e = RgbdScene::withTower(calibration::TowerBlock{}, rig);  // platform, rig, then the tower
        const std::size_t keep = std::size_t(std::find(e.part.begin(), e.part.end(), RgbdScene::Tower) - e.part.begin());
        e.part.resize(keep);
        e.mesh.triangles.resize(keep);
        e.hasTower = false;
    }
    if (s && !s->background.triangles.empty()) {
        geometry::appendMesh(e.mesh, s->background);
        e.part.resize(e.mesh.triangles.size(), RgbdScene::Background);
    }
    return e;
}

}  // namespace

std::vector<RgbdScene> realisticScenes(const RealisticScene& s, const RgbdRig& rig, const RgbdRealism& r) {
    const RgbdScene env = environment(&s, rig, r);
    std::vector<RgbdScene> scenes;
    for (std::size_t v = 0; v < rig.cameras.size(); ++v) {
        const Isometry3d S = v < s.sway.size() ? s.sway[v].S : Isometry3d::Identity();
        geometry::TriangleMesh left = s.feet.left, right = s.feet.right, legs = s.legs;
        transform(left, S);
        transform(right, S);
        transform(legs, S);
        RgbdScene scene = env;
        geometry::appendMesh(scene.mesh, left);
        geometry::appendMesh(scene.mesh, right);
        geometry::appendMesh(scene.mesh, legs);
        scene.part.resize(scene.mesh.triangles.size(), RgbdScene::Foot);
        scene.mirroredFeet = left;
        geometry::appendMesh(scene.mirroredFeet, right);
        for (auto& p : scene.mirroredFeet.vertices_mm) p.y() = -p.y();
        scenes.push_back(std::move(scene));
    }
    return scenes;
}

RgbdScene realisticTowerScene(const RgbdRig& rig, const RgbdRealism& r) {
    if (!r.turntable()) return RgbdScene::withTower(calibration::TowerBlock{}, rig);
    RgbdScene e = environment(nullptr, rig, r);
    e.tower = calibration::TowerBlock{};
    geometry::appendMesh(e.mesh, e.tower.mesh());
    e.part.resize(e.mesh.triangles.size(), RgbdScene::Tower);
    e.hasTower = true;
    return e;
}

QJsonObject realismTruth(const RealisticScene& s, const RgbdRealism& r, const QJsonArray& views) {
    QJsonObject options;
    const QVariantMap om = core::toVariantMap(r);
    for (auto it = om.begin(); it != om.end(); ++it) options[it.key()] = QJsonValue::fromVariant(it.value());
    const QVariantMap sm = core::toVariantMap(r.sensor);
    for (auto it = sm.begin(); it != sm.end(); ++it) options[it.key()] = QJsonValue::fromVariant(it.value());
    QJsonObject feet;
    for (int f = 0; f < 2; ++f) {
        // Toes out: the right foot (-X side) turns them towards -X (negative yaw about +Y).
        feet[f == 0 ? "left" : "right"] = QJsonObject{
            {"yaw_deg", s.yaw_deg[f]},
            {"toe_out_deg", f == 0 ? s.yaw_deg[f] : -s.yaw_deg[f]},
            {"T_world_canonical", matrixJson(s.T_world_canonical[f])}};
    }
    QJsonArray sway;
    for (std::size_t v = 0; v < s.sway.size(); ++v) {
        const SwayOfView& w = s.sway[v];
        sway.append(QJsonObject{{"view", int(v) + 1},
                                {"translation_mm", vecJson(w.translation_mm)},
                                {"yaw_deg", w.yaw_deg},
                                {"max_displacement_mm", w.maxDisplacement_mm},
                                {"T_view_true", matrixJson(w.S)}});
    }
    return QJsonObject{
        {"options", options},
        {"frames",
         "world mm; true feet = T_world_canonical x canonical feet (the landmarks and girth planes of "
         "'left'/'right' are of the true feet); view k renders S_k x true feet (T_view_true); the truth is view 1's"},
        {"feet", feet},
        {"feet_gap_mm", s.gap_mm},
        {"feet_gap_definition", "smallest X gap between the feet over 1 mm Z slices of their vertices"},
        {"stance_offset_mm", QJsonArray{s.stanceOffset_mm.x(), s.stanceOffset_mm.y()}},
        {"legs", QJsonObject{{"height_mm", r.legHeight_mm}, {"present", !s.legs.triangles.empty()}}},
        {"objects", s.objects},
        {"sway", sway},
        {"views", views},
    };
}

QJsonObject posedFootTruth(const QJsonObject& canonicalTruth, const Eigen::Isometry3d& T, double yaw_deg) {
    const auto point = [&](const QJsonValue& v) {
        const QJsonArray a = v.toArray();
        return vecJson(T * Vector3d(a.at(0).toDouble(), a.at(1).toDouble(), a.at(2).toDouble()));
    };
    const auto direction = [&](const QJsonValue& v) {
        const QJsonArray a = v.toArray();
        return vecJson(T.linear() * Vector3d(a.at(0).toDouble(), a.at(1).toDouble(), a.at(2).toDouble()));
    };
    QJsonObject out = canonicalTruth;
    QJsonObject landmarks = out.value("landmarks").toObject();
    for (auto it = landmarks.begin(); it != landmarks.end(); ++it) it.value() = point(it.value());
    out["landmarks"] = landmarks;
    QJsonObject planes = out.value("girth_planes").toObject();
    for (auto it = planes.begin(); it != planes.end(); ++it) {
        QJsonObject plane = it.value().toObject();
        plane["point"] = point(plane.value("point"));
        plane["normal"] = direction(plane.value("normal"));
        it.value() = plane;
    }
    out["girth_planes"] = planes;
    out["foot_axis_angle_deg"] = out.value("foot_axis_angle_deg").toDouble() + yaw_deg;
    return out;
}

void writeOpen3dPly(const QString& path, const std::vector<Eigen::Vector3d>& points_m,
                    const std::vector<std::uint8_t>& grey) {
    if (QFileInfo::exists(path)) throw Error(QStringLiteral("'%1' already exists; choose an empty folder for the clouds").arg(path));
    if (grey.size() != points_m.size())
        throw Error(QStringLiteral("cloud writer: %1 colours for %2 points").arg(grey.size()).arg(points_m.size()));
    QByteArray bytes = QByteArrayLiteral("ply\nformat binary_little_endian 1.0\ncomment Created by Open3D\n");
    bytes += "element vertex " + QByteArray::number(qulonglong(points_m.size())) + "\n";
    bytes += "property double x\nproperty double y\nproperty double z\n"
             "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
    const qsizetype header = bytes.size();
    bytes.resize(header + qsizetype(points_m.size()) * 27);
    char* out = bytes.data() + header;
    for (std::size_t i = 0; i < points_m.size(); ++i) {
        for (int k = 0; k < 3; ++k, out += 8) qToLittleEndian(points_m[i][k], out);
        for (int k = 0; k < 3; ++k) *out++ = char(grey[i]);
    }
    writeFileAtomically(path, bytes);
}

}  // namespace pedis::simulation
