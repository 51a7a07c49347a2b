// A simulated RGB-D session on disk: complete, loadable, reproducible byte for byte, with the
// ground truth in the measurements.json schema; bad requests are refused without damage.
#include <QCryptographicHash>
#include <QDirIterator>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QtTest>

#include "core/AtomicFile.h"
#include "core/Session.h"
#include "io/Images.h"
#include "simulation/RgbdSession.h"

using namespace pedis;

static QMap<QString, QByteArray> digests(const QString& dir) {
    QMap<QString, QByteArray> out;
    QDirIterator it(dir, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString f = it.next();
        out[QDir(dir).relativeFilePath(f)] =
            QCryptographicHash::hash(readWholeFile(f), QCryptographicHash::Sha1).toHex();
    }
    return out;
}

class TestRgbdSession : public QObject {
    Q_OBJECT
private slots:
    void writesACompleteReproducibleSession() {
        QTemporaryDir a, b, c;
        simulation::RgbdSimOptions o;
        o.frames = 2;
        o.phantom.voxel_mm = 2;  // quicker; the default is 1 mm
        simulation::writeRgbdSession(a.filePath("s"), o, 11);
        simulation::writeRgbdSession(b.filePath("s"), o, 11);
        simulation::writeRgbdSession(c.filePath("s"), o, 12);
        const auto da = digests(a.filePath("s")), db = digests(b.filePath("s")), dc = digests(c.filePath("s"));
        // session, ground truth (json and the two exact foot surfaces), 2 captures x 4 cams x
        // 2 frames x 2 images
        QCOMPARE(da.size(), 1 + 3 + 2 * 4 * 2 * 2);
        QVERIFY(da.contains("ground_truth/left.ply") && da.contains("ground_truth/right.ply"));
        QCOMPARE(da, db);  // same seed: identical bytes
        QVERIFY(da["frames/camera_1/depth_000.png"] != dc["frames/camera_1/depth_000.png"]);

        const core::Session s = core::Session::load(a.filePath("s"));
        QCOMPARE(s.kind(), QString("foot-rgbd"));
        QCOMPARE(s.json()["rig"].toObject()["cameras"].toArray().size(), 4);
        const auto depth = io::readDepthPng(a.filePath("s/frames/camera_3/depth_001.png"));
        QCOMPARE(depth.width, 640);
        QCOMPARE(depth.height, 480);

        const QJsonObject gt = QJsonDocument::fromJson(readWholeFile(a.filePath("s/ground_truth.json"))).object();
        QCOMPARE(gt["units"].toString(), QString("mm"));
        for (const char* foot : {"left", "right"}) {
            const QJsonObject f = gt[foot].toObject();
            for (const char* key : {"foot_length", "foot_width", "ball_girth", "instep_girth", "short_heel_girth",
                                    "metatarsus_height", "tarsus_height", "talus_height"})
                QVERIFY2(f[key].toDouble() > 10, key);
            QCOMPARE(f["landmarks"].toObject().size() >= 8, true);
            QVERIFY(std::abs(f["foot_length"].toDouble() - 260) < 0.5);
        }
        QCOMPARE(gt["calibration"].toObject()["tower_marks"].toArray().size(), 4);
    }
    void refusesToOverwriteASession() {
        QTemporaryDir d;
        simulation::RgbdSimOptions o;
        o.frames = 1;
        o.phantom.voxel_mm = 3;
        simulation::writeRgbdSession(d.path(), o, 1);
        const QByteArray before = readWholeFile(d.filePath("session.json"));
        QVERIFY_THROWS_EXCEPTION(Error, simulation::writeRgbdSession(d.path(), o, 2));
        QCOMPARE(readWholeFile(d.filePath("session.json")), before);
    }
};

QTEST_GUILESS_MAIN(TestRgbdSession)
#include "test_rgbd_session.moc"
