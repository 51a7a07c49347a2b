// The simulated colour capture as a session folder: complete, readable by what comes next
// (calibration reads linegrid_points.json and the line-grid images, segmentation the frames),
// exact against independent ground truth, byte-for-byte reproducible, and never written over
// another session. Set PEDIS_KEEP_TEST_OUTPUT=1 to keep the folders for a look.
#include <QDirIterator>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QtTest>

#include "ColourTestScene.h"
#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/Session.h"
#include "render/Rasterizer.h"
#include "segmentation/Hsi.h"
#include "simulation/colour/ColourSession.h"
#include "TestFiles.h"

using namespace pedis;
using namespace pedis::simulation::colour;
using pedis::segmentation::Hsi;
using pedis::segmentation::hueDistance_deg;
using pedis::segmentation::rgbToHsi;
using pedis::segmentation::rgbToHsi8;

namespace {

using test::readJson;

Eigen::MatrixXd matrixOf(const QJsonArray& rows) {
    Eigen::MatrixXd m(rows.size(), rows[0].toArray().size());
    for (int r = 0; r < m.rows(); ++r)
        for (int c = 0; c < m.cols(); ++c) m(r, c) = rows[r].toArray()[c].toDouble();
    return m;
}

QStringList filesUnder(const QString& dir) {
    QStringList out;
    QDirIterator it(dir, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext()) out << QDir(dir).relativeFilePath(it.next());
    out.sort();
    return out;
}

ColourSimOptions smallOptions() {
    ColourSimOptions o;
    o.width_px = 640;
    o.height_px = 480;
    return o;
}

}  // namespace

class TestSimColourSession : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;

