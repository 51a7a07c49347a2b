#include "acquisition/RgbdCapture.h"

#include <QCoreApplication>
#include <QDir>
#include <QJsonArray>

#include "core/Error.h"
#include "core/Session.h"

namespace pedis::acquisition {

QString AveragedCapture::summary() const {
    std::size_t valid = 0;
    for (const auto& v : views)
        for (float z : v.depth_mm) valid += z > 0;
    return QCoreApplication::translate("Stages", "%1 cameras averaged, %2 valid depth pixels")
        .arg(views.size())
        .arg(valid);
}

DepthAccumulator::DepthAccumulator(geometry::Camera camera, const AverageOptions& options)
    : camera_(std::move(camera)), o_(options) {
    const std::size_t pixels = std::size_t(camera_.intrinsics.width) * camera_.intrinsics.height;
    sum_.assign(pixels, 0.0);
    irSum_.assign(pixels, 0.0);
    valid_.assign(pixels, 0);
}

void DepthAccumulator::add(const io::DepthImage& d, const io::GrayImage& ir) {
    const int w = camera_.intrinsics.width, h = camera_.intrinsics.height;
    if (d.width != w || d.height != h)
        throw Error(QStringLiteral("%1: a frame is %2 x %3 px, the camera is %4 x %5")
                        .arg(camera_.name).arg(d.width).arg(d.height).arg(w).arg(h));
    const std::size_t pixels = sum_.size();
    const bool withIr = !ir.empty() && ir.pixels.size() == pixels;
    for (std::size_t i = 0; i < pixels; ++i) {
        const double z = d.pixels[i];
        if (withIr) irSum_[i] += ir.pixels[i];
        if (z < o_.minValid_mm || z > o_.maxValid_mm) continue;  // invalid: excluded (§4.1)
        sum_[i] += z;
        ++valid_[i];
    }
    ++frames_;
}

AveragedView DepthAccumulator::finish() const {
    AveragedView view;
    view.camera = camera_;
    view.width = camera_.intrinsics.width;
    view.height = camera_.intrinsics.height;
    const int n = frames_;
    const std::size_t pixels = sum_.size();
    view.validFrames = valid_;
    view.frames = n;
    view.depth_mm.assign(pixels, 0.f);
    view.ir.assign(pixels, 0);
    std::size_t valid = 0;
    for (std::size_t i = 0; i < pixels && n > 0; ++i) {
        view.ir[i] = std::uint8_t(std::lround(irSum_[i] / n));
        if (view.validFrames[i] >= std::min(o_.minValidFrames, n)) {
            view.depth_mm[i] = float(sum_[i] / view.validFrames[i]);
            ++valid;
        }
    }
    if (valid == 0)
        throw Error(QStringLiteral("%1: every depth pixel is invalid in all %2 frames; check that "
                                   "the camera is not covered and the subject is in range")
                        .arg(camera_.name).arg(n));
    return view;
}

AveragedCapture averageCapture(const AverageOptions& o, core::Progress& progress) {
    const core::Session session = core::Session::load(o.session);
    AveragedCapture out;
    out.session = session.folder();
    const QJsonArray cams = session.json().value("rig").toObject().value("cameras").toArray();
    if (cams.isEmpty())
        throw Error(QStringLiteral("session '%1' lists no cameras; it is not an RGB-D capture").arg(o.session));
    for (int c = 0; c < cams.size(); ++c) {
        AveragedView view;
        view.camera = geometry::cameraFromJson(cams[c].toObject());
        const QDir dir(QDir(session.folder()).filePath(o.capture + "/" + view.camera.name));
        const QStringList files = dir.entryList({"depth_*.png"}, QDir::Files, QDir::Name);
        if (files.isEmpty())
            throw Error(QStringLiteral("%1: no depth frames in '%2'; capture again with this camera "
                                       "connected")
                            .arg(view.camera.name, dir.path()));
        const int n = std::min<int>(int(files.size()), o.maxFrames);
        DepthAccumulator acc(view.camera, o);
        for (int k = 0; k < n; ++k) {
            progress.throwIfCancelled();
            const QString depthPath = dir.filePath(files[k]);
            const QString irPath = dir.filePath(QString(files[k]).replace("depth_", "ir_"));
            try {
                acc.add(io::readDepthPng(depthPath),
                        QFileInfo::exists(irPath) ? io::readGrayImage(irPath) : io::GrayImage{});
            } catch (const Error& e) {
                throw Error(QStringLiteral("%1 (frame '%2')").arg(e.message(), depthPath));
            }
            progress.report((c + double(k + 1) / n) / cams.size());
        }
        view = acc.finish();
        out.views.push_back(std::move(view));
    }
    return out;
}

QString AverageFramesStage::title() const {
    return QCoreApplication::translate("Stages", "Average depth frames");
}

QString AverageFramesStage::validate() const {
    if (options_.session.isEmpty())
        return QCoreApplication::translate("Stages", "no capture: open a session or capture one");
    if (options_.minValid_mm >= options_.maxValid_mm)
        return QCoreApplication::translate("Stages", "min_valid_mm must be below max_valid_mm");
    return {};
}

std::shared_ptr<const AveragedCapture> AverageFramesStage::compute(core::StageContext& ctx) const {
    return std::make_shared<AveragedCapture>(averageCapture(options_, ctx));
}

}  // namespace pedis::acquisition
