#pragma once
// Point-cloud files: PLY and PCD (ASCII or binary), with normals and colours when present.
#include <QString>
#include <vector>

#include "geometry/Mesh.h"

namespace pedis::io {

/// Reads the points (and normals "normal_x/nx", colours "rgb"/"red,green,blue" when present) of a
/// PLY (ascii or binary, any scalar type; a PLY mesh gives its vertices) or PCD file (ascii,
/// binary, binary_compressed), parsed by io/formats (issue 19 part 1). Coordinates are multiplied by `scaleToMm` (1000 for a file in metres); the
/// returned cloud's frame is `frame`. Non-finite points (organised clouds mark holes with NaN)
/// are dropped. Throws pedis::Error naming the file: missing, unknown extension, unreadable, no
/// x/y/z fields, a damaged or truncated file (with the parser's reason), or no finite point.
geometry::PointCloud readCloud(const QString& path, double scaleToMm = 1.0,
                               const QString& frame = QStringLiteral("world"));

/// Writes a cloud as binary PLY (x, y, z in mm; normals and colours when present), atomically.
void writeCloud(const geometry::PointCloud& cloud, const QString& path);

/// The units of input files (issue 19 part 1, `--units auto|mm|m`).
struct InputUnits {
    QString units;          ///< "m" or "mm"
    bool inferred = false;  ///< chosen from the data's extent ("auto")
    double toMm = 1.0;      ///< factor from the file's unit to mm
};

/// The diagonal of the box between the 1st and 99th percentiles of x, y and z over all the
/// points of `sets`, in the points' own units (at most ~1 M points sampled at a fixed stride).
double robustExtent(const std::vector<const std::vector<Eigen::Vector3f>*>& sets);

/// "mm", "m", or "auto": metres when `extent` (robustExtent, file units) is in [0.03, 5],
/// millimetres in [30, 5000]. Throws pedis::Error naming --units for any other extent (`what`
/// names the data) or an unknown `units`.
InputUnits resolveUnits(const QString& units, double extent, const QString& what);

/// File extensions accepted by readCloud, lower case without dot.
QStringList cloudExtensions();

}  // namespace pedis::io
