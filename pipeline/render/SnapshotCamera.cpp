#include "render/SnapshotCamera.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

namespace pedis::render {

void frameForReport(vtkRenderer* renderer, const Eigen::Vector3d& direction,
                    const Eigen::Vector3d& up) {
    // Framed once to find the props' centre and a distance that fits them, turned to look along
    // -direction from that distance, then framed again for the new view.
    renderer->ResetCamera();
    vtkCamera* camera = renderer->GetActiveCamera();
    double focal[3];
    camera->GetFocalPoint(focal);
    const Eigen::Vector3d d = direction.normalized() * camera->GetDistance();
    camera->SetPosition(focal[0] + d.x(), focal[1] + d.y(), focal[2] + d.z());
    camera->SetViewUp(up.x(), up.y(), up.z());
    renderer->ResetCamera();
    renderer->ResetCameraClippingRange();
}

}  // namespace pedis::render
