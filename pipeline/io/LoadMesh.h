#pragma once
// Stage "io.load_mesh": a mesh file (STL, PLY or OBJ) into the pipeline, in mm.
#include "core/Stage.h"
#include "geometry/Mesh.h"

namespace pedis::io {

struct LoadMeshOptions {
    QString path;           ///< STL, PLY or OBJ
    double scaleToMm = 1.0; ///< 1 for files in mm, 1000 for files in metres; wins over auto when not 1
    QString units = QStringLiteral("auto");  ///< "auto" (from the extent), "mm" (times scaleToMm) or "m"
    static void describe(core::OptionBinder<LoadMeshOptions>& b) {
        b.text("path", &LoadMeshOptions::path, "Mesh file to load (STL, PLY or OBJ)");
        b.real("scale_to_mm", &LoadMeshOptions::scaleToMm, "", 1e-3, 1e4,
               "Factor from the file's unit to millimetres (1000 for metres)");
        b.choice("units", &LoadMeshOptions::units,
                 {QStringLiteral("auto"), QStringLiteral("mm"), QStringLiteral("m")},
                 "Units of the mesh file: auto (inferred from its extent unless scale_to_mm is not "
                 "1), millimetres (times scale_to_mm) or metres");
    }
};

class LoadMeshStage : public core::TypedStage<LoadMeshStage, LoadMeshOptions, geometry::MeshData> {
public:
    QString typeName() const override { return QStringLiteral("io.load_mesh"); }
    QString title() const override;
    QString validate() const override;
    std::shared_ptr<const geometry::MeshData> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::io
