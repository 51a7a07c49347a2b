// Benchmark (not a test): carving a 300 x 120 x 120 mm volume at 1 mm through the five 1280 x 960
// views of the simulated colour rig (issue #5's figure: under 0.5 s on the 2-core machine).
// Silhouettes: the ellipsoid test foot (ColourTestScene.h) rasterised through each exact camera.
// Prints the median of 5 runs and checks the voxels against a plain per-voxel reference carve.
//
//   build/tests/bench_carve
#include <Eigen/Geometry>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <algorithm>
#include <cstdio>
#include <vector>

#include "../simulation_colour/ColourTestScene.h"
#include "reconstruction/colour/VisualHull.h"
#include "simulation/colour/ColourRig.h"

using namespace pedis;

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    const simulation::colour::ColourRig rig = simulation::colour::defaultColourRig();
    const geometry::TriangleMesh foot = test::ellipsoidFoot(100);
    std::vector<io::GrayImage> masks;
    std::vector<reconstruction::CarveView> views;
    masks.reserve(rig.cameras.size());
    for (const geometry::Camera& c : rig.cameras)
        masks.push_back(reconstruction::projectMeshMask(foot, c.projectionMatrix(), c.intrinsics.width,
                                                    c.intrinsics.height));
    for (std::size_t i = 0; i < rig.cameras.size(); ++i)
        views.push_back({rig.cameras[i].name, rig.cameras[i].projectionMatrix(), &masks[i]});
    // 300 x 120 x 120 mm around the foot (x 40-160, y 0-120, z -150-150): 301 x 121 x 121 voxel
    // centres.
    const Eigen::AlignedBox3d box(Eigen::Vector3d(40, 0, -150), Eigen::Vector3d(160, 120, 150));
    std::vector<double> times;
    geometry::VoxelGrid g;
    for (int run = 0; run < 5; ++run) {
        QElapsedTimer t;
        t.start();
        g = reconstruction::carveVolume(views, box, 1.0);
        times.push_back(t.nsecsElapsed() / 1e9);
    }
    std::sort(times.begin(), times.end());
    QElapsedTimer t;
    t.start();
    const geometry::VoxelGrid ref = reconstruction::carveVolumeReference(views, box, 1.0);
    const double refS = t.nsecsElapsed() / 1e9;
    std::size_t differ = 0;
    for (std::size_t i = 0; i < g.filled.size(); ++i) differ += g.filled[i] != ref.filled[i];
    std::printf(
        "carve %d x %d x %d voxels of 1 mm (%.2f M) through %zu views of %d x %d px: median %.3f s "
        "(min %.3f, max %.3f) over 5 runs; per-voxel reference %.3f s (%.1fx); %zu voxels kept; "
        "%zu differ from the reference\n",
        g.dims.x(), g.dims.y(), g.dims.z(), double(g.filled.size()) / 1e6, views.size(),
        masks[0].width, masks[0].height, times[2], times[0], times[4], refS,
        refS / times[2], g.count(), differ);
    return differ == 0 ? 0 : 1;
}
