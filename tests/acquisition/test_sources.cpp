// Live sources: the simulated rig streams every camera in turn with fresh noise per frame, a
// recorded session plays back its frames, and a broken camera is reported while others go on.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "acquisition/SessionPlayback.h"
#include "simulation/sources/SimulatedSources.h"
#include "simulation/RgbdSession.h"

using namespace pedis;
using namespace pedis::acquisition;
using namespace pedis::simulation;

class TestSources : public QObject {
    Q_OBJECT
private slots:
    void simulatedRigStreamsCamerasInTurn() {
        QObject receiver;  // declared first, destroyed last: drops frames still queued to it
        SimulatedRgbdSource source(3);
        QCOMPARE(source.cameras().size(), 4);
        QList<FramePtr> frames;
        connect(&source, &FrameSource::frameReady, &receiver, [&](FramePtr f) { frames << f; });
        source.start();
        QTRY_VERIFY_WITH_TIMEOUT(frames.size() >= 8, 10000);
        source.stop();
        QVERIFY(!source.isRunning());
        for (int i = 0; i < 8; ++i) {
            QCOMPARE(frames[i]->cameraIndex, i % 4);  // one camera after another
            QCOMPARE(frames[i]->sequence, qint64(i / 4));
            QCOMPARE(frames[i]->depth.width, 640);
            QVERIFY(i == 0 || frames[i]->timestamp_us >= frames[i - 1]->timestamp_us);
        }
        QVERIFY(frames[0]->depth.pixels != frames[4]->depth.pixels);  // fresh noise per frame
    }
    void simulatedColourRigStreamsFiveCameras() {
        QObject receiver;
        SimulatedColourSource source(2);
        QCOMPARE(source.cameras().size(), 5);
        QList<FramePtr> frames;
        connect(&source, &FrameSource::frameReady, &receiver, [&](FramePtr f) { frames << f; });
        source.start();
        QTRY_VERIFY_WITH_TIMEOUT(frames.size() >= 10, 60000);
        source.stop();
        for (int i = 0; i < 10; ++i) {
            QCOMPARE(frames[i]->cameraIndex, i % 5);
            QCOMPARE(frames[i]->colour.channels, 3);
            QVERIFY(frames[i]->depth.empty());
        }
        QVERIFY(frames[0]->colour.pixels != frames[5]->colour.pixels);  // another noise frame
    }
    void playsBackARecordedSessionAndReportsABrokenCamera() {
        QTemporaryDir dir;
        simulation::RgbdSimOptions o;
        o.frames = 2;
        o.phantom.voxel_mm = 3;
        simulation::writeRgbdSession(dir.filePath("s"), o, 5);
        QFile::remove(dir.filePath("s/frames/camera_2/depth_001.png"));
        QObject receiver;
        SessionPlaybackSource source(dir.filePath("s"));
        QCOMPARE(source.framesPerCamera(), 2);
        QList<FramePtr> frames;
        QStringList failed;
        connect(&source, &FrameSource::frameReady, &receiver, [&](FramePtr f) { frames << f; });
        connect(&source, &FrameSource::cameraStateChanged, &receiver,
                [&](const QString& cam, CameraState st, const QString& msg) {
                    if (st == CameraState::Failed) failed << cam + ": " + msg;
                });
        source.start();
        QTRY_VERIFY_WITH_TIMEOUT(frames.size() >= 10, 10000);
        source.stop();
        QCOMPARE(failed.size(), 1);
        QVERIFY2(failed.first().startsWith("camera_2") && failed.first().contains("does not exist"),
                 qPrintable(failed.first()));
        int fromCamera1 = 0;
        for (const auto& f : frames) fromCamera1 += f->cameraIndex == 0;
        QVERIFY(fromCamera1 >= 3);  // the others keep streaming
        QVERIFY_THROWS_EXCEPTION(Error, SessionPlaybackSource(dir.filePath("nothing")));
    }
};

QTEST_GUILESS_MAIN(TestSources)
#include "test_sources.moc"