private slots:
    void initTestCase() {
        QVERIFY(tmp_.isValid());
        if (qEnvironmentVariableIsSet("PEDIS_KEEP_TEST_OUTPUT")) {
            tmp_.setAutoRemove(false);
            qInfo("output kept in %s", qPrintable(tmp_.path()));
        }
    }

    void writesACompleteSessionWithExactGroundTruth() {
        const QString dir = tmp_.filePath("visit");
        const test::TestFeet feet = test::testFeet();
        const ColourSimOptions o;  // 1280 x 960
        QElapsedTimer timer;
        timer.start();
        const ColourSessionSummary summary = writeColourSession(dir, feet.both, o, 42);
        qInfo("five cameras at 1280 x 960 written in %lld ms", qlonglong(timer.elapsed()));
        QCOMPARE(summary.cameraCount, 5);

        const QStringList expected = {
            "calibration/linegrid_colour_1.png", "calibration/linegrid_colour_2.png",
            "calibration/linegrid_colour_3.png", "calibration/linegrid_colour_4.png",
            "calibration/linegrid_colour_5.png", "calibration/linegrid_points.json",
            "frames/colour_1.png", "frames/colour_2.png", "frames/colour_3.png",
            "frames/colour_4.png", "frames/colour_5.png",
            "ground_truth/projection_matrices.json", "ground_truth/silhouette_colour_1.png",
            "ground_truth/silhouette_colour_2.png", "ground_truth/silhouette_colour_3.png",
            "ground_truth/silhouette_colour_4.png", "ground_truth/silhouette_colour_5.png",
            "session.json"};
        QCOMPARE(filesUnder(dir), expected);

        // session.json: kind, rig (cameras as geometry::toJson), capture settings.
        const core::Session s = core::Session::load(dir);
        QCOMPARE(s.kind(), QString("foot-color"));
        const QJsonArray cams = s.json().value("rig").toObject().value("cameras").toArray();
        QCOMPARE(cams.size(), 5);
        const ColourRig rig = defaultColourRig(o);
        // Like a real rig's, the recorded poses are the nominal ones of the drawing, within
        // 5 mm per axis and 1.5 degrees of the exact poses (which only ground_truth/ holds).
        for (int i = 0; i < 5; ++i) {
            const geometry::Camera c = geometry::cameraFromJson(cams[i].toObject());
            const geometry::Camera& exact = rig.cameras[std::size_t(i)];
            QCOMPARE(c.name, exact.name);
            QCOMPARE(c.serial, exact.serial);
            QCOMPARE(c.intrinsics.fx, exact.intrinsics.fx);
            QCOMPARE(c.intrinsics.cx, exact.intrinsics.cx);
            const Eigen::Vector3d dt = c.T_world_camera.translation() - exact.T_world_camera.translation();
            const double angle = Eigen::AngleAxisd(c.T_world_camera.rotation() *
                                                   exact.T_world_camera.rotation().transpose()).angle();
            qInfo("%s: nominal pose %.1f mm and %.2f deg off the exact one", qPrintable(c.name),
                  dt.norm(), angle * 180 / M_PI);
            QVERIFY(dt.cwiseAbs().maxCoeff() <= 5 + 1e-9 && angle * 180 / M_PI <= 1.5 + 1e-9);
            QVERIFY(dt.norm() > 0.1 || angle > 1e-4);
            QVERIFY(cams[i].toObject().value("pose_source").toString().startsWith("nominal"));
        }
        const QJsonObject capture = s.json().value("capture").toObject();
        QCOMPARE(capture.value("seed").toString(), QString("42"));
        QCOMPARE(capture.value("skin_tone").toString(), QString("medium"));
        QCOMPARE(capture.value("background_srgb").toArray(), (QJsonArray{97, 155, 204}));
        QCOMPARE(capture.value("simulation_options").toObject().value("width_px").toInt(), 1280);

        // Projection matrices on disk are the cameras' exact P = K [R | t].
        const QJsonArray mats = readJson(dir + "/ground_truth/projection_matrices.json").value("cameras").toArray();
        QCOMPARE(mats.size(), 5);
        std::vector<Eigen::MatrixXd> P;
        for (int i = 0; i < 5; ++i) {
            const QJsonObject m = mats[i].toObject();
            QCOMPARE(m.value("camera").toString(), rig.cameras[std::size_t(i)].name);
            P.push_back(matrixOf(m.value("P").toArray()));
            const Eigen::MatrixXd exact = rig.cameras[std::size_t(i)].projectionMatrix();
            QVERIFY((P.back() - exact).norm() < 1e-12 * exact.norm());
            const Eigen::MatrixXd K = matrixOf(m.value("K").toArray()), R = matrixOf(m.value("R_camera_world").toArray());
            Eigen::MatrixXd Rt(3, 4);
            Rt << R, matrixOf(QJsonArray{m.value("t_camera_world_mm").toArray()}).transpose();
            QVERIFY((K * Rt - exact).norm() < 1e-9 * exact.norm());
            QVERIFY(std::abs(matrixOf(m.value("P_m34_1").toArray())(2, 3) - 1) < 1e-12);
        }

        // linegrid_points.json: projecting its 3D points with its P gives its pixels, and the
        // line-grid image on disk is dark there (a line intersection).
        const QJsonObject grid = readJson(dir + "/calibration/linegrid_points.json");
        const QJsonArray points = grid.value("pattern").toObject().value("points").toArray();
        QVERIFY(points.size() > 300);
        const QJsonArray perCamera = grid.value("cameras").toArray();
        QCOMPARE(perCamera.size(), 5);
        for (int i = 0; i < 5; ++i) {
            const QJsonObject c = perCamera[i].toObject();
            const io::RgbImage img = io::decodePng(readWholeFile(dir + "/" + c.value("image").toString()), 3, "grid");
            QCOMPARE(img.width, 1280);
            const QJsonArray visible = c.value("visible").toArray();
            QVERIFY2(visible.size() >= 30, qPrintable(c.value("camera").toString()));
            QCOMPARE(int(visible.size()), summary.visiblePointsPerCamera[std::size_t(i)]);
            double worst = 0;
            int dark = 0;
            for (const auto& v : visible) {
                const QJsonObject o = v.toObject();
                const QJsonArray w = points[o.value("id").toInt()].toObject().value("world_mm").toArray();
                const Eigen::Vector4d X(w[0].toDouble(), w[1].toDouble(), w[2].toDouble(), 1);
                const Eigen::Vector3d h = P[std::size_t(i)] * X;
                const QJsonArray px = o.value("pixel_px").toArray();
                const Eigen::Vector2d uv(px[0].toDouble(), px[1].toDouble());
                worst = std::max(worst, (h.hnormalized() - uv).norm());
                const std::uint8_t* p = test::rgbAt(img, int(std::lround(uv.x())), int(std::lround(uv.y())));
                dark += (p[0] + p[1] + p[2]) < 3 * 0.3 * 255;
            }
            QVERIFY2(worst < 1e-9, qPrintable(QString::number(worst)));
            QCOMPARE(dark, int(visible.size()));
        }

        // Silhouettes on disk equal the z-buffer coverage of the feet, computed again here;
        // the frames are colour images of the same size with blue around the feet.
        for (int i = 0; i < 5; ++i) {
            const auto& cam = rig.cameras[std::size_t(i)];
            const io::GrayImage mask = io::decodePng(readWholeFile(dir + "/ground_truth/silhouette_" + cam.name + ".png"), 1, "mask");
            const io::GrayImage expect = coverageMask(render::rasterize(feet.both, cam));
            QCOMPARE(mask.width, expect.width);
            QCOMPARE(mask.height, expect.height);
            QVERIFY(mask.pixels == expect.pixels);
            QVERIFY(test::borderClearance(mask) > 40);
            const io::RgbImage frame = io::decodePng(readWholeFile(dir + "/frames/" + cam.name + ".png"), 3, "frame");
            QCOMPARE(frame.width, 1280);
            QCOMPARE(frame.height, 960);
            const std::uint8_t* corner = test::rgbAt(frame, 5, 5);
            QVERIFY(hueDistance_deg(rgbToHsi8(corner[0], corner[1], corner[2]).hue_deg, 207.2) < 10);
        }
    }

    void sameSeedGivesTheSameBytes() {
        const test::TestFeet feet = test::testFeet();
        const QString a = tmp_.filePath("a"), b = tmp_.filePath("b"), c = tmp_.filePath("c");
        writeColourSession(a, feet.both, smallOptions(), 7);
        writeColourSession(b, feet.both, smallOptions(), 7);
        writeColourSession(c, feet.both, smallOptions(), 8);
        const QStringList files = filesUnder(a);
        QCOMPARE(filesUnder(b), files);
        int differentWithOtherSeed = 0;
        for (const QString& f : files) {
            if (f == "session.json") continue;
            QVERIFY2(readWholeFile(a + "/" + f) == readWholeFile(b + "/" + f), qPrintable(f));
            differentWithOtherSeed += readWholeFile(a + "/" + f) != readWholeFile(c + "/" + f);
        }
        // session.json too: its id follows from the seed and it holds no time stamps.
        QVERIFY(readWholeFile(a + "/session.json") == readWholeFile(b + "/session.json"));
        QCOMPARE(readJson(a + "/session.json").value("session_id").toString(), QString("sim-foot-color-7"));
        QVERIFY(readWholeFile(a + "/session.json") != readWholeFile(c + "/session.json"));
        // Another seed changes the images (noise, texture, lamps), not the geometry.
        QCOMPARE(differentWithOtherSeed, 10);
        QVERIFY(readWholeFile(a + "/ground_truth/silhouette_colour_3.png") ==
                readWholeFile(c + "/ground_truth/silhouette_colour_3.png"));
        QVERIFY(readWholeFile(a + "/calibration/linegrid_points.json") ==
                readWholeFile(c + "/calibration/linegrid_points.json"));
    }

    void refusesToWriteOverASession() {
        const QString dir = tmp_.filePath("a");  // written above
        const QByteArray before = readWholeFile(dir + "/frames/colour_1.png");
        const QByteArray sessionBefore = readWholeFile(dir + "/session.json");
        ColourSimOptions o = smallOptions();
        o.noiseSigma_dn = 5;
        try {
            writeColourSession(dir, test::testFeet().both, o, 1);
            QFAIL("a folder holding a session must be refused");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("already holds a session"), qPrintable(e.message()));
        }
        QVERIFY(readWholeFile(dir + "/frames/colour_1.png") == before);
        QVERIFY(readWholeFile(dir + "/session.json") == sessionBefore);
    }

    void refusesBadInput() {
        const QString dir = tmp_.filePath("bad");
        try {
            writeColourSession(dir, geometry::TriangleMesh{}, smallOptions(), 1);
            QFAIL("an empty mesh must be refused");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("no triangles"), qPrintable(e.message()));
        }
        ColourSimOptions o = smallOptions();
        o.skinTone = "purple";
        try {
            writeColourSession(dir, test::testFeet().both, o, 1);
            QFAIL("an unknown skin tone must be refused");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("skin_tone"), qPrintable(e.message()));
        }
        QVERIFY(!QFileInfo::exists(dir + "/session.json"));
    }
};

QTEST_GUILESS_MAIN(TestSimColourSession)
#include "test_sim_colour_session.moc"
