// Benchmark (not a test): how long the GUI waits while a landmark handle is dragged, on a foot
// of about 200k triangles (the shared average foot subdivided twice, or a lofted foot without
// the data). Each landmark is dragged in 40 steps of 0.25 mm (P1-P4 across the foot, the others
// along it) with remeasureWithLandmark, Interactive (the measurements that depend on it
// recomputed); then the drag is released (Exact: the whole measurement on the edited landmarks).
// Run by hand: build/tests/bench_landmark_edit
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <algorithm>
#include <cstdio>
#include <map>

#include "io/MeshIO.h"
#include "measurement/FootDefinitions.h"
#include "measurement/FootReview.h"
#include "measurement/FootShapes.h"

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
    const FootMeasurements automatic = measureFoot(foot, detectLandmarks(foot, FootSide::Right));
    std::printf("pipeline measurement (landmarks + measureFoot): %.1f ms\n\n",
                t.nsecsElapsed() / 1e6);

    const MeasureOptions options;
    const Eigen::Vector3d across = Eigen::Vector3d::UnitY().cross(automatic.landmarks.footAxis);
    std::printf("%-4s %-40s %9s %9s %9s %10s %10s %13s\n", "mark", "recomputed while dragging",
                "min ms", "median ms", "max ms", "release ms", "change mm", "drag-exact mm");
    double worst = 0;
    for (const auto& d : footLandmarkDefinitions()) {
        FootMeasurements m = automatic;
        const Eigen::Vector3d start = landmarkPosition(m.landmarks, d.key);
        const bool sideways = QStringList{"P1", "P2", "P3", "P4"}.contains(d.key);
        const Eigen::Vector3d dir = sideways ? across : automatic.landmarks.footAxis;
        std::vector<double> ms;
        for (int step = 1; step <= 40; ++step) {
            t.restart();
            m = remeasureWithLandmark(foot, m, d.key, start + 0.25 * step * dir, options,
                                      RemeasureMode::Interactive);
            ms.push_back(t.nsecsElapsed() / 1e6);
        }
        t.restart();
        const FootMeasurements exact = remeasureWithLandmark(foot, m, d.key, start + 10.0 * dir,
                                                             options, RemeasureMode::Exact);
        const double release = t.nsecsElapsed() / 1e6;
        std::sort(ms.begin(), ms.end());
        worst = std::max(worst, ms.back());
        // The largest change of a dependent measurement, and how far the values seen at the end
        // of the drag are from the exact ones at the same place.
        double change = 0, gap = 0;
        for (const QString& key : measurementsDependingOn(d.key, options)) {
            change = std::max(
                change, std::abs(measurementValue(exact, key) - measurementValue(automatic, key)));
            gap = std::max(gap, std::abs(measurementValue(exact, key) - measurementValue(m, key)));
        }
        std::printf("%-4s %-40s %9.2f %9.2f %9.2f %10.1f %10.2f %13.3f\n", qPrintable(d.label),
                    qPrintable(measurementsDependingOn(d.key, options).join(",")), ms.front(),
                    ms[ms.size() / 2], ms.back(), release, change, gap);
    }
    std::printf("\nworst step while dragging: %.2f ms (target: under 50 ms)\n", worst);
    return 0;
}
