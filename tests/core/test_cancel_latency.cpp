// The cancel contract of core/Progress.h measured on the slow algorithms: each runs on a thread of
// its own with a CallbackProgress on the stages' pool, the cancel flag is raised about 100 ms
// into the run, and the algorithm must end with CancelledError. The latency from the flag to the
// end is printed against the contract (200 ms) and asserted only under a generous bound (2 s),
// so that a loaded two-core machine passes. Also: parallelFor's own rules, and the same results
// with and without the pool's threads (registration, Hoppe, dense stereo).
#include <QtTest>

#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QThreadPool>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <random>
#include <thread>
#include <vector>

#include "TestWound.h"
#include "calibration/chessboard/ChessboardCalibration.h"
#include "core/Error.h"
#include "core/Pipeline.h"
#include "SimulatedCapture.h"
#include "core/Progress.h"
#include "reconstruction/colour/VisualHull.h"
#include "reconstruction/rgbd/FeetRegistration.h"
#include "reconstruction/rgbd/ReflectionFilter.h"
#include "simulation/FootPhantom.h"
#include "simulation/RgbdRig.h"
#include "simulation/wound/WoundSession.h"
#include "surface/HoleFilling.h"
#include "surface/HoppeSurface.h"
#include "surface/PoissonMesh.h"
#include "wound/BundleAdjustment.h"
#include "wound/DenseStereo.h"
#include "wound/MarkerScale.h"
#include "wound/TwoViewReconstruction.h"

using namespace pedis;

