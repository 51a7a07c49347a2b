#include "io/LoadMesh.h"

#include <QCoreApplication>
#include <QFileInfo>

#include "io/CloudIO.h"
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
    const QString& u = options_.units;
    const bool scaled = u == QLatin1String("mm") || (u == QLatin1String("auto") && options_.scaleToMm != 1.0);
    out->mesh = readMesh(options_.path, scaled ? options_.scaleToMm : 1.0);
    if (scaled) {  // an explicit factor wins over the inference
        out->inputUnits = options_.scaleToMm == 1.0 ? QStringLiteral("mm")
                          : options_.scaleToMm == 1000.0 ? QStringLiteral("m")
                                                         : QStringLiteral("%1 mm").arg(options_.scaleToMm);
    } else {  // issue 19 part 1: "m", or inferred from the extent
        const InputUnits units = resolveUnits(u, u == QLatin1String("auto") ? robustExtent({&out->mesh.vertices_mm}) : 0.0,
                                              QStringLiteral("'%1'").arg(options_.path));
        if (units.toMm != 1.0)
            for (auto& v : out->mesh.vertices_mm) v *= float(units.toMm);
        out->inputUnits = units.units;
        out->unitsInferred = units.inferred;
    }
    out->source = options_.path;
    ctx.report(1.0, out->summary());  // says the units chosen
    return out;
}

}  // namespace pedis::io
