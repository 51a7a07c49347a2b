#pragma once
// Placement of a foot mesh on the platform, from its own geometry (sole, long axis, heel-to-toe
// direction and side), and the foot types the foot pipelines share.
//
// World frame (mm): origin at the platform centre, Y up, Z from heel to toe, X = Y x Z (to the
// subject's left). The sole stands on y = 0. The right foot is on the -X side of the platform
// with its medial border (big toe) towards +X; the left foot mirrors it.
#include <Eigen/Core>
#include <QJsonObject>
#include <QString>

#include "geometry/Mesh.h"

namespace pedis::measurement {

enum class Foot { Left, Right };
QString footName(Foot foot);  ///< "left" / "right"

/// Mirrors a foot mesh across x = 0 (right <-> left), keeping triangles outward-facing.
geometry::TriangleMesh mirrorX(const geometry::TriangleMesh& mesh);

struct FootPair {
    geometry::TriangleMesh left, right;  ///< world frame, on the platform
    QString source;                      ///< "parametric" or the mesh file
    QJsonObject description;             ///< parameters or placement, for ground_truth.json
};

/// Any foot mesh (STL/PLY/OBJ, mm): finds its sole, long axis, heel-to-toe direction and side
/// from the geometry, stands it on y = 0 along +Z and mirrors it for the other foot. Throws
/// pedis::Error when the mesh does not look like one foot (what was found, what to do).
FootPair placeFootMesh(const geometry::TriangleMesh& mesh, const QString& source,
                       double feetGap_mm = 100);
/// The same with an explicit pose: the given foot stands exactly at p_world = T_world_file *
/// p_file (its side is read from its anatomy) and the other foot is its mirror image across the
/// platform's mid-plane x = 0. Throws pedis::Error when the placed foot does not stand on y = 0
/// or crosses x = 0.
FootPair placeFootMesh(const geometry::TriangleMesh& mesh, const QString& source,
                       const Eigen::Matrix4d& T_world_file);

/// The pose found by placeFootMesh: p_world = R * p_file + t for the mesh as given.
struct Placement {
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    Foot side = Foot::Right;  ///< which foot the given mesh is
};
Placement findFootPlacement(const geometry::TriangleMesh& mesh);

/// A right-foot-local mesh (medial +X, heel at z = 0) and its mirror placed on the platform:
/// heels at z = -L/2, medial borders `gap_mm` apart.
FootPair placeFootPair(const geometry::TriangleMesh& rightLocal, double gap_mm);
/// Keeps triangles counter-clockwise seen from outside: flips all when the volume is negative.
void orientOutward(geometry::TriangleMesh& mesh);
/// Area-weighted unit vertex normals from the triangles.
void computeVertexNormals(geometry::TriangleMesh& mesh);

}  // namespace pedis::measurement
