#include "simulation/FootPhantom.h"

#include <vtkFlyingEdges3D.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>

#include <Eigen/Eigenvalues>
#include <QJsonArray>
#include <algorithm>
#include <cmath>

#include "core/Error.h"

#include "measurement/FootMeasurement.h"
#include "geometry/Camera.h"
#include "render/VtkConvert.h"
#include "measurement/FootPlacement.h"

namespace pedis::simulation {
namespace {

using Eigen::Vector3d;

// Signed distance helpers (negative inside). Ellipsoid: Quilez's first-order bound.
double sdEllipsoid(const Vector3d& p, const Vector3d& c, const Vector3d& r) {
    const Vector3d q = (p - c).cwiseQuotient(r);
    const double k0 = q.norm();
    const double k1 = (p - c).cwiseQuotient(r.cwiseProduct(r)).norm();
    return k1 > 0 ? k0 * (k0 - 1.0) / k1 : -r.minCoeff();
}
double sdCapsule(const Vector3d& p, const Vector3d& a, const Vector3d& b, double r) {
    const Vector3d pa = p - a, ba = b - a;
    const double h = std::clamp(pa.dot(ba) / ba.squaredNorm(), 0.0, 1.0);
    return (pa - ba * h).norm() - r;
}
// Vertical elliptic cylinder (axis along Y) through (cx, ·, cz), radii rx and rz.
double sdVerticalCylinder(const Vector3d& p, double cx, double cz, double rx, double rz) {
    const Eigen::Vector2d q((p.x() - cx) / rx, (p.z() - cz) / rz);
    return (q.norm() - 1.0) * std::min(rx, rz);
}
// Polynomial smooth minimum / maximum with blend radius k (mm).
double smin(double a, double b, double k) {
    const double h = std::max(k - std::abs(a - b), 0.0) / k;
    return std::min(a, b) - h * h * k * 0.25;
}
double smax(double a, double b, double k) { return -smin(-a, -b, k); }

// Rounded box centred at c with half sizes b and rounding radius r (exact distance).
double sdRoundBox(const Vector3d& p, const Vector3d& c, const Vector3d& b, double r) {
    const Vector3d q = (p - c).cwiseAbs() - (b - Vector3d::Constant(r));
    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0) - r;
}

struct FootShape {
    FootPhantomParams p;
    double s = 1;           // width scale (W / 100 mm)
    double ballHeight = 34;  // forefoot height over the metatarsal heads, from the girth target

    explicit FootShape(const FootPhantomParams& params) : p(params), s(params.footWidth_mm / 100.0) {
        // The ball section is close to a rounded rectangle W wide and h high with corner radius
        // 0.4 h: its perimeter 2W + 2h - (8 - 2π) 0.4 h is the girth target; solve for h.
        ballHeight = std::clamp((p.ballGirth_mm - 2 * p.footWidth_mm) / (2 - (8 - 2 * M_PI) * 0.4),
                                18.0, 70.0);
    }

    double operator()(const Vector3d& q) const {
        const double L = p.footLength_mm;
        const double heel = sdEllipsoid(q, {0, 32, 0.145 * L}, {31 * s, 34, 0.145 * L});
        const double midfoot = sdEllipsoid(q, {-8 * s, 28, 0.42 * L}, {37 * s, 32, 0.24 * L});
        const double ball = sdRoundBox(q, {4 * s, 0.5 * ballHeight - 1.0, 0.695 * L},
                                       {50 * s, 0.5 * ballHeight + 1.0, 0.11 * L}, 0.4 * ballHeight);
        const double dorsumHalf = 0.5 * std::max(10.0, p.instepHeight_mm - 12);
        const double dorsum = sdEllipsoid(q, {6 * s, p.instepHeight_mm - dorsumHalf, 0.52 * L},
                                          {27 * s, dorsumHalf, 0.21 * L});
        const double ankle = std::max(sdVerticalCylinder(q, 2 * s, 0.245 * L, 31 * s, 0.14 * L),
                                      20 - q.y());
        double body = smin(smin(heel, midfoot, 14), ball, 16);
        body = smin(body, dorsum, 18);
        body = smin(body, ankle, 20);
        // Toes: (x offset in units of s, radius in units of s, tip as a fraction of L).
        struct Toe { double x, r, tip; };
        static constexpr Toe toes[5] = {
            {22, 12.5, 1.0}, {0, 9.0, 0.985}, {-17, 8.5, 0.95}, {-31, 8.0, 0.905}, {-43, 7.5, 0.85}};
        double toeField = 1e9;
        for (const Toe& t : toes) {
            const double r = t.r * s;
            const Vector3d a(t.x * s, r, 0.74 * L), b(t.x * s, r, t.tip * L - r);
            toeField = smin(toeField, sdCapsule(q, a, b, r), 1.5);
        }
        body = smin(body, toeField, 7);
        // Medial longitudinal arch: carved from below on the medial side (+X).
        const double arch = sdEllipsoid(q, {34 * s, -6, 0.42 * L},
                                        {30 * s, p.archHeight_mm + 6, 0.17 * L});
        body = smax(body, -arch, 6);
        body = std::max(body, -q.y());                     // flat sole on the floor
        return std::max(body, q.y() - p.ankleCutHeight_mm);  // the ankle is cut
    }
};


}  // namespace

