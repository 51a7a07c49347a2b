#pragma once
// Simulated four-camera RGB-D rig of the RGB-D document (§2-4): SR300-like depth and IR cameras
// (640x480, 71.5° x 55°) at the corners of a 600 mm square, horizontal at 100 mm (#1, #2, behind
// the heels) and 120 mm (#3, #4, in front of the toes), aimed at the platform centre.
//
// Frames: world (mm) as in FootPhantom.h; camera frames follow OpenCV. Depth images hold z in
// the camera frame in whole millimetres (uint16, 0 = invalid), IR images are 8-bit.
//
//   RgbdScene scene = RgbdScene::withFeet(makeFootPair({}));
//   RgbdSimulator sim(defaultRgbdRig(), scene, {});
//   RgbdFrame f = sim.frame(0, seed, 7);   // camera #1, frame 7: independent noise per frame
#include <QString>
#include <cstdint>
#include <vector>

#include "core/Options.h"
#include "geometry/Camera.h"
#include "simulation/FootPhantom.h"
#include "render/Rasterizer.h"
#include "calibration/tower/TowerBlock.h"

namespace pedis::simulation {

/// What the SR300-like sensor adds to the ideal depth and IR.
struct RgbdNoiseModel {
    double axialSigmaAt500_mm = 1.0;  ///< σ(z) = σ500 (z / 500 mm)², structured-light model
    double grazingLimit_deg = 78;     ///< surfaces seen more obliquely return no depth
    double minRange_mm = 200;         ///< SR300 effective range 0.2-1.5 m (§2.1)
    double maxRange_mm = 1500;
    double flyingPixelProbability = 0.5;  ///< at depth edges, chance of a mixed depth
    double edgeJump_mm = 15;          ///< depth step that makes an edge
    double dropoutProbability = 0.002;  ///< random invalid pixels per frame
    double irNoiseSigma = 2.0;        ///< grey levels
    double reflectionHeight_mm = 25;  ///< foot parts this close to the floor are mirrored
    double reflectionIrFactor = 0.2;  ///< the mirrored foot is this much darker in IR
    bool simultaneousProjection = false;  ///< all projectors at once: interference

    static void describe(core::OptionBinder<RgbdNoiseModel>& b) {
        b.real("axial_sigma_at_500_mm", &RgbdNoiseModel::axialSigmaAt500_mm, "mm", 0, 10,
               "Depth noise at 0.5 m, growing with the square of the distance");
        b.real("grazing_limit_deg", &RgbdNoiseModel::grazingLimit_deg, "deg", 45, 90,
               "Incidence angle beyond which depth is invalid");
        b.real("min_range_mm", &RgbdNoiseModel::minRange_mm, "mm", 0, 1000, "Nearest valid depth");
        b.real("max_range_mm", &RgbdNoiseModel::maxRange_mm, "mm", 300, 10000, "Farthest valid depth");
        b.real("flying_pixel_probability", &RgbdNoiseModel::flyingPixelProbability, "", 0, 1,
               "Chance of a mixed depth at a depth edge");
        b.real("edge_jump_mm", &RgbdNoiseModel::edgeJump_mm, "mm", 1, 500, "Depth step of an edge");
        b.real("dropout_probability", &RgbdNoiseModel::dropoutProbability, "", 0, 0.5,
               "Random invalid pixels per frame");
        b.real("ir_noise_sigma", &RgbdNoiseModel::irNoiseSigma, "grey levels", 0, 50, "IR noise");
        b.real("reflection_height_mm", &RgbdNoiseModel::reflectionHeight_mm, "mm", 0, 100,
               "Foot parts this close to the platform appear mirrored below it");
        b.real("reflection_ir_factor", &RgbdNoiseModel::reflectionIrFactor, "", 0, 1,
               "IR brightness of the reflection relative to the foot");
        b.flag("simultaneous_projection", &RgbdNoiseModel::simultaneousProjection,
               "All cameras project at once (interference) instead of one after another");
    }
};

/// Faults of an active-stereo sensor like the Intel RealSense D435 (issue 19 part 5), added to
/// RgbdNoiseModel's. Every default is "off": a simulator without them is today's, frame for frame.
struct RgbdSensorFaults {
    /// When > 0, the axial depth noise is σ(z) = σ1m (z / 1000 mm)² (stereo: the error grows with
    /// the square of the depth; D435 about 1 % of the depth at 1 m) instead of the SR300 model.
    double depthSigmaAt1m_mm = 0;
    /// Disparity quantisation: depth comes from a disparity d = f b / z counted in steps of
    /// `disparity_subpixel` px, so z takes the values f b / (k s); the step is dz = z² s / (f b).
    /// 0 = off. D435: s = 0.08 px, b = 50 mm, f = the depth camera's focal length.
    double disparitySubpixel_px = 0;
    double stereoBaseline_mm = 50;
    double stereoFocal_px = 0;  ///< 0 = the camera's own fx
    /// IR speckle holes: clustered invalid blobs (not single pixels) per frame, per 100 000
    /// pixels, each a disc of radius uniform in [1, speckle_hole_radius_px] with a ragged rim.
    double speckleHolesPer100kPixels = 0;
    double speckleHoleRadius_px = 4;
    /// Multipath near the floor: foot surface at height h above the floor is seen farther along
    /// its ray by multipath_mm · exp(-h / multipath_decay_mm) (the floor's second bounce).
    double multipath_mm = 0;
    double multipathDecay_mm = 10;