namespace {

constexpr qint64 kContractMs = 200;  // core/Progress.h
constexpr qint64 kBoundMs = 2000;    // asserted: the contract with room for a loaded machine

using Algorithm = std::function<void(core::Progress&)>;

struct Run {
    bool cancelled = false;        // ended with CancelledError
    bool endedBeforeFlag = false;  // ended before the flag was raised
    QString error;                 // another exception
    qint64 flagMs = -1;            // when the flag was raised, from the start
    qint64 totalMs = 0;            // start to end
    qint64 latencyMs = -1;         // flag to end
};

/// Runs `algorithm` on a thread of its own, on the stages' pool, and raises the cancel flag
/// `delayMs` after the start (unless it ended before), or, with `raiseOnMessage`, when the
/// algorithm first reports a message containing it (and never by the clock).
Run runAndCancel(const Algorithm& algorithm, qint64 delayMs, const QString& raiseOnMessage = {}) {
    std::atomic_bool flag{false};
    std::atomic<qint64> flagMs{-1};
    QElapsedTimer clock;
    const auto raiseOn = [&](double, const QString& message) {
        if (!raiseOnMessage.isEmpty() && message.contains(raiseOnMessage) && !flag.exchange(true))
            flagMs = clock.elapsed();
    };
    core::CallbackProgress progress(raiseOn, [&] { return flag.load(); }, core::Pipeline::defaultPool());
    std::mutex mutex;
    std::condition_variable ended;
    bool done = false;
    Run run;
    qint64 endMs = 0;
    clock.start();
    std::thread worker([&] {
        try {
            algorithm(progress);
        } catch (const CancelledError&) {
            run.cancelled = true;
        } catch (const std::exception& e) {
            run.error = QString::fromUtf8(e.what());
        }
        std::lock_guard lock(mutex);
        endMs = clock.elapsed();
        done = true;
        ended.notify_all();
    });
    if (raiseOnMessage.isEmpty()) {
        std::unique_lock lock(mutex);
        if (!ended.wait_for(lock, std::chrono::milliseconds(delayMs), [&] { return done; })) {
            flagMs = clock.elapsed();
            flag = true;
        }
    }
    worker.join();
    run.flagMs = flagMs;
    run.totalMs = endMs;
    run.endedBeforeFlag = run.flagMs < 0;
    run.latencyMs = run.endedBeforeFlag ? -1 : endMs - run.flagMs;
    return run;
}

/// Cancels `algorithm` `delayMs` into its run (or on its message; see the retry below) and checks
/// that it stops with CancelledError within kBoundMs; prints the latency.
void expectCancelled(const char* what, const Algorithm& algorithm, qint64 delayMs = 100,
                     const QString& raiseOnMessage = {}) {
    Run run = runAndCancel(algorithm, delayMs, raiseOnMessage);
    // A run that ended before the flag, or so soon after it that its last check had passed,
    // is cancelled again at a third of its length; one that ignores that flag too fails.
    if (raiseOnMessage.isEmpty() && run.error.isEmpty() && !run.cancelled) {
        const qint64 earlier = std::max<qint64>(1, run.totalMs / 3);
        qInfo("%s: the whole run took %lld ms, the cancel at %lld ms came %s: cancelling at %lld ms",
              what, run.totalMs, delayMs, run.endedBeforeFlag ? "after its end" : "after its last check",
              earlier);
        run = runAndCancel(algorithm, earlier);
    }
    QVERIFY2(run.error.isEmpty(), qPrintable(QStringLiteral("%1 failed: %2").arg(what, run.error)));
    QVERIFY2(!run.endedBeforeFlag,
             qPrintable(QStringLiteral("%1 ended (%2 ms) before the cancel").arg(what).arg(run.totalMs)));
    QVERIFY2(run.cancelled, qPrintable(QStringLiteral("%1 ignored the cancel: it ran to its end, %2 ms "
                                                      "after the flag")
                                           .arg(what)
                                           .arg(run.latencyMs)));
    qInfo("%s: cancelled %lld ms into the run, CancelledError %lld ms later (contract %lld ms, "
          "asserted below %lld ms)",
          what, run.flagMs, run.latencyMs, kContractMs, kBoundMs);
    QVERIFY2(run.latencyMs < kBoundMs,
             qPrintable(QStringLiteral("%1 took %2 ms to stop after the cancel").arg(what).arg(run.latencyMs)));
}

/// How long `algorithm` takes without a cancel, on the stages' pool.
qint64 uncancelledMs(const Algorithm& algorithm) {
    core::CallbackProgress progress({}, {}, core::Pipeline::defaultPool());
    QElapsedTimer clock;
    clock.start();
    algorithm(progress);
    return clock.elapsed();
}

// --- Inputs.

/// The simulated rig's averaged capture of the phantom feet (test_feet_registration's rule:
/// per pixel the mean over the frames with a valid value), cameras 2-4 perturbed like a
/// calibration error of 1 degree and 2-3 mm, reflections filtered, as camera clouds.
geometry::CameraClouds simulatedFeetClouds() {
    simulation::FootPhantomParams p;
    p.voxel_mm = 2;
    const measurement::FootPair feet = simulation::makeFootPair(p);
    const simulation::RgbdSimulator sim(simulation::defaultRgbdRig(), simulation::RgbdScene::withFeet(feet),
                                        simulation::RgbdNoiseModel{});
    acquisition::AveragedCapture cap = pedis::test::averagedCapture(sim, 11, 6);
    for (std::size_t c = 1; c < cap.views.size(); ++c) {
        Eigen::Isometry3d d = Eigen::Isometry3d::Identity();
        d.linear() = Eigen::AngleAxisd(M_PI / 180, Eigen::Vector3d(double(c % 2), 1.0, double(c / 2)).normalized())
                         .toRotationMatrix();
        d.translation() = Eigen::Vector3d(2.0, -1.0, c == 2 ? 2.0 : -2.5);
        cap.views[c].camera.T_world_camera = d * cap.views[c].camera.T_world_camera;
    }
    return reconstruction::depthToClouds(reconstruction::filterReflections(cap, {}), {});
}

/// The phantom's right foot seen from the sides (no top, no sole), holes filled: the Poisson
/// input of test_foot_surface.
geometry::PointCloud filledFootSides(std::size_t* measured) {
    simulation::FootPhantomParams p;
    p.voxel_mm = 1.5;
    const geometry::TriangleMesh foot = simulation::makeRightFootLocal(p);
    geometry::PointCloud sides;
    for (std::size_t i = 0; i < foot.vertices_mm.size(); ++i) {
        const auto& v = foot.vertices_mm[i];
        const auto& n = foot.normals[i];
        if (v.y() > 108 || (n.y() < -0.7f && v.y() < 4)) continue;
        sides.points_mm.push_back(v);
        sides.normals.push_back(n);
    }
    *measured = sides.size();
    return surface::fillHoles(sides, {});
}

/// The surface voxels of a carved 1 mm ball of radius `R` mm, outward normals (Hoppe's input).
geometry::PointCloud ballSurface(double R) {
    const int n = int(2 * R) + 11;
    geometry::VoxelGrid g;
    g.voxel_mm = 1;
    g.dims = Eigen::Vector3i(n, n, n);
    g.origin_mm = Eigen::Vector3d::Constant(-(n - 1) / 2.0);
    g.filled.assign(std::size_t(n) * n * n, 0);
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) g.filled[g.index(i, j, k)] = g.centre(i, j, k).norm() <= R ? 1 : 0;
    return reconstruction::surfacePoints(g);
}