geometry::TriangleMesh makeRightFootLocal(const FootPhantomParams& params) {
    const FootShape shape(params);
    const double h = params.voxel_mm, s = shape.s, L = params.footLength_mm;
    // The grid is offset so that no sample lies exactly on the sole or cut planes (marching
    // cubes is ill-posed on samples that are exactly zero).
    const Vector3d lo(-62 * s - 3 * h, -2.37 * h, -3.29 * h);
    const Vector3d hi(62 * s + 3 * h, params.ankleCutHeight_mm + 3 * h, L + 3 * h);
    const Eigen::Vector3i n = ((hi - lo) / h).array().ceil().cast<int>() + 1;
    vtkNew<vtkImageData> grid;
    grid->SetDimensions(n.x(), n.y(), n.z());
    grid->SetOrigin(lo.x(), lo.y(), lo.z());
    grid->SetSpacing(h, h, h);
    vtkNew<vtkFloatArray> values;
    values->SetNumberOfTuples(vtkIdType(n.x()) * n.y() * n.z());
    float* v = values->GetPointer(0);
    for (int k = 0; k < n.z(); ++k)
        for (int j = 0; j < n.y(); ++j)
            for (int i = 0; i < n.x(); ++i)
                *v++ = float(shape(lo + h * Vector3d(i, j, k)));
    grid->GetPointData()->SetScalars(values);
    vtkNew<vtkFlyingEdges3D> contour;  // marching cubes, VTK's fastest
    contour->SetInputData(grid);
    contour->SetValue(0, 0.0);
    contour->ComputeNormalsOff();
    contour->ComputeGradientsOff();
    contour->Update();
    geometry::TriangleMesh mesh = render::toTriangleMesh(contour->GetOutput());
    if (mesh.triangles.empty()) throw Error(QStringLiteral("foot phantom: empty surface"));
    // Foot length first by the extent along Z (the construction axis), refined below.
    float zmin = 1e9f, zmax = -1e9f;
    for (const auto& p : mesh.vertices_mm) {
        zmin = std::min(zmin, p.z());
        zmax = std::max(zmax, p.z());
    }
    const float scale = float(L) / (zmax - zmin);
    for (auto& p : mesh.vertices_mm) p.z() = (p.z() - zmin) * scale;
    for (auto& p : mesh.vertices_mm) p.y() = std::max(p.y(), 0.f);  // contour noise below floor
    measurement::orientOutward(mesh);
    // Foot length and width as the measurement stage reads them (F-axis from the sole outline,
    // RGB-D document §4.6 eq. 11-12): scale along Z about the pternion and along X about the
    // centre line until both match the request (two or three rounds converge below 0.05 mm).
    for (int round = 0; round < 4; ++round) {
        const auto lm = measurement::detectLandmarks(mesh, measurement::FootSide::Right, {});
        const auto m = measurement::measureFoot(mesh, lm, {});
        const double sz = L / m.footLength_mm, sx = params.footWidth_mm / m.footWidth_mm;
        if (std::abs(sz - 1) < 1e-4 && std::abs(sx - 1) < 1e-4) break;
        for (auto& p : mesh.vertices_mm) {
            p.z() = float(p.z() * sz);
            p.x() = float(p.x() * sx);
        }
    }
    measurement::computeVertexNormals(mesh);
    return mesh;
}

measurement::FootPair makeFootPair(const FootPhantomParams& params) {
    measurement::FootPair pair = measurement::placeFootPair(makeRightFootLocal(params), params.feetGap_mm);
    pair.source = QStringLiteral("parametric");
    QJsonObject d;
    for (const auto& spec : core::schemaOf<FootPhantomParams>())
        d.insert(spec.key, QJsonValue::fromVariant(core::toVariantMap(params).value(spec.key)));
    pair.description = QJsonObject{{"kind", "parametric"}, {"parameters", d}};
    return pair;
}

}  // namespace pedis::simulation
