#include "geometry/Mesh.h"

#include <QCoreApplication>

namespace pedis::geometry {

Bounds boundsOf(const std::vector<Eigen::Vector3f>& points_mm) {
    Bounds b;
    if (points_mm.empty()) return b;
    b.min_mm = b.max_mm = points_mm.front();
    for (const auto& p : points_mm) {
        b.min_mm = b.min_mm.cwiseMin(p);
        b.max_mm = b.max_mm.cwiseMax(p);
    }
    b.valid = true;
    return b;
}

QString MeshData::summary() const {
    const Eigen::Vector3f s = boundsOf(mesh.vertices_mm).size_mm();
    QString line = QStringLiteral("mesh: %1 vertices, %2 triangles, %3 x %4 x %5 mm")
                       .arg(mesh.vertices_mm.size())
                       .arg(mesh.triangles.size())
                       .arg(s.x(), 0, 'f', 1)
                       .arg(s.y(), 0, 'f', 1)
                       .arg(s.z(), 0, 'f', 1);
    if (!inputUnits.isEmpty())
        line += QStringLiteral(" (file in %1, %2)").arg(inputUnits, unitsInferred ? "inferred" : "given");
    return line;
}

QString CloudData::summary() const {
    return QStringLiteral("cloud: %1 points").arg(cloud.points_mm.size());
}

QString CameraClouds::summary() const {
    std::size_t n = 0;
    for (const auto& c : clouds) n += c.size();
    if (inputUnits.isEmpty())
        return QCoreApplication::translate("Stages", "%1 clouds, %2 points").arg(clouds.size()).arg(n);
    return (unitsInferred ? QCoreApplication::translate("Stages", "%1 clouds, %2 points; files in %3 (inferred from their extent)")
                          : QCoreApplication::translate("Stages", "%1 clouds, %2 points; files in %3 (given)"))
        .arg(clouds.size())
        .arg(n)
        .arg(inputUnits);
}

}  // namespace pedis::geometry