/// Three photos round a shallow bowl of 600 points (test_wound_bundle's scene, smaller).
wound::TwoViewReconstruction bowlScene() {
    const auto lookingAtBowl = [](double yawDeg, double pitchDeg) {
        const Eigen::Vector3d centre(0, 0, 200);
        const Eigen::Matrix3d R = (Eigen::AngleAxisd(yawDeg * M_PI / 180, Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(pitchDeg * M_PI / 180, Eigen::Vector3d::UnitX()))
                                      .toRotationMatrix();
        Eigen::Isometry3d T_1_k = Eigen::Isometry3d::Identity();
        T_1_k.linear() = R;
        T_1_k.translation() = centre - R * Eigen::Vector3d(0, 0, 200);
        return Eigen::Isometry3d(T_1_k.inverse());
    };
    wound::TwoViewReconstruction r;
    r.intrinsics.width = 1600;
    r.intrinsics.height = 1200;
    r.intrinsics.fx = r.intrinsics.fy = 2000;
    r.intrinsics.cx = 799.5;
    r.intrinsics.cy = 599.5;
    r.scaleSource = QStringLiteral("marker");
    r.unitsToMm = 1;
    r.T_camera2_camera1 = lookingAtBowl(8, 0);
    wound::ExtraView e;
    e.T_camera_camera1 = lookingAtBowl(0, 8);
    r.extraViews.push_back(e);
    r.pixelsExtra.assign(1, {});
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> xy(-50, 50);
    std::normal_distribution<double> noise(0, 0.3);
    const Eigen::Matrix3d K = r.intrinsics.K();
    for (int i = 0; i < 600; ++i) {
        const double x = xy(rng), y = xy(rng);
        const Eigen::Vector3d p(x, y, 200 + 0.002 * (x * x + y * y));
        r.points_camera1.push_back(p + Eigen::Vector3d(0.3, -0.2, 0.4));  // the start: off by 0.5 mm
        for (int k = 0; k < r.viewCount(); ++k) {
            const Eigen::Vector2d px = (K * (r.pose(k) * p)).hnormalized() + Eigen::Vector2d(noise(rng), noise(rng));
            if (k == 0)
                r.pixels1.push_back(px);
            else if (k == 1)
                r.pixels2.push_back(px);
            else
                r.pixelsExtra[0].push_back(px);
        }
    }
    return r;
}

}  // namespace

class TestCancelLatency : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;

