#pragma once
// OpenNI2 depth cameras (PrimeSense, Asus Xtion, Orbbec, ...) behind the FrameSource interface:
// depth in mm and IR of every connected device, one ThreadedSource loop. Compiled only when
// CMake finds libOpenNI2 (Debian libopenni2-dev); no hardware is needed to build it. OpenNI's
// headers stay in the .cpp.
#include <memory>

#include "acquisition/FrameSource.h"

namespace pedis::acquisition {

class OpenNI2Source : public ThreadedSource {
    Q_OBJECT
public:
    /// Opens every OpenNI2 device found, with its depth (1 mm) and IR streams. Throws
    /// pedis::Error saying what to check when OpenNI2 cannot start or no device is connected.
    explicit OpenNI2Source(QObject* parent = nullptr);
    ~OpenNI2Source() override;
    QList<geometry::Camera> cameras() const override;
    QString description() const override;
    /// The URIs of the connected devices (empty when none; never throws).
    static QStringList deviceUris();

protected:
    /// Waits up to 500 ms for the device's next depth frame; a device that sends none is
    /// reported disconnected (the base class marks it failed, the others go on).
    Frame produce(int cameraIndex, qint64 sequence) override;

private:
    struct Impl;
    std::unique_ptr<Impl> d_;
};

}  // namespace pedis::acquisition
