#pragma once
// The camera of a report's 3D snapshots, one code for the GUI (in the 3D view's scene) and for
// pedis-cli's headless report (OffscreenRenderer): both frame the feet or the wound alike.
#include <Eigen/Core>

class vtkRenderer;

namespace pedis::render {

/// Points `renderer`'s active camera at its visible props from `direction` (from their centre
/// towards the camera, any length), with `up` up, and frames them to fit: the view of a report's
/// snapshot (report::SnapshotView). Hidden props are not framed.
void frameForReport(vtkRenderer* renderer, const Eigen::Vector3d& direction,
                    const Eigen::Vector3d& up);

}  // namespace pedis::render
