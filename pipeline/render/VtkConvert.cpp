#include "render/VtkConvert.h"

#include <vtkActor.h>

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTriangleFilter.h>
#include <vtkUnsignedCharArray.h>
#include <cstring>

namespace pedis::render {
namespace {

using geometry::PointCloud;
using geometry::Rgb8;
using geometry::TriangleMesh;

vtkSmartPointer<vtkPoints> toVtkPoints(const std::vector<Eigen::Vector3f>& pts_mm) {
    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(static_cast<vtkIdType>(pts_mm.size()));
    auto* array = vtkFloatArray::SafeDownCast(points->GetData());
    float* dst = array->GetPointer(0);
    for (std::size_t i = 0; i < pts_mm.size(); ++i) {
        dst[3 * i + 0] = pts_mm[i].x();
        dst[3 * i + 1] = pts_mm[i].y();
        dst[3 * i + 2] = pts_mm[i].z();
    }
    return points;
}

vtkSmartPointer<vtkFloatArray> toVtkNormals(const std::vector<Eigen::Vector3f>& normals) {
    auto array = vtkSmartPointer<vtkFloatArray>::New();
    array->SetName("Normals");
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(static_cast<vtkIdType>(normals.size()));
    float* dst = array->GetPointer(0);
    for (std::size_t i = 0; i < normals.size(); ++i) {
        dst[3 * i + 0] = normals[i].x();
        dst[3 * i + 1] = normals[i].y();
        dst[3 * i + 2] = normals[i].z();
    }
    return array;
}

vtkSmartPointer<vtkUnsignedCharArray> toVtkColors(const std::vector<Rgb8>& colors) {
    auto array = vtkSmartPointer<vtkUnsignedCharArray>::New();
    array->SetName("Colors");
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(static_cast<vtkIdType>(colors.size()));
    unsigned char* dst = array->GetPointer(0);
    static_assert(sizeof(Rgb8) == 3);
    if (!colors.empty()) std::memcpy(dst, colors.data(), 3 * colors.size());
    return array;
}

/// Fixed-size cells (triangles or vertices) from a flat list of point ids.
vtkSmartPointer<vtkCellArray> toVtkCells(vtkIdType cellSize, std::vector<vtkIdType> ids) {
    auto conn = vtkSmartPointer<vtkIdTypeArray>::New();
    conn->SetNumberOfValues(static_cast<vtkIdType>(ids.size()));
    if (!ids.empty()) std::memcpy(conn->GetPointer(0), ids.data(), ids.size() * sizeof(vtkIdType));
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    cells->SetData(cellSize, conn);
    return cells;
}

/// Triangles with out-of-range indices are dropped (VTK would read out of bounds).
}  // namespace

MeshPolyData meshToPolyData(const TriangleMesh& mesh, bool withColors) {
    MeshPolyData out;
    const auto nv = static_cast<int>(mesh.vertices_mm.size());
    std::vector<vtkIdType> ids;
    ids.reserve(3 * mesh.triangles.size());
    bool dropped = false;
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const auto& t = mesh.triangles[i];
        if (t.minCoeff() < 0 || t.maxCoeff() >= nv) {
            if (!dropped) {  // from now on cell ids and triangle indices differ
                dropped = true;
                for (std::size_t k = 0; k < i; ++k) out.cellToTriangle.push_back(qint64(k));
            }
            continue;
        }
        ids.insert(ids.end(), {t[0], t[1], t[2]});
        if (dropped) out.cellToTriangle.push_back(static_cast<qint64>(i));
    }

    out.poly = vtkSmartPointer<vtkPolyData>::New();
    out.poly->SetPoints(toVtkPoints(mesh.vertices_mm));
    out.poly->SetPolys(toVtkCells(3, std::move(ids)));
    // Without normals VTK shades each triangle flat, which keeps sharp edges sharp.
    if (!mesh.normals.empty() && mesh.normals.size() == mesh.vertices_mm.size())
        out.poly->GetPointData()->SetNormals(toVtkNormals(mesh.normals));
    if (withColors) out.poly->GetPointData()->SetScalars(toVtkColors(mesh.colors));
    return out;
}

/// One vertex cell per point, so that a picked cell id is the point index.
vtkSmartPointer<vtkPolyData> cloudToPolyData(const PointCloud& cloud, bool withColors) {
    const std::size_t n = cloud.points_mm.size();
    std::vector<vtkIdType> ids(n);
    for (std::size_t i = 0; i < n; ++i) ids[i] = static_cast<vtkIdType>(i);

    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(toVtkPoints(cloud.points_mm));
    poly->SetVerts(toVtkCells(1, std::move(ids)));
    if (cloud.normals.size() == n && n > 0)
        poly->GetPointData()->SetNormals(toVtkNormals(cloud.normals));
    if (withColors) poly->GetPointData()->SetScalars(toVtkColors(cloud.colors));
    return poly;
}

