// Issue 19 part 1 on real files: every PCL test cloud in ../shared/data/clouds/pcl_test that PCL
// itself can read gives the same points (and colours) through io::readCloud (io/formats).
// Skipped when ../shared/data is absent.
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <QDir>
#include <QtTest>

#include "io/CloudIO.h"

using namespace pedis;

class TestCloudFormatsData : public QObject {
    Q_OBJECT
private slots:
    void pclTestCloudsReadAsPclReadsThem() {
        const QDir dir(QStringLiteral(PEDIS_SHARED_DATA "/clouds/pcl_test"));
        if (!dir.exists()) QSKIP("../shared/data/clouds/pcl_test is absent");
        int compared = 0;
        for (const QString& name : dir.entryList({"*.pcd", "*.ply"}, QDir::Files, QDir::Name)) {
            const std::string path = dir.filePath(name).toStdString();
            pcl::PCLPointCloud2 raw;
            const bool pcd = name.endsWith(".pcd");
            if ((pcd ? pcl::io::loadPCDFile(path, raw) : pcl::io::loadPLYFile(path, raw)) < 0) continue;
            bool colours = false, rgba = false;
            for (const auto& f : raw.fields) {
                colours |= f.name == "rgb" || f.name == "rgba";
                rgba |= f.name == "rgba";
            }
            pcl::PointCloud<pcl::PointXYZRGBA> want;  // r, g, b from "rgb" or "rgba"
            if (rgba) {
                pcl::fromPCLPointCloud2(raw, want);
            } else {
                pcl::PointCloud<pcl::PointXYZRGB> rgb;
                pcl::fromPCLPointCloud2(raw, rgb);
                for (const auto& p : rgb) {
                    pcl::PointXYZRGBA q;
                    q.getVector3fMap() = p.getVector3fMap();
                    q.r = p.r, q.g = p.g, q.b = p.b;
                    want.push_back(q);
                }
            }
            std::vector<std::size_t> finite;
            for (std::size_t i = 0; i < want.size(); ++i)
                if (want[i].getVector3fMap().allFinite()) finite.push_back(i);
            const geometry::PointCloud got = io::readCloud(dir.filePath(name));
            QVERIFY2(got.size() == finite.size(), qPrintable(QString("%1: %2 points, PCL %3").arg(name).arg(got.size()).arg(finite.size())));
            for (std::size_t k = 0; k < finite.size(); ++k) {
                const auto& p = want[finite[k]];
                // Equal for binary files; ascii decimals may round to the neighbouring float.
                const Eigen::Vector3f w = p.getVector3fMap();
                QVERIFY2((got.points_mm[k] - w).norm() <= 1e-6f * w.norm() + 1e-12f,
                         qPrintable(QString("%1: point %2").arg(name).arg(k)));
                if (colours)
                    QVERIFY2(got.colors.at(k) == (geometry::Rgb8{p.r, p.g, p.b}), qPrintable(QString("%1: colour %2").arg(name).arg(k)));
            }
            QCOMPARE(got.colors.empty(), !colours);
            ++compared;
        }
        QVERIFY2(compared >= 5, qPrintable(QString("only %1 files compared").arg(compared)));
    }
};

QTEST_GUILESS_MAIN(TestCloudFormatsData)
#include "test_cloud_formats_data.moc"
