// Benchmark (not a test): the global step of the registration from rough poses (issue 19 part 3)
// on simulated views of the phantom's left foot (tests/SimulatedFootViews.h: poses off by 10-30 mm
// and 3-10 degrees, 0-5 mm sway). Prints, per view, the time of alignGlobally onto the other views
// placed at their true poses and how far its match is from the truth; then the time of
// registerFeet with the global step on and off and each view's residual error.
//
//   build/tests/bench_global_registration [--seed 1] [--views 8]
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QStringList>
#include <cstdio>

#include "SimulatedFootViews.h"
#include "core/Error.h"
#include "reconstruction/rgbd/FeetRegistration.h"
#include "reconstruction/rgbd/GlobalRegistration.h"
#include "simulation/FootPhantom.h"

using namespace pedis;
using namespace pedis::reconstruction;

namespace {

/// Largest displacement (mm) of the exact points of view i (every 10th) by correction * truth[i],
/// and its angle (degrees): zero when the correction undoes the view's error exactly.
std::pair<double, double> residual(const Eigen::Matrix4d& correction, const test::Scene& s, std::size_t i) {
    const Eigen::Isometry3d R = Eigen::Isometry3d(correction) * s.truth[i];
    double mm = 0;
    for (std::size_t k = 0; k < s.exact[i].size(); k += 10) {
        const Eigen::Vector3d p = s.exact[i][k].cast<double>();
        mm = std::max(mm, (R * p - p).norm());
    }
    return {mm, Eigen::AngleAxisd(R.rotation()).angle() * 180 / M_PI};
}

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    const QStringList args = app.arguments();
    const auto value = [&](const char* key, int fallback) {
        const int i = int(args.indexOf(QString::fromLatin1(key)));
        return i >= 0 && i + 1 < args.size() ? args[i + 1].toInt() : fallback;
    };
    const unsigned seed = unsigned(value("--seed", 1));
    const int views = value("--views", 8);

    simulation::FootPhantomParams p;
    p.voxel_mm = 2;
    const measurement::FootPair feet = simulation::makeFootPair(p);
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const auto& v : feet.left.vertices_mm) centre += v.cast<double>();
    centre /= double(feet.left.vertices_mm.size());
    const test::Scene s = test::makeScene({&feet.left}, centre, {}, seed, views);

    const RegisterFeetOptions defaults;
    GlobalRegistrationOptions g;
    g.voxel_mm = defaults.globalVoxel_mm;
    g.normalRadius_mm = 2 * g.voxel_mm, g.featureRadius_mm = 5 * g.voxel_mm, g.inlierDistance_mm = 1.5 * g.voxel_mm;
    g.iterations = defaults.globalIterations;
    std::printf("global step per view (%d views, seed %u, leaf %.1f mm, %d iterations):\n", views, seed,
                g.voxel_mm, g.iterations);
    double total = 0;
    for (std::size_t i = 1; i < s.exact.size(); ++i) {
        std::vector<Eigen::Vector3f> model;  // the other views at their true poses
        for (std::size_t j = 0; j < s.exact.size(); ++j)
            if (j != i) model.insert(model.end(), s.exact[j].begin(), s.exact[j].end());
        Eigen::Vector3f inside = Eigen::Vector3f::Zero();
        for (const auto& q : model) inside += q;
        inside /= float(model.size());
        QElapsedTimer t;
        t.start();
        const GlobalCandidate c = alignGlobally(s.clouds.clouds[i].points_mm, model, inside, g);
        const double ms = double(t.nsecsElapsed()) / 1e6;
        total += ms;
        const auto [mm, deg] = residual(c.correction, s, i);
        std::printf("  %s: %7.1f ms  %s  inliers %.2f  residual %.2f mm / %.2f deg%s%s\n",
                    qPrintable(s.clouds.cameras[i]), ms, c.found ? "found    " : "not found", c.inlierFraction, mm,
                    deg, c.found ? "" : "  ", qPrintable(c.reason));
    }
    std::printf("  mean %.1f ms per view\n", total / double(std::max<std::size_t>(1, s.exact.size() - 1)));

    for (const bool global : {true, false}) {
        RegisterFeetOptions o;
        o.feet = QStringLiteral("left");
        o.global = global;
        QElapsedTimer t;
        t.start();
        try {
            const FeetClouds f = registerFeet(s.clouds, o);
            std::printf("registerFeet, global %s: %.2f s\n", global ? "on " : "off", double(t.elapsed()) / 1000);
            for (const ViewRegistration& d : f.diagnostics) {
                const auto [mm, deg] = residual(d.correction, s, std::size_t(d.camera.mid(7).toInt() - 1));
                std::printf("  %s: start %-9s overlap %.2f rms %.2f mm  residual %.2f mm / %.2f deg%s%s\n",
                            qPrintable(d.camera), qPrintable(d.start), d.overlap, d.rms_mm, mm, deg,
                            d.refused ? "  refused: " : "", qPrintable(d.reason));
            }
        } catch (const Error& e) {
            std::printf("registerFeet, global %s: %.2f s, failed: %s\n", global ? "on " : "off",
                        double(t.elapsed()) / 1000, e.what());
        }
    }
    return 0;
}
