#include "io/Middlebury.h"

#include <QFile>
#include <QRegularExpression>
#include <QTextStream>
#include <Eigen/LU>
#include <cmath>

#include "core/Error.h"
#include "core/Limits.h"

namespace pedis::io {

geometry::Matrix34 ParCamera::P() const {
    geometry::Matrix34 Rt;
    Rt.leftCols<3>() = R_camera_world;
    Rt.col(3) = t_camera_world;
    return K * Rt;
}

std::vector<ParCamera> readMiddleburyPar(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text))
        throw Error(QStringLiteral("cannot read the camera file '%1'; give the set's *_par.txt").arg(path));
    QTextStream in(&f);
    QStringList lines;
    while (!in.atEnd()) {
        const QString l = in.readLine().trimmed();
        if (!l.isEmpty()) lines << l;
    }
    bool ok = false;
    const int n = lines.isEmpty() ? 0 : lines.first().toInt(&ok);
    if (!ok || n <= 0)
        throw Error(QStringLiteral("'%1': the first line must be the number of images").arg(path));
    if (n > limits::kMaxViews)
        throw Error(QStringLiteral("'%1' lists %2 images, over the limit of %3 views; carve a subset of at most %3")
                        .arg(path).arg(n).arg(limits::kMaxViews));
    if (lines.size() - 1 < n)
        throw Error(QStringLiteral("'%1' announces %2 images but lists %3; the file is truncated").arg(path).arg(n).arg(lines.size() - 1));
    std::vector<ParCamera> cams;
    for (int i = 1; i <= n; ++i) {
        const QStringList f2 = lines[i].split(QRegularExpression(QStringLiteral("\\s+")), Qt::SkipEmptyParts);
        if (f2.size() != 22)
            throw Error(QStringLiteral("'%1' line %2: expected a name and 21 numbers (K, R, t), found %3 fields")
                            .arg(path).arg(i + 1).arg(f2.size()));
        ParCamera c;
        c.image = f2[0];
        double v[21];
        for (int k = 0; k < 21; ++k) {
            v[k] = f2[k + 1].toDouble(&ok);
            if (!ok) throw Error(QStringLiteral("'%1' line %2: '%3' is not a number").arg(path).arg(i + 1).arg(f2[k + 1]));
            if (!std::isfinite(v[k]) || std::abs(v[k]) > 1e12)  // nan, inf and 1e308 are numbers to toDouble
                throw Error(QStringLiteral("'%1' line %2: '%3' is not a finite camera value; fix or re-export the file")
                                .arg(path).arg(i + 1).arg(f2[k + 1]));
        }
        c.K << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
        c.R_camera_world << v[9], v[10], v[11], v[12], v[13], v[14], v[15], v[16], v[17];
        c.t_camera_world << v[18], v[19], v[20];
        // P = K [R | t] is inverted by the carve and eq. 3: K must be invertible, R a rotation.
        const double scaleK = c.K.cwiseAbs().maxCoeff();
        if (!(scaleK > 0) || !(std::abs(c.K.determinant()) > 1e-12 * scaleK * scaleK * scaleK))
            throw Error(QStringLiteral("'%1' line %2: the intrinsic matrix K of '%3' is not invertible; fix or "
                                       "re-export the file").arg(path).arg(i + 1).arg(c.image));
        if (!((c.R_camera_world * c.R_camera_world.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-2) ||
            !(c.R_camera_world.determinant() > 0))
            throw Error(QStringLiteral("'%1' line %2: the rotation R of '%3' is not a rotation; fix or re-export the file")
                            .arg(path).arg(i + 1).arg(c.image));
        cams.push_back(c);
    }
    return cams;
}

}  // namespace pedis::io
