#pragma once
// Conversions between Pedis geometry (mm) and VTK poly data (the same mm, same frame), shared by
// the GUI's VtkView and the headless renderer.
#include <QtGlobal>
#include <vtkSmartPointer.h>

#include <vector>

#include "geometry/Mesh.h"

class vtkPolyData;
class vtkActor;
class vtkProp;
class vtkRenderer;

namespace pedis::render {

struct MeshPolyData {
    vtkSmartPointer<vtkPolyData> poly;
    std::vector<qint64> cellToTriangle;  ///< empty when every triangle was kept (identity)
};

/// Triangles with out-of-range vertex indices are dropped (VTK would read out of bounds);
/// per-vertex normals are kept when complete, colours when `withColors`.
MeshPolyData meshToPolyData(const geometry::TriangleMesh& mesh, bool withColors);
/// One vertex cell per point, so that a picked cell id is the point index.
vtkSmartPointer<vtkPolyData> cloudToPolyData(const geometry::PointCloud& cloud, bool withColors);

/// Triangles only (polygons are triangulated; lines and vertices ignored); keeps point normals
/// and RGB(A) point colours when present.
geometry::TriangleMesh toTriangleMesh(vtkPolyData* polyData, const QString& frame = "world");

/// An actor for a mesh: per-vertex colours when present and `rgb` is null, else `rgb` (0-1).
vtkSmartPointer<vtkActor> makeMeshActor(const geometry::TriangleMesh& mesh,
                                        const double* rgb = nullptr, double opacity = 1.0);

/// An actor for a point cloud: its colours when present and `rgb` is null, else `rgb` (0-1).
vtkSmartPointer<vtkActor> makeCloudActor(const geometry::PointCloud& cloud,
                                         const double* rgb = nullptr, double pointSizePx = 2.0);

/// Hides every visible prop of `renderer` and returns them (to show them again after a frame
/// of something else, e.g. a report's snapshot).
std::vector<vtkProp*> hideVisibleProps(vtkRenderer* renderer);

/// A distinct colour (RGB 0-1) for item `index` (cameras, feet): a fixed qualitative palette.
const double* categoryColor(int index);

}  // namespace pedis::render
