#pragma once
// Planar sections of a triangle mesh and the tape length of a girth.
//
//   const auto curves = measurement::sliceMesh(mesh_world, point_mm, normal);
//   for (const auto& c : curves) qDebug() << c.closed << measurement::polylineLength(c);
//
// Frames and units: every point is in the frame of the mesh given (the world frame of the foot
// rigs for the foot measurements: platform centre, Y up, Z heel to toe, X = Y x Z, mm); lengths
// are in mm. Plane normals are direction vectors in the same frame (any length above 1e-12).
#include <Eigen/Core>
#include <vector>

#include "geometry/Mesh.h"

namespace pedis::measurement {

/// One connected curve of a planar section, in the mesh's frame, mm.
struct SectionCurve {
    std::vector<Eigen::Vector3d> points_mm;  ///< in order along the curve; a closed curve does not
                                             ///< repeat its first point at the end
    bool closed = false;                     ///< true when the curve returns to its start
};

/// Cuts `mesh` with the plane through `planePoint_mm` of normal `planeNormal` and returns every
/// connected curve of the cut (closed loops for a watertight mesh; open polylines where the mesh
/// has holes). Curves are chained through the mesh's shared edges, so points from two sides of
/// one edge are never merged by distance. A vertex lying exactly on the plane counts as being
/// on the positive side (symbolic perturbation), so the result is a clean set of curves.
/// Cost: one pass over the vertices and triangles (no acceleration structure to rebuild):
/// about 0.5 ms for 200k triangles (bench_girth). Throws nothing; a zero normal gives no curves.
std::vector<SectionCurve> sliceMesh(const geometry::TriangleMesh& mesh,
                                    const Eigen::Vector3d& planePoint_mm,
                                    const Eigen::Vector3d& planeNormal);

/// Sections of one mesh by planes that all contain one axis line (a pencil of planes, e.g. the
/// instep girth search: every plane through P6 and the foot frame's x' axis). Each triangle is
/// filed once by the angles round the axis at which a plane can meet it, so a slice visits a few
/// hundred triangles instead of all; the curves are exactly sliceMesh's (same triangles met, in
/// the same order). The mesh must outlive the slicer. Frame and units of the mesh (mm).
class PencilSlicer {
  public:
    PencilSlicer(const geometry::TriangleMesh& mesh, const Eigen::Vector3d& axisPoint_mm,
                 const Eigen::Vector3d& axisDirection);
    /// sliceMesh(mesh, axisPoint_mm, planeNormal); a normal not perpendicular to the axis (not a
    /// plane of the pencil) slices the whole mesh.
    std::vector<SectionCurve> slice(const Eigen::Vector3d& planeNormal) const;

  private:
    static constexpr int kBuckets = 720;  ///< quarter-degree sectors of the half turn
    const geometry::TriangleMesh& mesh_;
    Eigen::Vector3d point_, axis_ = Eigen::Vector3d::Zero(), e1_, e2_;
    std::vector<std::vector<int>> buckets_;  ///< triangles per sector, ascending
    std::vector<int> always_;                ///< triangles near the axis, in every sector
};

/// Length of a curve in mm (the closing segment included when `curve.closed`).
double polylineLength(const SectionCurve& curve);

/// Perimeter (mm) of the convex hull of `points_mm` after projection onto the plane of normal
/// `planeNormal`: the length of a tape stretched round a section, which bridges concavities
/// (domain.md, "Foot measurements"). Optionally returns the hull's corners (3D, projected on the
/// plane through the points' centroid, counter-clockwise seen from the normal's tip).
double convexPerimeterInPlane(const std::vector<Eigen::Vector3d>& points_mm,
                              const Eigen::Vector3d& planeNormal,
                              std::vector<Eigen::Vector3d>* hull_mm = nullptr);

/// Convex hull of 2D points (any planar coordinates, e.g. world (x, z) in mm), counter-clockwise
/// in those coordinates, first point not repeated, collinear points dropped. Exact in double.
std::vector<Eigen::Vector2d> convexHull2d(std::vector<Eigen::Vector2d> points);

/// Shortest distance in mm from `p_mm` to the curve (segments, closing one included if closed).
double distanceToCurve(const SectionCurve& curve, const Eigen::Vector3d& p_mm);

}  // namespace pedis::measurement
