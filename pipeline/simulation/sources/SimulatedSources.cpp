#include "simulation/sources/SimulatedSources.h"

#include "geometry/MeshBuilders.h"

#include <QDir>
#include <QJsonArray>

#include "core/Error.h"
#include "core/Session.h"
#include "simulation/colour/ColourRender.h"

namespace pedis::simulation {

SimulatedRgbdSource::SimulatedRgbdSource(std::uint64_t seed, QObject* parent)
    : SimulatedRgbdSource(simulation::RgbdScene::withFeet(simulation::makeFootPair({})), seed, parent) {}

SimulatedRgbdSource::SimulatedRgbdSource(simulation::RgbdScene scene, std::uint64_t seed, QObject* parent)
    : acquisition::ThreadedSource(30.0, parent),
      sim_(std::make_unique<simulation::RgbdSimulator>(simulation::defaultRgbdRig(), std::move(scene),
                                                       simulation::RgbdNoiseModel{})),
      seed_(seed) {}

SimulatedRgbdSource::~SimulatedRgbdSource() { stop(); }

QList<geometry::Camera> SimulatedRgbdSource::cameras() const {
    return QList<geometry::Camera>(sim_->rig().cameras.begin(), sim_->rig().cameras.end());
}

QString SimulatedRgbdSource::description() const {
    return tr("Simulated RGB-D rig (4 x SR300, 640 x 480, 30 fps per camera)");
}

acquisition::Frame SimulatedRgbdSource::produce(int cameraIndex, qint64 sequence) {
    const simulation::RgbdFrame f = sim_->frame(cameraIndex, seed_, int(sequence % 100000));
    acquisition::Frame out;
    out.depth.width = out.ir.width = f.width;
    out.depth.height = out.ir.height = f.height;
    out.depth.pixels = f.depth_mm;
    out.ir.pixels = f.ir;
    return out;
}

SimulatedColourSource::SimulatedColourSource(std::uint64_t seed, QObject* parent)
    : acquisition::ThreadedSource(30.0, parent), rig_(simulation::colour::defaultColourRig(options_)), seed_(seed) {
    const measurement::FootPair feet = simulation::makeFootPair({});
    feet_ = feet.left;
    geometry::appendMesh(feet_, feet.right);
    feet_.normals = feet.left.normals;
    feet_.normals.insert(feet_.normals.end(), feet.right.normals.begin(), feet.right.normals.end());
    cache_.resize(rig_.cameras.size());
}

SimulatedColourSource::~SimulatedColourSource() { stop(); }

QList<geometry::Camera> SimulatedColourSource::cameras() const {
    return QList<geometry::Camera>(rig_.cameras.begin(), rig_.cameras.end());
}

QString SimulatedColourSource::description() const {
    return tr("Simulated colour rig (5 cameras, %1 x %2, blue booth)")
        .arg(options_.width_px)
        .arg(options_.height_px);
}

acquisition::Frame SimulatedColourSource::produce(int cameraIndex, qint64 sequence) {
    auto& frames = cache_[std::size_t(cameraIndex)];
    const int k = int(sequence % kNoiseFrames);
    if (int(frames.size()) <= k) {
        frames.push_back(simulation::colour::renderFeetView(feet_, rig_.cameras[std::size_t(cameraIndex)], options_,
                                                            seed_ + std::uint64_t(k), cameraIndex)
                             .image);
    }
    acquisition::Frame f;
    f.colour = frames[std::size_t(k)];
    return f;
}

}  // namespace pedis::simulation
