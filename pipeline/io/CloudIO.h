#pragma once
// Point-cloud files: PLY and PCD (ASCII or binary), with normals and colours when present.
#include <QString>

#include "geometry/Mesh.h"

namespace pedis::io {

/// Reads the points (and normals "normal_x/nx", colours "rgb"/"red,green,blue" when present) of a
/// PLY or PCD file. Coordinates are multiplied by `scaleToMm` (1000 for a file in metres); the
/// returned cloud's frame is `frame`. Non-finite points (organised clouds mark holes with NaN)
/// are dropped. Throws pedis::Error naming the file: missing, unknown extension, unreadable, no
/// x/y/z fields, or no finite point.
geometry::PointCloud readCloud(const QString& path, double scaleToMm = 1.0,
                               const QString& frame = QStringLiteral("world"));

/// Writes a cloud as binary PLY (x, y, z in mm; normals and colours when present), atomically.
void writeCloud(const geometry::PointCloud& cloud, const QString& path);

/// File extensions accepted by readCloud, lower case without dot.
QStringList cloudExtensions();

}  // namespace pedis::io
