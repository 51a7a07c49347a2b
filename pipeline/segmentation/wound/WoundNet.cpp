#include "segmentation/wound/WoundNet.h"

#include <QDateTime>
#include <QFileInfo>
#include <map>
#include <mutex>
#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

#include "segmentation/wound/CvInternal.h"
#include "segmentation/wound/WoundKnowledge.h"
#include "core/Error.h"

namespace pedis::segmentation {

struct WoundNet::Impl {
    QString path;
    mutable cv::dnn::Net net;  // forward() is not const and not re-entrant: guarded by mutex
    mutable std::mutex mutex;

    // Probability at inputPx x inputPx; with `flips`, the mean over the photo and its
    // horizontal, vertical and double flips (the network was trained on flipped photos).
    cv::Mat run(const cv::Mat& rgb, int inputPx, bool flips) const {
        cv::Mat f, small;
        rgb.convertTo(f, CV_32FC3);  // RGB 0-255, as in training
        const bool shrink = rgb.cols >= inputPx && rgb.rows >= inputPx;
        cv::resize(f, small, cv::Size(inputPx, inputPx), 0, 0,
                   shrink ? cv::INTER_AREA : cv::INTER_LINEAR);
        const std::vector<int> codes = flips ? std::vector<int>{2, 1, 0, -1} : std::vector<int>{2};
        std::vector<cv::Mat> views;  // code 2 = as is, otherwise cv::flip's code
        for (int c : codes) {
            cv::Mat v;  // a new buffer: flipping into a view of `small` would flip it too
            if (c == 2)
                v = small;
            else
                cv::flip(small, v, c);
            views.push_back(v);
        }
        cv::Mat sum = cv::Mat::zeros(inputPx, inputPx, CV_32F);
        for (std::size_t i = 0; i < views.size(); ++i) {  // batch 1: the exported graph's shape
            const cv::Mat blob = cv::dnn::blobFromImage(views[i], 1.0, cv::Size(), cv::Scalar(),
                                                        false, false, CV_32F);
            cv::Mat out;
            {
                std::lock_guard<std::mutex> lock(mutex);
                net.setInput(blob);
                out = net.forward().clone();
            }
            if (out.dims != 4 || out.size[0] != 1 || out.size[1] != 1 || out.size[2] != inputPx ||
                out.size[3] != inputPx)
                throw Error(
                    QStringLiteral("wound network '%1' does not output one %2x%2 probability map; "
                                   "give a network written by tools/wound/train_unet.py (or set "
                                   "net_input_px to the size it was trained at)")
                        .arg(path)
                        .arg(inputPx));
            const cv::Mat p(inputPx, inputPx, CV_32F, out.ptr<float>());
            cv::Mat back;
            if (codes[i] == 2)
                back = p;
            else
                cv::flip(p, back, codes[i]);
            sum += back;
        }
        return sum / double(views.size());
    }
};

WoundNet::WoundNet(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
WoundNet::~WoundNet() = default;

QString WoundNet::path() const {
    return impl_->path;
}

std::shared_ptr<const WoundNet> WoundNet::load(const QString& path) {
    if (!QFileInfo(path).isFile())
        throw Error(
            QStringLiteral("wound network file '%1' does not exist; give the ONNX file written "
                           "by tools/wound/train_unet.py (option net_file) or choose another "
                           "method")
                .arg(path));
    auto impl = std::make_unique<Impl>();
    impl->path = path;
    try {
        impl->net = cv::dnn::readNetFromONNX(QFile::encodeName(path).toStdString());
    } catch (const cv::Exception& e) {
        throw Error(
            QStringLiteral("wound network file '%1' cannot be read as an ONNX model (%2); give "
                           "the file written by tools/wound/train_unet.py")
                .arg(path, QString::fromStdString(e.msg).simplified()));
    }
    if (impl->net.empty())
        throw Error(
            QStringLiteral("wound network file '%1' holds no network; give the file written by "
                           "tools/wound/train_unet.py")
                .arg(path));
    impl->net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
    impl->net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
    return std::shared_ptr<const WoundNet>(new WoundNet(std::move(impl)));
}

std::vector<float> WoundNet::probability(const io::RgbImage& photo, int inputPx, bool flips) const {
    if (photo.empty() || photo.channels != 3)
        throw Error(QStringLiteral(
            "wound network: the photo is empty or not RGB; load a colour PNG or JPEG"));
    if (inputPx < 8 || inputPx % 8 != 0)
        throw Error(QStringLiteral("wound network: net_input_px must be a multiple of 8 (got %1)")
                        .arg(inputPx));
    cv::Mat prob;
    try {
        prob = impl_->run(detail::view(photo), inputPx, flips);
    } catch (const cv::Exception& e) {
        throw Error(
            QStringLiteral("wound network '%1' failed on a %2x%3 photo (%4); check that the "
                           "file is a network written by tools/wound/train_unet.py")
                .arg(impl_->path)
                .arg(photo.width)
                .arg(photo.height)
                .arg(QString::fromStdString(e.msg).simplified()));
    }
    cv::Mat full;
    cv::resize(prob, full, cv::Size(photo.width, photo.height), 0, 0, cv::INTER_LINEAR);
    std::vector<float> out(std::size_t(photo.width) * photo.height);
    for (int v = 0; v < full.rows; ++v)
        std::copy_n(full.ptr<float>(v), full.cols, out.data() + std::size_t(v) * full.cols);
    return out;
}

std::shared_ptr<const WoundNet> loadWoundNetCached(const QString& path) {
    return loadCachedByFile<WoundNet>(path, [](const QString& p) -> std::shared_ptr<const WoundNet> {
        return WoundNet::load(p);
    });
}

QString defaultWoundNetPath() {
    return findWoundResource(QStringLiteral("fuseg_unet.onnx"));
}

QString resolveWoundNetPath(const QString& path) {
    if (!path.isEmpty()) return path;  // WoundNet::load says when it does not exist
    const QString p = defaultWoundNetPath();
    if (p.isEmpty())
        throw Error(QStringLiteral(
            "the shipped wound network (resources/wound/fuseg_unet.onnx) was not "
            "found beside the program, in ../share/pedis or in "
            "$PEDIS_RESOURCE_DIR; set the option net_file or choose another method"));
    return p;
}

}  // namespace pedis::segmentation
