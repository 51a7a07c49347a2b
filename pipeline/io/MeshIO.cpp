#include "io/MeshIO.h"

#include <vtkNew.h>
#include <vtkOBJWriter.h>
#include <vtkPLYWriter.h>
#include <vtkPolyData.h>
#include <vtkSTLWriter.h>

#include <Eigen/LU>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <cmath>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "io/FileBytes.h"
#include "io/formats/Formats.h"
#include "render/VtkConvert.h"

namespace pedis::io {

QStringList meshExtensions() { return {"stl", "ply", "obj"}; }

Eigen::Matrix4d readPose4x4(const QString& path) {
    if (!QFileInfo::exists(path)) throw Error(QStringLiteral("pose file '%1' does not exist").arg(path));
    const QStringList words = QString::fromUtf8(readWholeFile(path))
                                  .split(QRegularExpression(QStringLiteral("[\\s,;\\[\\]]+")),
                                         Qt::SkipEmptyParts);
    if (words.size() != 16)
        throw Error(QStringLiteral("pose file '%1' holds %2 numbers; a 4x4 pose needs 16 (row-major)")
                        .arg(path)
                        .arg(words.size()));
    Eigen::Matrix4d T;
    for (int i = 0; i < 16; ++i) {
        bool ok = false;
        T(i / 4, i % 4) = words[i].toDouble(&ok);
        if (!ok) throw Error(QStringLiteral("pose file '%1': '%2' is not a number").arg(path, words[i]));
        // NaN, inf and 1e308 are numbers to toDouble, and NaN passes every comparison below
        // (issue 18): no pose entry may be non-finite or beyond 1e9 (a km in mm, or 1e9 m).
        if (!std::isfinite(T(i / 4, i % 4)) || std::abs(T(i / 4, i % 4)) > 1e9)
            throw Error(QStringLiteral("pose file '%1': the value '%2' (row %3, column %4) is not a finite "
                                       "coordinate; give a rigid 4x4 pose in mm")
                            .arg(path, words[i])
                            .arg(i / 4 + 1)
                            .arg(i % 4 + 1));
    }
    const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
    if (!((R * R.transpose() - Eigen::Matrix3d::Identity()).norm() <= 1e-3) || !(R.determinant() > 0) ||
        (T.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9)
        throw Error(QStringLiteral("pose file '%1' is not a rigid transform (rotation and translation "
                                   "in mm, last row 0 0 0 1)")
                        .arg(path));
    return T;
}

geometry::TriangleMesh readMesh(const QString& path, double scaleToMm) {
    const QFileInfo info(path);
    if (!info.exists()) throw Error(QStringLiteral("mesh file '%1' does not exist").arg(path));
    if (!(scaleToMm > 0))
        throw Error(QStringLiteral("mesh scale %1 must be positive").arg(scaleToMm));
    const QString ext = info.suffix().toLower();
    if (!meshExtensions().contains(ext))
        throw Error(QStringLiteral("'%1': unknown mesh format '.%2'; use one of .%3")
                        .arg(path, ext, meshExtensions().join(", .")));
    formats::RawGeometry raw;
    {
        const FileBytes bytes(path);
        try {  // io/formats (issue 18 part 1): checked against the file size, fuzzed
            raw = ext == "stl"   ? formats::parseStl(bytes.data(), bytes.size())
                  : ext == "ply" ? formats::parsePly(bytes.data(), bytes.size())
                                 : formats::parseObj(bytes.data(), bytes.size());
        } catch (const formats::FormatError& e) {
            throw Error(QStringLiteral("'%1' cannot be read as a %2 mesh: %3; check that the file is "
                                       "complete, or export it again")
                            .arg(path, ext.toUpper(), QString::fromStdString(e.what())));
        }
    }
    if (ext == "ply" && !raw.hasFaces)
        throw Error(QStringLiteral("'%1' is a point cloud (%2 vertices, no faces), not a mesh; "
                                   "reconstruct a surface from it (pedis-cli reconstruct --cloud) first")
                        .arg(path)
                        .arg(raw.points.size()));
    geometry::TriangleMesh mesh;
    mesh.vertices_mm.reserve(raw.points.size());
    for (const Eigen::Vector3d& p : raw.points) mesh.vertices_mm.push_back((scaleToMm * p).cast<float>());
    mesh.triangles = std::move(raw.triangles);
    if (raw.normals.size() == raw.points.size()) mesh.normals = std::move(raw.normals);
    if (raw.colors.size() == raw.points.size()) mesh.colors = std::move(raw.colors);
    if (mesh.triangles.empty())
        throw Error(QStringLiteral("'%1' contains no triangles (empty or damaged file)").arg(path));
    return mesh;
}

void writeMesh(const geometry::TriangleMesh& mesh, const QString& path) {
    const QString ext = QFileInfo(path).suffix().toLower();
    if (!meshExtensions().contains(ext))
        throw Error(QStringLiteral("'%1': unknown mesh format '.%2'; use one of .%3")
                        .arg(path, ext, meshExtensions().join(", .")));
    // VTK writers write in place; write to a private temporary file, then move atomically.
    QTemporaryDir tmp;
    if (!tmp.isValid()) throw Error(QStringLiteral("cannot create a temporary folder"));
    const QString tmpFile = tmp.filePath("mesh." + ext);
    const QByteArray file = QFile::encodeName(tmpFile);
    auto pd = render::meshToPolyData(mesh, !mesh.colors.empty()).poly;
    int ok = 0;
    if (ext == "stl") {
        vtkNew<vtkSTLWriter> w;
        w->SetFileName(file.constData());
        w->SetInputData(pd);
        w->SetFileTypeToBinary();
        ok = w->Write();
    } else if (ext == "ply") {
        vtkNew<vtkPLYWriter> w;
        w->SetFileName(file.constData());
        w->SetInputData(pd);
        w->SetFileTypeToBinary();
        if (!mesh.colors.empty()) w->SetArrayName("Colors");
        ok = w->Write();
    } else {
        vtkNew<vtkOBJWriter> w;
        w->SetFileName(file.constData());
        w->SetInputData(pd);
        ok = w->Write();
    }
    if (!ok) throw Error(QStringLiteral("writing the mesh '%1' failed").arg(path));
    writeFileAtomically(path, readWholeFile(tmpFile));
}

}  // namespace pedis::io
