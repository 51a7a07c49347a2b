#include "surface/HoppeSurface.h"

#include "surface/PoissonMesh.h"

#include <vtkContourFilter.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataConnectivityFilter.h>
#include <vtkSmartPointer.h>
#include <vtkSurfaceReconstructionFilter.h>
#include <vtkTriangleFilter.h>

#include <Eigen/Eigenvalues>
#include <QCoreApplication>
#include <array>
#include <cmath>
#include <limits>
#include <map>

#include "core/Error.h"
#include "core/Progress.h"
#include "render/VtkConvert.h"

namespace pedis::surface {

namespace {

// Points bucketed in cubic cells of edge h: exact k-nearest queries by growing rings of cells.
class Buckets {
public:
    Buckets(const std::vector<Eigen::Vector3d>& pts, double h) : pts_(pts), h_(h) {
        for (const auto& p : pts) box_.extend(p);
        n_ = ((box_.sizes() / h).array().floor().cast<int>() + 1).matrix();
        start_.assign(std::size_t(n_.x()) * n_.y() * n_.z() + 1, 0);
        std::vector<std::size_t> cellOf(pts.size());
        for (std::size_t i = 0; i < pts.size(); ++i) ++start_[(cellOf[i] = cell(cellIndex(pts[i]))) + 1];
        for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
        items_.resize(pts.size());
        std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
        for (std::size_t i = 0; i < pts.size(); ++i) items_[fill[cellOf[i]]++] = int(i);  // ascending within a cell
    }
    /// The k nearest points of q (ties by index), nearest first.
    void nearest(const Eigen::Vector3d& q, int k, std::vector<std::pair<double, int>>& out) const {
        const Eigen::Vector3i c = cellIndex(q);
        out.clear();
        const int maxRing = n_.maxCoeff();
        for (int r = 1;; ++r) {
            out.clear();
            for (int z = std::max(0, c.z() - r); z <= std::min(n_.z() - 1, c.z() + r); ++z)
                for (int y = std::max(0, c.y() - r); y <= std::min(n_.y() - 1, c.y() + r); ++y)
                    for (int x = std::max(0, c.x() - r); x <= std::min(n_.x() - 1, c.x() + r); ++x) {
                        const std::size_t id = cell({x, y, z});
                        for (std::size_t t = start_[id]; t < start_[id + 1]; ++t)
                            out.emplace_back((pts_[std::size_t(items_[t])] - q).squaredNorm(), items_[t]);
                    }
            const std::size_t kk = std::min<std::size_t>(std::size_t(k), out.size());
            std::partial_sort(out.begin(), out.begin() + std::ptrdiff_t(kk), out.end());
            // Exact once the k-th lies within the ring's guaranteed radius (r cells from q's cell).
            if ((kk == std::size_t(k) && out[kk - 1].first <= (r * h_) * (r * h_)) || r > maxRing) {
                out.resize(kk);
                return;
            }
        }
    }

private:
    Eigen::Vector3i cellIndex(const Eigen::Vector3d& p) const {
        const Eigen::Vector3i c = ((p - box_.min()) / h_).array().floor().cast<int>().matrix();
        return c.cwiseMax(Eigen::Vector3i::Zero()).cwiseMin(n_ - Eigen::Vector3i::Ones());
    }
    std::size_t cell(const Eigen::Vector3i& c) const { return (std::size_t(c.z()) * n_.y() + c.y()) * n_.x() + c.x(); }
    const std::vector<Eigen::Vector3d>& pts_;
    double h_;
    Eigen::AlignedBox3d box_;
    Eigen::Vector3i n_;
    std::vector<std::size_t> start_;
    std::vector<int> items_;
};

// Hoppe's signed distance (§2.4.3) with the planes oriented by the cloud's normals, sampled on a
// grid of `spacing` over the points' bounds plus two nodes (as VTK's filter does). Hoppe leaves
// f undefined farther than the sampling density plus noise from every centre: here the nodes
// within `band` of a centre get f = (x - o_j) . n_j of their nearest centre o_j (exact), the
// others +band outside (the region of undefined nodes connected to the grid's border) or -band
// inside, so the contour lies only where f is defined.
vtkSmartPointer<vtkImageData> orientedSignedDistance(const geometry::PointCloud& cloud, int k, double spacing,
                                                     core::Progress& progress) {
    const std::size_t n = cloud.size();
    std::vector<Eigen::Vector3d> pts(n);
    for (std::size_t i = 0; i < n; ++i) pts[i] = cloud.points_mm[i].cast<double>();
    Eigen::AlignedBox3d box;
    for (const auto& p : pts) box.extend(p);
    // Mean point spacing (points of a surface: area / n ~ (bounding area) / n).
    const Eigen::Vector3d sz = box.sizes();
    const double area = 2 * (sz.x() * sz.y() + sz.y() * sz.z() + sz.z() * sz.x());
    const double rho = std::sqrt(area / double(n));
    // Tangent planes: centroid and least-variance direction of the k nearest points, turned to
    // agree with the point's normal.
    std::vector<Eigen::Vector3d> centre(n), normal(n);
    {
        const Buckets buckets(pts, std::max(rho, 1e-6) * 2);
        const auto planes = [&](std::size_t from, std::size_t to) {
            std::vector<std::pair<double, int>> nb;
            for (std::size_t i = from; i < to; ++i) {
                buckets.nearest(pts[i], k, nb);
                Eigen::Vector3d o = Eigen::Vector3d::Zero();
                for (const auto& q : nb) o += pts[std::size_t(q.second)];
                o /= double(nb.size());
                Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
                for (const auto& q : nb) C += (pts[std::size_t(q.second)] - o) * (pts[std::size_t(q.second)] - o).transpose();
                const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
                Eigen::Vector3d nn = es.eigenvectors().col(0);  // smallest eigenvalue first
                if (nn.dot(cloud.normals[i].cast<double>()) < 0) nn = -nn;
                centre[i] = o;
                normal[i] = nn;
            }
        };
        // Every point's plane is its own: chunks of 2000 points (~10-20 ms), any thread.
        core::parallelFor(progress, int(n), [&](int from, int to) { planes(std::size_t(from), std::size_t(to)); },
                          2000);
    }
    progress.report(0.3, QStringLiteral("nearest tangent planes"));

    const Eigen::Vector3d lo = box.min() - Eigen::Vector3d::Constant(2 * spacing);
    const Eigen::Vector3d hi = box.max() + Eigen::Vector3d::Constant(2 * spacing);
    const Eigen::Vector3i dim = (((hi - lo) / spacing).array().floor().cast<int>() + 1).matrix();
    const double nodes = double(dim.x()) * dim.y() * dim.z();
    if (nodes > 1.5e8)
        throw Error(QStringLiteral("Hoppe's surface: a grid of %1 million nodes at %2 mm; use a larger sample spacing")
                        .arg(nodes / 1e6, 0, 'f', 0)
                        .arg(spacing));
    const std::size_t N = std::size_t(nodes);
    const auto at = [&](int x, int y, int z) { return (std::size_t(z) * dim.y() + y) * dim.x() + x; };
    // Nearest centre of every node within the band: each centre claims the nodes of the cube
    // around it (ties to the lower index, so the result does not depend on the order).
    const double band = std::max(2 * spacing, 3 * rho);
    const int reach = int(std::ceil(band / spacing));
    std::vector<float> best(N, std::numeric_limits<float>::infinity());
    std::vector<int> nearest(N, -1);
    const auto claim = [&](int z0, int z1) {  // nodes with z in [z0, z1) only: no races
        for (std::size_t i = 0; i < n; ++i) {
            const Eigen::Vector3d g = (centre[i] - lo) / spacing;
            const int cz = int(std::lround(g.z()));
            if (cz + reach < z0 || cz - reach >= z1) continue;
            const int cx = int(std::lround(g.x())), cy = int(std::lround(g.y()));
            for (int z = std::max(z0, cz - reach); z <= std::min(z1 - 1, cz + reach); ++z)
                for (int y = std::max(0, cy - reach); y <= std::min(dim.y() - 1, cy + reach); ++y)
                    for (int x = std::max(0, cx - reach); x <= std::min(dim.x() - 1, cx + reach); ++x) {
                        const double d2 = (lo + spacing * Eigen::Vector3d(x, y, z) - centre[i]).squaredNorm();
                        const std::size_t a = at(x, y, z);
                        if (d2 <= band * band && float(d2) < best[a]) {
                            best[a] = float(d2);
                            nearest[a] = int(i);
                        }
                    }
        }
    };
    // Slabs of z (about 32): a node is written only by the chunk of its z, which visits the
    // centres in index order, so its nearest centre does not depend on the split or threads.
    core::parallelFor(progress, dim.z(), [&](int z0, int z1) { claim(z0, z1); }, std::max(1, (dim.z() + 31) / 32));
    progress.report(0.5, QStringLiteral("signed distance"));
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetOrigin(lo.x(), lo.y(), lo.z());
    image->SetSpacing(spacing, spacing, spacing);
    image->SetDimensions(dim.x(), dim.y(), dim.z());
    vtkNew<vtkFloatArray> values;
    values->SetName("signed_distance");
    values->SetNumberOfTuples(vtkIdType(N));
    float* f = values->GetPointer(0);
    std::vector<std::uint8_t> outside(N, 0);
    std::vector<std::size_t> stack;
    for (int z = 0; z < dim.z(); ++z) {
        if (z % 8 == 0) progress.throwIfCancelled();
        for (int y = 0; y < dim.y(); ++y)
            for (int x = 0; x < dim.x(); ++x) {
                const std::size_t a = at(x, y, z);
                if (nearest[a] >= 0) {
                    const auto j = std::size_t(nearest[a]);
                    f[a] = float((lo + spacing * Eigen::Vector3d(x, y, z) - centre[j]).dot(normal[j]));
                } else if (x == 0 || y == 0 || z == 0 || x == dim.x() - 1 || y == dim.y() - 1 || z == dim.z() - 1) {
                    outside[a] = 1;
                    stack.push_back(a);
                }
            }
    }
    // Undefined nodes connected (6-neighbourhood) to the border are outside.
    for (std::size_t popped = 0; !stack.empty(); ++popped) {
        if ((popped & 0xfffff) == 0) progress.throwIfCancelled();  // every million nodes
        const std::size_t a = stack.back();
        stack.pop_back();
        const int x = int(a % std::size_t(dim.x())), y = int((a / std::size_t(dim.x())) % std::size_t(dim.y())),
                  z = int(a / (std::size_t(dim.x()) * dim.y()));
        const int nb[6][3] = {{x - 1, y, z}, {x + 1, y, z}, {x, y - 1, z}, {x, y + 1, z}, {x, y, z - 1}, {x, y, z + 1}};
        for (const auto& q : nb) {
            if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= dim.x() || q[1] >= dim.y() || q[2] >= dim.z()) continue;
            const std::size_t b = at(q[0], q[1], q[2]);
            if (nearest[b] < 0 && !outside[b]) {
                outside[b] = 1;
                stack.push_back(b);
            }
        }
    }
    progress.throwIfCancelled();
    for (std::size_t a = 0; a < N; ++a)
        if (nearest[a] < 0) f[a] = outside[a] ? float(band) : float(-band);
    image->GetPointData()->SetScalars(values);
    return image;
}

}  // namespace

