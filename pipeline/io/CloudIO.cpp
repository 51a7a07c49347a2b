#include "io/CloudIO.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <QFileInfo>

#include "core/AtomicFile.h"
#include "core/Error.h"

namespace pedis::io {
namespace {

bool hasField(const pcl::PCLPointCloud2& c, const char* name) {
    for (const auto& f : c.fields)
        if (f.name == name) return true;
    return false;
}

}  // namespace

QStringList cloudExtensions() { return {QStringLiteral("ply"), QStringLiteral("pcd")}; }

geometry::PointCloud readCloud(const QString& path, double scaleToMm, const QString& frame) {
    const QFileInfo info(path);
    if (!info.isFile())
        throw Error(QStringLiteral("'%1': no such point-cloud file; check the path").arg(path));
    const QString ext = info.suffix().toLower();
    if (!cloudExtensions().contains(ext))
        throw Error(QStringLiteral("'%1': unknown point-cloud format '.%2'; use .ply or .pcd").arg(path, ext));
    pcl::PCLPointCloud2 raw;
    const std::string file = path.toStdString();
    const int rc = ext == QLatin1String("pcd") ? pcl::io::loadPCDFile(file, raw) : pcl::io::loadPLYFile(file, raw);
    if (rc < 0)
        throw Error(QStringLiteral("'%1': cannot be read as a %2 point cloud; check that the file is "
                                   "complete").arg(path, ext.toUpper()));
    if (!hasField(raw, "x") || !hasField(raw, "y") || !hasField(raw, "z"))
        throw Error(QStringLiteral("'%1': the cloud has no x, y, z fields").arg(path));
    pcl::PointCloud<pcl::PointXYZ> xyz;
    pcl::fromPCLPointCloud2(raw, xyz);
    const bool withNormals = hasField(raw, "normal_x");
    const bool withColours = hasField(raw, "rgb") || hasField(raw, "rgba");
    pcl::PointCloud<pcl::Normal> normals;
    pcl::PointCloud<pcl::PointXYZRGB> colours;
    if (withNormals) pcl::fromPCLPointCloud2(raw, normals);
    if (withColours) pcl::fromPCLPointCloud2(raw, colours);
    geometry::PointCloud out;
    out.frame = frame;
    const float s = float(scaleToMm);
    for (std::size_t i = 0; i < xyz.size(); ++i) {
        const Eigen::Vector3f p = xyz[i].getVector3fMap();
        if (!p.allFinite()) continue;
        out.points_mm.push_back(s * p);
        if (withNormals) {
            Eigen::Vector3f n = normals[i].getNormalVector3fMap();
            out.normals.push_back(n.allFinite() && n.norm() > 1e-6f ? n.normalized() : Eigen::Vector3f::Zero());
        }
        if (withColours) out.colors.push_back({colours[i].r, colours[i].g, colours[i].b});
    }
    if (out.points_mm.empty())
        throw Error(QStringLiteral("'%1': the cloud has no finite point (%2 points, all NaN or "
                                   "infinite); check the export of the other rig").arg(path).arg(xyz.size()));
    return out;
}

void writeCloud(const geometry::PointCloud& cloud, const QString& path) {
    const bool withNormals = cloud.normals.size() == cloud.size();
    const bool withColours = cloud.colors.size() == cloud.size();
    QByteArray header = "ply\nformat binary_little_endian 1.0\ncomment units mm, frame ";
    header += cloud.frame.toUtf8() + "\nelement vertex " + QByteArray::number(qulonglong(cloud.size())) +
              "\nproperty float x\nproperty float y\nproperty float z\n";
    if (withNormals) header += "property float nx\nproperty float ny\nproperty float nz\n";
    if (withColours) header += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    header += "end_header\n";
    QByteArray body;
    body.reserve(qsizetype(cloud.size() * (12 + (withNormals ? 12 : 0) + (withColours ? 3 : 0))));
    const auto put = [&body](const void* data, std::size_t n) { body.append(static_cast<const char*>(data), qsizetype(n)); };
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        put(cloud.points_mm[i].data(), 12);  // little-endian hosts (x86-64, arm64)
        if (withNormals) put(cloud.normals[i].data(), 12);
        if (withColours) put(cloud.colors[i].data(), 3);
    }
    writeFileAtomically(path, header + body);
}

}  // namespace pedis::io
