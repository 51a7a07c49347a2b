#pragma once
// Stands one foot mesh of any file frame on the platform: sole on y = 0, heel to toe along +Z,
// centred on x = 0 (findFootPlacement), so that the measurement stage can read it.
#include "core/Stage.h"
#include "geometry/Mesh.h"

namespace pedis::measurement {

struct PlaceFootOptions {
    QString mode = QStringLiteral("auto");  ///< "auto": found from the geometry; "none": as given
    static void describe(core::OptionBinder<PlaceFootOptions>& b) {
        b.choice("mode", &PlaceFootOptions::mode, {QStringLiteral("auto"), QStringLiteral("none")},
                 "auto: find the sole, axis and heel from the mesh; none: the mesh is already in "
                 "the world frame (mm, sole on y = 0, heel to toe along +Z)");
    }
};

class PlaceFootStage : public core::TypedStage<PlaceFootStage, PlaceFootOptions, geometry::MeshData> {
public:
    QString typeName() const override { return QStringLiteral("measurement.place_foot"); }
    QString title() const override;
    QList<core::InputPort> inputs() const override { return {core::port<geometry::MeshData>("mesh")}; }
    std::shared_ptr<const geometry::MeshData> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::measurement