geometry::TriangleMesh hoppeSurface(const geometry::PointCloud& cloud, const HoppeOptions& o,
                                    core::Progress& progress) {
    if (cloud.size() < 50)
        throw Error(QStringLiteral("Hoppe's surface needs at least 50 points, the cloud has %1").arg(cloud.size()));
    const bool propagate = o.orientation == QLatin1String("propagate");
    if (!propagate && o.orientation != QLatin1String("normals"))
        throw Error(QStringLiteral("Hoppe's surface: unknown orientation '%1'; use 'normals' or 'propagate'").arg(o.orientation));
    if (!propagate && cloud.normals.size() != cloud.size())
        throw Error(QStringLiteral("Hoppe's surface: orientation 'normals' needs a normal per point, the cloud has %1 "
                                   "normals for %2 points; use orientation 'propagate' for clouds without normals")
                        .arg(cloud.normals.size())
                        .arg(cloud.size()));
    vtkNew<vtkContourFilter> contour;
    vtkNew<vtkSurfaceReconstructionFilter> hoppe;
    vtkNew<vtkPolyData> poly;
    vtkNew<vtkPoints> pts;
    if (propagate) {
        pts->SetDataTypeToDouble();
        for (const auto& p : cloud.points_mm) pts->InsertNextPoint(p.x(), p.y(), p.z());
        poly->SetPoints(pts);
        hoppe->SetInputData(poly);
        hoppe->SetNeighborhoodSize(o.neighbourhoodSize);
        if (o.sampleSpacing_mm > 0) hoppe->SetSampleSpacing(o.sampleSpacing_mm);
        contour->SetInputConnection(hoppe->GetOutputPort());
    } else {
        double spacing = o.sampleSpacing_mm;
        if (!(spacing > 0)) {  // VTK's estimate: the cube root of the bounding volume per point
            Eigen::AlignedBox3f b;
            for (const auto& p : cloud.points_mm) b.extend(p);
            spacing = std::cbrt(double(b.sizes().prod()) / double(cloud.size()));
        }
        contour->SetInputData(orientedSignedDistance(cloud, o.neighbourhoodSize, spacing, progress));
    }
    progress.throwIfCancelled();
    contour->SetValue(0, 0.0);
    contour->ComputeNormalsOff();
    contour->ComputeScalarsOff();
    vtkNew<vtkTriangleFilter> tri;
    tri->SetInputConnection(contour->GetOutputPort());
    vtkNew<vtkPolyDataConnectivityFilter> largest;
    largest->SetInputConnection(tri->GetOutputPort());
    largest->SetExtractionModeToLargestRegion();
    vtkAlgorithm* last = o.keepLargest ? static_cast<vtkAlgorithm*>(largest) : static_cast<vtkAlgorithm*>(tri);
    last->Update();  // one uninterruptible VTK call (core/Progress.h)
    progress.throwIfCancelled();
    progress.report(0.9, QStringLiteral("contour"));
    vtkPolyData* out = vtkPolyData::SafeDownCast(last->GetOutputDataObject(0));
    geometry::TriangleMesh mesh = render::toTriangleMesh(out, cloud.frame);
    // Drop the vertices the connectivity filter left unused.
    std::vector<int> remap(mesh.vertices_mm.size(), -1);
    geometry::TriangleMesh m;
    m.frame = cloud.frame;
    for (auto& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) {
            int& r = remap[std::size_t(t[k])];
            if (r < 0) {
                r = int(m.vertices_mm.size());
                m.vertices_mm.push_back(mesh.vertices_mm[std::size_t(t[k])]);
            }
            t[k] = r;
        }
    m.triangles = mesh.triangles;
    if (m.empty())
        throw Error(QStringLiteral("Hoppe's surface is empty: the points do not enclose a volume at this sample "
                                   "spacing; use a larger neighbourhood or spacing"));
    // With propagation the sign of the whole field is a guess (VTK starts from the first point's
    // plane) and may come out inverted; the contour's winding also depends on the field's sign
    // convention: orient by the enclosed volume.
    double volume = 0;
    for (const auto& t : m.triangles)
        volume += double(m.vertices_mm[std::size_t(t[0])].dot(m.vertices_mm[std::size_t(t[1])].cross(m.vertices_mm[std::size_t(t[2])])));
    if (volume < 0)
        for (auto& t : m.triangles) std::swap(t[1], t[2]);
    if (o.clampToPlatform)
        for (auto& v : m.vertices_mm) v.y() = std::max(v.y(), float(o.platformY_mm));
    return m;
}

