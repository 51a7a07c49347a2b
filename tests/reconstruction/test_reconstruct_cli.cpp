// pedis-cli reconstruct (foot issue): clouds from "another rig" (the simulated rig's camera
// clouds moved into their camera frames, in metres, with pose files) give the measurements of
// `run foot` on the same capture; one foot alone; and the capture's bad inputs end with a clear
// message and leave earlier results untouched. The rig's clouds hold no floor (its IR mask removes
// the platform): register.floor=nominal, as the "foot" workflow sets it (issue 19).
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <Eigen/Geometry>
#include <cmath>
#include <utility>

#include "core/AtomicFile.h"
#include "io/CloudIO.h"
#include "io/Images.h"
#include "TestFiles.h"

using namespace pedis;

namespace {

struct Run {
    int code;
    QString err;
};

Run cli(const QStringList& args) {
    QProcess p;
    p.start(PEDIS_CLI, args);
    if (!p.waitForFinished(600000)) return {-1, "timeout"};
    return {p.exitCode(), QString::fromUtf8(p.readAllStandardError())};
}

using test::readJson;

const QStringList kKeys = {"foot_length", "foot_width", "ball_girth", "instep_girth", "short_heel_girth",
                           "metatarsus_height", "tarsus_height", "talus_height"};

}  // namespace

class TestReconstructCli : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    QString session_, reference_;
    QStringList views_;       // FILE,POSE per camera (metres, camera frames)
    QStringList leftViews_;   // the left foot's points only

