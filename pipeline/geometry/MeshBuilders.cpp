#include "geometry/MeshBuilders.h"

namespace pedis::geometry {

TriangleMesh boxMesh(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
    TriangleMesh m;
    for (int i = 0; i < 8; ++i)
        m.vertices_mm.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                                   (i & 4) ? hi.z() : lo.z());
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        m.triangles.emplace_back(q[0], q[1], q[2]);
        m.triangles.emplace_back(q[0], q[2], q[3]);
    }
    return m;
}

std::size_t appendMesh(TriangleMesh& mesh, const TriangleMesh& part) {
    const int offset = int(mesh.vertices_mm.size());
    const std::size_t first = mesh.triangles.size();
    mesh.vertices_mm.insert(mesh.vertices_mm.end(), part.vertices_mm.begin(), part.vertices_mm.end());
    for (const auto& t : part.triangles) mesh.triangles.emplace_back(t + Eigen::Vector3i::Constant(offset));
    return first;
}

}  // namespace pedis::geometry
