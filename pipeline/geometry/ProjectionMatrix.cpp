#include "geometry/ProjectionMatrix.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <Eigen/Dense>
#include <Eigen/SVD>
#include <cmath>

#include "core/Error.h"

namespace pedis::geometry {
namespace {

Eigen::Vector2d project(const Matrix34& M, const Eigen::Vector3d& X) {
    const Eigen::Vector3d p = M.leftCols<3>() * X + M.col(3);
    return p.head<2>() / p.z();
}

struct Normalisation {
    Eigen::Vector3d mX = Eigen::Vector3d::Zero();
    Eigen::Vector2d mx = Eigen::Vector2d::Zero();
    double sX = 1, sx = 1;
    Eigen::Matrix4d U = Eigen::Matrix4d::Identity();  ///< normalised world = U world
    Eigen::Matrix3d T = Eigen::Matrix3d::Identity();  ///< normalised pixel = T pixel
};

// Hartley: centroid to the origin, mean distance sqrt(3) (world) and sqrt(2) (pixels).
Normalisation normalisation(const std::vector<Correspondence>& c) {
    Normalisation z;
    const double n = double(c.size());
    for (const auto& x : c) {
        z.mX += x.world_mm;
        z.mx += x.pixel;
    }
    z.mX /= n;
    z.mx /= n;
    double dX = 0, dx = 0;
    for (const auto& x : c) {
        dX += (x.world_mm - z.mX).norm();
        dx += (x.pixel - z.mx).norm();
    }
    z.sX = std::sqrt(3.0) * n / std::max(dX, 1e-12);
    z.sx = std::sqrt(2.0) * n / std::max(dx, 1e-12);
    z.U.topLeftCorner<3, 3>() *= z.sX;
    z.U.block<3, 1>(0, 3) = -z.sX * z.mX;
    z.T.topLeftCorner<2, 2>() *= z.sx;
    z.T.block<2, 1>(0, 2) = -z.sx * z.mx;
    return z;
}

Matrix34 scaleM34(const Matrix34& M) {
    return std::abs(M(2, 3)) > 1e-12 * M.norm() ? Matrix34(M / M(2, 3)) : Matrix34(M / M.norm());
}

}  // namespace

QString dltMethodName(DltMethod m) {
    return m == DltMethod::M34Lu ? QStringLiteral("m34_lu") : QStringLiteral("normalised_svd");
}

DltMethod parseDltMethod(const QString& name) {
    if (name == "m34_lu") return DltMethod::M34Lu;
    if (name == "normalised_svd") return DltMethod::NormalisedSvd;
    throw Error(QStringLiteral("unknown DLT method '%1'; choose m34_lu or normalised_svd").arg(name));
}

void checkCorrespondences(const std::vector<Correspondence>& c, const QString& camera, int minPoints) {
    const int need = std::max(6, minPoints);
    if (int(c.size()) < need)
        throw Error(QStringLiteral("camera %1: only %2 line-grid intersections matched, %3 needed for "
                                   "the 12-parameter matrix; check that the pattern fills the middle of "
                                   "the image, is lit and in focus")
                        .arg(camera)
                        .arg(c.size())
                        .arg(need));
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& x : c) mean += x.world_mm;
    mean /= double(c.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& x : c) cov += (x.world_mm - mean) * (x.world_mm - mean).transpose();
    const Eigen::Vector3d s = Eigen::JacobiSVD<Eigen::Matrix3d>(cov).singularValues();
    // Spread along the thinnest direction relative to the widest (standard deviations).
    const double ratio = std::sqrt(std::max(0.0, s[2]) / std::max(1e-30, s[0]));
    if (ratio < 0.02)
        throw Error(QStringLiteral("camera %1: the %2 matched intersections are (nearly) coplanar "
                                   "(thickness %3 % of their extent); the 12-parameter matrix needs "
                                   "points on at least two non-parallel faces of the pattern: turn "
                                   "the pattern so that the camera sees two of its faces")
                        .arg(camera)
                        .arg(c.size())
                        .arg(100 * ratio, 0, 'f', 2));
}

