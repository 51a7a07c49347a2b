// The colour surface stage's two methods on one simulated capture (issue #5, part 6): Hoppe's
// surface (the document's, §2.4.3) and the RGB-D issue's Poisson path, both through
// `pedis-cli run foot-color`, against the exact phantom. A visual hull cannot see concavities
// (the arch, the hollows around the ankle), so both read high there; the figures are printed.
#include <QtTest>
#include <map>

#include "ColourFootTestUtil.h"
#include "SurfaceDistance.h"
#include "io/MeshIO.h"
#include "simulation/FootPhantom.h"

using namespace pedis;

class TestColourSurface : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;

    static bool run(const QString& session, const QString& out, const QStringList& sets) {
        QStringList args{"run", session, "--pipeline", "foot-color", "--out", out};
        for (const QString& s : sets) args << "--set" << s;
        QProcess p;
        p.start(PEDIS_CLI, args);
        if (!p.waitForFinished(200000) || p.exitCode() != 0) {
            qWarning() << "run failed:" << p.readAllStandardError();
            return false;
        }
        return true;
    }

  private slots:
    void initTestCase() { QVERIFY(test::simulateColourSession(tmp_.filePath("s"), 11)); }

    void hoppeAgainstPoisson() {
        const QString s = tmp_.filePath("s");
        QElapsedTimer t;
        t.start();
        QVERIFY(run(s, tmp_.filePath("hoppe"), {}));
        const qint64 hoppeMs = t.restart();
        QVERIFY(run(s, tmp_.filePath("poisson"),
                    {"left_mesh.method=poisson", "right_mesh.method=poisson"}));
        const qint64 poissonMs = t.elapsed();
        const measurement::FootPair exact =
            simulation::makeFootPair(simulation::FootPhantomParams{});
        const QJsonObject gt = test::readJsonObject(s + "/ground_truth.json");
        std::map<QString, std::vector<double>> p95;
        for (const QString method : {QStringLiteral("hoppe"), QStringLiteral("poisson")}) {
            const QJsonObject m =
                test::readJsonObject(tmp_.filePath(method + "/measurements.json"));
            for (const QString foot : {QStringLiteral("left"), QStringLiteral("right")}) {
                const geometry::TriangleMesh mesh =
                    io::readMesh(tmp_.filePath(method + "/" + foot + ".ply"));
                const auto [all, above] =
                    test::p95Distance(mesh, foot == "left" ? exact.left : exact.right, 12.0f);
                const QJsonObject a = m.value(foot).toObject(), b = gt.value(foot).toObject();
                QString errors;
                for (const char* k : {"foot_length", "foot_width", "ball_girth", "instep_girth",
                                      "short_heel_girth"})
                    errors += QStringLiteral(" %1 %2").arg(k).arg(
                        a.value(k).toDouble() - b.value(k).toDouble(), 0, 'f', 2);
                qInfo(
                    "%s %s: surface distance p95 %.2f mm (above 12 mm: %.2f mm), %zu triangles; "
                    "errors (mm):%s",
                    qPrintable(method), qPrintable(foot), all, above, mesh.triangles.size(),
                    qPrintable(errors));
                QVERIFY(mesh.triangles.size() > 1000);
                // The hull's own limit: five views leave wedges of excess volume around the
                // instep, the ankle and the arch (p95 about 8 mm); where the views agree it hugs
                // the foot (length and width below).
                QVERIFY2(all < 12.0 && above < 12.0, qPrintable(method + " " + foot));
                p95[method].push_back(all);
                QVERIFY2(std::abs(a.value("foot_length").toDouble() -
                                  b.value("foot_length").toDouble()) <= 1.5,
                         qPrintable(method + " " + foot));
                QVERIFY2(std::abs(a.value("foot_width").toDouble() -
                                  b.value("foot_width").toDouble()) <= 1.5,
                         qPrintable(method + " " + foot));
            }
        }
        qInfo("run times: Hoppe %lld ms, Poisson %lld ms", hoppeMs, poissonMs);
        // Both surfaces approximate the same hull: their distances agree within 2 mm.
        for (std::size_t i = 0; i < 2; ++i)
            QVERIFY(std::abs(p95["hoppe"][i] - p95["poisson"][i]) < 2.0);
    }

    void radialCalibrationThroughTheWorkflow() {
        // calibration.distortion=radial end to end: the RMS stays at most the linear one's and the
        // carve (through undistorted silhouettes) measures the same feet. The simulated lenses
        // have no distortion, but the pattern fills only the middle of each view, where k1 and k2
        // trade off: they are printed, not asserted near 0 (see the README).
        const QString s = tmp_.filePath("s"), out = tmp_.filePath("radial");
        QVERIFY(QFileInfo::exists(s + "/session.json"));
        QVERIFY(run(s, out, {"calibration.distortion=radial"}));
        const QJsonObject m = test::readJsonObject(out + "/measurements.json");
        const QJsonArray cams = m.value("calibration").toObject().value("cameras").toArray();
        QCOMPARE(cams.size(), 5);
        for (const QJsonValue& c : cams) {
            const QJsonObject o = c.toObject();
            const QJsonObject k = o.value("intrinsics").toObject();
            qInfo("%s: RMS %.3f px (linear %.3f), k1 %.5f, k2 %.5f",
                  qPrintable(o.value("name").toString()), o.value("rms_px").toDouble(),
                  o.value("rms_px_linear").toDouble(), k.value("k1").toDouble(),
                  k.value("k2").toDouble());
            QVERIFY(o.value("rms_px").toDouble() <= 0.3);
            QVERIFY(o.value("rms_px").toDouble() <= o.value("rms_px_linear").toDouble() + 0.01);
            QVERIFY(k.contains("k1") && k.contains("k2"));
        }
        const QJsonObject gt = test::readJsonObject(s + "/ground_truth.json");
        for (const QString foot : {QStringLiteral("left"), QStringLiteral("right")})
            for (const char* key : {"foot_length", "foot_width"})
                QVERIFY2(std::abs(m.value(foot).toObject().value(key).toDouble() -
                                  gt.value(foot).toObject().value(key).toDouble()) <= 1.5,
                         qPrintable(foot + " " + key));
    }
};

QTEST_GUILESS_MAIN(TestColourSurface)
#include "test_colour_surface.moc"
