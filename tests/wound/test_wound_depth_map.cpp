// The 3D view's depth colours (pipeline: render::ColourMap, wound::woundDepthMap), computed on
// the wound review's worker: the map's ends and bins, and a review's range and per-vertex
// colours on a small mesh.
#include <QtTest>
#include <cmath>

#include "core/Error.h"
#include "render/ColourMap.h"
#include "wound/WoundReview.h"

using namespace pedis;

class TestWoundDepthMap : public QObject {
    Q_OBJECT
  private slots:
    void colourMap() {
        const auto& t = render::ColourMap::table();
        // Blue (hue 0.667) to red (hue 0), saturated; green (hue 1/3) half way.
        QCOMPARE(t.front()[2], std::uint8_t(255));
        QVERIFY(t.front()[0] <= 1 && t.front()[1] == 0);
        QCOMPARE(t.back(), (geometry::Rgb8{255, 0, 0}));
        const geometry::Rgb8 mid = t[128];
        QVERIFY2(mid[1] == 255 && mid[0] < 40 && mid[2] < 40,
                 qPrintable(QStringLiteral("%1 %2 %3").arg(mid[0]).arg(mid[1]).arg(mid[2])));
        const render::ColourMap map{0.0, 8.0};
        QCOMPARE(map.step(-3), 0);
        QCOMPARE(map.step(0), 0);
        QCOMPARE(map.step(std::nan("")), 0);
        QCOMPARE(map.step(4.0), 128);
        QCOMPARE(map.step(8.0), 255);
        QCOMPARE(map.step(80.0), 255);
        QCOMPARE(map.step(8.0 * 10.5 / 256), 10);
        QCOMPARE(map.colour(2.0), t[64]);
        QCOMPARE(map.colours({-1.f, 4.f, 9.f}),
                 (std::vector<geometry::Rgb8>{t.front(), t[128], t.back()}));
        QCOMPARE((render::ColourMap{3.0, 3.0}.step(3.5)), 128);  // hi <= lo: [lo, lo + 1]
    }

    void reviewDepthMap() {
        geometry::TriangleMesh mesh;
        mesh.vertices_mm = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 2, 0}};
        mesh.triangles = {{0, 1, 2}, {1, 3, 2}, {3, 4, 2}};
        wound::WoundReviewResult r;
        // The deepest vertex inside the outline is 6 mm; the one outside (20 mm, where the
        // reference surface is extrapolated) does not stretch the map.
        r.vertexDepth = {0.f, 3.f, 6.f, 20.f, -2.f};
        r.vertexInWound = {1, 1, 1, 0, 0};
        const wound::WoundDepthMap map = wound::woundDepthMap(r, mesh);
        QCOMPARE(map.lo, 0.0);
        QCOMPARE(map.hi, 6.0);
        QVERIFY(map.mesh);
        QCOMPARE(map.mesh->vertices_mm, mesh.vertices_mm);
        QCOMPARE(map.mesh->triangles, mesh.triangles);
        const auto& t = render::ColourMap::table();
        QCOMPARE(map.mesh->colors,
                 (std::vector<geometry::Rgb8>{t.front(), t[128], t.back(), t.back(), t.front()}));
        QVERIFY(mesh.colors.empty());  // the input is not touched

        // No wound vertex deeper than the skin: a tiny range, everything blue.
        r.vertexDepth = {0.f, 0.f, 0.f, 0.f, 0.f};
        QCOMPARE(wound::woundDepthMap(r, mesh).hi, double(1e-3f));
        // Depths of another mesh: refused with what to do.
        r.vertexDepth.pop_back();
        try {
            wound::woundDepthMap(r, mesh);
            QFAIL("a depth map of 4 depths for 5 vertices was accepted");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("4 depths") && e.message().contains("5 vertices"),
                     qPrintable(e.message()));
        }
    }
};

QTEST_GUILESS_MAIN(TestWoundDepthMap)
#include "test_wound_depth_map.moc"
