#include "io/CloudIO.h"

#include <QFileInfo>
#include <algorithm>
#include <cmath>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "io/FileBytes.h"
#include "io/formats/Formats.h"

namespace pedis::io {

QStringList cloudExtensions() { return {QStringLiteral("ply"), QStringLiteral("pcd")}; }

geometry::PointCloud readCloud(const QString& path, double scaleToMm, const QString& frame) {
    const QFileInfo info(path);
    if (!info.isFile())
        throw Error(QStringLiteral("'%1': no such point-cloud file; check the path").arg(path));
    const QString ext = info.suffix().toLower();
    if (!cloudExtensions().contains(ext))
        throw Error(QStringLiteral("'%1': unknown point-cloud format '.%2'; use .ply or .pcd").arg(path, ext));
    formats::RawGeometry raw;
    {
        const FileBytes bytes(path);
        try {
            // A PLY mesh is read as its vertices.
            raw = ext == QLatin1String("pcd") ? formats::parsePcd(bytes.data(), bytes.size())
                                              : formats::parsePly(bytes.data(), bytes.size());
        } catch (const formats::FormatError& e) {
            throw Error(QStringLiteral("'%1' cannot be read as a %2 point cloud: %3; check that the file "
                                       "is complete, or export it again")
                            .arg(path, ext.toUpper(), QString::fromStdString(e.what())));
        }
    }
    const bool withNormals = raw.normals.size() == raw.points.size();
    const bool withColours = raw.colors.size() == raw.points.size();
    geometry::PointCloud out;
    out.frame = frame;
    out.points_mm.reserve(raw.points.size());
    for (std::size_t i = 0; i < raw.points.size(); ++i) {
        const Eigen::Vector3f p = (scaleToMm * raw.points[i]).cast<float>();
        if (!p.allFinite()) continue;  // organised clouds mark holes with NaN
        out.points_mm.push_back(p);
        if (withNormals) {
            const Eigen::Vector3f& n = raw.normals[i];
            out.normals.push_back(n.allFinite() && n.norm() > 1e-6f ? n.normalized() : Eigen::Vector3f::Zero());
        }
        if (withColours) out.colors.push_back(raw.colors[i]);
    }
    if (out.points_mm.empty())
        throw Error(QStringLiteral("'%1': the cloud has no finite point (%2 points, all NaN or "
                                   "infinite); check the export of the other rig").arg(path).arg(raw.points.size()));
    return out;
}

double robustExtent(const std::vector<const std::vector<Eigen::Vector3f>*>& sets) {
    std::size_t n = 0;
    for (const auto* s : sets) n += s->size();
    if (n == 0) return 0;
    // At most ~1 M points, taken at a fixed stride (deterministic).
    const std::size_t stride = std::max<std::size_t>(1, n / 1'000'000);
    std::vector<float> c[3];
    std::size_t k = 0;
    for (const auto* s : sets)
        for (const auto& p : *s)
            if (k++ % stride == 0 && p.allFinite())
                for (int a = 0; a < 3; ++a) c[a].push_back(p[a]);
    if (c[0].empty()) return 0;
    double d2 = 0;
    for (auto& v : c) {
        const auto lo = std::ptrdiff_t(0.01 * double(v.size() - 1)), hi = std::ptrdiff_t(0.99 * double(v.size() - 1));
        std::nth_element(v.begin(), v.begin() + lo, v.end());
        const double a = v[std::size_t(lo)];
        std::nth_element(v.begin(), v.begin() + hi, v.end());
        const double b = v[std::size_t(hi)];
        d2 += (b - a) * (b - a);
    }
    return std::sqrt(d2);
}

InputUnits resolveUnits(const QString& units, double extent, const QString& what) {
    if (units == QLatin1String("mm")) return {QStringLiteral("mm"), false, 1.0};
    if (units == QLatin1String("m")) return {QStringLiteral("m"), false, 1000.0};
    if (units != QLatin1String("auto"))
        throw Error(QStringLiteral("units '%1' are unknown; use --units auto, mm or m").arg(units));
    // Issue 19 part 1: a foot is 0.15-0.35 m; a capture with floor and background a few metres.
    if (extent >= 0.03 && extent <= 5.0) return {QStringLiteral("m"), true, 1000.0};
    if (extent >= 30.0 && extent <= 5000.0) return {QStringLiteral("mm"), true, 1.0};
    throw Error(QStringLiteral("%1: the data spans %2 file units (1st-99th percentile box diagonal), "
                               "neither metres (0.03-5) nor millimetres (30-5000); give --units m or "
                               "--units mm")
                    .arg(what)
                    .arg(extent, 0, 'g', 4));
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
