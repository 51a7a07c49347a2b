#pragma once
// Private to pipeline/wound/*.cpp (includes OpenCV): conversions and checked image reading.
#include <QString>
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "geometry/Camera.h"

namespace pedis::wound {

cv::Mat cameraMatrix(const geometry::Intrinsics& c);  ///< K, CV_64F
cv::Mat distortion(const geometry::Intrinsics& c);    ///< (k1, k2, p1, p2, k3), CV_64F
/// Colour photo (BGR); throws pedis::Error for a missing or unreadable file.
cv::Mat readPhoto(const QString& path);
/// 8-bit mask (0 / 255) of `size`; throws pedis::Error when missing, unreadable, empty or of
/// another size.
cv::Mat readMask(const QString& path, const cv::Size& size);
/// Throws pedis::Error when the mask touches the photo border (the wound is cut off).
void checkNotTouchingBorder(const cv::Mat& mask, const QString& path);
/// Linear triangulation (§2.9, eq. 2.47-2.51): the point seen at pixel x1 through the 3x4
/// projection P1 and at x2 through P2, in the frame both projections map from; false when the
/// solution lies at infinity.
bool triangulateLinear(const Eigen::Matrix<double, 3, 4>& P1, const Eigen::Matrix<double, 3, 4>& P2,
                       const Eigen::Vector2d& x1, const Eigen::Vector2d& x2, Eigen::Vector3d& point);
/// The same over any number of views: pixel x[j] through P[j]; rows of each view normalised so
/// that every view weighs alike (two views: triangulateLinear). False with fewer than two views or a solution at infinity.
bool triangulateViews(const std::vector<Eigen::Matrix<double, 3, 4>>& P, const std::vector<Eigen::Vector2d>& x,
                      Eigen::Vector3d& point);

}  // namespace pedis::wound
