#pragma once
// Mesh files in millimetres: STL, PLY, OBJ (read and write, chosen by the file extension).
#include <QString>

#include "geometry/Mesh.h"

namespace pedis::io {

/// Reads a triangle mesh (io/formats: binary or ascii STL, merged by position; PLY with faces,
/// polygons fan-triangulated; OBJ). `scaleToMm` multiplies coordinates (e.g. 1000 for a file in
/// metres). Throws pedis::Error naming the file: missing, unknown extension, damaged or truncated
/// (with the parser's reason), a PLY point cloud without faces, or no triangles.
geometry::TriangleMesh readMesh(const QString& path, double scaleToMm = 1.0);

/// Writes a mesh (binary STL/PLY, text OBJ) atomically. Throws pedis::Error.
void writeMesh(const geometry::TriangleMesh& mesh, const QString& path);

/// Reads a rigid 4x4 pose (16 numbers, row-major, separated by spaces, commas or new lines;
/// translation in mm), e.g. T_world_file. Throws pedis::Error when the file is missing, has not
/// 16 numbers, or the rotation part is not a rotation (within 1e-3).
Eigen::Matrix4d readPose4x4(const QString& path);

/// File extensions accepted by readMesh/writeMesh, lower case without dot.
QStringList meshExtensions();

}  // namespace pedis::io
