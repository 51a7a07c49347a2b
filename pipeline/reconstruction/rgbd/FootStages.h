#pragma once
// One foot out of the registered pair (so that the two feet mesh and measure as independent,
// parallel branches of the RGB-D foot pipeline).
#include "core/Stage.h"
#include "geometry/Mesh.h"

namespace pedis::reconstruction {

struct SelectFootOptions {
    QString foot = QStringLiteral("left");  ///< by anatomy; the left foot stands on +X
    static void describe(core::OptionBinder<SelectFootOptions>& b) {
        b.choice("foot", &SelectFootOptions::foot, {QStringLiteral("left"), QStringLiteral("right")},
                 "Which foot of the registered pair");
    }
};

/// Stage "reconstruction.select_foot": input "feet" (FeetClouds), output one foot's cloud.
class SelectFootStage : public core::TypedStage<SelectFootStage, SelectFootOptions, geometry::CloudData> {
public:
    QString typeName() const override { return QStringLiteral("reconstruction.select_foot"); }
    QString title() const override;
    QList<core::InputPort> inputs() const override;
    std::shared_ptr<const geometry::CloudData> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::reconstruction