Matrix34 solveProjection(const std::vector<Correspondence>& c, DltMethod method) {
    const int n = int(c.size());
    if (n < 6)
        throw Error(QStringLiteral("the projection matrix needs at least 6 correspondences, got %1").arg(n));
    if (method == DltMethod::M34Lu) {
        // u (m31 X + m32 Y + m33 Z + 1) = m11 X + m12 Y + m13 Z + m14, likewise for v.
        Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 11);
        Eigen::VectorXd b(2 * n);
        for (int i = 0; i < n; ++i) {
            const Eigen::Vector3d& X = c[std::size_t(i)].world_mm;
            const double u = c[std::size_t(i)].pixel.x(), v = c[std::size_t(i)].pixel.y();
            A.block<1, 3>(2 * i, 0) = X.transpose();
            A(2 * i, 3) = 1;
            A.block<1, 3>(2 * i, 8) = -u * X.transpose();
            b[2 * i] = u;
            A.block<1, 3>(2 * i + 1, 4) = X.transpose();
            A(2 * i + 1, 7) = 1;
            A.block<1, 3>(2 * i + 1, 8) = -v * X.transpose();
            b[2 * i + 1] = v;
        }
        const Eigen::MatrixXd AtA = A.transpose() * A;
        Eigen::PartialPivLU<Eigen::MatrixXd> lu(AtA);
        if (std::abs(lu.determinant()) < 1e-300 || !std::isfinite(lu.determinant()))
            throw Error(QStringLiteral("the m34 = 1 system is singular: the points are degenerate or "
                                       "the world origin lies in the camera's focal plane; use the "
                                       "normalised DLT"));
        const Eigen::VectorXd m = lu.solve(A.transpose() * b);
        Matrix34 M;
        M << m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8], m[9], m[10], 1.0;
        return M;
    }
    const Normalisation nz = normalisation(c);
    const double sX = nz.sX, sx = nz.sx;
    const Eigen::Vector3d mX = nz.mX;
    const Eigen::Vector2d mx = nz.mx;
    const Eigen::Matrix4d& U = nz.U;
    const Eigen::Matrix3d& T = nz.T;
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 12);
    for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d X = sX * (c[std::size_t(i)].world_mm - mX);
        const Eigen::Vector2d p = sx * (c[std::size_t(i)].pixel - mx);
        const Eigen::Vector4d Xh(X.x(), X.y(), X.z(), 1);
        A.block<1, 4>(2 * i, 0) = Xh.transpose();
        A.block<1, 4>(2 * i, 8) = -p.x() * Xh.transpose();
        A.block<1, 4>(2 * i + 1, 4) = Xh.transpose();
        A.block<1, 4>(2 * i + 1, 8) = -p.y() * Xh.transpose();
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
    const Eigen::VectorXd m = svd.matrixV().col(11);
    Matrix34 Mn;
    Mn << m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8], m[9], m[10], m[11];
    const Matrix34 M = T.inverse() * Mn * U;
    return scaleM34(M);
}

double reprojectionRms(const Matrix34& M, const std::vector<Correspondence>& c, double* max_px) {
    double sum = 0, mx = 0;
    for (const auto& x : c) {
        const double e = (project(M, x.world_mm) - x.pixel).norm();
        sum += e * e;
        mx = std::max(mx, e);
    }
    if (max_px) *max_px = mx;
    return c.empty() ? 0.0 : std::sqrt(sum / double(c.size()));
}

