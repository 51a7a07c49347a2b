// The simulated colour rig of the line-grid document against its own ground truth: the rig
// frames both feet with blue around them, the HSI hue separates skin from the Pantone-like
// background for every skin tone, the line-grid intersections project where the images show
// them, and they are not coplanar in any camera.
#include <Eigen/SVD>
#include <QtTest>

#include "ColourTestScene.h"
#include "render/Rasterizer.h"
#include "segmentation/Hsi.h"
#include "simulation/colour/ColourRig.h"
#include "simulation/colour/LineGrid.h"

using namespace pedis;
using namespace pedis::simulation::colour;
using pedis::segmentation::Hsi;
using pedis::segmentation::hueDistance_deg;
using pedis::segmentation::rgbToHsi;
using pedis::segmentation::rgbToHsi8;

namespace {

ColourSimOptions smallOptions() {  // the default rig at half resolution (same field of view)
    ColourSimOptions o;
    o.width_px = 640;
    o.height_px = 480;
    return o;
}

// RMS distance of points from their best-fitting plane (smallest singular value of the centred
// point matrix over sqrt(n)).
double planeRms(const std::vector<Eigen::Vector3d>& pts) {
    Eigen::MatrixXd A(pts.size(), 3);
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : pts) mean += p;
    mean /= double(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) A.row(Eigen::Index(i)) = (pts[i] - mean).transpose();
    return Eigen::JacobiSVD<Eigen::MatrixXd>(A).singularValues()(2) / std::sqrt(double(pts.size()));
}

double intensityAt(const io::RgbImage& img, int u, int v) {
    const std::uint8_t* p = test::rgbAt(img, u, v);
    return (p[0] + p[1] + p[2]) / (3.0 * 255.0);
}

}  // namespace

class TestSimColour : public QObject {
    Q_OBJECT
private slots:
    void rigHasFiveNamedCamerasAimedAtTheFeet() {
        const ColourRig rig = defaultColourRig();
        QCOMPARE(int(rig.cameras.size()), 5);
        for (int i = 0; i < 5; ++i) {
            const auto& c = rig.cameras[std::size_t(i)];
            QCOMPARE(c.name, QStringLiteral("colour_%1").arg(i + 1));
            QCOMPARE(c.serial, QStringLiteral("sim-colour-%1").arg(i + 1));
            QCOMPARE(c.intrinsics.width, 1280);
            QCOMPARE(c.intrinsics.height, 960);
            QVERIFY(std::abs(c.intrinsics.fx - 1600) < 2);  // 6 mm lens, 3.75 um pixels
            QCOMPARE(c.intrinsics.fx, c.intrinsics.fy);
            QVERIFY(!c.intrinsics.hasDistortion());
            // The rotation is proper and the platform centre is ahead, near the image centre.
            QVERIFY(std::abs(c.T_world_camera.rotation().determinant() - 1) < 1e-12);
            const auto centre = c.projectWorld({0, i < 4 ? 50.0 : 0.0, 0});
            QVERIFY(centre && (*centre - Eigen::Vector2d(639.5, 479.5)).norm() < 1e-6);
        }
        // Where each camera stands: toes side, subject's left, heels side, right, under the glass.
        const auto at = [&](int i) { return Eigen::Vector3d(rig.cameras[std::size_t(i)].T_world_camera.translation()); };
        QVERIFY(at(0).z() > 600 && at(1).x() > 600 && at(2).z() < -600 && at(3).x() < -600);
        for (int i = 0; i < 4; ++i) QVERIFY(at(i).y() > 200);
        QVERIFY(at(4).y() < -600 && std::abs(at(4).x()) < 1e-9 && std::abs(at(4).z()) < 1e-9);
        // World up is up in the four surrounding images; the toes are at the top of the sole image.
        for (int i = 0; i < 4; ++i) {
            const auto& c = rig.cameras[std::size_t(i)];
            QVERIFY(c.projectWorld({0, 100, 0})->y() < c.projectWorld({0, 0, 0})->y());
        }
        const auto& sole = rig.cameras[4];
        QVERIFY(sole.projectWorld({0, 0, 100})->y() < sole.projectWorld({0, 0, 0})->y());
        // colour_1 looks along -Z from the toes: the subject's left (+X) is on the image's right.
        QVERIFY(rig.cameras[0].projectWorld({100, 0, 0})->x() > 639.5);
    }

