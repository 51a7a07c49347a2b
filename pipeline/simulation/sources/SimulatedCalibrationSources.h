#pragma once
// Simulated rigs looking at their calibration objects, live: the RGB-D rig at the tower block,
// the colour rig at the 3D line-grid pattern (the wizards' captures on simulated rigs).
#include <QJsonObject>

#include "simulation/sources/SimulatedSources.h"
#include "simulation/colour/LineGrid.h"

namespace pedis::simulation {

/// The four-camera RGB-D rig facing the tower block (RGB-D document §3.3).
std::unique_ptr<SimulatedRgbdSource> makeSimulatedTowerSource(std::uint64_t seed = 1, QObject* parent = nullptr);

/// The five-camera colour rig facing the line-grid pattern. Each camera renders a few noise
/// realisations on first use and cycles through them.
class SimulatedLineGridSource : public acquisition::ThreadedSource {
    Q_OBJECT
public:
    explicit SimulatedLineGridSource(std::uint64_t seed = 1, QObject* parent = nullptr);
    ~SimulatedLineGridSource() override;
    QList<geometry::Camera> cameras() const override;
    QString description() const override;
    /// The pattern's linegrid_points.json object ({"pattern": ...}).
    QJsonObject patternFile() const;

protected:
    acquisition::Frame produce(int cameraIndex, qint64 sequence) override;

private:
    static constexpr int kNoiseFrames = 2;
    simulation::colour::ColourSimOptions options_;
    simulation::colour::ColourRig rig_;
    simulation::colour::LineGridPattern pattern_;
    std::uint64_t seed_;
    std::vector<std::vector<io::RgbImage>> cache_;
};

}  // namespace pedis::simulation
