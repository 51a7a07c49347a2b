// The foot-color workflow end to end on simulated captures (line-grid document): silhouettes
// against the exact masks for each skin tone, bad input, and `pedis-cli run foot-color --out`
// against the simulator's ground truth (length and width within 1.5 mm; girths reported).
#include <QtTest>

#include "ColourFootTestUtil.h"
#include "colourfoot/HoppeSurface.h"
#include "colourfoot/HsiSegmentation.h"
#include "colourfoot/VisualHull.h"
#include "core/Error.h"
#include "io/Images.h"

using namespace pedis;
using namespace pedis::colourfoot;

class TestColourFoot : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;

private slots:
    void hoppeOnCarvedSphere() {
        // A 1 mm voxel ball of radius 40 mm (its hull, as the carving gives it), its surface
        // voxels with outward normals, Hoppe's surface at the workflow's 2 mm grid: every vertex
        // within 0.8 mm of the sphere, the enclosed volume within 2 %, one closed outward piece.
        VoxelGrid g;
        g.voxel_mm = 1;
        g.dims = Eigen::Vector3i(91, 91, 91);
        g.origin_mm = Eigen::Vector3d::Constant(-45);
        g.filled.assign(std::size_t(91) * 91 * 91, 0);
        const double R = 40;
        for (int k = 0; k < 91; ++k)
            for (int j = 0; j < 91; ++j)
                for (int i = 0; i < 91; ++i) g.filled[g.index(i, j, k)] = g.centre(i, j, k).norm() <= R ? 1 : 0;
        const geometry::PointCloud cloud = surfacePoints(g);
        HoppeOptions o;
        o.clampToPlatform = false;
        QElapsedTimer t;
        t.start();
        const geometry::TriangleMesh m = hoppeSurface(cloud, o);
        const qint64 ms = t.elapsed();
        double worst = 0, volume = 0;
        for (const auto& v : m.vertices_mm) worst = std::max(worst, std::abs(double(v.norm()) - R));
        for (const auto& tr : m.triangles)
            volume += double(m.vertices_mm[std::size_t(tr[0])].dot(
                          m.vertices_mm[std::size_t(tr[1])].cross(m.vertices_mm[std::size_t(tr[2])]))) / 6;
        const double exact = 4.0 / 3.0 * M_PI * R * R * R;
        qInfo("Hoppe on a carved ball: %zu points, %zu triangles, radius error max %.3f mm, volume %+.2f %%, %lld ms",
              cloud.size(), m.triangles.size(), worst, 100 * (volume / exact - 1), ms);
        QVERIFY(worst < 0.8);
        QVERIFY(std::abs(volume / exact - 1) < 0.02);
        // Orientation from normals needs normals.
        geometry::PointCloud bare = cloud;
        bare.normals.clear();
        try {
            hoppeSurface(bare, o);
            QFAIL("a cloud without normals was accepted for orientation 'normals'");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("propagate"), qPrintable(e.message()));
        }
    }

    void silhouettesPerSkinTone() {
        for (const QString tone : {QStringLiteral("light"), QStringLiteral("medium"), QStringLiteral("dark")}) {
            const QString s = tmp_.filePath("tone_" + tone);
            QVERIFY(test::simulateColourSession(s, 11, {"skin_tone=" + tone}));
            for (int c = 1; c <= 5; ++c) {
                const QString cam = QStringLiteral("colour_%1").arg(c);
                double hue = 0;
                const io::GrayImage mask = segmentHsi(io::readRgbImage(s + "/frames/" + cam + ".png"), SilhouetteOptions{}, cam, &hue);
                const io::GrayImage truth = io::readGrayImage(s + "/ground_truth/silhouette_" + cam + ".png");
                const double iou = maskIoU(mask, truth);
                qInfo("%s %s: IoU %.4f, background hue %.1f deg", qPrintable(tone), qPrintable(cam), iou, hue);
                QVERIFY2(iou >= 0.99, qPrintable(tone + " " + cam));
                QVERIFY(std::abs(hue - 207) < 10);
            }
        }
    }

    void badInputIsExplained() {
        const QString s = tmp_.filePath("tone_medium");
        io::RgbImage img = io::readRgbImage(s + "/frames/colour_1.png");
        // Background not blue: swap red and blue.
        io::RgbImage red = img;
        for (std::size_t i = 0; i < red.pixels.size(); i += 3) std::swap(red.pixels[i], red.pixels[i + 2]);
        try {
            segmentHsi(red, SilhouetteOptions{}, "colour_1");
            QFAIL("a red background was accepted");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("not blue") && e.message().contains("deg"), qPrintable(e.message()));
        }
        // Foot outside the field of view: paint skin over the left border.
        io::RgbImage cut = img;
        for (int v = 300; v < 600; ++v)
            for (int u = 0; u < 400; ++u)
                for (int k = 0; k < 3; ++k) cut.at(u, v, k) = std::uint8_t(std::array<int, 3>{215, 189, 150}[std::size_t(k)]);
        try {
            segmentHsi(cut, SilhouetteOptions{}, "colour_1");
            QFAIL("a border-touching silhouette was accepted");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("border"), qPrintable(e.message()));
        }
        // A missing camera image: the workflow fails naming it.
        QVERIFY(QFile::rename(s + "/frames/colour_3.png", s + "/frames/colour_3.bak"));
        QProcess p;
        p.start(PEDIS_CLI, {"run", "foot-color", "--session", s});
        QVERIFY(p.waitForFinished(120000));
        const QString err = QString::fromUtf8(p.readAllStandardError() + p.readAllStandardOutput());
        QCOMPARE(p.exitCode(), 1);
        QVERIFY2(err.contains("colour_3") && err.contains("missing"), qPrintable(err));
        QVERIFY(QFile::rename(s + "/frames/colour_3.bak", s + "/frames/colour_3.png"));
    }

    void workflowMeasuresTheFeet() {
        const QString s = tmp_.filePath("tone_light"), out = tmp_.filePath("out");
        QProcess p;
        p.start(PEDIS_CLI, {"run", "foot-color", "--session", s, "--out", out});
        QVERIFY(p.waitForFinished(170000));
        QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
        const QJsonObject m = test::readJsonObject(out + "/measurements.json");
        const QJsonObject gt = test::readJsonObject(s + "/ground_truth.json");
        for (const QString foot : {QStringLiteral("left"), QStringLiteral("right")}) {
            QVERIFY(QFileInfo::exists(out + "/" + foot + ".stl"));
            const QJsonObject a = m.value(foot).toObject(), b = gt.value(foot).toObject();
            for (const char* k : {"foot_length", "foot_width", "ball_girth", "instep_girth", "short_heel_girth"})
                qInfo("%s %s: %.2f mm (truth %.2f, %+.2f)", qPrintable(foot), k, a.value(k).toDouble(), b.value(k).toDouble(),
                      a.value(k).toDouble() - b.value(k).toDouble());
            QVERIFY2(std::abs(a.value("foot_length").toDouble() - b.value("foot_length").toDouble()) <= 1.5, qPrintable(foot));
            QVERIFY2(std::abs(a.value("foot_width").toDouble() - b.value("foot_width").toDouble()) <= 1.5, qPrintable(foot));
        }
    }
};

QTEST_GUILESS_MAIN(TestColourFoot)
#include "test_colour_foot.moc"
