#include "io/LoadMesh.h"

#include <QCoreApplication>
#include <QFileInfo>

#include "io/MeshIO.h"

namespace pedis::io {

QString LoadMeshStage::title() const { return QCoreApplication::translate("Stages", "Load mesh"); }

QString LoadMeshStage::validate() const {
    if (options_.path.isEmpty())
        return QCoreApplication::translate("Stages",
                                           "no mesh file chosen: open a mesh (STL, PLY or OBJ)");
    return {};
}

std::shared_ptr<const geometry::MeshData> LoadMeshStage::compute(core::StageContext& ctx) const {
    ctx.report(0.0, QCoreApplication::translate("Stages", "reading %1")
                        .arg(QFileInfo(options_.path).fileName()));
    auto out = std::make_shared<geometry::MeshData>();
    out->mesh = readMesh(options_.path, options_.scaleToMm);
    out->source = options_.path;
    ctx.report(1.0);
    return out;
}

}  // namespace pedis::io
