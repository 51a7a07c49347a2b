#include "workflows/StageRegistry.h"

#include <map>

#include "acquisition/RgbdCapture.h"
#include "measurement/MeasureFootStage.h"
#include "calibration/tower/TowerCalibration.h"
#include "reconstruction/colour/Fusion.h"
#include "surface/HoppeSurface.h"
#include "segmentation/HsiSegmentation.h"
#include "calibration/linegrid/LineGridCalibration.h"
#include "reconstruction/colour/SurfaceIoU.h"
#include "reconstruction/colour/VisualHull.h"
#include "io/CloudFiles.h"
#include "reconstruction/rgbd/DepthClouds.h"
#include "reconstruction/rgbd/FeetRegistration.h"
#include "calibration/ApplyCalibration.h"
#include "io/LoadMesh.h"
#include "io/LoadWoundPhoto.h"
#include "reconstruction/rgbd/FootStages.h"
#include "reconstruction/rgbd/ReflectionFilter.h"
#include "measurement/PlaceFootStage.h"
#include "surface/HoleFilling.h"
#include "surface/MeshStages.h"
#include "surface/PoissonMesh.h"
#include "wound/BundleAdjustment.h"
#include "calibration/chessboard/ChessboardCalibration.h"
#include "wound/DenseStereo.h"
#include "wound/MarkerScale.h"
#include "wound/TwoViewReconstruction.h"
#include "wound/WoundMeasurement.h"
#include "wound/WoundMesh.h"
#include "wound/WoundTissueStage.h"
#include "segmentation/wound/WoundSegmentation.h"
#include "segmentation/wound/WoundTissue.h"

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
        entry<io::LoadCloudsStage>(),
        entry<calibration::TowerCalibrationStage>(),
        entry<calibration::SessionTowerCalibrationStage>(),
        entry<calibration::ApplyCalibrationStage>(),
        entry<reconstruction::ReflectionFilterStage>(),
        entry<reconstruction::RegisterFeetStage>(),
        entry<reconstruction::SelectFootStage>(),
        entry<io::LoadMeshStage>(),
        entry<surface::MeshCheckStage>(),
        entry<surface::FillHolesStage>(),
        entry<surface::PoissonStage>(),
        entry<measurement::MeasureFootStage>(),
        entry<measurement::PlaceFootStage>(),
        entry<calibration::LineGridCalibrationStage>(),
        entry<segmentation::HsiSegmentationStage>(),
        entry<reconstruction::CarveStage>(),
        entry<reconstruction::HullFootStage>(),
        entry<surface::HoppeStage>(),
        entry<reconstruction::SessionRgbdStage>(),
        entry<reconstruction::FuseRgbdStage>(),
        entry<reconstruction::FusedMeshStage>(),
        entry<reconstruction::SurfaceIoUStage>(),
        entry<calibration::ChessboardCalibrationStage>(),
        entry<wound::TwoViewStage>(),
        entry<wound::MarkerScaleStage>(),
        entry<wound::BundleAdjustmentStage>(),
        entry<wound::DenseStereoStage>(),
        entry<wound::WoundMeshStage>(),
        entry<wound::WoundMeasureStage>(),
        entry<wound::ReconstructionTissueStage>(),
        entry<io::LoadWoundPhotoStage>(),
        entry<segmentation::SegmentWoundStage>(),
        entry<segmentation::WoundTissueStage>(),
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
