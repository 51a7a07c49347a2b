#include "simulation/sources/SimulatedWoundCamera.h"

#include <opencv2/imgproc.hpp>

#include "core/Error.h"
#include "simulation/wound/WoundPhantom.h"
#include "simulation/wound/WoundPhotos.h"

namespace pedis::simulation {

namespace sw = simulation::wound;

sw::WoundSimOptions SimulatedWoundCamera::previewOptions() {
    sw::WoundSimOptions o;
    o.imageWidthPx = 800;
    o.imageHeightPx = 600;
    o.focalPx = 1000;
    return o;
}

SimulatedWoundCamera::SimulatedWoundCamera(Scene scene, std::uint64_t seed, QObject* parent)
    : SimulatedWoundCamera(scene, previewOptions(), seed, parent) {}

SimulatedWoundCamera::SimulatedWoundCamera(Scene scene, const sw::WoundSimOptions& options,
                                           std::uint64_t seed, QObject* parent)
    : acquisition::ThreadedSource(10.0, parent), scene_(scene), options_(options), seed_(seed) {
    if (const QString why = options_.validate(); !why.isEmpty())
        throw Error(QStringLiteral("simulated wound camera: %1").arg(why));
}

SimulatedWoundCamera::~SimulatedWoundCamera() {
    stop();
}

QList<geometry::Camera> SimulatedWoundCamera::cameras() const {
    geometry::Camera c = sw::phoneCamera(options_);
    c.name = QStringLiteral("wound_camera");
    return {c};
}

QString SimulatedWoundCamera::description() const {
    return scene_ == Scene::Wound ? tr("Simulated wound camera (leg with an ulcer and a marker)")
                                  : tr("Simulated wound camera (printed chessboard)");
}

int SimulatedWoundCamera::poseCount() const {
    return scene_ == Scene::Wound ? options_.photoCount : options_.chessboardPhotos;
}

void SimulatedWoundCamera::setPose(int k) {
    pose_ = std::clamp(k, 0, poseCount() - 1);
}

void SimulatedWoundCamera::setDefocus(double sigma_px) {
    defocus_ = std::max(0.0, sigma_px);
}

acquisition::Frame SimulatedWoundCamera::produce(int, qint64) {
    if (poses_.empty()) {
        if (scene_ == Scene::Wound) {
            phantom_ = std::make_unique<sw::WoundPhantom>(options_, seed_);
            poses_ = sw::woundPhotoCameras(*phantom_, seed_, options_.photoCount);
        } else {
            poses_ = sw::chessboardCameras(options_, seed_);
        }
    }
    const int k = pose_;
    auto it = rendered_.find(k);
    if (it == rendered_.end()) {
        io::RgbImage rgb =
            scene_ == Scene::Wound
                ? sw::renderWoundPhoto(*phantom_, poses_[std::size_t(k)], seed_ + 11 + k).rgb
                : sw::renderChessboardPhoto(options_, poses_[std::size_t(k)], seed_ + 12 + k);
        it = rendered_.emplace(k, std::move(rgb)).first;
    }
    acquisition::Frame f;
    f.colour = it->second;
    if (const double sigma = defocus_; sigma > 0) {
        cv::Mat m(f.colour.height, f.colour.width, CV_8UC3, f.colour.pixels.data());
        cv::GaussianBlur(m, m, cv::Size(0, 0), sigma);
    }
    return f;
}

}  // namespace pedis::simulation
