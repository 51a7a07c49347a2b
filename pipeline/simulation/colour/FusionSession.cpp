#include "simulation/colour/FusionSession.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>

#include "acquisition/RgbdCapture.h"
#include "core/Error.h"
#include "core/Session.h"
#include "io/CloudIO.h"
#include "io/MeshIO.h"
#include "reconstruction/rgbd/DepthClouds.h"
#include "reconstruction/rgbd/ReflectionFilter.h"
#include "simulation/colour/ColourFeetSession.h"

namespace pedis::simulation::colour {

simulation::colour::ColourSessionSummary writeColourRgbdSession(
    const QString& dir, const measurement::FootPair& feet,
    const simulation::colour::ColourSimOptions& colour, const FusionSimOptions& o,
    std::uint64_t seed) {
    if (o.frames < 1 || o.frames > 600)
        throw Error(QStringLiteral("RGB-D frames per camera must be 1-600 (got %1)").arg(o.frames));
    if (QFileInfo::exists(QDir(dir).filePath(core::Session::kFileName)))
        throw Error(
            QStringLiteral("'%1' already holds a session (session.json); choose an empty folder")
                .arg(dir));
    // The RGB-D capture first: session.json (written by the colour writer, then completed here)
    // only names files that exist.
    const simulation::RgbdRig rig = simulation::defaultRgbdRig();
    const simulation::RgbdSimulator sim(rig, simulation::RgbdScene::withFeet(feet, rig), o.noise);
    acquisition::AveragedCapture capture;
    const int minValid =
        std::min(10, o.frames);  // AverageOptions' flicker rule, scaled to few frames
    for (int c = 0; c < int(rig.cameras.size()); ++c) {
        acquisition::AveragedView v;
        v.camera = rig.cameras[std::size_t(c)];
        std::vector<double> sum, irSum;
        for (int k = 0; k < o.frames; ++k) {
            const simulation::RgbdFrame f = sim.frame(c, seed ^ 0xf05e0ULL, k);
            if (k == 0) {
                v.width = f.width;
                v.height = f.height;
                sum.assign(f.depth_mm.size(), 0);
                irSum.assign(f.depth_mm.size(), 0);
                v.validFrames.assign(f.depth_mm.size(), 0);
            }
            for (std::size_t i = 0; i < f.depth_mm.size(); ++i) {
                irSum[i] += f.ir[i];
                if (f.depth_mm[i] == 0) continue;
                sum[i] += f.depth_mm[i];
                ++v.validFrames[i];
            }
        }
        v.frames = o.frames;
        v.depth_mm.assign(sum.size(), 0);
        v.ir.assign(sum.size(), 0);
        for (std::size_t i = 0; i < sum.size(); ++i) {
            v.ir[i] = std::uint8_t(std::lround(irSum[i] / o.frames));
            if (v.validFrames[i] >= minValid)
                v.depth_mm[i] = float(sum[i] / v.validFrames[i]);
            else
                v.validFrames[i] = 0;
        }
        capture.views.push_back(std::move(v));
    }
    const geometry::CameraClouds clouds = reconstruction::depthToClouds(
        reconstruction::filterReflections(capture, reconstruction::ReflectionFilterOptions{}),
        reconstruction::DepthCloudOptions{});

    simulation::colour::ColourSessionSummary summary =
        simulation::colour::writeColourFeetSession(dir, feet, colour, seed);
    const QDir folder(dir);
    if (!folder.mkpath("rgbd") || !folder.mkpath("ground_truth"))
        throw Error(
            QStringLiteral("cannot create '%1/rgbd'; check that the folder is writable").arg(dir));
    QJsonObject files;
    QJsonArray cameras;
    for (std::size_t c = 0; c < clouds.clouds.size(); ++c) {
        const QString file = QStringLiteral("rgbd/%1.ply").arg(clouds.cameras[c]);
        io::writeCloud(clouds.clouds[c], folder.filePath(file));
        files[clouds.cameras[c]] = file;
        cameras.append(geometry::toJson(rig.cameras[c]));
    }
    io::writeMesh(feet.left, folder.filePath("ground_truth/left.ply"));
    io::writeMesh(feet.right, folder.filePath("ground_truth/right.ply"));

    core::Session session = core::Session::load(dir);
    QJsonObject noise;
    const QVariantMap nm = core::toVariantMap(o.noise);
    for (auto it = nm.begin(); it != nm.end(); ++it)
        noise[it.key()] = QJsonValue::fromVariant(it.value());
    session.json()["rgbd"] = QJsonObject{
        {"rig",
         "simulated SR300 x4 (RGB-D document), exact calibration, same world frame as the colour "
         "rig"},
        {"clouds", files},
        {"frame", "world"},
        {"units", "mm"},
        {"cameras", cameras},
        {"frames_averaged", o.frames},
        {"processing",
         "per-pixel mean of the valid frames, reflection filter (IR Otsu + opening), band-pass "
         "240-750 mm, back-projected with the exact poses"},
        {"noise_model", noise},
    };
    QJsonObject f = session.json().value("files").toObject();
    f["ground_truth_surfaces"] =
        QJsonObject{{"left", "ground_truth/left.ply"}, {"right", "ground_truth/right.ply"}};
    session.json()["files"] = f;
    session.save(dir);
    return summary;
}

}  // namespace pedis::simulation::colour
