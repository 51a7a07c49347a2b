#pragma once
// Simulated frame sources: the simulated RGB-D and colour rigs streaming live.
#include <memory>

#include "acquisition/FrameSource.h"
#include "simulation/RgbdRig.h"
#include "simulation/colour/ColourRig.h"

namespace pedis::simulation {

/// The simulated four-camera RGB-D rig streaming the parametric feet (or any scene).
class SimulatedRgbdSource : public acquisition::ThreadedSource {
    Q_OBJECT
public:
    explicit SimulatedRgbdSource(std::uint64_t seed = 1, QObject* parent = nullptr);
    SimulatedRgbdSource(simulation::RgbdScene scene, std::uint64_t seed, QObject* parent = nullptr);
    ~SimulatedRgbdSource() override;
    QList<geometry::Camera> cameras() const override;
    QString description() const override;

protected:
    acquisition::Frame produce(int cameraIndex, qint64 sequence) override;

private:
    std::unique_ptr<simulation::RgbdSimulator> sim_;
    std::uint64_t seed_;
};

/// The simulated five-camera colour rig (blue booth) streaming the parametric feet. Each camera
/// renders a few sensor-noise realisations on first use and cycles through them, so previews run
/// at the rig's rate after the first round.
class SimulatedColourSource : public acquisition::ThreadedSource {
    Q_OBJECT
public:
    explicit SimulatedColourSource(std::uint64_t seed = 1, QObject* parent = nullptr);
    ~SimulatedColourSource() override;
    QList<geometry::Camera> cameras() const override;
    QString description() const override;

protected:
    acquisition::Frame produce(int cameraIndex, qint64 sequence) override;

private:
    static constexpr int kNoiseFrames = 3;
    simulation::colour::ColourSimOptions options_;
    simulation::colour::ColourRig rig_;
    geometry::TriangleMesh feet_;
    std::uint64_t seed_;
    std::vector<std::vector<io::RgbImage>> cache_;  // [camera][noise frame]
};

}  // namespace pedis::simulation
