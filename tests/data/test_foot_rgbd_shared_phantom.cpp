// The RGB-D foot pipeline with the shared real average foot as the phantom (foot issue:
// "also on ../shared/data/feet/ loaded as the phantom"): simulated capture of that surface,
// `pedis-cli run`, measurements against the values measured on the exact surface, watertight
// meshes, surface distance. Skips when ../shared/data is absent.
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "SurfaceDistance.h"
#include "core/AtomicFile.h"
#include "io/MeshIO.h"
#include "surface/MeshStages.h"

using namespace pedis;

class TestFootRgbdSharedPhantom : public QObject {
    Q_OBJECT
private slots:
    void measuresTheRealFootShape() {
        const QString foot = PEDIS_SHARED_DATA "/feet/average_foot_size10.5_mean_minus_1sd.stl";
        if (!QFile::exists(foot)) QSKIP("../shared/data/feet is absent");
        QTemporaryDir tmp;
        const auto cli = [](const QStringList& args) {
            QProcess p;
            p.start(PEDIS_CLI, args);
            p.waitForFinished(600000);
            return std::pair{p.exitCode(), QString::fromUtf8(p.readAllStandardError())};
        };
        auto [code, err] = cli({"simulate", "foot-rgbd", "--out", tmp.filePath("s"), "--seed", "1", "--phantom", foot});
        QVERIFY2(code == 0, qPrintable(err));
        std::tie(code, err) = cli({"run", tmp.filePath("s"), "--pipeline", "foot-rgbd", "--out", tmp.filePath("o")});
        QVERIFY2(code == 0, qPrintable(err));
        const QJsonObject truth = QJsonDocument::fromJson(readWholeFile(tmp.filePath("s/ground_truth.json"))).object();
        const QJsonObject measured = QJsonDocument::fromJson(readWholeFile(tmp.filePath("o/measurements.json"))).object();
        const std::vector<std::pair<QString, double>> keys = {
            {"foot_length", 1.0},      {"foot_width", 1.0},       {"ball_girth", 2.0},
            {"instep_girth", 2.0},     {"short_heel_girth", 2.0}, {"metatarsus_height", 1.0},
            {"tarsus_height", 1.0},    {"talus_height", 1.0}};
        for (const QString side : {QStringLiteral("left"), QStringLiteral("right")}) {
            QString line = side + ":";
            for (const auto& [key, tol] : keys) {
                const double e = measured[side].toObject()[key].toDouble() - truth[side].toObject()[key].toDouble();
                line += QStringLiteral(" %1 %2").arg(key).arg(e, 0, 'f', 2);
                QVERIFY2(std::abs(e) <= tol, qPrintable(side + " " + key + QStringLiteral(" off by %1 mm").arg(e)));
            }
            const auto mesh = io::readMesh(tmp.filePath("o/" + side + ".ply"));
            QVERIFY(surface::checkMesh(mesh).watertight());
            const auto [all, seen] = test::p95Distance(mesh, io::readMesh(tmp.filePath("s/ground_truth/" + side + ".ply")), 12.f);
            qInfo("%s | p95 surface distance %.2f mm, %.2f mm above 12 mm", qPrintable(line), all, seen);
            QVERIFY2(seen <= 1.5, "surface distance p95 above 1.5 mm on the seen surface");
        }
    }
};

QTEST_GUILESS_MAIN(TestFootRgbdSharedPhantom)
#include "test_foot_rgbd_shared_phantom.moc"