    void everyCameraSeesTheWholeWorkingVolume() {
        const ColourRig rig = defaultColourRig();
        const Eigen::AlignedBox3d box = colourRigWorkingVolume();
        for (const auto& c : rig.cameras) {
            double margin = 1e9;
            for (int k = 0; k < 8; ++k) {
                const auto uv = c.projectWorld(box.corner(Eigen::AlignedBox3d::CornerType(k)));
                QVERIFY(uv);
                margin = std::min({margin, uv->x(), uv->y(), 1279 - uv->x(), 959 - uv->y()});
            }
            qInfo("%s: working volume at least %.0f px from the border", qPrintable(c.name), margin);
            QVERIFY2(margin > 40, qPrintable(c.name));
        }
    }

    void hsiFollowsTheStandardEquations() {
        const auto h = [](double r, double g, double b) { return rgbToHsi(r, g, b); };
        QCOMPARE(h(1, 0, 0).hue_deg, 0.0);
        QVERIFY(std::abs(h(1, 1, 0).hue_deg - 60) < 1e-9);
        QVERIFY(std::abs(h(0, 1, 0).hue_deg - 120) < 1e-9);
        QVERIFY(std::abs(h(0, 1, 1).hue_deg - 180) < 1e-9);
        QVERIFY(std::abs(h(0, 0, 1).hue_deg - 240) < 1e-9);
        QVERIFY(std::abs(h(1, 0, 1).hue_deg - 300) < 1e-9);
        QVERIFY(std::abs(h(1, 0, 0).saturation - 1) < 1e-12);
        QVERIFY(std::abs(h(1, 0, 0).intensity - 1.0 / 3) < 1e-12);
        const Hsi grey = h(0.4, 0.4, 0.4);
        QVERIFY(!grey.hueDefined && grey.saturation < 1e-12 && std::abs(grey.intensity - 0.4) < 1e-12);
        QVERIFY(!h(0, 0, 0).hueDefined);
        // The default background and the skin tones.
        const Hsi bg = rgbToHsi8(97, 155, 204);
        QVERIFY(std::abs(bg.hue_deg - 207.2) < 0.1 && std::abs(bg.saturation - 0.362) < 0.001);
        for (const auto& t : skinTones()) {
            const Hsi s = rgbToHsi8(std::uint8_t(t.srgb[0]), std::uint8_t(t.srgb[1]), std::uint8_t(t.srgb[2]));
            QVERIFY2(hueDistance_deg(s.hue_deg, bg.hue_deg) > 150, qPrintable(t.name));
        }
        QCOMPARE(hueDistance_deg(350, 10), 20.0);
        QCOMPARE(hueDistance_deg(10, 190), 180.0);
    }

    void optionsSchema() {
        const auto specs = core::schemaOf<ColourSimOptions>();
        QStringList keys;
        for (const auto& s : specs) {
            QVERIFY2(!keys.contains(s.key), qPrintable(s.key));
            keys << s.key;
            QVERIFY(!s.doc.isEmpty());
        }
        QVERIFY(keys.contains("skin_tone") && keys.contains("background_blue") && keys.contains("width_px"));
        QVERIFY(ColourSimOptions{}.validate().isEmpty());
        ColourSimOptions o;
        QVERIFY(core::applyVariantMap(o, {{"skin_tone", "purple"}}).contains("skin_tone"));
        QVERIFY(core::applyVariantMap(o, {{"skin_tone", "dark"}, {"width_px", "800"}}).isEmpty());
        QCOMPARE(o.skinTone, QString("dark"));
        QCOMPARE(o.width_px, 800);
        o.backgroundRed = 300;
        QVERIFY(o.validate().contains("background_red"));
    }

