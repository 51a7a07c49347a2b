// pedis-cli as a user runs it: version, help, usage errors (exit 2), failures (exit 1), a
// workflow run with JSON output, session options saved back, a headless snapshot.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "TestMeshes.h"
#include "core/AtomicFile.h"
#include "core/Session.h"
#include "io/MeshIO.h"

using namespace pedis;

struct Run {
    int code;
    QString out, err;
};

static Run cli(const QStringList& args) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove("DISPLAY");
    p.setProcessEnvironment(env);
    p.start(PEDIS_CLI, args);
    if (!p.waitForFinished(120000)) return {-1, {}, "timeout"};
    return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

class TestCli : public QObject {
    Q_OBJECT
private slots:
    void version() {
        const Run r = cli({"--version"});
        QCOMPARE(r.code, 0);
        QVERIFY2(r.out.startsWith("pedis " PEDIS_VERSION), qPrintable(r.out));
        QVERIFY(r.out.contains("VTK 9.1") && r.out.contains("PCL 1.13") && r.out.contains("OpenCV 4"));
    }
    void help() {
        const Run r = cli({"--help"});
        QCOMPARE(r.code, 0);
        for (const char* c : {"run", "stages", "snapshot", "workflows", "simulate"}) QVERIFY(r.out.contains(c));
    }
    void unknownCommandExits2WithHelpfulMessage() {
        const Run r = cli({"frobnicate"});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("unknown command 'frobnicate'") && r.err.contains("run"),
                 qPrintable(r.err));
        QCOMPARE(r.err.count('\n'), 1);  // one line
    }
    void usageErrorsExit2() {
        QCOMPARE(cli({"run"}).code, 2);
        QCOMPARE(cli({"run", "elbow"}).code, 2);
        const Run r = cli({"run", "mesh", "--set", "load.nosuch=1"});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("unknown option 'nosuch'"), qPrintable(r.err));
        QCOMPARE(cli({"run", "foot", "--bogus"}).code, 2);
    }
    void failureExits1WithReason() {
        const Run r = cli({"run", "mesh", "--set", "load.path=/no/such/foot.stl"});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("does not exist") && r.err.contains("load"), qPrintable(r.err));
    }
    void stagesListsOptionsAsJson() {
        const Run r = cli({"stages", "--json"});
        QCOMPARE(r.code, 0);
        const QJsonArray stages = QJsonDocument::fromJson(r.out.toUtf8()).array();
        QVERIFY(!stages.isEmpty());
        bool found = false;
        for (const auto& s : stages)
            if (s.toObject().value("type").toString() == "io.load_mesh") {
                found = true;
                QCOMPARE(s.toObject().value("options").toArray()[1].toObject().value("key").toString(),
                         QString("scale_to_mm"));
            }
        QVERIFY(found);
    }
    void runsWorkflowWithJsonSessionAndSnapshot() {
        QTemporaryDir dir;
        const QString mesh = dir.filePath("box.ply");
        io::writeMesh(test::box(0.1f, 0.05f, 0.25f), mesh);  // in metres
        const QString session = dir.filePath("session");
        const QString png = dir.filePath("shot.png");
        const Run r = cli({"run", "mesh", "--set", "load.path=" + mesh, "--set",
                           "load.scale_to_mm=1000", "--session", session, "--snapshot", png, "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(o["workflow"].toString(), QString("mesh"));
        const QJsonArray stages = o["stages"].toArray();
        QCOMPARE(stages.size(), 2);
        for (const auto& s : stages) QCOMPARE(s.toObject().value("status").toString(), QString("done"));
        QVERIFY2(stages[1].toObject().value("message").toString().contains("volume 1250.0 cm³"),
                 qPrintable(stages[1].toObject().value("message").toString()));
        QVERIFY(QFileInfo(png).size() > 1000);
        // The options were saved; a second run reads them back from the session alone.
        QCOMPARE(core::Session::load(session).stageOptions("load").value("path").toString(), mesh);
        const Run again = cli({"run", "mesh", "--session", session, "--json"});
        QVERIFY2(again.code == 0, qPrintable(again.err));
        // Without --json, a run that sets options says they stay in the session.
        const Run told =
            cli({"run", "mesh", "--set", "load.scale_to_mm=1000", "--session", session});
        QVERIFY2(told.code == 0, qPrintable(told.err));
        QVERIFY2(told.out.contains("load.scale_to_mm=1000") && told.out.contains("session.json") &&
                     told.out.contains("next runs"),
                 qPrintable(told.out));
        QVERIFY(!cli({"run", "mesh", "--session", session}).out.contains("next runs"));
    }
    void simulatesAndRunsTheFootCaptureHeadless() {
        QTemporaryDir dir;
        const QString session = dir.filePath("capture");
        const Run sim = cli({"simulate", "foot-rgbd", "--out", session, "--frames", "3", "--set",
                             "voxel_mm=2", "--foot-length-mm", "250"});
        QVERIFY2(sim.code == 0, qPrintable(sim.err));
        QVERIFY(sim.out.contains("written to"));
        // Simulating into the same folder again is refused: nothing is overwritten.
        const Run again = cli({"simulate", "foot-rgbd", "--out", session, "--frames", "3"});
        QCOMPARE(again.code, 1);
        QVERIFY2(again.err.contains("already holds a session"), qPrintable(again.err));
        QCOMPARE(cli({"simulate", "elbow", "--out", dir.filePath("x")}).code, 2);
        QCOMPARE(cli({"simulate", "foot-rgbd", "--out", dir.filePath("y"), "--set", "bogus=1"}).code, 2);
        const Run run = cli({"run", "foot", "--session", session, "--json", "--out", dir.filePath("out")});
        QVERIFY2(run.code == 0, qPrintable(run.err));
        const QJsonArray stages = QJsonDocument::fromJson(run.out.toUtf8()).object()["stages"].toArray();
        QVERIFY(stages.size() >= 10);  // calibration to both feet measured
        for (const auto& s : stages) {
            const QJsonObject o = s.toObject();
            QVERIFY2(o["status"].toString() == "done", qPrintable(o["stage"].toString() + ": " + o["message"].toString()));
            if (o["stage"].toString() == "clouds") QVERIFY(o["message"].toString().contains("4 clouds"));
            if (o["stage"].toString() == "left_measure") QVERIFY(o["message"].toString().contains("left foot"));
        }
        // --out: both feet's meshes and measurements.json in the RGB-D issue's schema.
        for (const char* f : {"left.ply", "left.stl", "right.ply", "right.stl", "measurements.json"})
            QVERIFY2(QFileInfo(dir.filePath(QString("out/") + f)).size() > 100, f);
        const QJsonObject m = QJsonDocument::fromJson(readWholeFile(dir.filePath("out/measurements.json"))).object();
        QCOMPARE(m["units"].toString(), QString("mm"));
        QVERIFY(m["left"].toObject()["foot_length"].toDouble() > 200);
        QVERIFY(m["calibration"].toObject().contains("cameras"));
        QVERIFY(m["timings_ms"].toObject().contains("register"));
        // Plausibility (issue 19 part 6): a normal simulated pair passes every check, in the file
        // (the pair and each foot) and in --json, and nothing is warned of.
        QVERIFY2(m["quality"].toObject()["ok"].toBool(), QJsonDocument(m["quality"].toObject()).toJson().constData());
        QVERIFY(m["quality"].toObject()["flags"].toArray().isEmpty());
        QVERIFY(m["right"].toObject()["quality"].toObject()["ok"].toBool());
        const QJsonObject quality = QJsonDocument::fromJson(run.out.toUtf8()).object()["quality"].toObject();
        QVERIFY2(quality["ok"].toBool() && quality.contains("flags"), qPrintable(run.out.left(2000)));
        QVERIFY2(!run.err.contains("quality warning:"), qPrintable(run.err));
    }
    void measuresAFootMeshInAnyFrame() {
        const QString path = PEDIS_SHARED_DATA "/feet/average_foot_size10.5_mean_minus_1sd.stl";
        if (!QFile::exists(path)) QSKIP("../shared/data/feet is absent");
        const Run r = cli({"measure", path, "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(o["units"].toString(), QString("mm"));
        const QJsonObject right = o["right"].toObject();  // the file holds a right foot
        QVERIFY2(std::abs(right["foot_length"].toDouble() - 270) < 3, qPrintable(r.out));
        QVERIFY(right["landmarks"].toObject().contains("P8"));
        // The plausibility checks of the one foot, in its object and for the result.
        QVERIFY(right["quality"].toObject().contains("ok"));
        QVERIFY(o["quality"].toObject().contains("flags"));
        // --units auto (the default): the file's extent says millimetres (issue 19 part 1).
        QCOMPARE(o["input_units"].toObject(), (QJsonObject{{"units", "mm"}, {"inferred", true}}));
        QCOMPARE(cli({"measure", path, "--foot", "middle"}).code, 2);
        QCOMPARE(cli({"measure", path, "--units", "inch"}).code, 2);
        QCOMPARE(cli({"measure", "/no/such.stl"}).code, 1);
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
