#include "reconstruction/colour/VisualHull.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <Eigen/Dense>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QJsonArray>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "calibration/linegrid/LineGridCalibration.h"
#include "core/Error.h"
#include "core/Limits.h"
#include "core/Progress.h"
#include "render/Rasterizer.h"

namespace pedis::reconstruction {
namespace {

bool insideMask(const io::GrayImage& m, double u, double v) {
    if (!(std::abs(u) < 1e9 && std::abs(v) < 1e9)) return false;
    const int iu = int(std::lround(u)), iv = int(std::lround(v));
    return iu >= 0 && iv >= 0 && iu < m.width && iv < m.height && m.pixels[std::size_t(iv) * m.width + iu] != 0;
}

}  // namespace


namespace {

// The grid of carveVolume: voxel centres inside `box`, centred in it.
geometry::VoxelGrid emptyGrid(const std::vector<CarveView>& views, const Eigen::AlignedBox3d& box, double s) {
    if (views.empty()) throw Error(QStringLiteral("carving needs at least one calibrated view"));
    if (!(s > 0)) throw Error(QStringLiteral("the voxel size must be positive"));
    for (const CarveView& v : views)
        if (!v.silhouette || v.silhouette->empty())
            throw Error(QStringLiteral("camera %1 has no silhouette; every calibrated camera needs one").arg(v.camera));
    geometry::VoxelGrid g;
    g.voxel_mm = s;
    // The cell count in double before any int conversion (issue 18 part 5): a huge box or a tiny
    // voxel must be refused, not overflow an int or allocate what it claims.
    const Eigen::Vector3d size = box.sizes();
    const Eigen::Vector3d n = (size / s).array().floor() + 1.0;
    const double total = n.allFinite() ? std::max(1.0, n.x()) * std::max(1.0, n.y()) * std::max(1.0, n.z())
                                       : std::numeric_limits<double>::infinity();
    // 4e8 cells (400 MB of occupancy) is this carve's own bound, below the product's 2 G.
    const double maxCells = std::min(4e8, double(limits::kMaxVoxelCells));
    if (!(total <= maxCells))
        throw Error(QStringLiteral("the carving volume would have %1 million voxels, over the limit of %2 million; "
                                   "use larger voxels (--voxel-size) or a smaller bounding volume")
                        .arg(std::isfinite(total) ? total / 1e6 : std::numeric_limits<double>::infinity(), 0, 'g', 4)
                        .arg(maxCells / 1e6, 0, 'f', 0));
    g.dims = Eigen::Vector3i(std::max(1, int(n.x())), std::max(1, int(n.y())), std::max(1, int(n.z())));
    g.origin_mm = box.center() - 0.5 * s * (g.dims - Eigen::Vector3i::Ones()).cast<double>();
    g.filled.assign(std::size_t(total), 0);
    return g;
}

// Runs row(j, k) for every row of voxels along x, slices handed out in turn to the caller and
// the free threads of progress.pool(); the cancel polled per slice. Every row writes its own
// voxels only: the result does not depend on the threads.
void forEachRow(const geometry::VoxelGrid& g, core::Progress& progress, const std::function<void(int, int)>& row) {
    core::parallelFor(progress, g.dims.z(), [&](int k0, int k1) {
        for (int k = k0; k < k1; ++k)
            for (int j = 0; j < g.dims.y(); ++j) row(j, k);
    });
}

// Per view, over the image rectangle `roi`: for every pixel, a lower bound of the chessboard
// distance to the nearest pixel of the other class (object pixels: to the nearest background
// pixel or the image border; background pixels: to the nearest object pixel), the pixels just
// outside `roi` counted as the other class. Every pixel closer than that is of its class.
struct ClassDistance {
    cv::Rect roi;
    std::vector<float> d;  ///< roi.width x roi.height
};
ClassDistance classDistance(const io::GrayImage& m, const cv::Rect& roi) {
    if (roi.empty()) return {};
    const cv::Mat mask = cv::Mat(m.height, m.width, CV_8U, const_cast<std::uint8_t*>(m.pixels.data()))(roi);
    cv::Mat padded, in, out, bg, bgPadded;
    cv::copyMakeBorder(mask, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
    cv::distanceTransform(padded, in, cv::DIST_C, 3);
    cv::compare(mask, 0, bg, cv::CMP_EQ);
    cv::copyMakeBorder(bg, bgPadded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
    cv::distanceTransform(bgPadded, out, cv::DIST_C, 3);
    ClassDistance c;
    c.roi = roi;
    c.d.resize(std::size_t(roi.width) * roi.height);
    for (int v = 0; v < roi.height; ++v) {
        const uchar* mk = mask.ptr<uchar>(v);
        const float* a = in.ptr<float>(v + 1) + 1;
        const float* b = out.ptr<float>(v + 1) + 1;
        for (int u = 0; u < roi.width; ++u) c.d[std::size_t(v) * roi.width + u] = mk[u] ? a[u] : b[u];
    }
    return c;
}

// The part of the image the box's voxel centres can project to (all of it when the box reaches
// behind the camera).
cv::Rect projectedRect(const geometry::Matrix34& M, const Eigen::AlignedBox3d& box, int width, int height) {
    double u0 = 1e300, v0 = 1e300, u1 = -1e300, v1 = -1e300;
    for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d X = box.corner(Eigen::AlignedBox3d::CornerType(c));
        const Eigen::Vector3d p = M.leftCols<3>() * X + M.col(3);
        if (!(p.z() > 0)) return {0, 0, width, height};
        u0 = std::min(u0, p.x() / p.z());
        u1 = std::max(u1, p.x() / p.z());
        v0 = std::min(v0, p.y() / p.z());
        v1 = std::max(v1, p.y() / p.z());
    }
    const int x0 = int(std::clamp(std::floor(u0) - 2, 0.0, double(width))), y0 = int(std::clamp(std::floor(v0) - 2, 0.0, double(height)));
    const int x1 = int(std::clamp(std::ceil(u1) + 3, 0.0, double(width))), y1 = int(std::clamp(std::ceil(v1) + 3, 0.0, double(height)));
    return {x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
}

}  // namespace

geometry::VoxelGrid carveVolumeReference(const std::vector<CarveView>& views, const Eigen::AlignedBox3d& box, double s, double minY,
                               int tolerance, core::Progress& progress) {
    geometry::VoxelGrid g = emptyGrid(views, box, s);
    forEachRow(g, progress, [&](int j, int k) {
        const Eigen::Vector3d row0 = g.centre(0, j, k);
        if (!std::isnan(minY) && row0.y() < minY) return;
        std::uint8_t* out = &g.filled[g.index(0, j, k)];
        for (int i = 0; i < g.dims.x(); ++i) {
            int misses = 0;
            for (std::size_t c = 0; c < views.size() && misses <= tolerance; ++c) {
                const Eigen::Vector3d h = views[c].M.leftCols<3>() * row0 + views[c].M.col(3);
                const Eigen::Vector3d p = h + double(i) * s * views[c].M.col(0);
                misses += p.z() > 0 && insideMask(*views[c].silhouette, p.x() / p.z(), p.y() / p.z()) ? 0 : 1;
            }
            out[i] = misses <= tolerance ? 1 : 0;
        }
    });
    return g;
}

geometry::VoxelGrid carveVolume(const std::vector<CarveView>& views, const Eigen::AlignedBox3d& box, double s, double minY,
                      int tolerance, core::Progress& progress) {
    geometry::VoxelGrid g = emptyGrid(views, box, s);
    // Distance images, one view per chunk (on the pool's free threads).
    std::vector<ClassDistance> dist(views.size());
    {
        const Eigen::AlignedBox3d centres(g.centre(0, 0, 0), g.centre(g.dims.x() - 1, g.dims.y() - 1, g.dims.z() - 1));
        core::parallelFor(progress, int(views.size()), [&](int c0, int c1) {
            for (int c = c0; c < c1; ++c) {
                const io::GrayImage& m = *views[std::size_t(c)].silhouette;
                dist[std::size_t(c)] = classDistance(m, projectedRect(views[std::size_t(c)].M, centres, m.width, m.height));
            }
        });
    }
    const int nx = g.dims.x();
    // Along a row of voxels each view's projection (u(i), v(i)) is monotonic in i (a ratio of
    // linear functions with a positive denominator), so when the pixel of voxel i lies d pixels
    // (chessboard) from the other class and voxel i + n projects less than d - 1 px away, every
    // voxel in between rounds to a pixel of the same class: its voxels take voxel i's answer
    // without being projected. Voxel i itself is projected exactly as carveVolumeReference does,
    // so the result is the same voxel for voxel.
    forEachRow(g, progress, [&](int j, int k) {
        const Eigen::Vector3d row0 = g.centre(0, j, k);
        if (!std::isnan(minY) && row0.y() < minY) return;
        thread_local std::vector<std::uint8_t> rowIn;
        thread_local std::vector<std::uint16_t> misses;
        std::uint8_t* out = &g.filled[g.index(0, j, k)];
        misses.assign(std::size_t(nx), 0);
        int rowsMissed = 0;  // views that see none of the row inside
        for (std::size_t c = 0; c < views.size(); ++c) {
            const io::GrayImage& m = *views[c].silhouette;
            const cv::Rect roi = dist[c].roi;
            const float* d = dist[c].d.data();
            const Eigen::Vector3d h = views[c].M.leftCols<3>() * row0 + views[c].M.col(3);
            const Eigen::Vector3d col0 = views[c].M.col(0);
            rowIn.assign(std::size_t(nx), 0);
            double step = 1;  // px per voxel, estimated from the last accepted jump
            bool any = false;
            for (int i = 0; i < nx;) {
                const Eigen::Vector3d p = h + double(i) * s * col0;
                if (!(p.z() > 0)) {
                    ++i;
                    continue;
                }
                const double u = p.x() / p.z(), v = p.y() / p.z();
                if (!(std::abs(u) < 1e9 && std::abs(v) < 1e9)) {
                    ++i;
                    continue;
                }
                const long iu = std::lround(u), iv = std::lround(v);
                bool in = false;
                double reach = 0;  // chessboard distance to the other class
                if (iu >= 0 && iv >= 0 && iu < m.width && iv < m.height) {
                    in = m.pixels[std::size_t(iv) * m.width + std::size_t(iu)] != 0;
                    const long ru = iu - roi.x, rv = iv - roi.y;
                    reach = ru >= 0 && rv >= 0 && ru < roi.width && rv < roi.height
                                ? d[std::size_t(rv) * roi.width + std::size_t(ru)]
                                : 1.0;  // outside the rectangle (rounding at its edge): no jump
                } else {
                    reach = double(std::max({-iu, iu - (m.width - 1), -iv, iv - (m.height - 1)}));
                }
                rowIn[std::size_t(i)] = in;
                any |= in;
                const double budget = reach - 1 - 1e-6;
                int n = budget > 0 ? int(std::min<double>(nx - 1 - i, std::floor(budget / std::max(step, 1e-3)))) : 0;
                while (n >= 1) {
                    const Eigen::Vector3d q = h + double(i + n) * s * col0;
                    if (q.z() > 0 && std::abs(q.x() / q.z() - u) < budget && std::abs(q.y() / q.z() - v) < budget) {
                        step = std::max(std::abs(q.x() / q.z() - u), std::abs(q.y() / q.z() - v)) / n;
                        std::fill(rowIn.begin() + i + 1, rowIn.begin() + i + n + 1, std::uint8_t(in));
                        break;
                    }
                    n /= 2;
                }
                i += n + 1;
            }
            if (!any && ++rowsMissed > tolerance) {
                std::fill(out, out + nx, std::uint8_t(0));
                return;
            }
            for (int i = 0; i < nx; ++i) misses[std::size_t(i)] += rowIn[std::size_t(i)] ? 0 : 1;
        }
        for (int i = 0; i < nx; ++i) out[i] = misses[std::size_t(i)] <= tolerance ? 1 : 0;
    });
    return g;
}

Eigen::AlignedBox3d silhouetteBoundingVolume(const std::vector<CarveView>& views, int margin,
                                             core::Progress& progress) {
    if (views.size() < 2) throw Error(QStringLiteral("the bounding volume needs at least two views"));
    // Centroid ray of each silhouette; the point nearest to all rays (least squares).
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    std::vector<Eigen::Vector3d> centres;
    std::vector<double> angularRadius;
    for (const CarveView& v : views) {
        const io::GrayImage& m = *v.silhouette;
        double su = 0, sv = 0, n = 0;
        for (int y = 0; y < m.height; ++y)
            for (int x = 0; x < m.width; ++x)
                if (m.pixels[std::size_t(y) * m.width + x]) {
                    su += x;
                    sv += y;
                    ++n;
                }
        if (n == 0) throw Error(QStringLiteral("camera %1: the silhouette is empty; nothing to carve").arg(v.camera));
        const Eigen::Vector2d c(su / n, sv / n);
        double r2 = 0;
        for (int y = 0; y < m.height; ++y)
            for (int x = 0; x < m.width; ++x)
                if (m.pixels[std::size_t(y) * m.width + x]) r2 = std::max(r2, (Eigen::Vector2d(x, y) - c).squaredNorm());
        const Eigen::Matrix3d KR = v.M.leftCols<3>();
        const Eigen::Vector3d C = -KR.inverse() * v.M.col(3);
        Eigen::Vector3d d = (KR.inverse() * Eigen::Vector3d(c.x(), c.y(), 1)).normalized();
        const Eigen::Matrix3d Q = Eigen::Matrix3d::Identity() - d * d.transpose();
        A += Q;
        b += Q * C;
        centres.push_back(C);
        // Radius in radians, from the focal length (the norm of the cross product of eq. 3).
        geometry::Matrix34 Mn = v.M / v.M.block<1, 3>(2, 0).norm();
        const double f = Mn.block<1, 3>(0, 0).cross(Mn.block<1, 3>(2, 0)).norm();
        angularRadius.push_back(std::sqrt(r2) / f);
    }
    const Eigen::Vector3d centre = A.ldlt().solve(b);
    double R = 0;
    for (std::size_t i = 0; i < views.size(); ++i) R = std::max(R, 1.5 * (centres[i] - centre).norm() * angularRadius[i]);
    if (!centre.allFinite() || !(R > 0))
        throw Error(QStringLiteral("the silhouettes' viewing rays do not meet; check the calibration"));
    Eigen::AlignedBox3d box(centre - Eigen::Vector3d::Constant(R), centre + Eigen::Vector3d::Constant(R));
    for (int attempt = 0; attempt < 4; ++attempt) {
        const double coarse = box.sizes().maxCoeff() / 48;
        const geometry::VoxelGrid g =
            carveVolumeReference(views, box, coarse, std::numeric_limits<double>::quiet_NaN(), 0, progress);
        Eigen::Vector3i lo = g.dims, hi = -Eigen::Vector3i::Ones();
        for (int k = 0; k < g.dims.z(); ++k)
            for (int j = 0; j < g.dims.y(); ++j)
                for (int i = 0; i < g.dims.x(); ++i)
                    if (g.filled[g.index(i, j, k)]) {
                        lo = lo.cwiseMin(Eigen::Vector3i(i, j, k));
                        hi = hi.cwiseMax(Eigen::Vector3i(i, j, k));
                    }
        if (hi.x() < 0)
            throw Error(QStringLiteral("the silhouettes do not intersect in space: no voxel is inside all of them; "
                                       "check the calibration and that every view shows the object"));
        const bool touches = (lo.array() == 0).any() || (hi.array() == g.dims.array() - 1).any();
        if (!touches || attempt == 3) {
            return Eigen::AlignedBox3d(g.centre(lo.x(), lo.y(), lo.z()) - Eigen::Vector3d::Constant((margin + 0.5) * coarse),
                                       g.centre(hi.x(), hi.y(), hi.z()) + Eigen::Vector3d::Constant((margin + 0.5) * coarse));
        }
        box = Eigen::AlignedBox3d(box.center() - box.sizes(), box.center() + box.sizes());  // twice as large
    }
    return box;
}

std::vector<int> labelComponents(const geometry::VoxelGrid& g, std::vector<std::size_t>* sizesOut) {
    std::vector<int> label(g.filled.size(), 0);
    std::vector<std::size_t> sizes;
    std::vector<std::size_t> stack;
    const int nx = g.dims.x(), ny = g.dims.y(), nz = g.dims.z();
    for (std::size_t start = 0; start < g.filled.size(); ++start) {
        if (!g.filled[start] || label[start]) continue;
        const int id = int(sizes.size()) + 1;
        std::size_t n = 0;
        stack.push_back(start);
        label[start] = id;
        while (!stack.empty()) {
            const std::size_t at = stack.back();
            stack.pop_back();
            ++n;
            const int i = int(at % nx), j = int((at / nx) % ny), k = int(at / (std::size_t(nx) * ny));
            const int nb[6][3] = {{i - 1, j, k}, {i + 1, j, k}, {i, j - 1, k}, {i, j + 1, k}, {i, j, k - 1}, {i, j, k + 1}};
            for (const auto& q : nb) {
                if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= nx || q[1] >= ny || q[2] >= nz) continue;
                const std::size_t idx = g.index(q[0], q[1], q[2]);
                if (g.filled[idx] && !label[idx]) {
                    label[idx] = id;
                    stack.push_back(idx);
                }
            }
        }
        sizes.push_back(n);
    }
    // Relabel largest first.
    std::vector<int> order(sizes.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = int(i);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return sizes[std::size_t(a)] > sizes[std::size_t(b)]; });
    std::vector<int> rank(sizes.size() + 1, 0);
    for (std::size_t r = 0; r < order.size(); ++r) rank[std::size_t(order[r]) + 1] = int(r) + 1;
    for (int& l : label) l = rank[std::size_t(l)];
    if (sizesOut) {
        sizesOut->clear();
        for (int o : order) sizesOut->push_back(sizes[std::size_t(o)]);
    }
    return label;
}

geometry::PointCloud surfacePoints(const geometry::VoxelGrid& g, const std::vector<int>* labels, int label, double offset) {
    geometry::PointCloud cloud;
    const auto in = [&](int i, int j, int k) {
        if (!g.at(i, j, k)) return false;
        return !labels || (*labels)[g.index(i, j, k)] == label;
    };
    for (int k = 0; k < g.dims.z(); ++k)
        for (int j = 0; j < g.dims.y(); ++j)
            for (int i = 0; i < g.dims.x(); ++i) {
                if (!in(i, j, k)) continue;
                // Eq. 5: the voxel and its 6 neighbours sum to less than 7.
                const int sum = 1 + in(i - 1, j, k) + in(i + 1, j, k) + in(i, j - 1, k) + in(i, j + 1, k) + in(i, j, k - 1) +
                                in(i, j, k + 1);
                if (sum >= 7) continue;
                Eigen::Vector3d grad = Eigen::Vector3d::Zero();
                for (int dk = -1; dk <= 1; ++dk)
                    for (int dj = -1; dj <= 1; ++dj)
                        for (int di = -1; di <= 1; ++di)
                            if ((di || dj || dk) && !in(i + di, j + dj, k + dk)) grad += Eigen::Vector3d(di, dj, dk).normalized();
                const Eigen::Vector3d n = grad.norm() > 1e-9 ? Eigen::Vector3d(grad.normalized()) : Eigen::Vector3d::UnitY();
                cloud.points_mm.push_back((g.centre(i, j, k) + offset * g.voxel_mm * n).cast<float>());
                cloud.normals.push_back(n.cast<float>());
            }
    return cloud;
}

geometry::TriangleMesh voxelBoundaryMesh(const geometry::VoxelGrid& g) {
    geometry::TriangleMesh m;
    const double h = 0.5 * g.voxel_mm;
    for (int k = 0; k < g.dims.z(); ++k)
        for (int j = 0; j < g.dims.y(); ++j)
            for (int i = 0; i < g.dims.x(); ++i) {
                if (!g.at(i, j, k)) continue;
                const Eigen::Vector3d c = g.centre(i, j, k);
                for (int axis = 0; axis < 3; ++axis)
                    for (int sgn : {-1, 1}) {
                        Eigen::Vector3i q(i, j, k);
                        q[axis] += sgn;
                        if (g.at(q.x(), q.y(), q.z())) continue;
                        Eigen::Vector3d n = Eigen::Vector3d::Zero();
                        n[axis] = sgn;
                        Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
                        a[(axis + 1) % 3] = h;
                        b[(axis + 2) % 3] = h;
                        if (sgn < 0) std::swap(a, b);  // counter-clockwise seen from outside
                        const Eigen::Vector3d f = c + h * n;
                        const int base = int(m.vertices_mm.size());
                        for (const Eigen::Vector3d v : std::array<Eigen::Vector3d, 4>{f - a - b, f + a - b, f + a + b, f - a + b})
                            m.vertices_mm.push_back(v.cast<float>());
                        m.triangles.emplace_back(base, base + 1, base + 2);
                        m.triangles.emplace_back(base, base + 2, base + 3);
                    }
            }
    return m;
}

io::GrayImage projectMeshMask(const geometry::TriangleMesh& mesh, const geometry::Matrix34& M, int width, int height) {
    geometry::Camera cam = geometry::cameraFromProjection(M, width, height, QStringLiteral("view"));
    // The rasterizer clips at mm-scale near planes: a set in metres is scaled up (a similarity
    // of world and camera centre leaves every projection unchanged).
    double d = 0;
    for (const auto& v : mesh.vertices_mm) d = std::max(d, (v.cast<double>() - cam.T_world_camera.translation()).norm());
    const double scale = d > 0 && d < 500 ? 1000 / d : 1.0;
    geometry::TriangleMesh scaled = mesh;
    if (scale != 1.0) {
        for (auto& v : scaled.vertices_mm) v *= float(scale);
        cam.T_world_camera.translation() *= scale;
    }
    const render::RasterFrame f = render::rasterize(scaled, cam);
    io::GrayImage out;
    out.width = width;
    out.height = height;
    out.channels = 1;
    out.pixels.resize(std::size_t(width) * height);
    for (std::size_t i = 0; i < out.pixels.size(); ++i) out.pixels[i] = f.triangle[i] >= 0 ? 255 : 0;
    return out;
}

io::GrayImage undistortMask(const io::GrayImage& mask, const geometry::Camera& camera) {
    const geometry::Intrinsics& k = camera.intrinsics;
    const cv::Mat K = (cv::Mat_<double>(3, 3) << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
    const cv::Mat dist = (cv::Mat_<double>(5, 1) << k.k1, k.k2, k.p1, k.p2, k.k3);
    cv::Mat mapX, mapY, out;
    cv::initUndistortRectifyMap(K, dist, cv::Mat(), K, cv::Size(mask.width, mask.height), CV_32FC1, mapX, mapY);
    const cv::Mat in(mask.height, mask.width, CV_8U, const_cast<std::uint8_t*>(mask.pixels.data()));
    cv::remap(in, out, mapX, mapY, cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
    io::GrayImage g;
    g.width = out.cols;
    g.height = out.rows;
    g.channels = 1;
    g.pixels.assign(out.datastart, out.dataend);
    return g;
}

QString HullData::summary() const {
    double mn = 1;
    for (double x : iou) mn = std::min(mn, x);
    return QStringLiteral("visual hull: %1 voxels of %2 mm, IoU min %3").arg(grid.count()).arg(grid.voxel_mm).arg(mn, 0, 'f', 4);
}

QJsonObject HullData::toJson() const {
    QJsonArray a;
    double mn = iou.empty() ? 0 : 1;
    for (double x : iou) {
        a.append(x);
        mn = std::min(mn, x);
    }
    QJsonArray cams;
    for (const QString& c : cameras) cams.append(c);
    return QJsonObject{{"views", int(cameras.size())}, {"cameras", cams}, {"iou", a}, {"iou_min", mn},
                       {"voxels", double(grid.count())}, {"voxel_size", grid.voxel_mm},
                       {"dims", QJsonArray{grid.dims.x(), grid.dims.y(), grid.dims.z()}}, {"carve_s", carve_s}};
}

QString CarveStage::title() const { return QCoreApplication::translate("Stages", "Reconstruction by projection"); }

QList<core::InputPort> CarveStage::inputs() const {
    return {core::port<calibration::ColourCalibration>("calibration"), core::port<segmentation::SilhouetteSet>("silhouettes")};
}

std::shared_ptr<const HullData> CarveStage::compute(core::StageContext& ctx) const {
    const auto cal = ctx.input<calibration::ColourCalibration>("calibration");
    const auto sil = ctx.input<segmentation::SilhouetteSet>("silhouettes");
    std::vector<CarveView> views;
    std::vector<io::GrayImage> undistorted;  // silhouettes of cameras with a lens model
    undistorted.reserve(cal->cameras.size());
    for (const calibration::CameraCalibration& c : cal->cameras) {
        const segmentation::ViewSilhouette* s = nullptr;
        for (const segmentation::ViewSilhouette& v : sil->views)
            if (v.camera == c.camera) s = &v;
        if (!s)
            throw Error(QStringLiteral("camera %1 is calibrated but has no silhouette; every calibrated camera must "
                                       "have a foot image")
                            .arg(c.camera));
        if (c.calibrated.intrinsics.hasDistortion()) {
            undistorted.push_back(undistortMask(s->mask, c.calibrated));
            views.push_back({c.camera, c.M, &undistorted.back()});
        } else {
            views.push_back({c.camera, c.M, &s->mask});
        }
    }
    for (const segmentation::ViewSilhouette& v : sil->views) {
        bool found = false;
        for (const CarveView& cv : views) found |= cv.camera == v.camera;
        if (!found)
            throw Error(QStringLiteral("camera %1 has a silhouette but no calibration; calibrate every camera").arg(v.camera));
    }
    ctx.report(0.05, QStringLiteral("bounding volume"));
    QElapsedTimer t;
    t.start();
    Eigen::AlignedBox3d box = silhouetteBoundingVolume(views, 2, ctx);
    const double minY = options_.clipBelowPlatform ? options_.platformY_mm : std::numeric_limits<double>::quiet_NaN();
    if (options_.clipBelowPlatform) box.min().y() = std::max(box.min().y(), options_.platformY_mm);
    ctx.report(0.2, QStringLiteral("carving"));
    auto out = std::make_shared<HullData>();
    out->grid = carveVolume(views, box, options_.voxel_mm, minY, 0, ctx);
    out->carve_s = t.elapsed() / 1000.0;
    for (const CarveView& v : views) out->cameras.push_back(v.camera);
    if (options_.reprojectionCheck) {
        const geometry::TriangleMesh hull = voxelBoundaryMesh(out->grid);
        for (std::size_t i = 0; i < views.size(); ++i) {
            ctx.throwIfCancelled();
            ctx.report(0.6 + 0.4 * i / views.size(), QStringLiteral("reprojecting into %1").arg(views[i].camera));
            out->iou.push_back(segmentation::maskIoU(projectMeshMask(hull, views[i].M, views[i].silhouette->width, views[i].silhouette->height),
                                       *views[i].silhouette));
        }
    }
    return out;
}

QString HullFootStage::title() const { return QCoreApplication::translate("Stages", "Surface voxels of one foot"); }

std::shared_ptr<const geometry::CloudData> HullFootStage::compute(core::StageContext& ctx) const {
    const auto hull = ctx.input<HullData>("hull");
    std::vector<std::size_t> sizes;
    const std::vector<int> labels = labelComponents(hull->grid, &sizes);
    if (sizes.size() < 2 || sizes[1] < sizes[0] / 10)
        throw Error(QStringLiteral("the visual hull has %1 large part(s), not two feet; check that both feet stand apart "
                                   "on the platform (the hull joins feet that touch)")
                        .arg(sizes.size() >= 2 && sizes[1] >= sizes[0] / 10 ? 2 : int(std::min<std::size_t>(1, sizes.size()))));
    double meanX[2] = {0, 0};
    for (int k = 0; k < hull->grid.dims.z(); ++k)
        for (int j = 0; j < hull->grid.dims.y(); ++j)
            for (int i = 0; i < hull->grid.dims.x(); ++i) {
                const int l = labels[hull->grid.index(i, j, k)];
                if (l == 1 || l == 2) meanX[l - 1] += hull->grid.centre(i, j, k).x();
            }
    meanX[0] /= double(sizes[0]);
    meanX[1] /= double(sizes[1]);
    const int leftLabel = meanX[0] > meanX[1] ? 1 : 2;  // the left foot stands on +X
    const int label = options_.foot == "left" ? leftLabel : 3 - leftLabel;
    ctx.throwIfCancelled();
    auto out = std::make_shared<geometry::CloudData>();
    out->cloud = surfacePoints(hull->grid, &labels, label, options_.offset_vox);
    out->cloud.frame = QStringLiteral("world");
    out->source = QStringLiteral("surface voxels (%1 foot)").arg(options_.foot);
    return out;
}

}  // namespace pedis::reconstruction
