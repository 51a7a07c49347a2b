#include "reconstruction/colour/Fusion.h"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Dense>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <cmath>

#include "surface/HoppeSurface.h"
#include "core/Error.h"
#include "core/Session.h"
#include "geometry/Camera.h"
#include "io/CloudIO.h"
#include "surface/PoissonMesh.h"

namespace pedis::reconstruction {
namespace {

pcl::PointCloud<pcl::PointXYZ>::Ptr toPcl(const std::vector<Eigen::Vector3f>& pts) {
    pcl::PointCloud<pcl::PointXYZ>::Ptr c(new pcl::PointCloud<pcl::PointXYZ>);
    c->reserve(pts.size());
    for (const auto& p : pts) c->push_back({p.x(), p.y(), p.z()});
    return c;
}

struct IcpState {
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    double rms = 0, overlap = 0;
};

// Point-to-plane ICP of `src` onto `dst` (with dst's normals), pairs within `maxDist`.
// Each step solves the linearised 6-parameter least squares (small rotation) exactly.
// planar: only the rotation about Y and the shift in X and Z (the platform plane stays).
void icpRound(const std::vector<Eigen::Vector3f>& src, const geometry::PointCloud& dst,
              const pcl::KdTreeFLANN<pcl::PointXYZ>& tree, double maxDist, int iterations,
              bool planar, IcpState& s) {
    std::vector<int> idx(1);
    std::vector<float> d2(1);
    for (int it = 0; it < iterations; ++it) {
        Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
        Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
        std::size_t pairs = 0;
        for (const auto& p0 : src) {
            const Eigen::Vector3d p = (s.T * p0.cast<double>().homogeneous()).head<3>();
            if (tree.nearestKSearch(pcl::PointXYZ{float(p.x()), float(p.y()), float(p.z())}, 1, idx,
                                    d2) < 1)
                continue;
            if (double(d2[0]) > maxDist * maxDist) continue;
            const Eigen::Vector3d q = dst.points_mm[std::size_t(idx[0])].cast<double>();
            const Eigen::Vector3d n = dst.normals[std::size_t(idx[0])].cast<double>();
            Eigen::Matrix<double, 6, 1> J;
            J << p.cross(n), n;
            const double r = (p - q).dot(n);
            A += J * J.transpose();
            b -= J * r;
            ++pairs;
        }
        if (pairs < 6) break;
        Eigen::Matrix<double, 6, 1> x = Eigen::Matrix<double, 6, 1>::Zero();
        if (planar) {
            const int k[3] = {1, 3, 5};  // omega_y, t_x, t_z
            Eigen::Matrix3d a;
            Eigen::Vector3d c;
            for (int r = 0; r < 3; ++r) {
                c[r] = b[k[r]];
                for (int q = 0; q < 3; ++q) a(r, q) = A(k[r], k[q]);
            }
            const Eigen::Vector3d y = a.ldlt().solve(c);
            for (int r = 0; r < 3; ++r) x[k[r]] = y[r];
        } else {
            x = A.ldlt().solve(b);
        }
        Eigen::Matrix4d step = Eigen::Matrix4d::Identity();
        step.topLeftCorner<3, 3>() = (Eigen::AngleAxisd(x[0], Eigen::Vector3d::UnitX()) *
                                      Eigen::AngleAxisd(x[1], Eigen::Vector3d::UnitY()) *
                                      Eigen::AngleAxisd(x[2], Eigen::Vector3d::UnitZ()))
                                         .toRotationMatrix();
        step.topRightCorner<3, 1>() = x.tail<3>();
        s.T = step * s.T;
        if (x.head<3>().norm() < 1e-6 && x.tail<3>().norm() < 1e-4) break;
    }
}

// Point-to-plane RMS and overlap of `src` (moved by T) against `dst` within `maxDist`.
void measure(const std::vector<Eigen::Vector3f>& src, const geometry::PointCloud& dst,
             const pcl::KdTreeFLANN<pcl::PointXYZ>& tree, double maxDist, IcpState& s) {
    std::vector<int> idx(1);
    std::vector<float> d2(1);
    double sum = 0;
    std::size_t n = 0;
    for (const auto& p0 : src) {
        const Eigen::Vector3d p = (s.T * p0.cast<double>().homogeneous()).head<3>();
        if (tree.nearestKSearch(pcl::PointXYZ{float(p.x()), float(p.y()), float(p.z())}, 1, idx,
                                d2) < 1)
            continue;
        if (double(d2[0]) > maxDist * maxDist) continue;
        const double r = (p - dst.points_mm[std::size_t(idx[0])].cast<double>())
                             .dot(dst.normals[std::size_t(idx[0])].cast<double>());
        sum += r * r;
        ++n;
    }
    s.rms = n ? std::sqrt(sum / double(n)) : 0;
    s.overlap = src.empty() ? 0 : double(n) / double(src.size());
}

// True when the depth camera saw past `p_world` by at least `margin` at its pixel and the 8
// around it (all with a return): the point lies in observed free space.
bool inSeenFreeSpace(const DepthView& v, const Eigen::Vector3d& p_world, double margin) {
    const Eigen::Vector3d p = v.camera.T_world_camera.inverse() * p_world;
    if (p.z() <= 1) return false;
    const geometry::Intrinsics& k = v.camera.intrinsics;
    const long u = std::lround(k.fx * p.x() / p.z() + k.cx),
               w = std::lround(k.fy * p.y() / p.z() + k.cy);
    if (u < 1 || w < 1 || u + 1 >= k.width || w + 1 >= k.height) return false;
    for (long dv = -1; dv <= 1; ++dv)
        for (long du = -1; du <= 1; ++du) {
            const float z =
                v.z_mm[std::size_t(w + dv) * std::size_t(k.width) + std::size_t(u + du)];
            if (z <= 0 || double(z) < p.z() + margin) return false;
        }
    return true;
}

}  // namespace

DepthView depthViewOf(const geometry::Camera& camera, const geometry::PointCloud& cloud) {
    DepthView v;
    v.camera = camera;
    const geometry::Intrinsics& k = camera.intrinsics;
    v.z_mm.assign(std::size_t(k.width) * std::size_t(k.height), 0.f);
    const Eigen::Isometry3d T = camera.T_world_camera.inverse();
    for (const auto& q : cloud.points_mm) {
        const Eigen::Vector3d p = T * q.cast<double>();
        if (p.z() <= 1) continue;
        const long u = std::lround(k.fx * p.x() / p.z() + k.cx),
                   w = std::lround(k.fy * p.y() / p.z() + k.cy);
        if (u < 0 || w < 0 || u >= k.width || w >= k.height) continue;
        float& z = v.z_mm[std::size_t(w) * std::size_t(k.width) + std::size_t(u)];
        if (z == 0 || float(p.z()) < z) z = float(p.z());
    }
    return v;
}

RgbdFeetData loadSessionRgbdFeet(const SessionRgbdOptions& o, core::Progress& progress) {
    RgbdFeetData out;
    const auto hullOnly = [&](const QString& why) {
        out.available = false;
        out.message = QCoreApplication::translate(
                          "Stages", "%1; the feet are meshed from the visual hull only")
                          .arg(why);
        return out;
    };
    if (!o.fuse)
        return hullOnly(QCoreApplication::translate(
            "Stages", "fusion with the RGB-D clouds is off (rgbd.fuse)"));
    if (o.session.isEmpty())
        return hullOnly(
            QCoreApplication::translate("Stages", "no session folder, so no RGB-D clouds"));
    const core::Session session = core::Session::load(o.session);
    const QJsonObject rgbd = session.json().value("rgbd").toObject();
    const QJsonObject files = rgbd.value("clouds").toObject();
    if (files.isEmpty())
        return hullOnly(QCoreApplication::translate(
            "Stages", "the session has no RGB-D clouds (session.json \"rgbd\".\"clouds\")"));
    geometry::CameraClouds clouds;
    QMap<QString, geometry::Camera> cameras;
    for (const QJsonValue& c : rgbd.value("cameras").toArray()) {
        const geometry::Camera cam = geometry::cameraFromJson(c.toObject());
        cameras[cam.name] = cam;
    }
    for (auto it = files.begin(); it != files.end(); ++it) {  // sorted by camera name
        progress.throwIfCancelled();
        const QString path = QDir(o.session).filePath(it.value().toString());
        try {
            clouds.clouds.push_back(io::readCloud(path));
        } catch (const Error& e) {
            return hullOnly(
                QCoreApplication::translate("Stages", "RGB-D cloud of %1 not usable: %2")
                    .arg(it.key(), e.message()));
        }
        clouds.cameras.push_back(it.key());
        out.points += clouds.clouds.back().size();
        if (cameras.contains(it.key())) {
            clouds.viewpoints_mm.push_back(
                cameras[it.key()].T_world_camera.translation().cast<float>());
            out.depthViews.push_back(depthViewOf(cameras[it.key()], clouds.clouds.back()));
        }
    }
    if (clouds.viewpoints_mm.size() != clouds.clouds.size()) clouds.viewpoints_mm.clear();
    out.views = clouds.clouds.size();
    try {
        out.feet = reconstruction::registerFeet(clouds, reconstruction::RegisterFeetOptions{}, progress);
    } catch (const CancelledError&) {
        throw;
    } catch (const Error& e) {
        return hullOnly(
            QCoreApplication::translate("Stages",
                                        "the RGB-D clouds could not be registered (%1); check that "
                                        "they are in the platform's world frame, in mm")
                .arg(e.message()));
    }
    out.available = true;
    out.message =
        QCoreApplication::translate(
            "Stages", "%1 RGB-D views, %2 points; registered feet: left %3, right %4 points")
            .arg(out.views)
            .arg(out.points)
            .arg(out.feet.left.size())
            .arg(out.feet.right.size());
    return out;
}

QString SessionRgbdStage::title() const {
    return QCoreApplication::translate("Stages", "RGB-D clouds of the session");
}

std::shared_ptr<const RgbdFeetData> SessionRgbdStage::compute(core::StageContext& ctx) const {
    ctx.report(0.05, QStringLiteral("reading the RGB-D clouds"));
    auto out = std::make_shared<RgbdFeetData>(
        loadSessionRgbdFeet(options_, ctx));
    ctx.report(1.0, out->message);
    return out;
}

QJsonObject FusionData::toJson() const {
    QJsonArray T;
    for (int r = 0; r < 4; ++r)
        T.append(
            QJsonArray{correction(r, 0), correction(r, 1), correction(r, 2), correction(r, 3)});
    return QJsonObject{{"fused", fused},
                       {"points_depth", qint64(depthPoints)},
                       {"points_hull", qint64(hullPoints)},
                       {"points_hull_total", qint64(hullPointsTotal)},
                       {"points_hull_free_space", qint64(hullFreeSpace)},
                       {"registration_residual_mm", residual_mm},
                       {"registration_overlap", overlap},
                       {"registration_shift_mm", shift_mm},
                       {"registration_rotation_deg", rotation_deg},
                       {"correction", T},
                       {"message", message}};
}

FusionData fuseHullAndDepth(const geometry::PointCloud& hull, const geometry::PointCloud& depth,
                            const FusionOptions& o, const std::vector<DepthView>& views) {
    FusionData out;
    out.hullPointsTotal = hull.size();
    const auto hullOnly = [&](const QString& why) {
        out.fused = false;
        out.cloud = hull;
        out.depthPoints = 0;
        out.hullPoints = hull.size();
        out.message =
            QCoreApplication::translate("Stages", "%1 foot: %2; meshed from the visual hull only")
                .arg(o.foot, why);
        return out;
    };
    if (hull.size() < 50 || hull.normals.size() != hull.size())
        throw Error(QStringLiteral("fusion: the %1 foot's hull cloud needs at least 50 points with "
                                   "normals (it has %2)")
                        .arg(o.foot)
                        .arg(hull.size()));
    if (depth.size() < 50)
        return hullOnly(
            QCoreApplication::translate("Stages", "only %1 RGB-D points").arg(depth.size()));
    if (depth.normals.size() != depth.size())
        return hullOnly(QCoreApplication::translate("Stages", "the RGB-D points have no normals"));

    pcl::KdTreeFLANN<pcl::PointXYZ> hullTree;
    hullTree.setInputCloud(toPcl(hull.points_mm));
    IcpState s;
    if (o.registration != QLatin1String("none")) {
        const bool planar = o.registration == QLatin1String("planar");
        icpRound(depth.points_mm, hull, hullTree, o.coarseCorrespondence_mm, o.iterations, planar,
                 s);
        icpRound(depth.points_mm, hull, hullTree, o.fineCorrespondence_mm, o.iterations, planar, s);
    }
    measure(depth.points_mm, hull, hullTree, o.fineCorrespondence_mm, s);
    out.correction = s.T;
    out.residual_mm = s.rms;
    out.overlap = s.overlap;
    out.shift_mm = s.T.topRightCorner<3, 1>().norm();
    out.rotation_deg =
        Eigen::AngleAxisd(Eigen::Matrix3d(s.T.topLeftCorner<3, 3>())).angle() * 180 / M_PI;
    const QString fit = QCoreApplication::translate(
                            "Stages", "overlap %1 %, residual %2 mm, correction %3 mm / %4 deg")
                            .arg(100 * s.overlap, 0, 'f', 1)
                            .arg(s.rms, 0, 'f', 2)
                            .arg(out.shift_mm, 0, 'f', 2)
                            .arg(out.rotation_deg, 0, 'f', 2);
    if (s.overlap < o.minOverlap || s.rms > o.maxResidual_mm || out.shift_mm > o.maxShift_mm ||
        out.rotation_deg > o.maxRotation_deg)
        return hullOnly(
            QCoreApplication::translate(
                "Stages",
                "the RGB-D points do not fit the hull (%1; limits: overlap %2 %, residual %3 mm, "
                "%4 mm, %5 deg): the clouds are probably in another frame or of another foot; "
                "check the RGB-D calibration")
                .arg(fit)
                .arg(100 * o.minOverlap, 0, 'f', 0)
                .arg(o.maxResidual_mm)
                .arg(o.maxShift_mm)
                .arg(o.maxRotation_deg));

    // Depth points where they exist, the hull where the depth cameras saw nothing.
    out.fused = true;
    out.cloud.frame = hull.frame;
    const Eigen::Matrix3f R = s.T.topLeftCorner<3, 3>().cast<float>();
    const Eigen::Vector3f t = s.T.topRightCorner<3, 1>().cast<float>();
    std::vector<Eigen::Vector3f> moved;
    moved.reserve(depth.size());
    for (std::size_t i = 0; i < depth.size(); ++i) {
        moved.push_back(R * depth.points_mm[i] + t);
        out.cloud.points_mm.push_back(moved.back());
        out.cloud.normals.push_back((R * depth.normals[i]).normalized());
    }
    out.depthPoints = depth.size();
    pcl::KdTreeFLANN<pcl::PointXYZ> depthTree;
    depthTree.setInputCloud(toPcl(moved));
    std::vector<int> idx(1);
    std::vector<float> d2(1);
    const Eigen::Matrix4d Tinv = s.T.inverse();  // the hull into the depth cameras' frame
    for (std::size_t i = 0; i < hull.size(); ++i) {
        const auto& p = hull.points_mm[i];
        if (depthTree.nearestKSearch(pcl::PointXYZ{p.x(), p.y(), p.z()}, 1, idx, d2) > 0 &&
            double(d2[0]) <= o.gap_mm * o.gap_mm)
            continue;
        const Eigen::Vector3d q = (Tinv * p.cast<double>().homogeneous()).head<3>();
        bool free = false;
        for (const DepthView& v : views) free = free || inSeenFreeSpace(v, q, o.freeSpaceMargin_mm);
        if (free) {
            ++out.hullFreeSpace;
            continue;
        }
        out.cloud.points_mm.push_back(p);
        out.cloud.normals.push_back(hull.normals[i]);
        ++out.hullPoints;
    }
    out.message =
        QCoreApplication::translate("Stages",
                                    "%1 foot fused: %2 depth points + %3 of %4 hull points, "
                                    "%5 hull points in seen free space dropped (%6)")
            .arg(o.foot)
            .arg(out.depthPoints)
            .arg(out.hullPoints)
            .arg(out.hullPointsTotal)
            .arg(out.hullFreeSpace)
            .arg(fit);
    return out;
}

QString FuseRgbdStage::title() const {
    return QCoreApplication::translate("Stages", "Fuse RGB-D and hull");
}

QString FuseRgbdStage::validate() const {
    if (options_.fineCorrespondence_mm > options_.coarseCorrespondence_mm)
        return QCoreApplication::translate(
            "Stages", "fine_correspondence_mm must not exceed coarse_correspondence_mm");
    return {};
}

QList<core::InputPort> FuseRgbdStage::inputs() const {
    return {core::port<geometry::CloudData>("hull"), core::port<RgbdFeetData>("rgbd")};
}

std::shared_ptr<const FusionData> FuseRgbdStage::compute(core::StageContext& ctx) const {
    const auto hull = ctx.input<geometry::CloudData>("hull");
    const auto rgbd = ctx.input<RgbdFeetData>("rgbd");
    std::shared_ptr<FusionData> out;
    if (!rgbd->available) {
        out = std::make_shared<FusionData>();
        out->cloud = hull->cloud;
        out->hullPoints = out->hullPointsTotal = hull->cloud.size();
        out->message = QCoreApplication::translate("Stages", "%1 foot: hull only (%2)")
                           .arg(options_.foot, rgbd->message);
    } else {
        ctx.report(0.1, QStringLiteral("ICP of the depth points onto the hull"));
        const auto& depth =
            options_.foot == QLatin1String("left") ? rgbd->feet.left : rgbd->feet.right;
        out = std::make_shared<FusionData>(
            fuseHullAndDepth(hull->cloud, depth, options_, rgbd->depthViews));
    }
    ctx.report(1.0, out->message);
    return out;
}

QString FusedMeshStage::title() const {
    return QCoreApplication::translate("Stages", "Foot surface");
}

std::shared_ptr<const geometry::MeshData> FusedMeshStage::compute(core::StageContext& ctx) const {
    const auto in = ctx.input<FusionData>("cloud");
    const QString method = in->fused ? options_.fusedMethod : options_.method;
    ctx.report(0.1, method);
    auto out = std::make_shared<geometry::MeshData>();
    if (method == QLatin1String("poisson")) {
        surface::PoissonOptions po;
        po.clampToPlatform = options_.clampToPlatform;
        po.platformY_mm = options_.platformY_mm;
        // Hull points are no measured surface: no refinement onto them, the tree as measured
        // for this pipeline (README).
        po.samplesPerNode = 2;
        po.refineRadius_mm = 0;
        out->mesh = surface::poissonMesh(in->cloud, po, SIZE_MAX, ctx);
    } else {
        surface::HoppeOptions ho;
        ho.neighbourhoodSize = options_.neighbourhoodSize;
        ho.sampleSpacing_mm = options_.sampleSpacing_mm;
        ho.clampToPlatform = options_.clampToPlatform;
        ho.platformY_mm = options_.platformY_mm;
        out->mesh = surface::hoppeSurface(in->cloud, ho, ctx);
    }
    out->source = QStringLiteral("%1 surface of the %2 cloud")
                      .arg(method == QLatin1String("poisson") ? QStringLiteral("Poisson")
                                                              : QStringLiteral("Hoppe"),
                           in->fused ? QStringLiteral("fused") : QStringLiteral("hull"));
    return out;
}

}  // namespace pedis::reconstruction
