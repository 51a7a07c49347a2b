#pragma once
// averageCapture's rule in memory, for the tests that need a capture without writing frames:
// per pixel the mean over the frames with a valid depth (kept when at least half the frames
// have one), the IR mean over all frames.
#include <cmath>
#include <cstdint>
#include <vector>

#include "acquisition/RgbdCapture.h"
#include "simulation/RgbdRig.h"

namespace pedis::test {

inline acquisition::AveragedCapture averagedCapture(const simulation::RgbdSimulator& sim,
                                                    std::uint64_t seed, int frames) {
    acquisition::AveragedCapture cap;
    cap.session = QStringLiteral("memory");
    for (int c = 0; c < int(sim.rig().cameras.size()); ++c) {
        acquisition::AveragedView v;
        v.camera = sim.rig().cameras[std::size_t(c)];
        std::vector<double> sum, irSum;
        for (int k = 0; k < frames; ++k) {
            const simulation::RgbdFrame f = sim.frame(c, seed, k);
            if (k == 0) {
                v.width = f.width, v.height = f.height;
                sum.assign(f.depth_mm.size(), 0), irSum.assign(f.depth_mm.size(), 0);
                v.validFrames.assign(f.depth_mm.size(), 0);
            }
            for (std::size_t i = 0; i < f.depth_mm.size(); ++i) {
                irSum[i] += f.ir[i];
                if (f.depth_mm[i] == 0) continue;
                sum[i] += f.depth_mm[i];
                ++v.validFrames[i];
            }
        }
        v.frames = frames;
        v.depth_mm.resize(sum.size());
        v.ir.resize(sum.size());
        for (std::size_t i = 0; i < sum.size(); ++i) {
            v.depth_mm[i] = v.validFrames[i] >= frames / 2 ? float(sum[i] / v.validFrames[i]) : 0.f;
            if (v.depth_mm[i] == 0) v.validFrames[i] = 0;
            v.ir[i] = std::uint8_t(std::lround(irSum[i] / frames));
        }
        cap.views.push_back(std::move(v));
    }
    return cap;
}

}  // namespace pedis::test
