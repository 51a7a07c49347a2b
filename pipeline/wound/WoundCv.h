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
/// Colour photo (BGR); throws pedis::Error for a missing or unreadable file. The last few
/// photos decoded are kept (keyed by path, size and modification time): the stages of one run
/// read the same 12 MP photos several times. The result is the caller's own copy.
cv::Mat readPhoto(const QString& path);
/// Smallest integer factor bringing the photo's longer side within `maxSide_px` (1: as it is).
int workingFactor(int width, int height, int maxSide_px);
/// The camera of the level reduced by the integer factor `f` (area average): level pixel x is
/// photo pixel (x + 0.5) f - 0.5; size width / f x height / f (rounded down); same distortion
/// (it acts on normalised coordinates).
geometry::Intrinsics reducedCamera(const geometry::Intrinsics& c, int f);
/// `img` reduced by the integer factor `f` by area average, the last width % f columns and
/// height % f rows left out, so that the pixel mapping of reducedCamera holds exactly.
cv::Mat reduceImage(const cv::Mat& img, int f);
/// A 0 / 255 mask reduced the same way (a level pixel is inside when half of it is).
cv::Mat reduceMask(const cv::Mat& mask, int f);
/// `mask` (0 / 255) grown by a disk of `radius_px`: 255 where the nearest mask pixel is at most
/// that far (Euclidean distance transform: linear time, where a large elliptic dilation is slow).
cv::Mat growMask(const cv::Mat& mask, int radius_px);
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
