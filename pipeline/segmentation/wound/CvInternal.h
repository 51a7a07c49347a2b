#pragma once
// Internal to pedis_segmentation's .cpp files (OpenCV types): never include from other libraries.
#include <opencv2/core.hpp>
#include <vector>

#include "io/Images.h"

namespace pedis::segmentation::detail {

/// Shares the buffer of an io image (no copy); CV_8UC1 or CV_8UC3 (RGB order kept).
cv::Mat view(const io::Image<std::uint8_t>& image);
io::GrayImage toGray(const cv::Mat& mask8u);

/// Per-pixel g(I) of eq. 1.1 (CV_32F in [0, 1]) from the membership table.
cv::Mat membershipMap(const cv::Mat& rgb, const std::vector<float>& table, int bitsPerChannel);

/// Resizes `rgb` so that the longer side is `size` (area interpolation when shrinking).
cv::Mat toWorkingSize(const cv::Mat& rgb, int size);

/// Feature rows (CV_32F, one row per pixel of `rgbSmall`, row-major) of the forest segmenter,
/// "pedis-wound-features-1": CIELAB at 4 scales, HSV saturation and hue (cos, sin), local
/// contrast of L and a against their wide surroundings, local standard deviation of L, gradient
/// magnitude of L at two scales, g(I) at 4 scales, distance from the photo centre.
cv::Mat forestFeatures(const cv::Mat& rgbSmall, const std::vector<float>& table, int bitsPerChannel);
inline constexpr int kForestFeatureCount = 26;

/// Morphological clean-up shared by every method (see SegmentOptions).
cv::Mat cleanUp(const cv::Mat& mask, int openRadius, int closeRadius, bool fillHoles,
                double minAreaPercent);

}  // namespace pedis::segmentation::detail