    void feetAreSeenWholeWithBlueAround() {
        const ColourSimOptions o = smallOptions();
        const ColourRig rig = defaultColourRig(o);
        const test::TestFeet feet = test::testFeet();
        geometry::TriangleMesh left = feet.both, right = feet.both;
        left.triangles.resize(std::size_t(feet.leftTriangles));
        right.triangles.erase(right.triangles.begin(), right.triangles.begin() + feet.leftTriangles);
        for (const auto& cam : rig.cameras) {
            const auto f = render::rasterize(feet.both, cam);
            const io::GrayImage all = coverageMask(f);
            const int clearance = test::borderClearance(all);
            // Each foot on its own is entirely inside the image, and shows in the joint view.
            const int cl = test::borderClearance(coverageMask(render::rasterize(left, cam)));
            const int cr = test::borderClearance(coverageMask(render::rasterize(right, cam)));
            int seenLeft = 0, seenRight = 0;
            for (int t : f.triangle) {
                if (t >= 0 && t < feet.leftTriangles) ++seenLeft;
                if (t >= feet.leftTriangles) ++seenRight;
            }
            qInfo("%s: feet %d px from the border (left %d, right %d); visible px left %d, right %d",
                  qPrintable(cam.name), clearance, cl, cr, seenLeft, seenRight);
            QVERIFY2(clearance >= 20 && cl >= 20 && cr >= 20, qPrintable(cam.name));
            QVERIFY(seenLeft > 2000 && seenRight > 2000);
        }
    }

    void legsLeaveOnlyThroughTheTopOfTheSideViews() {
        // A real subject's legs rise out of the booth: in the four surrounding views the
        // silhouette may touch the top border, never the others; the sole camera sees the
        // legs behind the feet.
        const ColourRig rig = defaultColourRig(smallOptions());
        const test::TestFeet feet = test::testFeet(true);
        for (int i = 0; i < 5; ++i) {
            const auto b = test::touchedBorders(coverageMask(render::rasterize(feet.both, rig.cameras[std::size_t(i)])));
            if (i < 4) {
                QVERIFY2(b.top && !b.bottom && !b.left && !b.right, qPrintable(rig.cameras[std::size_t(i)].name));
            } else {
                QVERIFY(!b.any());
            }
        }
    }

    void hueSeparatesSkinFromTheBackground_data() {
        QTest::addColumn<QString>("tone");
        for (const auto& t : skinTones()) QTest::newRow(qPrintable(t.name)) << t.name;
    }
    void hueSeparatesSkinFromTheBackground() {
        QFETCH(QString, tone);
        ColourSimOptions o = smallOptions();
        o.skinTone = tone;
        const ColourRig rig = defaultColourRig(o);
        const test::TestFeet feet = test::testFeet();
        const double bgHue = rgbToHsi8(97, 155, 204).hue_deg;
        for (int i = 0; i < 5; ++i) {
            const auto& cam = rig.cameras[std::size_t(i)];
            const FeetView view = renderFeetView(feet.both, cam, o, 11, i);
            const auto inside = test::interior(view.silhouette, 2);  // away from blurred edges
            std::size_t bg = 0, bgNear = 0, skin = 0, skinFar = 0;
            double worstBg = 0, bgSatMin = 1;
            for (int v = 0; v < view.image.height; ++v)
                for (int u = 0; u < view.image.width; ++u) {
                    const std::size_t k = std::size_t(v) * view.image.width + u;
                    if (!inside[k]) continue;
                    const std::uint8_t* p = test::rgbAt(view.image, u, v);
                    const Hsi h = rgbToHsi8(p[0], p[1], p[2]);
                    const double d = h.hueDefined ? hueDistance_deg(h.hue_deg, bgHue) : 0;
                    if (view.silhouette.pixels[k]) {
                        ++skin;
                        skinFar += d > 90;
                    } else {
                        ++bg;
                        bgNear += d < 10;
                        worstBg = std::max(worstBg, d);
                        bgSatMin = std::min(bgSatMin, h.saturation);
                    }
                }
            const double fBg = double(bgNear) / bg, fSkin = double(skinFar) / skin;
            qInfo("%s %s: background %.4f%% within 10 deg of %.1f (worst %.1f deg, min S %.2f); "
                  "skin %.3f%% more than 90 deg away (%zu px)",
                  qPrintable(tone), qPrintable(cam.name), 100 * fBg, bgHue, worstBg, bgSatMin,
                  100 * fSkin, skin);
            QVERIFY(skin > 5000);
            QVERIFY2(fBg > 0.9999, qPrintable(cam.name));
            QVERIFY(bgSatMin > 0.2);
            // Very dark skin in the shade is close to grey, where the noise scatters the hue;
            // the document cleans such pixels up with morphology (§3.2).
            QVERIFY2(fSkin > (tone == "dark" ? 0.97 : 0.999), qPrintable(cam.name));
        }
    }

