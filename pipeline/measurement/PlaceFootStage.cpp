#include "measurement/PlaceFootStage.h"

#include <QCoreApplication>

#include "measurement/FootPlacement.h"

namespace pedis::measurement {

QString PlaceFootStage::title() const {
    return QCoreApplication::translate("Stages", "Stand the foot on the platform");
}

std::shared_ptr<const geometry::MeshData> PlaceFootStage::compute(core::StageContext& ctx) const {
    auto in = ctx.input<geometry::MeshData>("mesh");
    auto out = std::make_shared<geometry::MeshData>(*in);
    out->mesh.frame = QStringLiteral("world");
    if (options_.mode == "auto") {
        const Placement pl = findFootPlacement(in->mesh);
        for (auto& p : out->mesh.vertices_mm) p = (pl.R * p.cast<double>() + pl.t).cast<float>();
        for (auto& n : out->mesh.normals) n = (pl.R * n.cast<double>()).cast<float>();
    }
    ctx.report(1.0);
    return out;
}

}  // namespace pedis::measurement