Matrix34 refineProjection(const Matrix34& M0, const std::vector<Correspondence>& c, int iterations) {
    if (c.size() < 6) return M0;
    // Levenberg-Marquardt on the 12 entries of M in Hartley-normalised coordinates (every
    // entry of order 1, so that the damping is meaningful), scale fixed by projecting out the
    // step along M. The pixel scaling is uniform: the normalised cost is the pixel cost times a
    // constant, so the minimiser is the same.
    const Normalisation nz = normalisation(c);
    std::vector<Correspondence> cn = c;
    for (auto& x : cn) {
        x.world_mm = nz.sX * (x.world_mm - nz.mX);
        x.pixel = nz.sx * (x.pixel - nz.mx);
    }
    Matrix34 M = nz.T * M0 * nz.U.inverse();
    M /= M.norm();
    const auto cost = [&](const Matrix34& m) {
        double s = 0;
        for (const auto& x : cn) s += (project(m, x.world_mm) - x.pixel).squaredNorm();
        return s;
    };
    double current = cost(M), lambda = 1e-4;
    for (int it = 0; it < iterations; ++it) {
        Eigen::Matrix<double, 12, 12> H = Eigen::Matrix<double, 12, 12>::Zero();
        Eigen::Matrix<double, 12, 1> g = Eigen::Matrix<double, 12, 1>::Zero();
        for (const auto& x : cn) {
            const Eigen::Vector4d Xh(x.world_mm.x(), x.world_mm.y(), x.world_mm.z(), 1);
            const Eigen::Vector3d p = M * Xh;
            const double w = p.z();
            const Eigen::Vector2d r(p.x() / w - x.pixel.x(), p.y() / w - x.pixel.y());
            // Row-major parameter order: m11..m14, m21..m24, m31..m34.
            Eigen::Matrix<double, 2, 12> J = Eigen::Matrix<double, 2, 12>::Zero();
            J.block<1, 4>(0, 0) = Xh.transpose() / w;
            J.block<1, 4>(0, 8) = -p.x() / (w * w) * Xh.transpose();
            J.block<1, 4>(1, 4) = Xh.transpose() / w;
            J.block<1, 4>(1, 8) = -p.y() / (w * w) * Xh.transpose();
            H += J.transpose() * J;
            g += J.transpose() * r;
        }
        Eigen::Matrix<double, 12, 1> mvec;
        for (int r = 0; r < 3; ++r)
            for (int k = 0; k < 4; ++k) mvec[4 * r + k] = M(r, k);
        H += (mvec * mvec.transpose()) * (H.trace() + 1);
        bool improved = false;
        for (int tries = 0; tries < 10 && !improved; ++tries) {
            Eigen::Matrix<double, 12, 12> Hd = H;
            Hd.diagonal() *= 1 + lambda;
            const Eigen::Matrix<double, 12, 1> step = Hd.ldlt().solve(-g);
            Matrix34 candidate = M;
            for (int r = 0; r < 3; ++r)
                for (int k = 0; k < 4; ++k) candidate(r, k) += step[4 * r + k];
            candidate /= candidate.norm();
            const double next = cost(candidate);
            if (std::isfinite(next) && next < current) {
                improved = true;
                const double gain = (current - next) / std::max(current, 1e-300);
                M = candidate;
                current = next;
                lambda = std::max(1e-12, lambda / 10);
                if (gain < 1e-14) it = iterations;
            } else {
                lambda *= 10;
            }
        }
        if (!improved) break;
    }
    const Matrix34 out = nz.T.inverse() * M * nz.U;
    return reprojectionRms(out, c) <= reprojectionRms(M0, c) ? scaleM34(out) : M0;
}

Eigen::Vector2d projectDistorted(const Matrix34& M, double k1, double k2, const Eigen::Vector3d& X) {
    const DecomposedProjection d = decomposeProjection(M);
    const Eigen::Vector3d c = d.R_camera_world * X + d.t_camera_world_mm;
    const double x = c.x() / c.z(), y = c.y() / c.z(), r2 = x * x + y * y, f = 1 + k1 * r2 + k2 * r2 * r2;
    return {d.K(0, 0) * f * x + d.K(0, 2), d.K(1, 1) * f * y + d.K(1, 2)};
}