    void lineGridIntersectionsAreKnownVisibleAndNotCoplanar() {
        const ColourSimOptions o;  // full resolution
        const ColourRig rig = defaultColourRig(o);
        const LineGridPattern pattern = defaultLineGridPattern();
        QVERIFY(pattern.points.size() > 300);
        std::vector<Eigen::Vector3d> all;
        for (const auto& p : pattern.points) all.push_back(p.world_mm);
        QVERIFY(planeRms(all) > 30);
        // Every listed intersection lies on its face and on two of its lines.
        for (const auto& p : pattern.points) {
            const auto& f = pattern.faces[std::size_t(p.face)];
            QVERIFY((f.at(p.face_mm.x(), p.face_mm.y()) - p.world_mm).norm() < 1e-9);
            QVERIFY(pattern.onLine(p.face, p.face_mm.x() + 1.2, p.face_mm.y()));
            QVERIFY(pattern.onLine(p.face, p.face_mm.x(), p.face_mm.y() + 1.2));
            QVERIFY(!pattern.onLine(p.face, p.face_mm.x() + 5, p.face_mm.y() + 5));
        }
        for (int i = 0; i < 5; ++i) {
            const auto& cam = rig.cameras[std::size_t(i)];
            const auto frame = render::rasterize(pattern.mesh, cam);
            const auto seen = visibleIntersections(pattern, cam, frame);
            std::vector<Eigen::Vector3d> pts;
            const Eigen::Matrix<double, 3, 4> P = cam.projectionMatrix();
            // P rebuilt from K, R, t independently of Camera::projectionMatrix().
            const Eigen::Isometry3d Tcw = cam.T_world_camera.inverse();
            Eigen::Matrix<double, 3, 4> Rt;
            Rt << Tcw.rotation(), Tcw.translation();
            QVERIFY((cam.intrinsics.K() * Rt - P).norm() < 1e-9 * P.norm());
            const io::RgbImage img = renderLineGridView(pattern, cam, o, 5, i, &frame);
            int dark = 0;
            double brightCells = 0;
            int cells = 0;
            QSet<int> faces;
            for (const auto& s : seen) {
                const auto& pt = pattern.points[std::size_t(s.pointId)];
                pts.push_back(pt.world_mm);
                faces.insert(pt.face);
                QVERIFY(((P * pt.world_mm.homogeneous()).hnormalized() - s.pixel).norm() < 1e-9);
                QVERIFY((*cam.projectWorld(pt.world_mm) - s.pixel).norm() < 1e-6);
                const int u = int(std::lround(s.pixel.x())), v = int(std::lround(s.pixel.y()));
                dark += intensityAt(img, u, v) < 0.3;
                // The middle of the grid cell beside the intersection is white paper.
                const auto& f = pattern.faces[std::size_t(pt.face)];
                const Eigen::Vector3d mid = f.at(pt.face_mm.x() + 10, pt.face_mm.y() + 10);
                const Eigen::Vector2d m = (P * mid.homogeneous()).hnormalized();
                const int mu = int(std::lround(m.x())), mv = int(std::lround(m.y()));
                if (mu < 0 || mv < 0 || mu >= frame.width || mv >= frame.height) continue;
                const int t = frame.triangle[frame.index(mu, mv)];
                if (t < 0 || pattern.triangleFace[std::size_t(t)] != pt.face ||
                    f.inHole(pt.face_mm.x() + 10, pt.face_mm.y() + 10) ||
                    pt.face_mm.x() + 10 > f.sizeA_mm || pt.face_mm.y() + 10 > f.sizeB_mm)
                    continue;
                brightCells += intensityAt(img, mu, mv) > 0.45;
                ++cells;
            }
            const double rms = planeRms(pts);
            qInfo("%s: %zu intersections visible on %lld faces, off-plane RMS %.1f mm, %d dark, "
                  "%.0f of %d cell centres bright",
                  qPrintable(cam.name), seen.size(), qlonglong(faces.size()), rms, dark, brightCells, cells);
            QVERIFY2(seen.size() >= 30, qPrintable(cam.name));
            QVERIFY(faces.size() >= 2);
            QVERIFY2(rms > 10, qPrintable(cam.name));  // well away from coplanar
            QCOMPARE(dark, int(seen.size()));
            QVERIFY(cells > 20 && brightCells >= 0.99 * cells);
        }
    }