QString HoppeStage::title() const { return QCoreApplication::translate("Stages", "Hoppe surface"); }

geometry::TriangleMesh occupancySurface(const geometry::VoxelGrid& g) {
    const Eigen::Vector3i dim = g.dims + Eigen::Vector3i::Constant(2);
    auto image = vtkSmartPointer<vtkImageData>::New();
    const Eigen::Vector3d o = g.origin_mm - Eigen::Vector3d::Constant(g.voxel_mm);
    image->SetOrigin(o.x(), o.y(), o.z());
    image->SetSpacing(g.voxel_mm, g.voxel_mm, g.voxel_mm);
    image->SetDimensions(dim.x(), dim.y(), dim.z());
    vtkNew<vtkFloatArray> values;
    values->SetName("occupancy");
    values->SetNumberOfTuples(vtkIdType(dim.x()) * dim.y() * dim.z());
    float* f = values->GetPointer(0);
    for (int z = 0; z < dim.z(); ++z)
        for (int y = 0; y < dim.y(); ++y)
            for (int x = 0; x < dim.x(); ++x)
                f[(std::size_t(z) * dim.y() + y) * dim.x() + x] = g.at(x - 1, y - 1, z - 1) ? 1.0f : 0.0f;
    image->GetPointData()->SetScalars(values);
    vtkNew<vtkContourFilter> contour;
    contour->SetInputData(image);
    contour->SetValue(0, 0.5);
    contour->ComputeNormalsOff();
    contour->ComputeScalarsOff();
    vtkNew<vtkTriangleFilter> tri;
    tri->SetInputConnection(contour->GetOutputPort());
    tri->Update();
    return render::toTriangleMesh(tri->GetOutput(), QStringLiteral("world"));
}

std::shared_ptr<const geometry::MeshData> HoppeStage::compute(core::StageContext& ctx) const {
    const auto cloud = ctx.input<geometry::CloudData>("cloud");
    ctx.report(0.1, QStringLiteral("signed distance and contour"));
    auto out = std::make_shared<geometry::MeshData>();
    if (options_.method == QLatin1String("poisson")) {
        surface::PoissonOptions po;
        po.clampToPlatform = options_.clampToPlatform;
        po.platformY_mm = options_.platformY_mm;
        // Hull points are no measured surface: no refinement onto them, the tree as measured
        // for this pipeline (README).
        po.samplesPerNode = 2;
        po.refineRadius_mm = 0;
        out->mesh = surface::poissonMesh(cloud->cloud, po, SIZE_MAX, ctx);
        out->source = QStringLiteral("Poisson surface of %1").arg(cloud->source);
    } else {
        out->mesh = hoppeSurface(cloud->cloud, options_, ctx);
        out->source = QStringLiteral("Hoppe surface of %1").arg(cloud->source);
    }
    return out;
}

}  // namespace pedis::surface