private slots:
    void initTestCase() {
        session_ = tmp_.filePath("s");
        reference_ = tmp_.filePath("a");
        Run r = cli({"simulate", "foot-rgbd", "--out", session_, "--seed", "3", "--frames", "8"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        // The foot issue's form: run SESSION --pipeline foot-rgbd (the accuracy test uses
        // run foot --session).
        r = cli({"run", session_, "--pipeline", "foot-rgbd", "--out", reference_, "--clouds"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        // Each calibrated camera cloud back into its camera frame, in metres, with T_world_camera.
        const QJsonArray cams = readJson(reference_ + "/measurements.json")["calibration"].toObject()["cameras"].toArray();
        QCOMPARE(cams.size(), 4);
        for (const auto& c : cams) {
            const QString name = c.toObject()["camera"].toString();
            Eigen::Matrix4d T;
            const QJsonArray rows = c.toObject()["T_world_camera_mm"].toArray();
            for (int i = 0; i < 4; ++i)
                for (int j = 0; j < 4; ++j) T(i, j) = rows[i].toArray()[j].toDouble();
            const Eigen::Matrix4d inv = T.inverse();
            geometry::PointCloud world = io::readCloud(reference_ + "/clouds/clouds_" + name + ".ply");
            geometry::PointCloud cam, camLeft;
            cam.frame = camLeft.frame = name;
            for (const auto& p : world.points_mm) {
                const Eigen::Vector3f q = (inv * p.cast<double>().homogeneous()).head<3>().cast<float>() / 1000.f;
                cam.points_mm.push_back(q);
                if (p.x() > 0) camLeft.points_mm.push_back(q);
            }
            const QString cloud = tmp_.filePath(name + ".pcd.ply"), left = tmp_.filePath(name + "_left.ply");
            io::writeCloud(cam, cloud);
            io::writeCloud(camLeft, left);
            QString pose;
            for (int i = 0; i < 4; ++i)
                for (int j = 0; j < 4; ++j) pose += QString::number(j == 3 && i < 3 ? T(i, j) / 1000 : T(i, j), 'g', 17) + (j == 3 ? "\n" : " ");
            const QString poseFile = tmp_.filePath(name + "_pose.txt");
            writeFileAtomically(poseFile, pose.toUtf8());
            views_ << cloud + "," + poseFile;
            leftViews_ << left + "," + poseFile;
        }
    }
    void irMaskOverlaysAreWritten() {
        // One overlay per camera (issue #6): red pixels = removed by the IR mask, blue = outside
        // the band-pass, as many as measurements.json counts; the removed ones match the
        // clouds' loss (the mask never removes more than the depth pixels it saw).
        const QJsonArray masks = readJson(reference_ + "/measurements.json")["ir_masks"].toArray();
        QCOMPARE(masks.size(), 4);
        std::size_t removedAll = 0;
        for (const auto& m : masks) {
            const QJsonObject o = m.toObject();
            const io::RgbImage img = io::readRgbImage(reference_ + "/" + o["overlay"].toString());
            QVERIFY(img.width > 0 && img.height > 0);
            std::size_t red = 0, blue = 0;
            for (std::size_t i = 0; i + 2 < img.pixels.size(); i += 3) {
                const int r = img.pixels[i], g = img.pixels[i + 1], b = img.pixels[i + 2];
                red += r > g + 60 && r > b + 60;
                blue += b > r + 60 && b > g + 30;
            }
            QCOMPARE(qint64(red), o["removed_px"].toInteger());
            QCOMPARE(qint64(blue), o["band_rejected_px"].toInteger());
            QVERIFY(o["depth_px"].toInteger() > o["removed_px"].toInteger());
            QVERIFY(std::abs(o["removed_fraction"].toDouble() -
                             double(red) / double(o["depth_px"].toInteger())) < 1e-12);
            removedAll += red;
        }
        QVERIFY2(removedAll > 0, "the simulated rig's platform reflections are not removed");
    }
    void cloudsFromAnotherRigMeasureLikeTheRig() {
        QStringList args{"reconstruct", "--units", "m", "--set", "register.floor=nominal", "--out", tmp_.filePath("b")};
        for (const QString& v : views_) args << "--cloud" << v;
        const Run r = cli(args);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject a = readJson(reference_ + "/measurements.json"), b = readJson(tmp_.filePath("b/measurements.json"));
        for (const QString foot : {"left", "right"}) {
            QVERIFY(QFile::exists(tmp_.filePath("b/" + foot + ".stl")));
            for (const QString& k : kKeys)
                QVERIFY2(std::abs(b[foot].toObject()[k].toDouble() - a[foot].toObject()[k].toDouble()) < 0.5,
                         qPrintable(foot + " " + k));
        }
        QCOMPARE(b["input_units"].toObject(), (QJsonObject{{"units", "m"}, {"inferred", false}}));
    }
    void d435TurntableCaptureMeasuresBothFeet() {
        // Issue 19: the simulator's D435 turntable capture (8 views, poses 10-30 mm and 3-10 deg
        // off, splayed and yawed feet, legs, background, sway, depth noise) as Open3D double PLYs
        // in metres through `reconstruct` with its defaults: the subject is aligned across the
        // views before the feet are told apart, then each foot is registered. Seed 3, the
        // suite's D435 seed (test_rgbd_realism_session). The bounds here are a regression guard
        // of that path, wider than the acceptance (length and width 1.0 mm, girths
        // 2.0 mm over 20 seeds), which is not reached yet.
        const QString sim = tmp_.filePath("d435"), clouds = tmp_.filePath("d435-clouds"), out = tmp_.filePath("d435-out");
        Run r = cli({"simulate", "foot-rgbd", "--realism", "d435", "--out", sim, "--seed", "3", "--frames", "4",
                     "--export-clouds", clouds});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QStringList args{"reconstruct", "--out", out};
        for (int v = 1; v <= 8; ++v) {
            const QString base = QStringLiteral("%1/view_%2").arg(clouds).arg(v, 2, 10, QLatin1Char('0'));
            args << "--cloud" << base + ".ply," + base + ".pose.txt";
        }
        r = cli(args);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject truth = readJson(sim + "/ground_truth.json"), m = readJson(out + "/measurements.json");
        const auto heelDistance = [&](const QString& measured, const QString& real) {  // floor plane, mm
            const QJsonArray a = m[measured].toObject()["landmarks"].toObject()["P4"].toArray();
            const QJsonArray b = truth[real].toObject()["landmarks"].toObject()["P4"].toArray();
            return std::hypot(a[0].toDouble() - b[0].toDouble(), a[2].toDouble() - b[2].toDouble());
        };
        for (const QString foot : {"left", "right"}) {
            const QJsonObject t = truth[foot].toObject(), f = m[foot].toObject();
            // The side: the measured heel (P4) is nearer that foot's true heel than the other's
            // (the result's frame is view 1's levelled nominal frame, some 30 mm off the truth's).
            const QString other = foot == QLatin1String("left") ? "right" : "left";
            QVERIFY2(heelDistance(foot, foot) < heelDistance(foot, other), qPrintable(foot + " foot found on the wrong side"));
            for (const auto& [key, bound] : {std::pair{"foot_length", 3.0}, std::pair{"foot_width", 3.0},
                                             std::pair{"ball_girth", 6.0}, std::pair{"instep_girth", 8.0},
                                             std::pair{"short_heel_girth", 6.0}}) {
                const double error = f[key].toDouble() - t[key].toDouble();
                qInfo("%s %s: %+.2f mm", qPrintable(foot), key, error);
                QVERIFY2(std::abs(error) < bound, qPrintable(QStringLiteral("%1 %2 off by %3 mm").arg(foot, key).arg(error)));
            }
        }
    }
    void oneFootAlone() {
        // --units left at auto: the clouds in metres are found to be in metres (issue 19 part 1).
        QStringList args{"reconstruct", "--set", "register.floor=nominal", "--foot", "left", "--out", tmp_.filePath("c")};
        for (const QString& v : leftViews_) args << "--cloud" << v;
        const Run r = cli(args);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(QFile::exists(tmp_.filePath("c/left.ply")));
        QVERIFY(!QFile::exists(tmp_.filePath("c/right.ply")));
        const QJsonObject a = readJson(reference_ + "/measurements.json"), c = readJson(tmp_.filePath("c/measurements.json"));
        QVERIFY(!c.contains("right"));
        QCOMPARE(c["input_units"].toObject(), (QJsonObject{{"units", "m"}, {"inferred", true}}));
        for (const QString& k : kKeys)
            QVERIFY2(std::abs(c["left"].toObject()[k].toDouble() - a["left"].toObject()[k].toDouble()) < 0.5, qPrintable(k));
        // Both feet asked of clouds that hold one: the message says which foot is missing.
        QStringList both{"reconstruct", "--units", "m", "--set", "register.floor=nominal", "--out", tmp_.filePath("d")};
        for (const QString& v : leftViews_) both << "--cloud" << v;
        const Run rb = cli(both);
        QCOMPARE(rb.code, 1);
        QVERIFY2(rb.err.contains("only one foot"), qPrintable(rb.err));
    }
    void badCloudsAreClearErrors() {
        Run r = cli({"reconstruct", "--cloud", tmp_.filePath("missing.ply"), "--out", tmp_.filePath("e")});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("missing.ply") && r.err.contains("no such"), qPrintable(r.err));
        geometry::PointCloud nan;
        nan.points_mm.assign(100, Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
        io::writeCloud(nan, tmp_.filePath("nan.ply"));
        r = cli({"reconstruct", "--cloud", tmp_.filePath("nan.ply"), "--out", tmp_.filePath("e")});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("no finite point"), qPrintable(r.err));
        r = cli({"reconstruct", "--cloud", tmp_.filePath("nan.ply")});
        QCOMPARE(r.code, 2);  // usage: no --out
        QVERIFY(!QFile::exists(tmp_.filePath("e/measurements.json")));
    }
    void badCapturesAreClearErrorsAndKeepEarlierResults() {
        const QByteArray before = readWholeFile(reference_ + "/measurements.json");
        // A camera with no frames.
        const QString noFrames = tmp_.filePath("s_noframes");
        QVERIFY(QProcess::execute("cp", {"-r", session_, noFrames}) == 0);
        for (const QString& f : QDir(noFrames + "/frames/camera_2").entryList({"depth_*.png"}))
            QVERIFY(QFile::remove(noFrames + "/frames/camera_2/" + f));
        Run r = cli({"run", "foot", "--session", noFrames, "--out", reference_});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("camera_2: no depth frames"), qPrintable(r.err));
        // All depth invalid in one camera.
        const QString blank = tmp_.filePath("s_blank");
        QVERIFY(QProcess::execute("cp", {"-r", session_, blank}) == 0);
        for (const QString& f : QDir(blank + "/frames/camera_3").entryList({"depth_*.png"})) {
            io::DepthImage d = io::readDepthPng(blank + "/frames/camera_3/" + f);
            std::fill(d.pixels.begin(), d.pixels.end(), 0);
            io::writePng(blank + "/frames/camera_3/" + f, d);
        }
        r = cli({"run", "foot", "--session", blank, "--out", reference_});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("camera_3: every depth pixel is invalid"), qPrintable(r.err));
        QCOMPARE(readWholeFile(reference_ + "/measurements.json"), before);  // nothing overwritten
    }
};

QTEST_GUILESS_MAIN(TestReconstructCli)
#include "test_reconstruct_cli.moc"
