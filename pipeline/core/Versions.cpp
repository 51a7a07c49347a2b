#include "core/Versions.h"

#include <pcl/pcl_config.h>
#include <vtkVersion.h>

#include <Eigen/Core>
#include <opencv2/core/version.hpp>

namespace pedis {

LibraryVersions libraryVersions() {
    return LibraryVersions{
        QStringLiteral(PEDIS_VERSION),
        QString::fromLatin1(qVersion()),
        QString::fromLatin1(vtkVersion::GetVTKVersion()),
        QStringLiteral(PCL_VERSION_PRETTY),
        QStringLiteral(CV_VERSION),
        QStringLiteral("%1.%2.%3").arg(EIGEN_WORLD_VERSION).arg(EIGEN_MAJOR_VERSION).arg(EIGEN_MINOR_VERSION),
    };
}

}  // namespace pedis