private slots:
    void parallelForRunsEveryChunkOnceAndRethrows() {
        QThreadPool pool;
        pool.setMaxThreadCount(3);
        core::CallbackProgress serial, onPool({}, {}, &pool);
        for (core::Progress* p : {static_cast<core::Progress*>(&serial), static_cast<core::Progress*>(&onPool)}) {
            std::vector<int> hits(1000, 0);
            std::mutex m;
            std::vector<int> begins;
            core::parallelFor(*p, 1000, [&](int b, int e) {
                for (int i = b; i < e; ++i) ++hits[std::size_t(i)];
                std::lock_guard lock(m);
                begins.push_back(b);
            }, 7);
            QVERIFY(std::all_of(hits.begin(), hits.end(), [](int h) { return h == 1; }));
            QCOMPARE(begins.size(), std::size_t(143));  // ceil(1000 / 7)
            if (p == &serial) QVERIFY(std::is_sorted(begins.begin(), begins.end()));  // in order
            // The first error comes back; no chunk starts after it.
            std::atomic<int> after{0};
            std::atomic<bool> thrown{false};
            QVERIFY_THROWS_EXCEPTION(Error, core::parallelFor(*p, 100, [&](int b, int) {
                if (thrown) ++after;
                if (b == 10) {
                    thrown = true;
                    throw Error(QStringLiteral("chunk 10"));
                }
            }));
            if (p == &serial) QCOMPARE(after.load(), 0);
        }
        // A cancelled progress runs no chunk and throws CancelledError.
        core::CallbackProgress cancelled({}, [] { return true; }, &pool);
        int calls = 0;
        QVERIFY_THROWS_EXCEPTION(CancelledError, core::parallelFor(cancelled, 10, [&](int, int) { ++calls; }));
        QCOMPARE(calls, 0);
        // SubProgress maps onto the parent's range and forwards the cancel and the pool.
        QList<double> seen;
        bool cancel = false;
        core::CallbackProgress parent([&](double f, const QString&) { seen << f; }, [&] { return cancel; }, &pool);
        core::SubProgress sub(parent, 0.2, 0.6);
        sub.report(0.5);
        sub.report(2.0);
        QCOMPARE(seen.size(), 2);
        QVERIFY(qFuzzyCompare(seen[0], 0.4));
        QVERIFY(qFuzzyCompare(seen[1], 0.6));
        QVERIFY(sub.pool() == &pool);
        QVERIFY(!sub.isCancelled());
        cancel = true;
        QVERIFY(sub.isCancelled());
        QVERIFY_THROWS_EXCEPTION(CancelledError, sub.throwIfCancelled());
        QVERIFY(!core::Progress::none().isCancelled());
        QVERIFY(core::Progress::none().pool() == nullptr);
    }

    void registrationWithMls() {
        const geometry::CameraClouds clouds = simulatedFeetClouds();
        // The same feet, bit for bit, with the pool's threads (both feet at once) and without.
        const reconstruction::FeetClouds serial = reconstruction::registerFeet(clouds, {});
        core::CallbackProgress onPool({}, {}, core::Pipeline::defaultPool());
        const reconstruction::FeetClouds parallel = reconstruction::registerFeet(clouds, {}, onPool);
        QVERIFY(!serial.left.points_mm.empty() && !serial.right.points_mm.empty());
        QVERIFY(serial.left.points_mm == parallel.left.points_mm);
        QVERIFY(serial.left.normals == parallel.left.normals);
        QVERIFY(serial.right.points_mm == parallel.right.points_mm);
        QVERIFY(serial.right.normals == parallel.right.normals);
        QCOMPARE(serial.diagnostics.size(), parallel.diagnostics.size());
        for (std::size_t i = 0; i < serial.diagnostics.size(); ++i)
            QVERIFY(serial.diagnostics[i].correction == parallel.diagnostics[i].correction);

        const Algorithm registration = [&](core::Progress& p) { reconstruction::registerFeet(clouds, {}, p); };
        const qint64 whole = uncancelledMs(registration);
        qInfo("registration (ICP and MLS of both feet): %lld ms uncancelled", whole);
        expectCancelled("registration, early (ICP)", registration);
        if (QTest::currentTestFailed()) return;
        // Late in the run the feet are smoothed (MLS, in chunks of points): the flag is raised
        // when the first foot's smoothing begins (its message), not by the clock, so that a run
        // faster than the measured one cannot end before the flag is seen.
        expectCancelled("registration, late (MLS)", registration, 0, QStringLiteral("(MLS)"));
    }

    void poisson() {
        std::size_t measured = 0;
        const geometry::PointCloud cloud = filledFootSides(&measured);
        const Algorithm poisson = [&](core::Progress& p) { surface::poissonMesh(cloud, {}, measured, p); };
        qInfo("Poisson mesh of one foot: %lld ms uncancelled (in the worker process)", uncancelledMs(poisson));
        expectCancelled("Poisson", poisson);
    }

    void hoppe() {
        const geometry::PointCloud cloud = ballSurface(60);
        surface::HoppeOptions o;
        o.clampToPlatform = false;
        o.sampleSpacing_mm = 1.0;
        const geometry::TriangleMesh serial = surface::hoppeSurface(cloud, o);
        core::CallbackProgress onPool({}, {}, core::Pipeline::defaultPool());
        const geometry::TriangleMesh parallel = surface::hoppeSurface(cloud, o, onPool);
        QVERIFY(!serial.triangles.empty());
        QVERIFY(serial.vertices_mm == parallel.vertices_mm);
        QVERIFY(serial.triangles == parallel.triangles);
        const Algorithm hoppe = [&](core::Progress& p) { surface::hoppeSurface(cloud, o, p); };
        qInfo("Hoppe surface of %zu points: %lld ms uncancelled", cloud.size(), uncancelledMs(hoppe));
        expectCancelled("Hoppe", hoppe);
    }

    void denseStereo() {
        QVERIFY(tmp_.isValid());
        const QString dir = tmp_.filePath(QStringLiteral("wound"));
        simulation::wound::writeWoundSession(dir, test::smallWoundPhotos(), 21);
        const wound::WoundSessionFiles s = wound::readWoundSession(dir);
        const auto cal = calibration::calibrateChessboard(calibration::chessboardPhotos(s.calibrationFolder),
                                                          calibration::ChessboardOptions{});
        const auto rel = wound::reconstructTwoView(cal.intrinsics, s.photos[0], s.photos[1], s.outline1,
                                                   wound::TwoViewOptions{});
        wound::MarkerScaleOptions mo;
        mo.session = dir;
        const wound::TwoViewReconstruction mm = wound::applyMarkerScale(rel, mo);
        const wound::DenseStereoOptions o{};
        const wound::TwoViewReconstruction serial = wound::denseStereo(mm, o);
        core::CallbackProgress onPool({}, {}, core::Pipeline::defaultPool());
        const wound::TwoViewReconstruction parallel = wound::denseStereo(mm, o, onPool);
        QVERIFY(serial.stereoPoints > 0);
        QVERIFY(serial.points_camera1 == parallel.points_camera1);
        const Algorithm dense = [&](core::Progress& p) { wound::denseStereo(mm, o, p); };
        qInfo("dense stereo: %lld ms uncancelled", uncancelledMs(dense));
        expectCancelled("dense stereo", dense);
    }

    void bundleAdjustmentStopsAtTheNextIteration() {
        // A small problem converges in a few ms: the cancel comes from the first iteration's
        // report, and the solve must stop at the next one.
        const wound::TwoViewReconstruction scene = bowlScene();
        QVERIFY(wound::bundleAdjust(scene, {}).bundle.run);
        std::atomic_bool flag{false};
        QElapsedTimer clock;
        qint64 flagMs = -1;
        core::CallbackProgress progress(
            [&](double, const QString&) {
                if (!flag) {
                    flagMs = clock.elapsed();
                    flag = true;
                }
            },
            [&] { return flag.load(); });
        clock.start();
        QVERIFY_THROWS_EXCEPTION(CancelledError, wound::bundleAdjust(scene, {}, progress));
        qInfo("bundle adjustment: CancelledError %lld ms after the cancel (contract %lld ms)",
              clock.elapsed() - flagMs, kContractMs);
        QVERIFY(flagMs >= 0);
        QVERIFY(clock.elapsed() - flagMs < kBoundMs);
    }
};

QTEST_GUILESS_MAIN(TestCancelLatency)
#include "test_cancel_latency.moc"
