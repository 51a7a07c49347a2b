#pragma once
// Private to pipeline/wound/*.cpp (includes OpenCV): the measurement of WoundMeasurement.h split
// so that the review can measure an edited mask without rasterising the mesh again.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "wound/WoundMeasurement.h"

namespace pedis::wound {

/// Depth (camera-1 z, units of the mesh) of the mesh seen through each undistorted pixel of
/// `cam` (photo 1 or a reduced level of it); NaN where it is not (CV_32F, the camera's size).
cv::Mat rasteriseDepth(const geometry::TriangleMesh& mesh, const geometry::Intrinsics& cam);
/// The camera of the level photo 1 is measured on (work_max_side_px): rasterise `zu` with it.
geometry::Intrinsics measuringCamera(const geometry::Intrinsics& cam, const WoundMeasureOptions& o);

struct WoundMeasureExtras {
    std::vector<Eigen::Vector3d> edge_camera1;  ///< wound edge lifted onto the reference surface
    std::vector<float>
        vertexDepth;  ///< per mesh vertex: depth below the reference (positive under the skin)
    std::vector<std::uint8_t>
        vertexInWound;  ///< per mesh vertex: 1 when photo 1 sees it inside the outline
};

/// measureWound with the mask (8-bit, photo-1 size, non-zero inside) and the rasterised depth
/// `zu` (of measuringCamera) given. Throws pedis::Error like measureWound and for an empty mask.
WoundMeasurements measureWoundMask(const TwoViewReconstruction& r,
                                   const geometry::TriangleMesh& mesh, const cv::Mat& zu,
                                   const cv::Mat& mask, const WoundMeasureOptions& o,
                                   WoundMeasureExtras* extras);

}  // namespace pedis::wound
