#pragma once
// Filling the areas no camera sees (RGB-D document §4.4), on one foot's merged cloud in the world
// frame (mm, Y up, Z heel to toe, sole near y = 0):
// - top: points within top_band_mm of the highest point, projected on y = y_max; their convex
//   hull is filled with a grid of points every grid_step_mm (normals +Y);
// - bottom: points within bottom_band_mm of the lowest point, cut in sections every
//   section_step_mm along Z; in each section a parabola through the two side end points with its
//   vertex on the lowest point, sampled every grid_step_mm along X (normals from its slope).
//   A standing foot rests on the platform, which the cameras cannot see under it. The default
//   sole model "platform" replaces the parabola when the section's lowest seen point is within
//   bottom_band_mm of the platform plane y = platform_y_mm (world frame): from each side's
//   lowest seen point the surface follows the circle tangent to it there (from the point's
//   normal) and to the platform, and lies flat on the platform in between. The parabola stays at the lowest
//   point the cameras saw (several mm up under the ball), so girths round the sole come short.
#include "core/Stage.h"
#include "geometry/Mesh.h"

namespace pedis::surface {

struct HoleFillOptions {
    double topBand_mm = 3;        ///< §4.4: points within 3 mm of the highest point
    double bottomBand_mm = 10;    ///< §4.4: from the lowest point up to about 1 cm
    double sectionStep_mm = 1;    ///< §4.4: a cross-section every 1 mm along Z
    double gridStep_mm = 1;       ///< §4.4: a point every 1 mm
    bool fillTop = true;
    bool fillBottom = true;
    QString soleModel = QStringLiteral("platform");  ///< "platform" or "parabola" (§4.4)
    double platformY_mm = 0;      ///< platform plane height in the world frame
    double sideReach_mm = 30;     ///< platform model: each side's lowest point searched this high
    double archHeight_mm = 15;    ///< platform model: a side seen only above this is the arch
    static void describe(core::OptionBinder<HoleFillOptions>& b) {
        b.real("top_band_mm", &HoleFillOptions::topBand_mm, "mm", 0.5, 30,
               "Points this close to the highest point form the top ring (§4.4)");
        b.real("bottom_band_mm", &HoleFillOptions::bottomBand_mm, "mm", 1, 50,
               "Points this close to the lowest point form the bottom contour (§4.4)");
        b.real("section_step_mm", &HoleFillOptions::sectionStep_mm, "mm", 0.2, 10,
               "Distance between the bottom cross-sections along Z");
        b.real("grid_step_mm", &HoleFillOptions::gridStep_mm, "mm", 0.2, 10,
               "Spacing of the inserted points");
        b.flag("fill_top", &HoleFillOptions::fillTop, "Close the top (the ankle cut)");
        b.flag("fill_bottom", &HoleFillOptions::fillBottom, "Close the sole");
        b.choice("sole_model", &HoleFillOptions::soleModel,
                 {QStringLiteral("platform"), QStringLiteral("parabola")},
                 "platform: the sole is flat on the platform with rounded edges (a standing foot); "
                 "parabola: through the lowest point seen, as in the RGB-D document §4.4");
        b.real("platform_y_mm", &HoleFillOptions::platformY_mm, "mm", -1000, 1000,
               "Height of the platform plane in the world frame (the rig's world has it at 0)");
        b.real("side_reach_mm", &HoleFillOptions::sideReach_mm, "mm", 1, 100,
               "Platform model: each side's lowest seen point is searched up to this height above "
               "the lowest point (under the arch the medial side is seen only higher up)");
        b.real("arch_height_mm", &HoleFillOptions::archHeight_mm, "mm", 0, 100,
               "Platform model: a side whose lowest seen point is higher than this above the platform "
               "is the arch's hollow, closed by a straight line to the platform at the middle of the "
               "section (below it: a circle tangent to the side and the platform)");
    }
};

struct HoleFillReport {
    std::size_t topPoints = 0, bottomPoints = 0, sections = 0;
};

/// Returns `cloud` with the inserted points appended (same frame). Throws pedis::Error for an
/// empty or non-finite cloud.
geometry::PointCloud fillHoles(const geometry::PointCloud& cloud, const HoleFillOptions& options,
                               HoleFillReport* report = nullptr);

class FillHolesStage
    : public core::TypedStage<FillHolesStage, HoleFillOptions, geometry::CloudData> {
public:
    QString typeName() const override { return QStringLiteral("surface.fill_holes"); }
    QString title() const override;
    QList<core::InputPort> inputs() const override { return {core::port<geometry::CloudData>("cloud")}; }
    std::shared_ptr<const geometry::CloudData> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::surface
