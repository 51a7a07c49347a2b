// Benchmark (not a test): two 4000 x 3000 simulated photos to wound.json (issue 8: under 5 s on
// this 2-core machine), with COLMAP 3.8 (Debian package colmap, CPU only) on the same pair in the
// same run for reference. Prints the time of each stage, the total against the 5 s target, the
// measurements against the simulator's truth, and COLMAP's feature extraction, matching and
// mapper times. COLMAP is skipped, with a message, when it is not installed.
//
//   build/tests/bench_wound [--seed 21] [--session DIR] [--photos 2] [--no-colmap]
//   [--calibrate-in-run]
//
// The camera is calibrated first, once, from the session's chessboard photos (timed, not counted:
// the calibration is stored per camera and reused); --calibrate-in-run counts it too.
#include <sys/resource.h>
#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <cstdio>

#include "TestFiles.h"
#include "core/Pipeline.h"
#include "simulation/wound/WoundSession.h"
#include "workflows/Workflows.h"
#include "calibration/chessboard/ChessboardCalibration.h"
#include "wound/WoundData.h"
#include "workflows/Results.h"

using namespace pedis;

namespace {

using test::readJson;

/// CPU seconds (user + system) this process has used so far.
double cpuSeconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

/// Runs colmap with `args`; seconds, or -1 on failure (its output printed).
double colmap(const QString& exe, const QStringList& args) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));  // no display
    p.setProcessEnvironment(env);
    p.setProcessChannelMode(QProcess::MergedChannels);
    QElapsedTimer t;
    t.start();
    p.start(exe, args);
    if (!p.waitForFinished(600000) || p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0) {
        std::printf("colmap %s failed:\n%s\n", qPrintable(args.value(0)),
                    p.readAll().right(2000).constData());
        return -1;
    }
    return t.elapsed() / 1000.0;
}

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    const QStringList a = app.arguments();
    const auto value = [&](const QString& key, const QString& def) {
        const int i = a.indexOf(key);
        return i >= 0 && i + 1 < a.size() ? a[i + 1] : def;
    };
    const int seed = value("--seed", "21").toInt();
    const int photos = value("--photos", "2").toInt();
    QTemporaryDir tmp;
    QString session = value("--session", "");
    if (session.isEmpty()) {
        session = tmp.filePath("session");
        simulation::wound::WoundSimOptions o;  // defaults: 4000 x 3000, fx 3000 px
        o.photoCount = photos;
        QElapsedTimer t;
        t.start();
        simulation::wound::writeWoundSession(session, o, std::uint64_t(seed));
        std::printf("simulated %d photos of 4000 x 3000 px (seed %d) in %.1f s (not counted)\n",
                    photos, seed, t.elapsed() / 1000.0);
    }

    // The phone is calibrated once (§3.1) and its camera file reused at every visit, as
    // `pedis-cli calibrate chessboard` then `pedis-cli run SESSION --camera camera.json` do: the
    // calibration is timed here but not counted in the two photos' time to wound.json.
    const QString cameraFile = tmp.filePath("camera.json");
    double calibrationS = -1;
    if (!a.contains("--calibrate-in-run")) {
        QElapsedTimer t;
        t.start();
        const wound::WoundSessionFiles s = wound::readWoundSession(session);
        calibration::ChessboardOptions co;
        co.cols = s.cols;
        co.rows = s.rows;
        co.square_mm = s.square_mm;
        const QStringList boards = calibration::chessboardPhotos(s.calibrationFolder);
        wound::writeCameraFile(calibration::calibrateChessboard(boards, co), cameraFile);
        calibrationS = t.elapsed() / 1000.0;
        std::printf(
            "camera calibrated once from %lld chessboard photos in %.2f s (not counted; reused "
            "below)\n",
            (long long)boards.size(), calibrationS);
    }

    // Pedis: the wound workflow as `pedis-cli run SESSION --out DIR` runs it.
    core::Pipeline p;
    workflows::buildWorkflow("wound", p);
    for (const auto& [stage, key] : workflows::inputOptions("wound"))
        p.setOptions(stage, {{key, session}});
    if (calibrationS >= 0) p.setOptions("calibration", {{"camera_file", cameraFile}});
    QElapsedTimer total;
    const double cpu0 = cpuSeconds();
    total.start();
    p.run();
    p.waitForFinished(900000);
    const QString out = tmp.filePath("out");
    bool ok = true;
    for (const QString& id : p.stageIds())
        if (p.state(id).status != core::StageStatus::Done) {
            std::printf("stage %s failed: %s\n", qPrintable(id), qPrintable(p.state(id).message));
            ok = false;
        }
    const qint64 runMs = total.elapsed();
    if (ok) workflows::writeWoundResults(p, out);
    const double pedisS = total.elapsed() / 1000.0;
    const qint64 writeMs = total.elapsed() - runMs;
    const double cpuS = cpuSeconds() - cpu0;
    std::printf("\nPedis stages (ms; 'tissue' runs beside dense/mesh/measure):\n");
    for (const QString& id : p.stageIds())
        std::printf("  %-12s %8lld  %s\n", qPrintable(id), p.state(id).durationMs,
                    qPrintable(p.state(id).message.left(110)));
    std::printf("  %-12s %8lld  wound.json, mesh, cloud, overlays\n", "write", writeMs);
    std::printf("Pedis total: %.2f s to wound.json (target 5 s: %s)\n", pedisS,
                pedisS <= 5 ? "met" : "NOT met");
    std::printf(
        "Pedis CPU time: %.2f s, both cores together (on an idle machine the wall time is about "
        "this "
        "or less, the stages using one or two cores; other processes' load lengthens the wall "
        "time)\n",
        cpuS);
    if (ok) {
        const QJsonObject j = readJson(out + "/wound.json"),
                          gt = readJson(session + "/ground_truth.json");
        std::printf(
            "  area %.3f / %.3f cm2 (%+.2f %%), depth %.2f / %.2f mm, volume %.3f / %.3f cm3 "
            "(%+.2f %%), %d dense points\n",
            j["area_cm2"].toDouble(), gt["area_cm2"].toDouble(),
            100 * (j["area_cm2"].toDouble() / gt["area_cm2"].toDouble() - 1),
            j["max_depth_mm"].toDouble(), gt["max_depth_mm"].toDouble(), j["volume_cm3"].toDouble(),
            gt["volume_cm3"].toDouble(),
            100 * (j["volume_cm3"].toDouble() / gt["volume_cm3"].toDouble() - 1),
            j["reconstruction"].toObject()["dense_points"].toInt());
    }

    // COLMAP on the same pair: SIFT extraction, exhaustive matching, incremental mapper, CPU.
    const QString exe = QStandardPaths::findExecutable(QStringLiteral("colmap"));
    if (a.contains("--no-colmap")) return ok ? 0 : 1;
    if (exe.isEmpty()) {
        std::printf("\nCOLMAP: not installed, skipped (Debian: apt-get install colmap, 3.8)\n");
        return ok ? 0 : 1;
    }
    const QString ws = tmp.filePath("colmap");
    QDir().mkpath(ws + "/images");
    QDir().mkpath(ws + "/sparse");
    const wound::WoundSessionFiles s = wound::readWoundSession(session);
    for (int i = 0; i < 2; ++i)
        QFile::copy(s.photos[i], ws + QStringLiteral("/images/photo_%1.jpg").arg(i + 1));
    // The same camera as Pedis's (the session's rig: OPENCV model k1, k2, p1, p2), kept fixed.
    const geometry::Intrinsics c = s.rigCameras.value(s.photoCameras.value(0));
    const QString params = QStringLiteral("%1,%2,%3,%4,%5,%6,%7,%8")
                               .arg(c.fx, 0, 'g', 10)
                               .arg(c.fy, 0, 'g', 10)
                               .arg(c.cx, 0, 'g', 10)
                               .arg(c.cy, 0, 'g', 10)
                               .arg(c.k1, 0, 'g', 10)
                               .arg(c.k2, 0, 'g', 10)
                               .arg(c.p1, 0, 'g', 10)
                               .arg(c.p2, 0, 'g', 10);
    const QString db = ws + "/database.db";
    const double fe =
        colmap(exe, {"feature_extractor", "--database_path", db, "--image_path", ws + "/images",
                     "--ImageReader.single_camera", "1", "--ImageReader.camera_model", "OPENCV",
                     "--ImageReader.camera_params", params, "--SiftExtraction.use_gpu", "0",
                     "--SiftExtraction.num_threads", "2"});
    const double fm =
        fe < 0 ? -1
               : colmap(exe, {"exhaustive_matcher", "--database_path", db, "--SiftMatching.use_gpu",
                              "0", "--SiftMatching.num_threads", "2"});
    const double mp =
        fm < 0 ? -1
               : colmap(exe, {"mapper", "--database_path", db, "--image_path", ws + "/images",
                              "--output_path", ws + "/sparse", "--Mapper.num_threads", "2",
                              "--Mapper.ba_refine_focal_length", "0",
                              "--Mapper.ba_refine_principal_point", "0",
                              "--Mapper.ba_refine_extra_params", "0"});
    if (mp < 0) return 1;
    const bool model = QFile::exists(ws + "/sparse/0/points3D.bin");
    std::printf(
        "\nCOLMAP 3.8 (CPU, 2 threads): feature extraction %.2f s, exhaustive matching %.2f s, "
        "mapper %.2f s; "
        "total %.2f s (%s)\n",
        fe, fm, mp, fe + fm + mp, model ? "sparse model written" : "no model");
    std::printf(
        "Pedis %.2f s (dense, metric, measured) vs COLMAP %.2f s (sparse, no scale): ratio %.2fx\n",
        pedisS, fe + fm + mp, (fe + fm + mp) / pedisS);
    return ok ? 0 : 1;
}
