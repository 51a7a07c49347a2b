#pragma once
// The RGB-D capture of a session, read back from disk (simulated or real: one loader), and the
// per-pixel averaging of its frames (RGB-D document §4.1).
#include <QString>
#include <vector>

#include "core/Stage.h"
#include "geometry/Camera.h"
#include "io/Images.h"

namespace pedis::acquisition {

/// One camera's averaged capture: depth averaged over the valid (non-zero, in-range) values of
/// each pixel, the mean IR, and how many frames were valid at each pixel.
struct AveragedView {
    geometry::Camera camera;                ///< intrinsics and the session's (nominal) pose
    int width = 0, height = 0;
    std::vector<float> depth_mm;            ///< 0 where no frame was valid
    std::vector<std::uint8_t> ir;
    std::vector<std::uint16_t> validFrames;
    int frames = 0;
};

struct AveragedCapture : core::Data {
    QString session;
    std::vector<AveragedView> views;
    QString summary() const override;
};

struct AverageOptions {
    QString session;           ///< session folder with frames/<camera>/depth_<k>.png, ir_<k>.png
    QString capture = "frames";  ///< "frames" (the feet) or "calibration/tower"
    int maxFrames = 60;        ///< frames averaged per camera (document: 60)
    double minValid_mm = 1;    ///< depth values below are invalid (0 = no return)
    double maxValid_mm = 1500; ///< and above (SR300 range)
    int minValidFrames = 10;   ///< pixels valid in fewer frames are dropped (flicker)

    static void describe(core::OptionBinder<AverageOptions>& b) {
        b.text("session", &AverageOptions::session, "Session folder holding the RGB-D frames");
        b.choice("capture", &AverageOptions::capture, {"frames", "calibration/tower"},
                 "Which capture of the session to average");
        b.integer("max_frames", &AverageOptions::maxFrames, "frames", 1, 600,
                  "Frames averaged per camera (RGB-D document §4.1: 60)");
        b.real("min_valid_mm", &AverageOptions::minValid_mm, "mm", 0, 10000, "Smallest valid depth");
        b.real("max_valid_mm", &AverageOptions::maxValid_mm, "mm", 1, 10000, "Largest valid depth");
        b.integer("min_valid_frames", &AverageOptions::minValidFrames, "frames", 1, 600,
                  "Pixels valid in fewer frames are dropped");
    }
};

/// Per-pixel averaging of one camera's frames (§4.1), from disk or live: add() each frame, then
/// finish(). Throws pedis::Error naming the camera on mis-sized or all-invalid frames.
class DepthAccumulator {
public:
    DepthAccumulator(geometry::Camera camera, const AverageOptions& options);
    void add(const io::DepthImage& depth_mm, const io::GrayImage& ir);  ///< ir may be empty
    int frames() const { return frames_; }
    AveragedView finish() const;

private:
    geometry::Camera camera_;
    AverageOptions o_;
    int frames_ = 0;
    std::vector<double> sum_, irSum_;
    std::vector<std::uint16_t> valid_;
};

/// Averages the frames of every camera of `options.session`. Throws pedis::Error naming the
/// camera and file: a camera with no frames, unreadable or mis-sized frames, all-invalid depth.
/// Cancel is polled between frames (core/Progress.h).
AveragedCapture averageCapture(const AverageOptions& options,
                               core::Progress& progress = core::Progress::none());

class AverageFramesStage
    : public core::TypedStage<AverageFramesStage, AverageOptions, AveragedCapture> {
public:
    QString typeName() const override { return QStringLiteral("acquisition.average_frames"); }
    QString title() const override;
    QString validate() const override;
    std::shared_ptr<const AveragedCapture> compute(core::StageContext& ctx) const override;
};

}  // namespace pedis::acquisition
