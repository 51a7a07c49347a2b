#pragma once
// Geometry products shared by all stages. Coordinates are millimetres in the frame named by
// `frame` (e.g. "world": platform centre, Y up, Z heel to toe; or "camera_2": OpenCV camera frame).
#include <Eigen/Core>
#include <QString>
#include <array>
#include <cstdint>
#include <vector>

#include "core/Stage.h"

namespace pedis::geometry {

using Rgb8 = std::array<std::uint8_t, 3>;

struct PointCloud {
    QString frame = QStringLiteral("world");
    std::vector<Eigen::Vector3f> points_mm;
    std::vector<Eigen::Vector3f> normals;  ///< unit, empty or one per point
    std::vector<Rgb8> colors;               ///< empty or one per point
    std::size_t size() const { return points_mm.size(); }
};

struct TriangleMesh {
    QString frame = QStringLiteral("world");
    std::vector<Eigen::Vector3f> vertices_mm;
    std::vector<Eigen::Vector3i> triangles;  ///< counter-clockwise seen from outside
    std::vector<Eigen::Vector3f> normals;    ///< per vertex; empty or one per vertex
    std::vector<Rgb8> colors;                 ///< per vertex; empty or one per vertex
    bool empty() const { return triangles.empty(); }
};

/// Axis-aligned bounds in mm; `valid` is false for no points.
struct Bounds {
    Eigen::Vector3f min_mm{0, 0, 0}, max_mm{0, 0, 0};
    bool valid = false;
    Eigen::Vector3f size_mm() const { return valid ? Eigen::Vector3f(max_mm - min_mm) : Eigen::Vector3f::Zero(); }
};
Bounds boundsOf(const std::vector<Eigen::Vector3f>& points_mm);

/// Stage products wrapping the geometry.
struct MeshData : core::Data {
    TriangleMesh mesh;
    QString source;  ///< file or stage it came from
    QString inputUnits;          ///< io.load_mesh: the file's units ("m", "mm"); empty otherwise
    bool unitsInferred = false;  ///< inputUnits chosen from the extent (--units auto)
    QString summary() const override;
};

struct CloudData : core::Data {
    PointCloud cloud;
    QString source;
    /// The first seenPoints points were measured; the rest were inserted (e.g. by the hole
    /// filling). SIZE_MAX: every point was measured.
    std::size_t seenPoints = SIZE_MAX;
    QString summary() const override;
};

/// One cloud per camera of a rig, in the world frame (mm).
struct CameraClouds : core::Data {
    std::vector<geometry::PointCloud> clouds;  ///< one per camera, world frame (mm)
    std::vector<QString> cameras;
    std::vector<Eigen::Vector3f> viewpoints_mm;  ///< camera centres, world mm (normal orientation)
    QString inputUnits;          ///< io.load_clouds: the files' units ("m", "mm"); empty for a rig
    bool unitsInferred = false;  ///< inputUnits chosen from the extent (--units auto)
    QString summary() const override;
};

}  // namespace pedis::geometry
