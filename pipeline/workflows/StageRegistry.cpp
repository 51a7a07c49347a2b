#include "StageRegistry.h"

#include <map>

#include "acquisition/RgbdCapture.h"
#include "measurement/MeasureFootStage.h"
#include "calibration/TowerCalibration.h"
#include "colourfoot/Fusion.h"
#include "colourfoot/HoppeSurface.h"
#include "colourfoot/HsiSegmentation.h"
#include "colourfoot/LineGridCalibration.h"
#include "colourfoot/SurfaceIoU.h"
#include "colourfoot/VisualHull.h"
#include "reconstruction/CloudFiles.h"
#include "reconstruction/DepthClouds.h"
#include "reconstruction/FeetRegistration.h"
#include "reconstruction/FootStages.h"
#include "reconstruction/ReflectionFilter.h"
#include "simulation/PlaceFootStage.h"
#include "surface/HoleFilling.h"
#include "surface/MeshStages.h"
#include "surface/PoissonMesh.h"
#include "wound/BundleAdjustment.h"
#include "wound/ChessboardCalibration.h"
#include "wound/DenseStereo.h"
#include "wound/MarkerScale.h"
#include "wound/TwoViewReconstruction.h"
#include "wound/WoundMeasurement.h"
#include "wound/WoundMesh.h"
#include "wound/WoundTissueStage.h"
#include "woundtissue/WoundSegmentation.h"
#include "woundtissue/WoundTissue.h"

namespace pedis::workflows {
namespace {

using core::Stage;
using Factory = std::function<std::unique_ptr<Stage>()>;

template <class S>
std::pair<QString, Factory> entry() {
    return {S().typeName(), [] { return std::make_unique<S>(); }};
}

const std::map<QString, Factory>& registry() {
    static const std::map<QString, Factory> factories = {
        entry<acquisition::AverageFramesStage>(),
        entry<reconstruction::DepthToCloudsStage>(),
        entry<reconstruction::LoadCloudsStage>(),
        entry<calibration::TowerCalibrationStage>(),
        entry<calibration::SessionTowerCalibrationStage>(),
        entry<reconstruction::ApplyCalibrationStage>(),
        entry<reconstruction::ReflectionFilterStage>(),
        entry<reconstruction::RegisterFeetStage>(),
        entry<reconstruction::SelectFootStage>(),
        entry<surface::LoadMeshStage>(),
        entry<surface::MeshCheckStage>(),
        entry<surface::FillHolesStage>(),
        entry<surface::PoissonStage>(),
        entry<measurement::MeasureFootStage>(),
        entry<simulation::PlaceFootStage>(),
        entry<colourfoot::LineGridCalibrationStage>(),
        entry<colourfoot::HsiSegmentationStage>(),
        entry<colourfoot::CarveStage>(),
        entry<colourfoot::HullFootStage>(),
        entry<colourfoot::HoppeStage>(),
        entry<colourfoot::SessionRgbdStage>(),
        entry<colourfoot::FuseRgbdStage>(),
        entry<colourfoot::FusedMeshStage>(),
        entry<colourfoot::SurfaceIoUStage>(),
        entry<wound::ChessboardCalibrationStage>(),
        entry<wound::TwoViewStage>(),
        entry<wound::MarkerScaleStage>(),
        entry<wound::BundleAdjustmentStage>(),
        entry<wound::DenseStereoStage>(),
        entry<wound::WoundMeshStage>(),
        entry<wound::WoundMeasureStage>(),
        entry<wound::ReconstructionTissueStage>(),
        entry<woundtissue::LoadWoundPhotoStage>(),
        entry<woundtissue::SegmentWoundStage>(),
        entry<woundtissue::WoundTissueStage>(),
    };
    return factories;
}

}  // namespace

QStringList stageTypeNames() {
    QStringList names;
    for (const auto& [name, factory] : registry()) names << name;
    return names;
}

std::unique_ptr<Stage> createStage(const QString& typeName) {
    auto it = registry().find(typeName);
    return it == registry().end() ? nullptr : it->second();
}

}  // namespace pedis::workflows
