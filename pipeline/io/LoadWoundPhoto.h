#pragma once
// Stage "io.load_wound_photo": a wound photo (PNG or JPEG) into the pipeline, in its own pixel
// frame.
#include <QString>

#include "core/Stage.h"
#include "io/Images.h"

namespace pedis::io {

/// A wound photo as loaded from disk (RGB, the photo's own pixel frame).
struct WoundPhotoData : core::Data {
    io::RgbImage image;
    QString path;
    QString summary() const override;
};

struct LoadPhotoOptions {
    QString path;  ///< PNG or JPEG
    static void describe(core::OptionBinder<LoadPhotoOptions>& b) {
        b.text("path", &LoadPhotoOptions::path, "Wound photo to load (PNG or JPEG)");
    }
};

class LoadWoundPhotoStage
    : public core::TypedStage<LoadWoundPhotoStage, LoadPhotoOptions, WoundPhotoData> {
public:
    QString typeName() const override { return QStringLiteral("io.load_wound_photo"); }
    QString title() const override;
    QString validate() const override;
    std::shared_ptr<const WoundPhotoData> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::io
