// Fusion of the RGB-D clouds with the carved hull (issue #5 part 7, line-grid document §4), on a
// simulated session where both rigs look at the same phantom feet in the same world frame:
// `pedis-cli run foot-color` fuses automatically; rgbd.fuse=false gives the hull alone. Against
// the exact phantom: surface distance (p95, max), length, width and the three girths.
#include <QtTest>

#include "FusionTestUtil.h"
#include "io/MeshIO.h"

using namespace pedis;

class TestColourFusion : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;

  private slots:
    void initTestCase() { QVERIFY(test::simulateFusionSession(tmp_.filePath("s"), 7, 30)); }

    void fusedBeatsHullAgainstGroundTruth() {
        const QString s = tmp_.filePath("s");
        QElapsedTimer t;
        t.start();
        QString log;
        QVERIFY(test::runColour(s, tmp_.filePath("fused"), {}, &log));
        const qint64 fusedMs = t.restart();
        QVERIFY2(log.contains("fused:"), qPrintable(log));
        QVERIFY(test::runColour(s, tmp_.filePath("hull"), {"rgbd.fuse=false"}, &log));
        const qint64 hullMs = t.elapsed();
        QVERIFY2(log.contains("fusion with the RGB-D clouds is off"), qPrintable(log));
        qInfo("pipeline run: fused %.1f s, hull only %.1f s", fusedMs / 1000.0, hullMs / 1000.0);

        const QJsonObject gt = test::readJsonObject(s + "/ground_truth.json");
        const QJsonObject mf = test::readJsonObject(tmp_.filePath("fused/measurements.json"));
        const QJsonObject mh = test::readJsonObject(tmp_.filePath("hull/measurements.json"));
        for (const QString foot : {QStringLiteral("left"), QStringLiteral("right")}) {
            // The output reports where the points came from and how well the depth fitted.
            const QJsonObject fu = mf.value("fusion").toObject().value(foot).toObject();
            QVERIFY2(fu.value("fused").toBool(), qPrintable(fu.value("message").toString()));
            const int depth = fu.value("points_depth").toInt(),
                      hull = fu.value("points_hull").toInt();
            qInfo(
                "%s: %d depth + %d of %d hull points; residual %.3f mm, overlap %.1f %%, "
                "correction %.2f mm / %.2f deg",
                qPrintable(foot), depth, hull, fu.value("points_hull_total").toInt(),
                fu.value("registration_residual_mm").toDouble(),
                100 * fu.value("registration_overlap").toDouble(),
                fu.value("registration_shift_mm").toDouble(),
                fu.value("registration_rotation_deg").toDouble());
            QVERIFY(depth > 1000 && hull > 500 && hull < fu.value("points_hull_total").toInt());
            QVERIFY(fu.value("registration_residual_mm").toDouble() < 1.0);
            QVERIFY(!mh.value("fusion").toObject().value(foot).toObject().value("fused").toBool());

            const geometry::TriangleMesh exact = io::readMesh(s + "/ground_truth/" + foot + ".ply");
            const test::Distances df = test::surfaceDistances(
                io::readMesh(tmp_.filePath("fused/" + foot + ".ply")), exact);
            const test::Distances dh =
                test::surfaceDistances(io::readMesh(tmp_.filePath("hull/" + foot + ".ply")), exact);
            qInfo(
                "%s surface distance to the phantom: fused p95 %.2f mm, max %.2f mm (p95 above 15 "
                "mm: %.2f); "
                "hull p95 %.2f mm, max %.2f mm (above 15 mm: %.2f)",
                qPrintable(foot), df.p95, df.max, df.p95Above, dh.p95, dh.max, dh.p95Above);
            QVERIFY2(df.p95 < dh.p95, qPrintable(foot));
            QVERIFY2(df.max < dh.max, qPrintable(foot));
            QVERIFY2(df.p95Above < dh.p95Above, qPrintable(foot));

            const QJsonObject a = mf.value(foot).toObject(), h = mh.value(foot).toObject(),
                              b = gt.value(foot).toObject();
            double girthFused = 0, girthHull = 0;
            for (const char* k :
                 {"foot_length", "foot_width", "ball_girth", "instep_girth", "short_heel_girth"}) {
                const double ef = a.value(k).toDouble() - b.value(k).toDouble();
                const double eh = h.value(k).toDouble() - b.value(k).toDouble();
                qInfo("%s %s: truth %.2f mm, fused %+.2f, hull %+.2f", qPrintable(foot), k,
                      b.value(k).toDouble(), ef, eh);
                if (QByteArray(k).endsWith("girth")) {
                    girthFused += std::abs(ef);
                    girthHull += std::abs(eh);
                    QVERIFY2(std::abs(ef) < std::abs(eh), qPrintable(foot + " " + k));
                    // The instep plane runs under the medial arch, which neither rig sees (the
                    // sole camera sees the whole footprint, the depth cameras look from above).
                    QVERIFY2(std::abs(ef) <=
                                 (QByteArray(k) == "instep_girth" ? 0.6 * std::abs(eh) : 2.0),
                             qPrintable(foot + " " + k));
                } else {
                    QVERIFY2(std::abs(ef) <= 1.5, qPrintable(foot + " " + k));
                }
            }
            QVERIFY2(girthFused < girthHull, qPrintable(foot));
        }
        // The final surfaces reprojected into every view (measurements.json "surface"), against the
        // carve stage's voxel cubes ("hull").
        for (int run = 0; run < 2; ++run) {
            const QJsonObject& m = run == 0 ? mf : mh;
            const QJsonArray iou = m.value("surface").toObject().value("iou").toArray();
            QCOMPARE(iou.size(), 5);
            qInfo("%s: surface IoU min %.4f (voxel hull %.4f)", run == 0 ? "fused" : "hull only",
                  m.value("surface").toObject().value("iou_min").toDouble(),
                  m.value("hull").toObject().value("iou_min").toDouble());
            QVERIFY(m.value("surface").toObject().value("iou_min").toDouble() >= 0.95);
        }
    }
};

QTEST_GUILESS_MAIN(TestColourFusion)
#include "test_colour_fusion.moc"
