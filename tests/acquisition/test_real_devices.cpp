// The real-device backends built on this machine, with no device connected (the CI machine has
// none; with one connected the checks that need its absence are skipped): opening the OpenNI2
// depth cameras fails with a message saying what to do, and the webcam source lists no camera,
// does not start and stays usable.
#include <QGuiApplication>
#include <QtTest>

#include "core/Error.h"
#ifdef PEDIS_HAVE_OPENNI2
#include "acquisition/openni2/OpenNI2Source.h"
#endif
#ifdef PEDIS_HAVE_QT_MULTIMEDIA
#include "devices/WebcamSource.h"
#endif

using namespace pedis;

class TestRealDevices : public QObject {
    Q_OBJECT
  private slots:
    void openni2WithoutDeviceSaysWhatToDo() {
#ifndef PEDIS_HAVE_OPENNI2
        QSKIP("built without OpenNI2 (libopenni2-dev not found at configure time)");
#else
        if (!acquisition::OpenNI2Source::deviceUris().isEmpty())
            QSKIP("an OpenNI2 device is connected");
        try {
            acquisition::OpenNI2Source source;
            QFAIL("opening OpenNI2 with no device connected did not fail");
        } catch (const Error& e) {
            // Either the drivers did not load or none is connected; both say what to do.
            QVERIFY2(e.message().contains("no OpenNI2 depth camera is connected; plug one in") ||
                         e.message().contains("check that its drivers are installed"),
                     qPrintable(e.message()));
        }
#endif
    }

    void webcamsWithoutDeviceDoNotStart() {
#ifndef PEDIS_HAVE_QT_MULTIMEDIA
        QSKIP("built without Qt Multimedia");
#else
        if (app::WebcamSource::available() > 0) QSKIP("a webcam is connected");
        app::WebcamSource source;
        QVERIFY(source.cameras().isEmpty());
        QVERIFY(source.description().contains("0 connected"));
        source.start();
        QVERIFY(!source.isRunning());
        source.stop();
        QVERIFY(!source.isRunning());
#endif
    }
};

int main(int argc, char** argv) {
    QGuiApplication app(argc, argv);  // Qt Multimedia lists devices from a GUI application
    TestRealDevices t;
    return QTest::qExec(&t, argc, argv);
}

#include "test_real_devices.moc"
