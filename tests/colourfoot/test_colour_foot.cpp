// The foot-color workflow end to end on simulated captures (line-grid document): silhouettes
// against the exact masks for each skin tone, bad input, and `pedis-cli run foot-color --out`
// against the simulator's ground truth (length and width within 1.5 mm; girths reported).
#include <QtTest>

#include "../simulation_colour/ColourTestScene.h"
#include "ColourFootTestUtil.h"
#include "simulation/colour/ColourRig.h"
#include "surface/HoppeSurface.h"
#include "segmentation/HsiSegmentation.h"
#include "reconstruction/colour/VisualHull.h"
#include "core/Error.h"
#include "io/Images.h"

using namespace pedis;
using namespace pedis::geometry;
using namespace pedis::io;
using namespace pedis::reconstruction;
using namespace pedis::segmentation;
using namespace pedis::surface;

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

    void fastCarveEqualsReference() {
        // The distance-transform carve keeps exactly the voxels of the per-voxel definition:
        // the five rig cameras on the test feet's masks, boxes that fit, that stick out of the
        // views and that lie partly behind a camera, voxels of 1 and 5 mm.
        const simulation::colour::ColourRig rig = simulation::colour::defaultColourRig();
        const test::TestFeet feet = test::testFeet();
        std::vector<io::GrayImage> masks;
        masks.reserve(rig.cameras.size());
        std::vector<CarveView> views;
        for (const geometry::Camera& c : rig.cameras)
            masks.push_back(projectMeshMask(feet.both, c.projectionMatrix(), c.intrinsics.width, c.intrinsics.height));
        for (std::size_t i = 0; i < rig.cameras.size(); ++i) views.push_back({rig.cameras[i].name, rig.cameras[i].projectionMatrix(), &masks[i]});
        const std::vector<std::pair<Eigen::AlignedBox3d, double>> cases = {
            {Eigen::AlignedBox3d(Eigen::Vector3d(-160, 0, -150), Eigen::Vector3d(160, 90, 150)), 1.0},
            {Eigen::AlignedBox3d(Eigen::Vector3d(-700, -300, -900), Eigen::Vector3d(700, 400, 900)), 5.0},
        };
        for (const auto& [box, s] : cases) {
            const VoxelGrid fast = carveVolume(views, box, s), ref = carveVolumeReference(views, box, s);
            QCOMPARE(fast.dims, ref.dims);
            std::size_t differ = 0;
            for (std::size_t i = 0; i < fast.filled.size(); ++i) differ += fast.filled[i] != ref.filled[i];
            qInfo("box %.0f x %.0f x %.0f mm at %.1f mm: %zu voxels kept, %zu differ", box.sizes().x(), box.sizes().y(),
                  box.sizes().z(), s, fast.count(), differ);
            QVERIFY(fast.count() > 1000);
            QCOMPARE(differ, std::size_t(0));
        }
        // With a tolerance of one view: the same too, and a superset of the strict hull.
        {
            const Eigen::AlignedBox3d box(Eigen::Vector3d(-160, 0, -150), Eigen::Vector3d(160, 90, 150));
            const VoxelGrid fast = carveVolume(views, box, 2.0, std::nan(""), 1);
            QVERIFY(fast.filled == carveVolumeReference(views, box, 2.0, std::nan(""), 1).filled);
            QVERIFY(fast.count() > carveVolume(views, box, 2.0).count());
        }
        // Clipped below the platform: the same too.
        const Eigen::AlignedBox3d box(Eigen::Vector3d(-160, -40, -150), Eigen::Vector3d(160, 90, 150));
        QVERIFY(carveVolume(views, box, 1.5, 0.0).filled == carveVolumeReference(views, box, 1.5, 0.0).filled);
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
        // The interface: "calibration":{"rms_px", "cameras":[..]} and per-view silhouettes.
        const QJsonObject cal = m.value("calibration").toObject();
        QVERIFY(cal.contains("rms_px"));
        QVERIFY2(cal.value("rms_px").toDouble() > 0 && cal.value("rms_px").toDouble() <= 0.3,
                 qPrintable(QString::number(cal.value("rms_px").toDouble())));
        const QJsonArray cams = cal.value("cameras").toArray();
        QCOMPARE(cams.size(), 5);
        for (int c = 1; c <= 5; ++c) {
            const QString cam = QStringLiteral("colour_%1").arg(c);
            const QJsonObject row = cams[c - 1].toObject();
            QCOMPARE(row.value("name").toString(), cam);
            QVERIFY2(row.value("rms_px").toDouble() <= 0.3, qPrintable(cam));
            const io::GrayImage mask = io::readGrayImage(out + "/silhouettes/" + cam + ".png");
            const io::GrayImage truth = io::readGrayImage(s + "/ground_truth/silhouette_" + cam + ".png");
            QVERIFY2(maskIoU(mask, truth) >= 0.99, qPrintable(cam));
            QVERIFY(QFileInfo(out + "/overlays/" + cam + ".png").size() > 1000);
        }
        QCOMPARE(m.value("hull").toObject().value("iou").toArray().size(), 5);
    }
};

QTEST_GUILESS_MAIN(TestColourFoot)
#include "test_colour_foot.moc"
