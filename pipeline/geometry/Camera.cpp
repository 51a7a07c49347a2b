#include "geometry/Camera.h"

#include <QJsonArray>
#include <cmath>

#include "core/Error.h"
#include "core/Limits.h"

namespace pedis::geometry {

Intrinsics Intrinsics::fromFov(int width, int height, double hfovDeg, double vfovDeg) {
    Intrinsics k;
    k.width = width;
    k.height = height;
    const double toRad = M_PI / 180.0;
    k.fx = 0.5 * width / std::tan(0.5 * hfovDeg * toRad);
    k.fy = 0.5 * height / std::tan(0.5 * vfovDeg * toRad);
    k.cx = 0.5 * (width - 1);
    k.cy = 0.5 * (height - 1);
    return k;
}

Eigen::Matrix3d Intrinsics::K() const {
    Eigen::Matrix3d m;
    m << fx, 0, cx, 0, fy, cy, 0, 0, 1;
    return m;
}

std::optional<Eigen::Vector2d> Camera::projectCamera(const Eigen::Vector3d& p) const {
    if (p.z() <= 0) return std::nullopt;
    const Intrinsics& k = intrinsics;
    double x = p.x() / p.z(), y = p.y() / p.z();
    if (k.hasDistortion()) {  // OpenCV's model (Brown-Conrady)
        const double r2 = x * x + y * y;
        const double radial = 1 + r2 * (k.k1 + r2 * (k.k2 + r2 * k.k3));
        const double xd = x * radial + 2 * k.p1 * x * y + k.p2 * (r2 + 2 * x * x);
        const double yd = y * radial + k.p1 * (r2 + 2 * y * y) + 2 * k.p2 * x * y;
        x = xd;
        y = yd;
    }
    return Eigen::Vector2d(k.fx * x + k.cx, k.fy * y + k.cy);
}

std::optional<Eigen::Vector2d> Camera::projectWorld(const Eigen::Vector3d& p) const {
    return projectCamera(T_world_camera.inverse() * p);
}

Eigen::Vector3d Camera::backProject(double u, double v, double z) const {
    const Intrinsics& k = intrinsics;
    return {(u - k.cx) / k.fx * z, (v - k.cy) / k.fy * z, z};
}

Eigen::Matrix<double, 3, 4> Camera::projectionMatrix() const {
    const Eigen::Isometry3d T_camera_world = T_world_camera.inverse();
    Eigen::Matrix<double, 3, 4> Rt;
    Rt.leftCols<3>() = T_camera_world.rotation();
    Rt.col(3) = T_camera_world.translation();
    return intrinsics.K() * Rt;
}

Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                         const Eigen::Vector3d& up) {
    const Eigen::Vector3d z = (target - eye).normalized();  // forward
    Eigen::Vector3d x = z.cross(up);  // image right: x = y × z with image y = -up (down)
    if (x.norm() < 1e-9) x = z.unitOrthogonal();
    x.normalize();
    const Eigen::Vector3d y = z.cross(x);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear().col(0) = x;
    T.linear().col(1) = y;
    T.linear().col(2) = z;
    T.translation() = eye;
    return T;
}

QJsonArray matrixToJson(const Eigen::MatrixXd& m) {
    QJsonArray rows;
    for (int r = 0; r < m.rows(); ++r) {
        QJsonArray row;
        for (int c = 0; c < m.cols(); ++c) row.append(m(r, c));
        rows.append(row);
    }
    return rows;
}

namespace {

double number(const QJsonObject& o, const char* key) {
    const QJsonValue v = o.value(QLatin1String(key));
    if (!v.isDouble())
        throw Error(QStringLiteral("camera description: '%1' is missing or not a number").arg(key));
    return v.toDouble();
}

}  // namespace

QJsonObject toJson(const Camera& c) {
    const Intrinsics& k = c.intrinsics;
    return QJsonObject{
        {"name", c.name},
        {"serial", c.serial},
        {"intrinsics", QJsonObject{{"width_px", k.width}, {"height_px", k.height},
                                   {"fx_px", k.fx}, {"fy_px", k.fy}, {"cx_px", k.cx},
                                   {"cy_px", k.cy}, {"k1", k.k1}, {"k2", k.k2}, {"p1", k.p1},
                                   {"p2", k.p2}, {"k3", k.k3}}},
        {"T_world_camera_mm", matrixToJson(c.T_world_camera.matrix())},
    };
}

Camera cameraFromJson(const QJsonObject& json) {
    Camera c;
    c.name = json.value("name").toString();
    c.serial = json.value("serial").toString();
    const QJsonObject k = json.value("intrinsics").toObject();
    Intrinsics& in = c.intrinsics;
    // The image size bounds every buffer later sized from it (issue 18 part 5: a 20000 x 20000
    // camera took 14 GB before it was refused): checked here, before any work, in double.
    const double w = number(k, "width_px"), h = number(k, "height_px");
    if (!(w >= 1 && h >= 1 && w <= limits::kMaxImageSide_px && h <= limits::kMaxImageSide_px &&
          w * h <= double(limits::kMaxImagePixels)) || w != std::floor(w) || h != std::floor(h))
        throw Error(QStringLiteral("camera '%1': an image of %2 x %3 px is outside the limits (1-%4 px per side, "
                                   "at most %5 MP); correct width_px and height_px in the camera description")
                        .arg(c.name)
                        .arg(w, 0, 'g', 10)
                        .arg(h, 0, 'g', 10)
                        .arg(limits::kMaxImageSide_px)
                        .arg(limits::kMaxImagePixels / 1'000'000));
    in.width = int(w);
    in.height = int(h);
    in.fx = number(k, "fx_px");
    in.fy = number(k, "fy_px");
    in.cx = number(k, "cx_px");
    in.cy = number(k, "cy_px");
    in.k1 = k.value("k1").toDouble();
    in.k2 = k.value("k2").toDouble();
    in.p1 = k.value("p1").toDouble();
    in.p2 = k.value("p2").toDouble();
    in.k3 = k.value("k3").toDouble();
    const QJsonArray rows = json.value("T_world_camera_mm").toArray();
    if (rows.size() != 4)
        throw Error(QStringLiteral("camera '%1': T_world_camera_mm must be a 4x4 matrix").arg(c.name));
    Eigen::Matrix4d m;
    for (int r = 0; r < 4; ++r) {
        const QJsonArray row = rows[r].toArray();
        if (row.size() != 4)
            throw Error(QStringLiteral("camera '%1': T_world_camera_mm must be 4x4").arg(c.name));
        for (int col = 0; col < 4; ++col) m(r, col) = row[col].toDouble();
    }
    if (!m.allFinite() || !std::isfinite(in.cx) || !std::isfinite(in.cy) || !(in.fx > 0 && in.fx < 1e9) || !(in.fy > 0 && in.fy < 1e9))
        throw Error(QStringLiteral("camera '%1': the focal lengths must be positive and every intrinsic and "
                                   "T_world_camera_mm value finite; correct the camera description").arg(c.name));
    c.T_world_camera.matrix() = m;
    return c;
}

}  // namespace pedis::geometry
