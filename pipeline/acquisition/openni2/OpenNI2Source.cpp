#include "acquisition/openni2/OpenNI2Source.h"

#include <OpenNI.h>

#include <cmath>
#include <vector>

#include "core/Error.h"

namespace pedis::acquisition {

namespace {
QString lastError() { return QString::fromUtf8(openni::OpenNI::getExtendedError()); }

struct Device {
    openni::Device device;
    openni::VideoStream depth, ir;
    bool hasIr = false;
    geometry::Camera camera;
};
}  // namespace

struct OpenNI2Source::Impl {
    std::vector<std::unique_ptr<Device>> devices;
};

QStringList OpenNI2Source::deviceUris() {
    QStringList uris;
    if (openni::OpenNI::initialize() != openni::STATUS_OK) return uris;
    openni::Array<openni::DeviceInfo> list;
    openni::OpenNI::enumerateDevices(&list);
    for (int i = 0; i < list.getSize(); ++i) uris << QString::fromUtf8(list[i].getUri());
    return uris;
}

OpenNI2Source::OpenNI2Source(QObject* parent) : ThreadedSource(30.0, parent), d_(std::make_unique<Impl>()) {
    if (openni::OpenNI::initialize() != openni::STATUS_OK)
        throw Error(QStringLiteral("OpenNI2 did not start (%1); check that its drivers are installed").arg(lastError()));
    openni::Array<openni::DeviceInfo> list;
    openni::OpenNI::enumerateDevices(&list);
    if (list.getSize() == 0)
        throw Error(QStringLiteral("no OpenNI2 depth camera is connected; plug one in (USB 2/3) and try again"));
    for (int i = 0; i < list.getSize(); ++i) {
        auto dev = std::make_unique<Device>();
        const QString uri = QString::fromUtf8(list[i].getUri());
        if (dev->device.open(list[i].getUri()) != openni::STATUS_OK)
            throw Error(QStringLiteral("OpenNI2 device %1 could not be opened (%2); check its USB connection")
                            .arg(uri, lastError()));
        if (dev->depth.create(dev->device, openni::SENSOR_DEPTH) != openni::STATUS_OK)
            throw Error(QStringLiteral("OpenNI2 device %1 has no depth stream (%2)").arg(uri, lastError()));
        openni::VideoMode mode = dev->depth.getVideoMode();
        mode.setPixelFormat(openni::PIXEL_FORMAT_DEPTH_1_MM);
        dev->depth.setVideoMode(mode);
        if (dev->depth.start() != openni::STATUS_OK)
            throw Error(QStringLiteral("OpenNI2 device %1: the depth stream did not start (%2)").arg(uri, lastError()));
        dev->hasIr = dev->device.hasSensor(openni::SENSOR_IR) &&
                     dev->ir.create(dev->device, openni::SENSOR_IR) == openni::STATUS_OK &&
                     dev->ir.start() == openni::STATUS_OK;
        const openni::VideoMode m = dev->depth.getVideoMode();
        const double hfov = dev->depth.getHorizontalFieldOfView() * 180.0 / M_PI;
        const double vfov = dev->depth.getVerticalFieldOfView() * 180.0 / M_PI;
        dev->camera.name = QStringLiteral("camera_%1").arg(i + 1);
        char serial[64] = {0};
        int size = sizeof(serial);
        dev->camera.serial = dev->device.getProperty(ONI_DEVICE_PROPERTY_SERIAL_NUMBER, serial, &size) == openni::STATUS_OK
                                 ? QString::fromLatin1(serial)
                                 : uri;
        dev->camera.intrinsics = geometry::Intrinsics::fromFov(m.getResolutionX(), m.getResolutionY(), hfov, vfov);
        d_->devices.push_back(std::move(dev));
    }
}

OpenNI2Source::~OpenNI2Source() {
    stop();
    for (auto& d : d_->devices) {
        d->depth.stop();
        d->depth.destroy();
        if (d->hasIr) {
            d->ir.stop();
            d->ir.destroy();
        }
        d->device.close();
    }
}

QList<geometry::Camera> OpenNI2Source::cameras() const {
    QList<geometry::Camera> out;
    for (const auto& d : d_->devices) out << d->camera;
    return out;
}

QString OpenNI2Source::description() const {
    return tr("OpenNI2 depth cameras (%1 connected)").arg(d_->devices.size());
}

Frame OpenNI2Source::produce(int cameraIndex, qint64) {
    Device& d = *d_->devices.at(std::size_t(cameraIndex));
    openni::VideoStream* streams[] = {&d.depth};
    int ready = -1;
    if (openni::OpenNI::waitForAnyStream(streams, 1, &ready, 500) != openni::STATUS_OK)
        throw Error(QStringLiteral("%1: no depth frame for 0.5 s; the device was probably disconnected")
                        .arg(d.camera.name));
    openni::VideoFrameRef depth;
    if (d.depth.readFrame(&depth) != openni::STATUS_OK || !depth.isValid())
        throw Error(QStringLiteral("%1: reading a depth frame failed (%2)").arg(d.camera.name, lastError()));
    Frame f;
    f.depth.width = depth.getWidth();
    f.depth.height = depth.getHeight();
    f.depth.pixels.resize(std::size_t(f.depth.width) * f.depth.height);
    const auto* rows = static_cast<const std::uint8_t*>(depth.getData());
    for (int v = 0; v < f.depth.height; ++v) {
        const auto* row = reinterpret_cast<const std::uint16_t*>(rows + std::size_t(v) * depth.getStrideInBytes());
        std::copy_n(row, f.depth.width, f.depth.pixels.data() + std::size_t(v) * f.depth.width);
    }
    openni::VideoFrameRef ir;
    if (d.hasIr && d.ir.readFrame(&ir) == openni::STATUS_OK && ir.isValid()) {
        f.ir.width = ir.getWidth();
        f.ir.height = ir.getHeight();
        f.ir.pixels.resize(std::size_t(f.ir.width) * f.ir.height);
        const bool gray16 = ir.getVideoMode().getPixelFormat() == openni::PIXEL_FORMAT_GRAY16;
        const auto* irRows = static_cast<const std::uint8_t*>(ir.getData());
        for (int v = 0; v < f.ir.height; ++v)
            for (int u = 0; u < f.ir.width; ++u) {
                const std::uint8_t* p = irRows + std::size_t(v) * ir.getStrideInBytes();
                f.ir.pixels[std::size_t(v) * f.ir.width + u] =
                    gray16 ? std::uint8_t(std::min<int>(255, reinterpret_cast<const std::uint16_t*>(p)[u] >> 2)) : p[u];
            }
    }
    return f;
}

}  // namespace pedis::acquisition
