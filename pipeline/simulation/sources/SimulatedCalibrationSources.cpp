#include "simulation/sources/SimulatedCalibrationSources.h"

#include "simulation/colour/ColourRender.h"

namespace pedis::simulation {

std::unique_ptr<SimulatedRgbdSource> makeSimulatedTowerSource(std::uint64_t seed, QObject* parent) {
    return std::make_unique<SimulatedRgbdSource>(
        simulation::RgbdScene::withTower({}, simulation::defaultRgbdRig()), seed, parent);
}

SimulatedLineGridSource::SimulatedLineGridSource(std::uint64_t seed, QObject* parent)
    : acquisition::ThreadedSource(15.0, parent),
      rig_(simulation::colour::defaultColourRig(options_)),
      pattern_(simulation::colour::defaultLineGridPattern()),
      seed_(seed) {
    cache_.resize(rig_.cameras.size());
}

SimulatedLineGridSource::~SimulatedLineGridSource() { stop(); }

QList<geometry::Camera> SimulatedLineGridSource::cameras() const {
    return QList<geometry::Camera>(rig_.cameras.begin(), rig_.cameras.end());
}

QString SimulatedLineGridSource::description() const {
    return tr("Simulated colour rig (5 cameras) facing the line-grid pattern");
}

QJsonObject SimulatedLineGridSource::patternFile() const {
    return QJsonObject{{"pattern", simulation::colour::toJson(pattern_)}};
}

acquisition::Frame SimulatedLineGridSource::produce(int cameraIndex, qint64 sequence) {
    auto& frames = cache_[std::size_t(cameraIndex)];
    const int k = int(sequence % kNoiseFrames);
    if (int(frames.size()) <= k) {
        frames.push_back(simulation::colour::renderLineGridView(
            pattern_, rig_.cameras[std::size_t(cameraIndex)], options_, seed_ + std::uint64_t(k), cameraIndex));
    }
    acquisition::Frame f;
    f.colour = frames[std::size_t(k)];
    return f;
}

}  // namespace pedis::simulation