RadialRefinement refineWithRadialDistortion(const Matrix34& M, const std::vector<Correspondence>& c, int width,
                                            int height) {
    if (c.size() < 8)
        throw Error(QStringLiteral("the radial distortion refinement needs at least 8 matched points (%1 given)").arg(c.size()));
    const DecomposedProjection d = decomposeProjection(M);
    std::vector<std::vector<cv::Point3f>> object(1);
    std::vector<std::vector<cv::Point2f>> image(1);
    // Centred on the points' mean (float precision is then ample for mm-sized patterns).
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Correspondence& x : c) mean += x.world_mm;
    mean /= double(c.size());
    for (const Correspondence& x : c) {
        const Eigen::Vector3d q = x.world_mm - mean;
        object[0].emplace_back(float(q.x()), float(q.y()), float(q.z()));
        image[0].emplace_back(float(x.pixel.x()), float(x.pixel.y()));
    }
    cv::Mat K = (cv::Mat_<double>(3, 3) << d.K(0, 0), 0, d.K(0, 2), 0, d.K(1, 1), d.K(1, 2), 0, 0, 1);
    cv::Mat dist = cv::Mat::zeros(5, 1, CV_64F);
    std::vector<cv::Mat> rvecs, tvecs;
    const int flags = cv::CALIB_USE_INTRINSIC_GUESS | cv::CALIB_ZERO_TANGENT_DIST | cv::CALIB_FIX_K3;
    cv::calibrateCamera(object, image, cv::Size(width, height), K, dist, rvecs, tvecs, flags,
                        cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-12));
    cv::Mat Rcv;
    cv::Rodrigues(rvecs[0], Rcv);
    Eigen::Matrix3d R, Ke;
    for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) {
            R(r, k) = Rcv.at<double>(r, k);
            Ke(r, k) = K.at<double>(r, k);
        }
    const Eigen::Vector3d t = Eigen::Vector3d(tvecs[0].at<double>(0), tvecs[0].at<double>(1), tvecs[0].at<double>(2)) - R * mean;
    Matrix34 Rt;
    Rt.leftCols<3>() = R;
    Rt.col(3) = t;
    RadialRefinement out;
    out.M = Ke * Rt;
    if (out.M(2, 3) != 0) out.M /= out.M(2, 3);
    out.k1 = dist.at<double>(0);
    out.k2 = dist.at<double>(1);
    double sum = 0;
    for (const Correspondence& x : c) {
        const double e = (projectDistorted(out.M, out.k1, out.k2, x.world_mm) - x.pixel).norm();
        sum += e * e;
        out.max_px = std::max(out.max_px, e);
    }
    out.rms_px = std::sqrt(sum / double(c.size()));
    return out;
}

DecomposedProjection decomposeProjection(const Matrix34& Min) {
    Matrix34 M = Min / Min.block<1, 3>(2, 0).norm();
    if (M.leftCols<3>().determinant() < 0) M = -M;
    const Eigen::Vector3d m1 = M.block<1, 3>(0, 0).transpose(), m2 = M.block<1, 3>(1, 0).transpose(),
                          m3 = M.block<1, 3>(2, 0).transpose();
    const double u0 = m1.dot(m3), v0 = m2.dot(m3);
    const double au = m1.cross(m3).norm(), av = m2.cross(m3).norm();
    if (au <= 0 || av <= 0)
        throw Error(QStringLiteral("the projection matrix is degenerate (zero focal length); recalibrate"));
    Eigen::Matrix3d R;
    R.row(0) = ((m1 - u0 * m3) / au).transpose();
    R.row(1) = ((m2 - v0 * m3) / av).transpose();
    R.row(2) = m3.transpose();
    DecomposedProjection d;
    d.orthonormalityError = (R.transpose() * R - Eigen::Matrix3d::Identity()).norm();
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
    d.R_camera_world = svd.matrixU() * svd.matrixV().transpose();
    if (d.R_camera_world.determinant() < 0) {  // cannot happen after the sign choice; be safe
        Eigen::Matrix3d U = svd.matrixU();
        U.col(2) *= -1;
        d.R_camera_world = U * svd.matrixV().transpose();
    }
    d.K << au, 0, u0, 0, av, v0, 0, 0, 1;
    d.t_camera_world_mm = Eigen::Vector3d((M(0, 3) - u0 * M(2, 3)) / au, (M(1, 3) - v0 * M(2, 3)) / av, M(2, 3));
    return d;
}

geometry::Camera cameraFromProjection(const Matrix34& M, int width, int height, const QString& name) {
    const DecomposedProjection d = decomposeProjection(M);
    geometry::Camera cam;
    cam.name = name;
    cam.intrinsics.width = width;
    cam.intrinsics.height = height;
    cam.intrinsics.fx = d.K(0, 0);
    cam.intrinsics.fy = d.K(1, 1);
    cam.intrinsics.cx = d.K(0, 2);
    cam.intrinsics.cy = d.K(1, 2);
    Eigen::Isometry3d T_camera_world = Eigen::Isometry3d::Identity();
    T_camera_world.linear() = d.R_camera_world;
    T_camera_world.translation() = d.t_camera_world_mm;
    cam.T_world_camera = T_camera_world.inverse();
    return cam;
}

}  // namespace pedis::geometry
