#pragma once
// Point clouds from another rig as the camera clouds of the RGB-D foot pipeline (foot issue:
// `pedis-cli reconstruct --cloud FILE[,POSE] ...`): one PLY or PCD file per view, each with an
// optional 4x4 pose file T_world_view (row-major, translation in the file's units), in metres
// or millimetres. The views then go through registration (ICP, MLS), hole filling, Poisson and
// the measurements like the rig's own.
#include "core/Stage.h"
#include "geometry/Mesh.h"

namespace pedis::io {

struct LoadCloudsOptions {
    /// "FILE[,POSE]" per view, separated by ';'; a backslash escapes ',', ';' and '\\' in a file
    /// name (escapeViewFile); an unescaped comma is kept in a name when the file exists.
    QString files;
    QString units = QStringLiteral("auto");  ///< "auto", "mm" or "m": of the cloud and pose files
    static void describe(core::OptionBinder<LoadCloudsOptions>& b) {
        b.text("files", &LoadCloudsOptions::files,
               "Cloud files (PLY or PCD), one per view, each optionally followed by ',POSE' (a 4x4 "
               "T_world_view file); separated by ';'");
        b.choice("units", &LoadCloudsOptions::units,
                 {QStringLiteral("auto"), QStringLiteral("mm"), QStringLiteral("m")},
                 "Units of the cloud and pose files: auto (inferred from the clouds' extent), "
                 "millimetres or metres");
    }
};

/// Reads the views: clouds in the world frame (mm) after their poses, named by their files,
/// with the view centres (pose translations) when every view has a pose. Units "auto" infers
/// m or mm from the robust extent of all posed views (io::resolveUnits); the choice is recorded
/// in inputUnits/unitsInferred. Throws pedis::Error naming the file: missing, unreadable, no
/// finite point, a bad pose, or no file at all; or naming --units for an ambiguous extent.
/// More than limits::kMaxViews views are refused before any file is read.
geometry::CameraClouds loadClouds(const LoadCloudsOptions& options);

/// `path` with ',', ';' and '\\' escaped by a backslash, for LoadCloudsOptions::files.
QString escapeViewFile(const QString& path);

/// Stage "io.load_clouds": no input, output geometry::CameraClouds.
class LoadCloudsStage : public core::TypedStage<LoadCloudsStage, LoadCloudsOptions, geometry::CameraClouds> {
public:
    QString typeName() const override { return QStringLiteral("io.load_clouds"); }
    QString title() const override;
    QString validate() const override;
    std::shared_ptr<const geometry::CameraClouds> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::io
