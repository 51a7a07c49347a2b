#pragma once
// Import of calibrated image sets in the Middlebury multi-view format (Seitz et al. 2006):
// `<set>_par.txt` holds the number of images, then one line per image:
//   name k11 k12 k13 k21 k22 k23 k31 k32 k33 r11 r12 r13 r21 r22 r23 r31 r32 r33 t1 t2 t3
// with P = K [R | t] mapping world points (the set's own unit, metres for the temple) to pixels.
// Middlebury's pixel convention is (0, 0) at the centre of the top-left pixel, as ours.
#include <QString>
#include <vector>

#include "geometry/ProjectionMatrix.h"

namespace pedis::io {

struct ParCamera {
    QString image;  ///< file name as listed
    Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
    Eigen::Matrix3d R_camera_world = Eigen::Matrix3d::Identity();
    Eigen::Vector3d t_camera_world = Eigen::Vector3d::Zero();  ///< the set's unit
    geometry::Matrix34 P() const;
};

/// Throws pedis::Error naming the file and line for a malformed or truncated file.
std::vector<ParCamera> readMiddleburyPar(const QString& path);

}  // namespace pedis::io
