#pragma once
// The 3D line-grid calibration pattern of the line-grid document (§2.2.2-2.2.3, figure 3): a
// solid whose white faces carry a grid of dark straight lines; the line intersections have
// known world coordinates, and their pixels are found by a Hough transform in each image.
//
// Our pattern is two stacked boxes, both turned 45 degrees about Y so that every surrounding
// camera looks at a vertical edge and sees two vertical faces at 45 degrees each:
//   base   100 x 50 x 100 mm (x' y z'), standing on the glass, y in [0, 50]
//   upper  200 x 120 x 200 mm, on the base, y in [50, 170], overhanging it by 50 mm all round
// The overhang's underside (y = 50) and the base's bottom (y = 0) are what the sole camera
// sees through the glass: two parallel planes, so no camera's points are coplanar (the DLT
// needs non-coplanar points). Lines every 20 mm, 3 mm wide, parallel to the face edges; the
// intersections listed are the grid nodes inside each face (not on its border, not in the
// underside's part hidden by the base).
#include <Eigen/Core>
#include <QJsonObject>
#include <QString>
#include <array>
#include <vector>

#include "geometry/Camera.h"
#include "geometry/Mesh.h"
#include "render/Rasterizer.h"

namespace pedis::simulation::colour {

/// A planar rectangular face: points origin + a * axisA + b * axisB for a in [0, sizeA],
/// b in [0, sizeB]; axisA x axisB is the outward normal.
struct LineGridFace {
    QString name;
    Eigen::Vector3d origin_mm = Eigen::Vector3d::Zero();
    Eigen::Vector3d axisA = Eigen::Vector3d::UnitX(), axisB = Eigen::Vector3d::UnitY();
    double sizeA_mm = 0, sizeB_mm = 0;
    /// Part of the rectangle that is not this face's surface (covered by another solid):
    /// [holeMin, holeMax] in face coordinates (mm); empty when holeMin > holeMax.
    Eigen::Vector2d holeMin_mm{1, 1}, holeMax_mm{0, 0};

    Eigen::Vector3d normal() const { return axisA.cross(axisB); }
    Eigen::Vector3d at(double a_mm, double b_mm) const { return origin_mm + a_mm * axisA + b_mm * axisB; }
    bool inHole(double a_mm, double b_mm, double margin_mm = 0) const;
};

struct LineGridPoint {
    int id = 0;                    ///< index in LineGridPattern::points
    int face = 0;                  ///< index in LineGridPattern::faces
    Eigen::Vector2d face_mm{0, 0};  ///< (a, b) on the face
    Eigen::Vector3d world_mm{0, 0, 0};
};

struct LineGridPattern {
    double spacing_mm = 20;    ///< distance between parallel lines
    double lineWidth_mm = 3;   ///< width of the dark lines
    std::array<int, 3> paperSrgb{238, 238, 236};  ///< white faces
    std::array<int, 3> inkSrgb{28, 28, 30};       ///< dark lines
    std::vector<LineGridFace> faces;
    std::vector<LineGridPoint> points;  ///< the line intersections (world mm)
    geometry::TriangleMesh mesh;        ///< world frame; mesh triangles of every face
    std::vector<int> triangleFace;      ///< face index of each mesh triangle

    /// Ink coverage of the point (a, b) of `face`: true on a line.
    bool onLine(int face, double a_mm, double b_mm) const;
};

/// The pattern described above.
LineGridPattern defaultLineGridPattern();

struct GridObservation {
    int pointId = 0;
    Eigen::Vector2d pixel{0, 0};  ///< exact projection (u, v), (0, 0) = centre of the top-left pixel
};

struct VisibilityOptions {
    double minCosine = 0.3;  ///< faces seen more obliquely than ~73 degrees are left out
    int borderMargin_px = 8;  ///< intersections this close to the image border are left out
    int clearRadius_px = 3;   ///< every pixel this close must see the point's own face
    double depthTolerance_mm = 1.0;
};

/// The intersections `camera` sees: in front of it, on a face turned towards it, inside the
/// image, and not hidden (the z-buffer `frame` of pattern.mesh through this camera shows the
/// point's own face at the point's depth, around the point as well). `frame` must be
/// rasterize(pattern.mesh, camera).
std::vector<GridObservation> visibleIntersections(const LineGridPattern& pattern,
                                                  const geometry::Camera& camera,
                                                  const render::RasterFrame& frame,
                                                  const VisibilityOptions& options = {});

/// The pattern's description for linegrid_points.json: faces, spacing, line width, points.
QJsonObject toJson(const LineGridPattern& pattern);

}  // namespace pedis::simulation::colour
