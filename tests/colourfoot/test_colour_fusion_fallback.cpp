// The foot-color workflow when fusion cannot happen (issue #5 part 7): a session without RGB-D
// clouds runs hull-only and says so in the log; RGB-D clouds in another frame (turned 180 deg
// about the vertical: the feet swapped and heel to toe) fail the registration onto the hull,
// which the log explains, and the feet are meshed from the hull alone.
#include <QtTest>

#include "FusionTestUtil.h"
#include "core/Session.h"
#include "io/CloudIO.h"

using namespace pedis;

class TestColourFusionFallback : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;

    static void copyFolder(const QString& from, const QString& to) {
        QDir().mkpath(to);
        for (const QFileInfo& f :
             QDir(from).entryInfoList(QDir::Files | QDir::Dirs | QDir::NoDotAndDotDot)) {
            if (f.isDir())
                copyFolder(f.filePath(), to + "/" + f.fileName());
            else
                QFile::copy(f.filePath(), to + "/" + f.fileName());
        }
    }

  private slots:
    void initTestCase() { QVERIFY(test::simulateFusionSession(tmp_.filePath("s"), 3, 10)); }

    void missingCloudsRunHullOnly() {
        const QString s = tmp_.filePath("no_clouds");
        copyFolder(tmp_.filePath("s"), s);
        core::Session session = core::Session::load(s);
        session.json().remove("rgbd");
        session.save(s);
        QString log;
        QVERIFY(test::runColour(s, tmp_.filePath("out_missing"), {}, &log));
        QVERIFY2(
            log.contains("the session has no RGB-D clouds") && log.contains("visual hull only"),
            qPrintable(log));
        const QJsonObject m = test::readJsonObject(tmp_.filePath("out_missing/measurements.json"));
        for (const QString foot : {QStringLiteral("left"), QStringLiteral("right")}) {
            const QJsonObject f = m.value("fusion").toObject().value(foot).toObject();
            QVERIFY(!f.value("fused").toBool());
            QCOMPARE(f.value("points_depth").toInt(), 0);
            QVERIFY(f.value("points_hull").toInt() > 1000);
            QVERIFY(QFileInfo(tmp_.filePath("out_missing/" + foot + ".stl")).size() > 10000);
            QVERIFY(m.value(foot).toObject().value("foot_length").toDouble() > 200);
        }
    }

    void cloudsInAnotherFrameFallBack() {
        const QString s = tmp_.filePath("turned");
        copyFolder(tmp_.filePath("s"), s);
        for (const QFileInfo& f : QDir(s + "/rgbd").entryInfoList({"*.ply"})) {
            geometry::PointCloud c = io::readCloud(f.filePath());
            for (auto& p : c.points_mm) p = Eigen::Vector3f(-p.x(), p.y(), -p.z());
            for (auto& n : c.normals) n = Eigen::Vector3f(-n.x(), n.y(), -n.z());
            QVERIFY(QFile::remove(f.filePath()));
            io::writeCloud(c, f.filePath());
        }
        QString log;
        QVERIFY(test::runColour(s, tmp_.filePath("out_turned"), {}, &log));
        QVERIFY2(log.contains("do not fit the hull") && log.contains("another frame") &&
                     log.contains("visual hull only"),
                 qPrintable(log));
        const QJsonObject m = test::readJsonObject(tmp_.filePath("out_turned/measurements.json"));
        for (const QString foot : {QStringLiteral("left"), QStringLiteral("right")}) {
            const QJsonObject f = m.value("fusion").toObject().value(foot).toObject();
            qInfo("%s: %s", qPrintable(foot), qPrintable(f.value("message").toString()));
            QVERIFY(!f.value("fused").toBool());
            QCOMPARE(f.value("points_depth").toInt(), 0);
            QVERIFY(QFileInfo(tmp_.filePath("out_turned/" + foot + ".stl")).size() > 10000);
        }
    }
};

QTEST_GUILESS_MAIN(TestColourFusionFallback)
#include "test_colour_fusion_fallback.moc"
