// Benchmark (not a test): time of girthOfSection, the GUI's editable girth, on a foot of about
// 200k triangles (the shared average foot subdivided twice, or a lofted foot without the data),
// plus the whole measurement. Run by hand: build/tests/bench_girth
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <algorithm>
#include <cstdio>
#include <map>

#include "FootShapes.h"
#include "io/MeshIO.h"
#include "measurement/FootMeasurement.h"

using namespace pedis;
using namespace pedis::measurement;

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    const QString path = PEDIS_SHARED_DATA "/feet/average_foot_size10.5_mean_minus_1sd.stl";
    QString what;
    const geometry::TriangleMesh foot = test::benchmarkFoot(path, &what);
    std::printf("%s: %zu triangles, %zu vertices\n", qPrintable(what), foot.triangles.size(),
                foot.vertices_mm.size());

    QElapsedTimer t;
    t.start();
    const FootLandmarks lm = detectLandmarks(foot, FootSide::Right);
    const double landmarks_ms = t.nsecsElapsed() / 1e6;
    t.restart();
    const FootMeasurements m = measureFoot(foot, lm);
    const double measure_ms = t.nsecsElapsed() / 1e6;
    std::printf("detectLandmarks %.1f ms, measureFoot %.1f ms\n  %s\n", landmarks_ms, measure_ms,
                qPrintable(m.summary()));

    // Editable girths: planes through the instep point, tilted like a user dragging them.
    std::vector<double> times_ms;
    double sum_mm = 0;
    for (int i = 0; i < 200; ++i) {
        const double tilt = (-30 + 60.0 * i / 199) * M_PI / 180;
        const Eigen::Vector3d normal =
            std::cos(tilt) * lm.footAxis + std::sin(tilt) * Eigen::Vector3d::UnitY();
        t.restart();
        const GirthResult g = girthOfSection(foot, lm.P6, normal, lm.P6);
        times_ms.push_back(t.nsecsElapsed() / 1e6);
        sum_mm += g.convex_mm;
    }
    std::sort(times_ms.begin(), times_ms.end());
    std::printf(
        "girthOfSection over %zu planes: min %.2f ms, median %.2f ms, max %.2f ms "
        "(mean girth %.1f mm)\n",
        times_ms.size(), times_ms.front(), times_ms[times_ms.size() / 2], times_ms.back(),
        sum_mm / times_ms.size());
    return 0;
}