    bool any() const {
        return depthSigmaAt1m_mm > 0 || disparitySubpixel_px > 0 || speckleHolesPer100kPixels > 0 ||
               multipath_mm > 0;
    }
    static void describe(core::OptionBinder<RgbdSensorFaults>& b) {
        b.real("depth_sigma_at_1m_mm", &RgbdSensorFaults::depthSigmaAt1m_mm, "mm", 0, 50,
               "Stereo depth noise at 1 m, growing with depth squared (0: the SR300 model)");
        b.real("disparity_subpixel_px", &RgbdSensorFaults::disparitySubpixel_px, "px", 0, 1,
               "Disparity quantisation step (D435: 0.08 px; 0: off)");
        b.real("stereo_baseline_mm", &RgbdSensorFaults::stereoBaseline_mm, "mm", 10, 200,
               "Stereo baseline of the depth quantisation");
        b.real("stereo_focal_px", &RgbdSensorFaults::stereoFocal_px, "px", 0, 5000,
               "Focal length of the depth quantisation (0: the camera's fx)");
        b.real("speckle_holes_per_100k_px", &RgbdSensorFaults::speckleHolesPer100kPixels, "", 0, 200,
               "IR speckle holes (invalid blobs) per frame and 100 000 pixels (0: off)");
        b.real("speckle_hole_radius_px", &RgbdSensorFaults::speckleHoleRadius_px, "px", 1, 30,
               "Largest radius of a speckle hole");
        b.real("multipath_mm", &RgbdSensorFaults::multipath_mm, "mm", 0, 20,
               "Multipath depth bias of the foot at the floor (0: off)");
        b.real("multipath_decay_mm", &RgbdSensorFaults::multipathDecay_mm, "mm", 1, 100,
               "Height over which the multipath bias decays (exponential)");
    }
};

struct RgbdRig {
    std::vector<geometry::Camera> cameras;  ///< exact poses (the ground truth)
};
/// The document's layout; camera i is named "camera_<i+1>", serial "sim-rgbd-<i+1>".
RgbdRig defaultRgbdRig();

/// A D435-like camera turned around the subject (issue 19): `stations` views evenly spaced on a
/// circle of `radius_mm` about the world Y axis, at `height_mm`, each aimed at (0, target_mm, 0);
/// depth FOV 87° x 58°. Station 1 is behind the heels (-Z), then counter-clockwise seen from
/// above. Cameras "camera_<k>", serials "sim-d435-<k>".
RgbdRig turntableRig(int width_px = 848, int height_px = 480, double radius_mm = 490,
                     double height_mm = 400, double target_mm = 40, int stations = 8);

/// The scene the cameras see: platform, the other cameras and their brackets, and either the
/// feet or the tower block. Triangles carry a part label and the IR albedo comes from it.
struct RgbdScene {
    enum Part : std::uint8_t { Platform, Foot, Rig, Tower, Background };
    geometry::TriangleMesh mesh;           ///< world mm
    std::vector<std::uint8_t> part;        ///< per triangle
    geometry::TriangleMesh mirroredFeet;   ///< the feet mirrored in the platform (reflections)
    calibration::TowerBlock tower;
    bool hasTower = false;

    static RgbdScene withFeet(const measurement::FootPair& feet, const RgbdRig& rig = defaultRgbdRig());
    static RgbdScene withTower(const calibration::TowerBlock& tower = {}, const RgbdRig& rig = defaultRgbdRig());
};

struct RgbdFrame {
    int width = 0, height = 0;
    std::vector<std::uint16_t> depth_mm;  ///< 0 = invalid
    std::vector<std::uint8_t> ir;
};

class RgbdSimulator {
public:
    RgbdSimulator(RgbdRig rig, RgbdScene scene, RgbdNoiseModel noise);
    /// One scene per camera (a subject that sways between views) and the sensor faults.
    RgbdSimulator(RgbdRig rig, std::vector<RgbdScene> scenePerCamera, RgbdNoiseModel noise,
                  RgbdSensorFaults faults);
    const RgbdRig& rig() const { return rig_; }
    /// Noise-free depth (float mm, 0 = invalid after range and grazing checks) of camera `i`.
    const std::vector<float>& idealDepth(int camera) const { return views_[std::size_t(camera)].depth; }
    const render::RasterFrame& raster(int camera) const { return views_[std::size_t(camera)].raster; }
    /// One captured frame: independent noise for every (seed, camera, frameIndex).
    RgbdFrame frame(int camera, std::uint64_t seed, int frameIndex) const;
    /// Multipath bias (mm along z, 0 where none) of camera `i`; empty when multipath is off.
    const std::vector<float>& multipathBias(int camera) const { return views_[std::size_t(camera)].multipath; }

private:
    struct View {
        render::RasterFrame raster;
        std::vector<float> depth;      // ideal depth incl. reflections, 0 invalid
        std::vector<float> irIdeal;    // 0-255
        std::vector<std::uint8_t> edge;       // 1 at depth edges
        std::vector<float> edgeOther;  // depth across the edge (for flying pixels)
        std::vector<std::uint8_t> sharedLight;  // lit by another projector too
        std::vector<float> multipath;  // depth bias (mm), empty when off
    };
    void build();
    RgbdRig rig_;
    std::vector<RgbdScene> scenes_;  // one, or one per camera
    RgbdNoiseModel noise_;
    RgbdSensorFaults faults_;
    std::vector<View> views_;
};

}  // namespace pedis::simulation
