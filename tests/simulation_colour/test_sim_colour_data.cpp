// Real data: the shared average-foot STL (file frame x across, y heel to toe, z up) and its
// mirror image stand on the platform in the simulated colour booth; every camera sees both
// feet with blue around them, and the hue still separates skin from the background. Skips when
// ../shared/data is absent. Set PEDIS_KEEP_TEST_OUTPUT=1 to keep the session folder.
#include <QTemporaryDir>
#include <QtTest>

#include "ColourTestScene.h"
#include "core/AtomicFile.h"
#include "io/MeshIO.h"
#include "segmentation/Hsi.h"
#include "simulation/colour/ColourSession.h"

using namespace pedis;
using namespace pedis::simulation::colour;
using pedis::segmentation::Hsi;
using pedis::segmentation::hueDistance_deg;
using pedis::segmentation::rgbToHsi;
using pedis::segmentation::rgbToHsi8;

class TestSimColourData : public QObject {
    Q_OBJECT
private slots:
    void averageFootInTheBooth() {
        const QString path = PEDIS_SHARED_DATA "/feet/average_foot_size10.5_mean_minus_1sd.stl";
        if (!QFile::exists(path)) QSKIP("../shared/data/feet is absent");
        const geometry::TriangleMesh file = io::readMesh(path);
        // File (x, y, z) -> world (-x, z, y): a proper rotation (determinant +1) putting the
        // file's up on Y and its heel-to-toe axis on Z. Its copy is its mirror image (the other
        // foot). Which one is the right foot: the longest toe is on the medial side, and the
        // right foot's medial side faces +X (towards the left foot).
        geometry::TriangleMesh a = file;
        a.normals.clear();
        for (auto& v : a.vertices_mm) v = Eigen::Vector3f(-v.x(), v.z(), v.y());
        const auto ba = geometry::boundsOf(a.vertices_mm);
        const Eigen::Vector3f centre = 0.5f * (ba.min_mm + ba.max_mm);
        const auto tip = std::max_element(a.vertices_mm.begin(), a.vertices_mm.end(),
                                          [](const auto& p, const auto& q) { return p.z() < q.z(); });
        const bool fileIsRight = tip->x() > centre.x();
        qInfo("the file holds a %s foot (toe tip %.0f mm %s of its middle)", fileIsRight ? "right" : "left",
              std::abs(tip->x() - centre.x()), fileIsRight ? "medial +X" : "medial -X");
        geometry::TriangleMesh b = a;  // mirror across x = 0 (winding flipped to stay outward)
        for (auto& v : b.vertices_mm) v.x() = -v.x();
        for (auto& t : b.triangles) std::swap(t[1], t[2]);
        geometry::TriangleMesh& right = fileIsRight ? a : b;
        geometry::TriangleMesh& left = fileIsRight ? b : a;
        // 100 mm between the two feet's medial borders, centred on the platform, sole on y = 0.
        const auto placeOnPlatform = [&](geometry::TriangleMesh& m, bool isLeft) {
            const auto bm = geometry::boundsOf(m.vertices_mm);
            const float dx = isLeft ? 50 - bm.min_mm.x() : -50 - bm.max_mm.x();
            for (auto& v : m.vertices_mm) v += Eigen::Vector3f(dx, -bm.min_mm.y(), -centre.z());
        };
        placeOnPlatform(left, true);
        placeOnPlatform(right, false);
        test::computeVertexNormals(a);
        test::computeVertexNormals(b);
        geometry::TriangleMesh feet;
        test::append(feet, a);
        test::append(feet, b);
        const auto bf = geometry::boundsOf(feet.vertices_mm);
        qInfo("feet in the world: x %.0f..%.0f, y %.0f..%.0f, z %.0f..%.0f mm", bf.min_mm.x(),
              bf.max_mm.x(), bf.min_mm.y(), bf.max_mm.y(), bf.min_mm.z(), bf.max_mm.z());
        QVERIFY(colourRigWorkingVolume().contains(bf.min_mm.cast<double>()) &&
                colourRigWorkingVolume().contains(bf.max_mm.cast<double>()));

        QTemporaryDir tmp;
        tmp.setAutoRemove(!qEnvironmentVariableIsSet("PEDIS_KEEP_TEST_OUTPUT"));
        ColourSimOptions o;
        o.skinTone = "light";
        const QString dir = tmp.filePath("average-foot");
        writeColourSession(dir, feet, o, 3);
        const double bgHue = rgbToHsi8(97, 155, 204).hue_deg;
        for (int i = 1; i <= 5; ++i) {
            const QString name = QStringLiteral("colour_%1").arg(i);
            const io::GrayImage mask = io::decodePng(readWholeFile(dir + "/ground_truth/silhouette_" + name + ".png"), 1, name);
            const io::RgbImage img = io::decodePng(readWholeFile(dir + "/frames/" + name + ".png"), 3, name);
            const int clearance = test::borderClearance(mask);
            const auto inside = test::interior(mask, 2);
            std::size_t skin = 0, skinFar = 0, bg = 0, bgNear = 0;
            for (int v = 0; v < img.height; ++v)
                for (int u = 0; u < img.width; ++u) {
                    const std::size_t k = std::size_t(v) * img.width + u;
                    if (!inside[k]) continue;
                    const std::uint8_t* p = test::rgbAt(img, u, v);
                    const Hsi h = rgbToHsi8(p[0], p[1], p[2]);
                    const double d = h.hueDefined ? hueDistance_deg(h.hue_deg, bgHue) : 0;
                    if (mask.pixels[k]) {
                        ++skin;
                        skinFar += d > 90;
                    } else {
                        ++bg;
                        bgNear += d < 10;
                    }
                }
            qInfo("%s: feet %d px from the border, %zu skin px (%.3f%% far from blue), "
                  "background %.4f%% blue", qPrintable(name), clearance, skin,
                  100.0 * skinFar / skin, 100.0 * bgNear / bg);
            QVERIFY2(clearance > 20, qPrintable(name));
            QVERIFY(double(skinFar) / skin > 0.999 && double(bgNear) / bg > 0.9999);
        }
    }
};

QTEST_GUILESS_MAIN(TestSimColourData)
#include "test_sim_colour_data.moc"
