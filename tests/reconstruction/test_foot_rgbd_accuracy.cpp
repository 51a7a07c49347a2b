// Acceptance of the RGB-D foot pipeline (RGB-D document §5; foot issue): simulated captures
// with the default noise over several seeds, through pedis-cli exactly as a user runs it
// (simulate, then run foot --out). Per seed: calibration residual, the eight measurements
// against the phantom's exact values, watertight meshes and the surface distance to the exact
// surfaces. Prints the table of the README. PEDIS_ACCURACY_SEEDS overrides the seed count.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QDir>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <map>
#include <numeric>

#include "SurfaceDistance.h"
#include "core/AtomicFile.h"
#include "io/MeshIO.h"
#include "surface/MeshStages.h"
#include "TestFiles.h"

using namespace pedis;

namespace {

int runCli(const QStringList& args, QString* err) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove("DISPLAY");
    p.setProcessEnvironment(env);
    p.start(PEDIS_CLI, args);
    if (!p.waitForFinished(600000)) return -1;
    *err = QString::fromUtf8(p.readAllStandardError());
    return p.exitCode();
}

using test::readJson;

struct Stats {
    std::vector<double> v;
    double mean() const { return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()); }
    double sd() const {
        if (v.size() < 2) return 0;
        const double m = mean();
        double s = 0;
        for (double x : v) s += (x - m) * (x - m);
        return std::sqrt(s / double(v.size() - 1));
    }
    double maxAbs() const {
        double m = 0;
        for (double x : v) m = std::max(m, std::abs(x));
        return m;
    }
};

}  // namespace

// name, tolerance on the error (mm): the foot issue's acceptance
const std::vector<std::pair<QString, double>> kKeys = {
    {"foot_length", 1.0},  {"foot_width", 1.0},        {"ball_girth", 2.0},    {"instep_girth", 2.0},
    {"short_heel_girth", 2.0}, {"metatarsus_height", 1.0}, {"tarsus_height", 1.0}, {"talus_height", 1.0}};

class TestFootRgbdAccuracy : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    std::map<QString, Stats> error_;  // per key, both feet of every seed
    std::map<QString, Stats> value_;  // measured values per foot and key, for the SD over seeds
    Stats calibration_, p95All_, p95Seen_;
    int seeds_ = 0;

private slots:
    void simulatesAndRunsASeed_data() {
        QTest::addColumn<int>("seed");
        const int seeds = qEnvironmentVariableIsSet("PEDIS_ACCURACY_SEEDS")
                              ? qEnvironmentVariableIntValue("PEDIS_ACCURACY_SEEDS")
                              : 10;
        for (int seed = 1; seed <= seeds; ++seed) QTest::newRow(qPrintable(QString::number(seed))) << seed;
    }
    void simulatesAndRunsASeed() {
        QFETCH(int, seed);
        const QString session = tmp_.filePath(QStringLiteral("s%1").arg(seed));
        const QString out = tmp_.filePath(QStringLiteral("o%1").arg(seed));
        QString err;
        QCOMPARE(runCli({"simulate", "foot-rgbd", "--out", session, "--seed", QString::number(seed)}, &err), 0);
        QVERIFY2(runCli({"run", "foot", "--session", session, "--out", out}, &err) == 0, qPrintable(err));
        const QJsonObject truth = readJson(session + "/ground_truth.json");
        const QJsonObject measured = readJson(out + "/measurements.json");
        calibration_.v.push_back(measured["calibration"].toObject()["mean_error_mm"].toDouble());
        QString line = QStringLiteral("seed %1:").arg(seed);
        for (const QString foot : {QStringLiteral("left"), QStringLiteral("right")}) {
            for (const auto& [key, tol] : kKeys) {
                const double m = measured[foot].toObject()[key].toDouble();
                error_[key].v.push_back(m - truth[foot].toObject()[key].toDouble());
                value_[foot + key].v.push_back(m);
                line += QStringLiteral(" %1").arg(error_[key].v.back(), 0, 'f', 2);
            }
            const auto mesh = io::readMesh(out + "/" + foot + ".ply");
            const auto report = surface::checkMesh(mesh);
            QVERIFY2(report.watertight(), qPrintable(foot + ": " + report.summary()));
            const auto [all, seen] =
                test::p95Distance(mesh, io::readMesh(session + "/ground_truth/" + foot + ".ply"), 12.f);
            p95All_.v.push_back(all);
            p95Seen_.v.push_back(seen);
            line += QStringLiteral(" | p95 %1/%2 |").arg(all, 0, 'f', 2).arg(seen, 0, 'f', 2);
        }
        qInfo("%s", qPrintable(line));
        ++seeds_;
        QDir(session).removeRecursively();  // 60 frames x 4 cameras: keep the disk free
    }
    void meetsTheAcceptance() {
        QVERIFY(seeds_ > 0);
        // The phantom is the same foot for every seed: the spread of a measured value over the
        // seeds is the repeatability the document reports (SD 0.29-0.76 mm).
        std::map<QString, double> sdOverSeeds;
        for (const auto& [key, tol] : kKeys)
            sdOverSeeds[key] = std::max(value_["left" + key].sd(), value_["right" + key].sd());
        QString table = QStringLiteral("\n| parameter | mean error (mm) | max abs error (mm) | SD over %1 seeds (mm) | tolerance (mm) |\n|---|---|---|---|---|\n").arg(seeds_);
        for (const auto& [key, tol] : kKeys)
            table += QStringLiteral("| %1 | %2 | %3 | %4 | %5 |\n")
                         .arg(key)
                         .arg(error_[key].mean(), 0, 'f', 2)
                         .arg(error_[key].maxAbs(), 0, 'f', 2)
                         .arg(sdOverSeeds[key], 0, 'f', 2)
                         .arg(tol, 0, 'f', 1);
        table += QStringLiteral("| calibration mean residual | %1 | %2 | | 0.5 |\n")
                     .arg(calibration_.mean(), 0, 'f', 3)
                     .arg(calibration_.maxAbs(), 0, 'f', 3);
        table += QStringLiteral("| surface distance p95, whole mesh | %1 | %2 | | 1.5 |\n")
                     .arg(p95All_.mean(), 0, 'f', 2)
                     .arg(p95All_.maxAbs(), 0, 'f', 2);
        table += QStringLiteral("| surface distance p95, above 12 mm (seen by the cameras) | %1 | %2 | | 1.5 |\n")
                     .arg(p95Seen_.mean(), 0, 'f', 2)
                     .arg(p95Seen_.maxAbs(), 0, 'f', 2);
        qInfo("%s", qPrintable(table));

        QVERIFY2(calibration_.maxAbs() <= 0.5, "calibration mean residual above 0.5 mm");
        for (const auto& [key, tol] : kKeys) {
            QVERIFY2(error_[key].maxAbs() <= tol, qPrintable(key + " error beyond its tolerance"));
            QVERIFY2(sdOverSeeds[key] <= 0.5, qPrintable(key + ": SD over the seeds above 0.5 mm"));
        }
        QVERIFY2(p95Seen_.maxAbs() <= 1.5, "surface distance p95 above 1.5 mm on the seen surface");
        // The foot issue's bound, sole and the unseen hollow under the arch included.
        QVERIFY2(p95All_.maxAbs() <= 1.5, "surface distance p95 over the whole mesh above 1.5 mm");
    }
};

QTEST_GUILESS_MAIN(TestFootRgbdAccuracy)
#include "test_foot_rgbd_accuracy.moc"