/// X11-style key names, as VTK's interactor styles expect them; nullptr for other keys.

geometry::TriangleMesh toTriangleMesh(vtkPolyData* input, const QString& frame) {
    geometry::TriangleMesh mesh;
    mesh.frame = frame;
    if (!input || input->GetNumberOfPoints() == 0) return mesh;
    vtkNew<vtkTriangleFilter> tri;
    tri->SetInputData(input);
    tri->PassLinesOff();
    tri->PassVertsOff();
    tri->Update();
    vtkPolyData* pd = tri->GetOutput();
    const vtkIdType n = pd->GetNumberOfPoints();
    mesh.vertices_mm.resize(std::size_t(n));
    for (vtkIdType i = 0; i < n; ++i) {
        double p[3];
        pd->GetPoint(i, p);
        mesh.vertices_mm[std::size_t(i)] = Eigen::Vector3d(p[0], p[1], p[2]).cast<float>();
    }
    vtkCellArray* polys = pd->GetPolys();
    mesh.triangles.reserve(std::size_t(polys->GetNumberOfCells()));
    vtkIdType npts = 0;
    const vtkIdType* ids = nullptr;
    for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
        if (npts == 3) mesh.triangles.emplace_back(int(ids[0]), int(ids[1]), int(ids[2]));
    if (vtkDataArray* normals = pd->GetPointData()->GetNormals(); normals && normals->GetNumberOfComponents() == 3) {
        mesh.normals.resize(std::size_t(n));
        for (vtkIdType i = 0; i < n; ++i) {
            double v[3];
            normals->GetTuple(i, v);
            mesh.normals[std::size_t(i)] = Eigen::Vector3d(v[0], v[1], v[2]).cast<float>();
        }
    }
    auto* colors = vtkUnsignedCharArray::SafeDownCast(pd->GetPointData()->GetScalars());
    if (colors && colors->GetNumberOfComponents() >= 3) {
        mesh.colors.resize(std::size_t(n));
        for (vtkIdType i = 0; i < n; ++i)
            for (int c = 0; c < 3; ++c)
                mesh.colors[std::size_t(i)][std::size_t(c)] = colors->GetTypedComponent(i, c);
    }
    return mesh;
}

vtkSmartPointer<vtkActor> makeMeshActor(const geometry::TriangleMesh& mesh, const double* rgb,
                                        double opacity) {
    const bool useVertexColors = !rgb && mesh.colors.size() == mesh.vertices_mm.size() &&
                                 !mesh.colors.empty();
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(meshToPolyData(mesh, useVertexColors).poly);
    mapper->SetScalarVisibility(useVertexColors);
    if (useVertexColors) mapper->SetColorModeToDirectScalars();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    const double skin[3] = {0.87, 0.72, 0.62};
    const double* c = rgb ? rgb : skin;
    actor->GetProperty()->SetColor(c[0], c[1], c[2]);
    actor->GetProperty()->SetOpacity(opacity);
    return actor;
}

vtkSmartPointer<vtkActor> makeCloudActor(const geometry::PointCloud& cloud, const double* rgb,
                                         double pointSizePx) {
    const bool useColors = !rgb && cloud.colors.size() == cloud.size() && cloud.size() > 0;
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(cloudToPolyData(cloud, useColors));
    mapper->SetScalarVisibility(useColors);
    if (useColors) mapper->SetColorModeToDirectScalars();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    const double white[3] = {0.9, 0.9, 0.9};
    const double* c = rgb ? rgb : white;
    actor->GetProperty()->SetColor(c[0], c[1], c[2]);
    actor->GetProperty()->SetPointSize(float(pointSizePx));
    actor->GetProperty()->SetLighting(false);
    return actor;
}

std::vector<vtkProp*> hideVisibleProps(vtkRenderer* renderer) {
    std::vector<vtkProp*> hidden;
    vtkPropCollection* props = renderer->GetViewProps();
    props->InitTraversal();
    while (vtkProp* p = props->GetNextProp())
        if (p->GetVisibility()) {
            p->VisibilityOff();
            hidden.push_back(p);
        }
    return hidden;
}

const double* categoryColor(int index) {
    // Okabe-Ito palette: distinguishable with colour-vision deficiencies.
    static const double palette[8][3] = {{0.90, 0.62, 0.00}, {0.34, 0.71, 0.91}, {0.00, 0.62, 0.45},
                                         {0.94, 0.89, 0.26}, {0.00, 0.45, 0.70}, {0.84, 0.37, 0.00},
                                         {0.80, 0.47, 0.65}, {0.60, 0.60, 0.60}};
    return palette[((index % 8) + 8) % 8];
}

}  // namespace pedis::render
