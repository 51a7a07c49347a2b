#include "simulation/RgbdSession.h"
#include "core/SessionFiles.h"

#include <Eigen/Geometry>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QMutex>
#include <QThreadPool>
#include <atomic>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/Session.h"
#include "io/Images.h"
#include "io/MeshIO.h"
#include "measurement/FootMeasurement.h"
#include "simulation/NominalPose.h"

namespace pedis::simulation {
namespace {

QJsonArray vec(const Eigen::Vector3d& v) { return QJsonArray{v.x(), v.y(), v.z()}; }

io::DepthImage toDepth(const RgbdFrame& f) {
    io::DepthImage d;
    d.width = f.width;
    d.height = f.height;
    d.pixels = f.depth_mm;
    return d;
}
io::GrayImage toIr(const RgbdFrame& f) {
    io::GrayImage g;
    g.width = f.width;
    g.height = f.height;
    g.pixels = f.ir;
    return g;
}

// Captures `frames` frames of every camera, one camera after another, into `root`/camera_<i>.
void captureAll(const RgbdSimulator& sim, const QString& root, int frames, std::uint64_t seed,
                const std::function<bool(int done)>& step) {
    const int cameras = int(sim.rig().cameras.size());
    std::atomic<int> done{0};
    std::atomic<bool> cancelled{false};
    QMutex errorMutex;
    QString error;
    QThreadPool pool;
    pool.setMaxThreadCount(std::max(1, QThread::idealThreadCount()));
    for (int c = 0; c < cameras; ++c) {
        const QString dir = QDir(root).filePath(sim.rig().cameras[std::size_t(c)].name);
        if (!QDir().mkpath(dir)) throw Error(QStringLiteral("cannot create '%1'; check the path and the free disk space").arg(dir));
        for (int k = 0; k < frames; ++k)
            pool.start([&, c, k, dir] {
                if (cancelled) return;
                try {
                    const RgbdFrame f = sim.frame(c, seed, k);
                    const QString n = QStringLiteral("%1").arg(k, 3, 10, QLatin1Char('0'));
                    io::writePng(QDir(dir).filePath("depth_" + n + ".png"), toDepth(f));
                    io::writePng(QDir(dir).filePath("ir_" + n + ".png"), toIr(f));
                } catch (const std::exception& e) {
                    QMutexLocker lock(&errorMutex);
                    error = QString::fromUtf8(e.what());
                    cancelled = true;
                }
                if (!step(++done)) cancelled = true;
            });
    }
    pool.waitForDone();
    if (!error.isEmpty()) throw Error(error);
    if (cancelled) throw CancelledError();
}

// Per view the cloud of one averaged depth frame (the mean of each pixel's valid samples over
// the view's frames, kept where at least half are valid), in the view's camera frame, metres, grey
// from the mean IR; and the view's NOMINAL pose (translation in metres).
void exportClouds(const RgbdSimulator& sim, const std::vector<geometry::Camera>& nominal, const QString& dir,
                  int frames, std::uint64_t seed) {
    if (!QDir().mkpath(dir)) throw Error(QStringLiteral("cannot create the folder '%1'; check the path and that you may write there").arg(dir));
    for (std::size_t c = 0; c < sim.rig().cameras.size(); ++c) {
        const geometry::Camera& cam = sim.rig().cameras[c];
        std::vector<double> sum, ir;
        std::vector<int> count;
        for (int k = 0; k < frames; ++k) {
            const RgbdFrame f = sim.frame(int(c), seed, k);  // the very frames written above
            if (sum.empty()) sum.assign(f.depth_mm.size(), 0), ir.assign(f.depth_mm.size(), 0), count.assign(f.depth_mm.size(), 0);
            for (std::size_t i = 0; i < f.depth_mm.size(); ++i) {
                ir[i] += f.ir[i];
                if (f.depth_mm[i] == 0) continue;
                sum[i] += f.depth_mm[i];
                ++count[i];
            }
        }
        std::vector<Eigen::Vector3d> points_m;
        std::vector<std::uint8_t> grey;
        const int width = cam.intrinsics.width;
        for (std::size_t i = 0; i < sum.size(); ++i) {
            if (count[i] == 0 || 2 * count[i] < frames) continue;
            const int u = int(i % std::size_t(width)), v = int(i / std::size_t(width));
            points_m.push_back(cam.backProject(u, v, sum[i] / count[i]) / 1000.0);
            grey.push_back(std::uint8_t(std::clamp(std::lround(ir[i] / frames), 0L, 255L)));
        }
        const QString base = QDir(dir).filePath(QStringLiteral("view_%1").arg(int(c) + 1, 2, 10, QLatin1Char('0')));
        writeOpen3dPly(base + ".ply", points_m, grey);
        Eigen::Matrix4d T = nominal[c].T_world_camera.matrix();
        T.topRightCorner<3, 1>() /= 1000.0;
        QString text;
        for (int r = 0; r < 4; ++r)
            text += QStringLiteral("%1 %2 %3 %4\n")
                        .arg(T(r, 0), 0, 'g', 17)
                        .arg(T(r, 1), 0, 'g', 17)
                        .arg(T(r, 2), 0, 'g', 17)
                        .arg(T(r, 3), 0, 'g', 17);
        writeFileAtomically(base + ".pose.txt", text.toUtf8());
    }
}

}  // namespace

QJsonObject feetGroundTruth(const measurement::FootPair& feet) {
    QJsonObject gt{{"units", "mm"}};
    for (const measurement::Foot foot : {measurement::Foot::Left, measurement::Foot::Right}) {
        const auto& mesh = foot == measurement::Foot::Left ? feet.left : feet.right;
        const auto side = foot == measurement::Foot::Left ? measurement::FootSide::Left : measurement::FootSide::Right;
        const auto landmarks = measurement::detectLandmarks(mesh, side, {});
        gt[measurement::footName(foot)] = measurement::toJson(measurement::measureFoot(mesh, landmarks, {}));
    }
    return gt;
}

void writeRgbdSession(const QString& dir, const RgbdSimOptions& o, std::uint64_t seed,
                      core::Progress& progress) {
    if (QFileInfo::exists(QDir(dir).filePath(core::Session::kFileName)))
        throw Error(QStringLiteral("'%1' already holds a session; choose an empty folder").arg(dir));
    if (o.frames < 1 || o.frames > 600)
        throw Error(QStringLiteral("frames per camera must be 1-600 (got %1)").arg(o.frames));
    if (!o.exportCloudsDir.isEmpty() && QFileInfo::exists(QDir(o.exportCloudsDir).filePath("view_01.ply")))
        throw Error(QStringLiteral("'%1' already holds exported clouds; choose an empty folder").arg(o.exportCloudsDir));
    const auto report = [&](double f, const QString& m) {
        progress.report(f, m);
        return !progress.isCancelled();
    };
    report(0.0, QStringLiteral("building the phantom"));
    const measurement::FootPair feet = o.phantomMesh.isEmpty() ? makeFootPair(o.phantom)
                          : o.phantomPose.isEmpty()
                              ? measurement::placeFootMesh(io::readMesh(o.phantomMesh), o.phantomMesh, o.phantom.feetGap_mm)
                              : measurement::placeFootMesh(io::readMesh(o.phantomMesh), o.phantomMesh,
                                              io::readPose4x4(o.phantomPose));
    const bool realistic = o.realism.any();
    const RgbdRig rig = realistic ? realismRig(o.realism) : defaultRgbdRig();
    if (!QDir().mkpath(dir)) throw Error(QStringLiteral("cannot create the folder '%1'; check the path and that you may write there").arg(dir));

    // Calibration capture of the tower block, then the feet (cameras one after another).
    const int total = 2 * int(rig.cameras.size()) * o.frames;
    const auto step = [&](int offset) {
        return [&, offset](int done) {
            return report(0.05 + 0.9 * double(offset + done) / total, QStringLiteral("capturing frames"));
        };
    };
    report(0.05, QStringLiteral("rendering the tower block"));
    const RgbdScene towerScene = realistic ? realisticTowerScene(rig, o.realism) : RgbdScene::withTower({}, rig);
    {
        const RgbdSimulator towerSim = realistic ? RgbdSimulator(rig, {towerScene}, o.noise, o.realism.sensor)
                                                 : RgbdSimulator(rig, towerScene, o.noise);
        captureAll(towerSim, QDir(dir).filePath(core::files::kTowerFramesFolder), o.frames, seed ^ 0x7077e4ULL,
                   step(0));
    }
    // With realism the feet are posed, the views sway and the nominal poses are rough.
    const RealisticScene real = realistic ? makeRealisticScene(feet, o.realism, int(rig.cameras.size()), seed)
                                          : RealisticScene{};
    std::vector<geometry::Camera> nominal;
    QJsonArray viewErrors;
    for (std::size_t c = 0; c < rig.cameras.size(); ++c) {
        if (o.realism.poseErrorMax_mm > 0 || o.realism.poseErrorMax_deg > 0) {
            PoseError e;
            nominal.push_back(nominalCameraInRange(rig.cameras[c], int(c), o.realism.poseErrorMin_mm,
                                                   o.realism.poseErrorMax_mm, o.realism.poseErrorMin_deg,
                                                   o.realism.poseErrorMax_deg, seed, &e));
            viewErrors.append(QJsonObject{{"camera", rig.cameras[c].name},
                                          {"offset_mm", vec(e.offset_mm)},
                                          {"offset_norm_mm", e.offset_mm.norm()},
                                          {"rotation_axis", vec(e.axis)},
                                          {"rotation_deg", e.angle_deg},
                                          {"nominal", geometry::toJson(nominal.back())}});
        } else {
            nominal.push_back(nominalCamera(rig.cameras[c], int(c), 5.0, 1.5, seed));
        }
    }
    {
        const RgbdSimulator feetSim = realistic ? RgbdSimulator(rig, realisticScenes(real, rig, o.realism), o.noise,
                                                                o.realism.sensor)
                                                : RgbdSimulator(rig, RgbdScene::withFeet(feet, rig), o.noise);
        captureAll(feetSim, QDir(dir).filePath(core::files::kFramesFolder), o.frames, seed,
                   step(int(rig.cameras.size()) * o.frames));
        if (!o.exportCloudsDir.isEmpty()) {
            report(0.95, QStringLiteral("exporting the clouds"));
            exportClouds(feetSim, nominal, o.exportCloudsDir, o.frames, seed);
        }
    }

    // Ground truth: exact poses, tower marks per camera, feet landmarks and measurements.
    report(0.96, QStringLiteral("measuring the exact surface"));
    QJsonObject gt = feetGroundTruth(feet);
    if (realistic) {  // measured on the canonical feet, carried to the true ones
        gt["left"] = posedFootTruth(gt["left"].toObject(), real.T_world_canonical[0], real.yaw_deg[0]);
        gt["right"] = posedFootTruth(gt["right"].toObject(), real.T_world_canonical[1], real.yaw_deg[1]);
    }
    QJsonArray cams, marks;
    for (std::size_t c = 0; c < rig.cameras.size(); ++c) {
        cams.append(geometry::toJson(rig.cameras[c]));
        // The side of the block facing camera c (sides face the diagonals in camera order).
        Eigen::Vector3d toCam = rig.cameras[c].T_world_camera.translation();
        toCam.y() = 0;
        int side = 0;
        double best = -2;
        for (int k = 0; k < 4; ++k)
            if (towerScene.tower.sideNormal(k).dot(toCam.normalized()) > best)
                best = towerScene.tower.sideNormal(k).dot(toCam.normalized()), side = k;
        QJsonArray m;
        for (int mark = 1; mark <= 5; ++mark) m.append(vec(towerScene.tower.markCentre(side, mark)));
        marks.append(QJsonObject{{"camera", rig.cameras[c].name}, {"side", side}, {"marks_world_mm", m}});
    }
    gt["calibration"] = QJsonObject{{"cameras", cams}, {"tower_marks", marks}};
    gt["phantom"] = feet.description;
    // The exact surfaces (world frame, mm), for surface-distance checks of reconstructions.
    QDir(dir).mkpath("ground_truth");
    const measurement::FootPair& trueFeet = realistic ? real.feet : feet;
    io::writeMesh(trueFeet.left, QDir(dir).filePath("ground_truth/left.ply"));
    io::writeMesh(trueFeet.right, QDir(dir).filePath("ground_truth/right.ply"));
    QJsonObject surfaces{{"left", "ground_truth/left.ply"}, {"right", "ground_truth/right.ply"},
                         {"frame", "world"}, {"units", "mm"}};
    if (realistic && !real.legs.triangles.empty()) {
        io::writeMesh(real.legs, QDir(dir).filePath("ground_truth/legs.ply"));
        surfaces["legs"] = "ground_truth/legs.ply";
    }
    if (realistic && !real.background.triangles.empty()) {  // fixed: no sway
        io::writeMesh(real.background, QDir(dir).filePath("ground_truth/background.ply"));
        surfaces["background"] = "ground_truth/background.ply";
    }
    gt["surfaces"] = surfaces;
    if (realistic) gt["realism"] = realismTruth(real, o.realism, viewErrors);
    writeFileAtomically(QDir(dir).filePath("ground_truth.json"),
                        QJsonDocument(gt).toJson(QJsonDocument::Indented));

    // session.json: what a real rig would record (intrinsics, serials, the nominal mounting
    // poses from the rig drawing; the exact poses are only in the ground truth).
    core::Session s = core::Session::createReproducible(
        "foot-rgbd", QStringLiteral("sim-foot-rgbd-%1").arg(seed));
    QJsonArray rigCams;
    for (std::size_t c = 0; c < rig.cameras.size(); ++c) {
        QJsonObject j = geometry::toJson(nominal[c]);
        j["pose_source"] = "nominal (rig drawing); calibrate with the tower block";
        rigCams.append(j);
    }
    s.json()["rig"] = QJsonObject{{"type", o.realism.turntable() ? "simulated D435 turntable x8" : "simulated SR300 x4"},
                                  {"cameras", rigCams}};
    QJsonObject noise;
    const QVariantMap nm = core::toVariantMap(o.noise);
    for (auto it = nm.begin(); it != nm.end(); ++it) noise[it.key()] = QJsonValue::fromVariant(it.value());
    s.json()["capture"] = QJsonObject{{"frames_per_camera", o.frames},
                                      {"order", "sequential"},
                                      {"depth_unit", "mm"},
                                      {"seed", QString::number(seed)},
                                      {"noise_model", noise}};
    if (realistic) {
        QJsonObject realism;
        for (const QVariantMap& m : {core::toVariantMap(o.realism), core::toVariantMap(o.realism.sensor)})
            for (auto it = m.begin(); it != m.end(); ++it) realism[it.key()] = QJsonValue::fromVariant(it.value());
        QJsonObject capture = s.json()["capture"].toObject();
        capture["realism"] = realism;
        s.json()["capture"] = capture;
    }
    s.json()["files"] = QJsonObject{{"frames", "frames/<camera>/depth_<k>.png, ir_<k>.png"},
                                    {"calibration", "calibration/tower/<camera>/..."},
                                    {"ground_truth", "ground_truth.json"}};
    s.json()["simulated"] = true;
    s.save(dir);
    report(1.0, QStringLiteral("done"));
}

}  // namespace pedis::simulation
