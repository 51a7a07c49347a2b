#pragma once
// The stage ids of the workflows' pipelines (Workflows.cpp builds them): the one list the app,
// the CLI and the result files use instead of string literals.
#include <QString>
#include <QStringList>

namespace pedis::workflows::ids {

// Pipelines.
inline constexpr char kFootPipeline[] = "foot";         ///< RGB-D capture
inline constexpr char kCloudsPipeline[] = "clouds";     ///< clouds from another rig
inline constexpr char kFootColorPipeline[] = "foot-color";
inline constexpr char kFootMeshPipeline[] = "foot-mesh";
inline constexpr char kMeshPipeline[] = "mesh";
inline constexpr char kWoundPipeline[] = "wound";

// Stages shared by several pipelines.
inline constexpr char kCalibration[] = "calibration";
inline constexpr char kLoad[] = "load";
inline constexpr char kCheck[] = "check";
inline constexpr char kMeasure[] = "measure";  ///< foot-mesh and wound

// RGB-D foot ("foot", "clouds").
inline constexpr char kCapture[] = "capture";
inline constexpr char kCalibrated[] = "calibrated";
inline constexpr char kReflections[] = "reflections";
inline constexpr char kClouds[] = "clouds";
inline constexpr char kRegister[] = "register";

// Colour foot ("foot-color").
inline constexpr char kSilhouettes[] = "silhouettes";
inline constexpr char kHull[] = "hull";
inline constexpr char kRgbd[] = "rgbd";
inline constexpr char kSurfaceIoU[] = "surface_iou";

// Foot mesh ("foot-mesh").
inline constexpr char kPlace[] = "place";

// Wound ("wound").
inline constexpr char kTwoView[] = "two_view";
inline constexpr char kScale[] = "scale";
inline constexpr char kBundle[] = "bundle";
inline constexpr char kDense[] = "dense";
inline constexpr char kMesh[] = "mesh";
inline constexpr char kTissue[] = "tissue";

/// The per-foot branches (side "left" or "right"): the foot's cloud, filled cloud, fused cloud
/// (colour rig), mesh and measurements.
inline QString footCloud(const QString& side) { return side; }
inline QString footFilled(const QString& side) { return side + QStringLiteral("_filled"); }
inline QString footFused(const QString& side) { return side + QStringLiteral("_fused"); }
inline QString footMesh(const QString& side) { return side + QStringLiteral("_mesh"); }
inline QString footMeasure(const QString& side) { return side + QStringLiteral("_measure"); }
/// The stage whose mesh a foot measurement stage measured: "place" for the foot-mesh pipeline's
/// "measure", "<side>_mesh" for "<side>_measure".
inline QString meshOfMeasure(const QString& measureStage) {
    if (measureStage == QLatin1String(kMeasure)) return QString::fromLatin1(kPlace);
    return measureStage.chopped(int(sizeof("_measure") - 1)) + QStringLiteral("_mesh");
}
/// The sides of a foot scan, in the order results are written.
inline const QStringList& feet() {
    static const QStringList sides{QStringLiteral("left"), QStringLiteral("right")};
    return sides;
}

}  // namespace pedis::workflows::ids