    void hiddenIntersectionsAreNotListed() {
        const ColourRig rig = defaultColourRig();
        const LineGridPattern pattern = defaultLineGridPattern();
        // From below only the base's bottom and the overhang's underside can be seen.
        const auto& sole = rig.cameras[4];
        for (const auto& s : visibleIntersections(pattern, sole, render::rasterize(pattern.mesh, sole))) {
            const QString face = pattern.faces[std::size_t(pattern.points[std::size_t(s.pointId)].face)].name;
            QVERIFY2(face == "base_bottom" || face == "upper_underside", qPrintable(face));
        }
        // A side camera never lists points on faces turned away from it, nor those a box in
        // front of the pattern hides.
        const auto& front = rig.cameras[0];
        const Eigen::Vector3d C = front.T_world_camera.translation();
        auto frame = render::rasterize(pattern.mesh, front);
        const auto seen = visibleIntersections(pattern, front, frame);
        for (const auto& s : seen) {
            const auto& pt = pattern.points[std::size_t(s.pointId)];
            QVERIFY(pattern.faces[std::size_t(pt.face)].normal().dot(C - pt.world_mm) > 0);
        }
        // A wall (x -200..200, y 150..200, z 300..310) between the camera and the pattern.
        const Eigen::AlignedBox3d wallBox(Eigen::Vector3d(-200, 150, 300), Eigen::Vector3d(200, 200, 310));
        LineGridPattern blocked = pattern;
        geometry::TriangleMesh wall = test::box(400, 50, 10);
        for (auto& v : wall.vertices_mm) v += wallBox.min().cast<float>();
        const int before = int(blocked.mesh.vertices_mm.size());
        blocked.mesh.vertices_mm.insert(blocked.mesh.vertices_mm.end(), wall.vertices_mm.begin(), wall.vertices_mm.end());
        for (const auto& t : wall.triangles) {
            blocked.mesh.triangles.emplace_back(t + Eigen::Vector3i::Constant(before));
            blocked.triangleFace.push_back(-1);
        }
        const auto crossesWall = [&](const Eigen::Vector3d& p) {  // slab test of the segment C-p
            double t0 = 0, t1 = 1;
            for (int k = 0; k < 3; ++k) {
                const double d = p[k] - C[k];
                if (std::abs(d) < 1e-12) {
                    if (C[k] < wallBox.min()[k] || C[k] > wallBox.max()[k]) return false;
                    continue;
                }
                double a = (wallBox.min()[k] - C[k]) / d, b = (wallBox.max()[k] - C[k]) / d;
                if (a > b) std::swap(a, b);
                t0 = std::max(t0, a);
                t1 = std::min(t1, b);
            }
            return t0 <= t1;
        };
        const auto hidden = visibleIntersections(blocked, front, render::rasterize(blocked.mesh, front));
        int behindWall = 0;
        for (const auto& s : seen) behindWall += crossesWall(pattern.points[std::size_t(s.pointId)].world_mm);
        qInfo("colour_1: %zu intersections visible, %d of them behind the wall, %zu listed with it",
              seen.size(), behindWall, hidden.size());
        QVERIFY(behindWall > 10);
        QVERIFY(int(hidden.size()) <= int(seen.size()) - behindWall);
        for (const auto& s : hidden) QVERIFY(!crossesWall(pattern.points[std::size_t(s.pointId)].world_mm));
    }
};

QTEST_GUILESS_MAIN(TestSimColour)
#include "test_sim_colour.moc"
