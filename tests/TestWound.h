#pragma once
// The simulated wound photos most wound tests use: 1600 x 1200 px with a 2000 px focal length
// (about the field of view of the full-size 4000 x 3000 simulation, at a size that runs quickly).
#include "simulation/wound/WoundOptions.h"

namespace pedis::test {

inline simulation::wound::WoundSimOptions smallWoundPhotos(int photoCount = 2) {
    simulation::wound::WoundSimOptions o;
    o.imageWidthPx = 1600;
    o.imageHeightPx = 1200;
    o.focalPx = 2000;
    o.photoCount = photoCount;
    return o;
}

}  // namespace pedis::test
