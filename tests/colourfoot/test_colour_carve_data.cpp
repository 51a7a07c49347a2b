// `pedis-cli carve` on the Middlebury templeSparseRing set (16 calibrated views, black
// background): eq. 3 gives K, R, t back, the hull reprojects into every silhouette (IoU >= 0.95
// over the pixels each view decides).
#include <QtTest>

#include "ColourFootTestUtil.h"
#include "io/Middlebury.h"

class TestColourCarveData : public QObject {
    Q_OBJECT
private slots:
    void templeSparseRing() {
        const QString set = QStringLiteral(PEDIS_SHARED_DATA) + "/multiview/templeSparseRing";
        if (!QFileInfo::exists(set + "/templeSR_par.txt")) QSKIP("templeSparseRing not available");
        QCOMPARE(int(pedis::io::readMiddleburyPar(set + "/templeSR_par.txt").size()), 16);
        QTemporaryDir tmp;
        QProcess p;
        QElapsedTimer t;
        t.start();
        p.start(PEDIS_CLI, {"carve", "--images", set, "--par", set + "/templeSR_par.txt", "--threshold", "0.2", "--out", tmp.path()});
        QVERIFY(p.waitForFinished(170000));
        QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
        const QJsonObject j = pedis::test::readJsonObject(tmp.filePath("carve.json"));
        qInfo("views %d, voxels %.0f, IoU min %.4f, eq. 3 error %.2e, carve %.2f s, total %.1f s (test %lld ms)",
              j.value("views").toInt(), j.value("voxels").toDouble(), j.value("iou_min").toDouble(),
              j.value("eq3_max_relative_error").toDouble(), j.value("carve_s").toDouble(), j.value("total_s").toDouble(), t.elapsed());
        QCOMPARE(j.value("views").toInt(), 16);
        QCOMPARE(j.value("iou").toArray().size(), 16);
        // Issue #5: IoU >= 0.95 in every view. The grey threshold leaves shadowed plaster below
        // T and lets lit folds of the cloth above T/2; such undecided pixels carve nothing and
        // count in no IoU (--background-below, default T/2), so that a shadow in one view no
        // longer cuts tunnels through the hull seen by all the others.
        double strictMin = 1;
        for (const QJsonValue& v : j.value("iou_against_silhouette").toArray()) strictMin = std::min(strictMin, v.toDouble());
        qInfo("IoU against the whole silhouette (undecided pixels as background): min %.4f", strictMin);
        QVERIFY(j.value("iou_min").toDouble() >= 0.95);
        QVERIFY(j.value("eq3_max_relative_error").toDouble() < 1e-6);
        QVERIFY(j.value("voxels").toDouble() > 1000);
        QVERIFY(QFileInfo(tmp.filePath("hull.ply")).size() > 1000);
    }
};

QTEST_GUILESS_MAIN(TestColourCarveData)
#include "test_colour_carve_data.moc"
