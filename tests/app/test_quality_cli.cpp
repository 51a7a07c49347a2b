// The plausibility checks (issue 19 part 6) end to end through pedis-cli reconstruct: a
// simulated capture of a normal pair gives "quality" {"ok": true} in measurements.json and in
// --json, with no warning; the same capture with the left foot scaled by 1.05 (13 mm longer) is
// still written, raises length_asymmetry with its figures, and says so on stderr.
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "SimulatedCapture.h"
#include "TestFiles.h"
#include "core/AtomicFile.h"
#include "io/CloudIO.h"
#include "reconstruction/rgbd/DepthClouds.h"
#include "reconstruction/rgbd/ReflectionFilter.h"
#include "simulation/FootPhantom.h"
#include "simulation/RgbdRig.h"

using namespace pedis;

namespace {

struct Run {
    int code;
    QString out, err;
};

Run cli(const QStringList& args) {
    QProcess p;
    p.start(PEDIS_CLI, args);
    if (!p.waitForFinished(600000)) return {-1, {}, "timeout"};
    return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

/// Scales the foot by `factor` about its heel on the floor (x at its centroid, y = 0, z at its
/// rearmost point): the sole stays on the floor, the foot grows towards the toes.
void scaleFoot(geometry::TriangleMesh& foot, float factor) {
    float cx = 0, zHeel = 1e9f;
    for (const auto& v : foot.vertices_mm) cx += v.x(), zHeel = std::min(zHeel, v.z());
    cx /= float(foot.vertices_mm.size());
    const Eigen::Vector3f c(cx, 0, zHeel);
    for (auto& v : foot.vertices_mm) v = c + factor * (v - c);
}

/// A simulated capture of `feet` as another rig's files: each camera's cloud in its own frame
/// (mm) with its pose T_world_camera (mm); returns the --cloud FILE,POSE arguments.
QStringList writeViews(const measurement::FootPair& feet, const QString& dir) {
    const simulation::RgbdSimulator sim(simulation::defaultRgbdRig(), simulation::RgbdScene::withFeet(feet),
                                        simulation::RgbdNoiseModel{});
    const acquisition::AveragedCapture cap = test::averagedCapture(sim, 5, 3);
    const geometry::CameraClouds clouds = reconstruction::depthToClouds(reconstruction::filterReflections(cap, {}), {});
    QDir().mkpath(dir);
    QStringList args;
    for (std::size_t c = 0; c < clouds.clouds.size(); ++c) {
        const Eigen::Matrix4d T = cap.views[c].camera.T_world_camera.matrix();
        const Eigen::Matrix4d inv = T.inverse();
        geometry::PointCloud cam;
        cam.frame = clouds.cameras[c];
        for (const auto& p : clouds.clouds[c].points_mm)
            cam.points_mm.push_back((inv * p.cast<double>().homogeneous()).head<3>().cast<float>());
        const QString cloud = QDir(dir).filePath(clouds.cameras[c] + ".ply");
        const QString pose = QDir(dir).filePath(clouds.cameras[c] + "_pose.txt");
        io::writeCloud(cam, cloud);
        QString text;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) text += QString::number(T(i, j), 'g', 17) + (j == 3 ? "\n" : " ");
        writeFileAtomically(pose, text.toUtf8());
        args << "--cloud" << cloud + "," + pose;
    }
    return args;
}

}  // namespace

class TestQualityCli : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    measurement::FootPair feet_;

  private slots:
    void initTestCase() {
        QVERIFY(tmp_.isValid());
        simulation::FootPhantomParams p;
        p.voxel_mm = 2;
        feet_ = simulation::makeFootPair(p);
    }

    void normalPairIsOk() {
        QStringList args{"reconstruct", "--units", "mm", "--set", "register.floor=nominal", "--json", "--out", tmp_.filePath("normal")};
        args << writeViews(feet_, tmp_.filePath("normal_views"));
        const Run r = cli(args);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject m = test::readJson(tmp_.filePath("normal/measurements.json"));
        const QJsonObject q = m["quality"].toObject();
        QVERIFY2(q["ok"].toBool() && q["flags"].toArray().isEmpty(),
                 QJsonDocument(q).toJson().constData());
        for (const char* foot : {"left", "right"})
            QVERIFY2(m[foot].toObject()["quality"].toObject()["ok"].toBool(), foot);
        const QJsonObject json = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QVERIFY2(json["quality"].toObject()["ok"].toBool(), qPrintable(r.out.left(2000)));
        QVERIFY2(!r.err.contains("quality warning:"), qPrintable(r.err));
    }

    void oneFootScaledRaisesLengthAsymmetry() {
        measurement::FootPair scaled = feet_;
        scaleFoot(scaled.left, 1.05f);  // 260 -> 273 mm
        QStringList args{"reconstruct", "--units", "mm", "--set", "register.floor=nominal", "--json", "--out", tmp_.filePath("scaled")};
        args << writeViews(scaled, tmp_.filePath("scaled_views"));
        const Run r = cli(args);
        // Flagged, still written.
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(QFile::exists(tmp_.filePath("scaled/left.stl")) && QFile::exists(tmp_.filePath("scaled/right.stl")));
        const QJsonObject m = test::readJson(tmp_.filePath("scaled/measurements.json"));
        const double left = m["left"].toObject()["foot_length"].toDouble();
        const double right = m["right"].toObject()["foot_length"].toDouble();
        QVERIFY2(left - right > 11 && left - right < 15, qPrintable(QString("%1 %2").arg(left).arg(right)));
        const QJsonObject q = m["quality"].toObject();
        QCOMPARE(q["ok"].toBool(), false);
        QJsonObject asym;
        for (const auto& f : q["flags"].toArray())
            if (f.toObject()["code"].toString() == "length_asymmetry") asym = f.toObject();
        QVERIFY2(!asym.isEmpty(), QJsonDocument(q).toJson().constData());
        QCOMPARE(asym["severity"].toString(), QString("warning"));
        QCOMPARE(asym["foot"].toString(), QString("both"));
        QVERIFY(std::abs(asym["value"].toDouble() - std::abs(left - right)) < 1e-9);
        QCOMPARE(asym["limit"].toDouble(), 8.0);
        QVERIFY(!asym["message"].toString().isEmpty());
        // The ratios of a scaled foot are those of the normal one: no other flag.
        QCOMPARE(q["flags"].toArray().size(), 1);
        // --json carries it, stderr warns of it.
        const QJsonObject json = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(json["quality"].toObject()["ok"].toBool(), false);
        QVERIFY2(r.err.contains("quality warning:") && r.err.contains("length_asymmetry"), qPrintable(r.err));
        // The pair-level flag is in neither foot's own list.
        QVERIFY(m["left"].toObject()["quality"].toObject()["ok"].toBool());
    }
};

QTEST_GUILESS_MAIN(TestQualityCli)
#include "test_quality_cli.moc"
