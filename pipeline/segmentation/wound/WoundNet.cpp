#include "segmentation/wound/WoundNet.h"

#include <QCryptographicHash>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

#include "segmentation/wound/CvInternal.h"
#include "segmentation/wound/WoundKnowledge.h"
#include "core/Error.h"
#include "core/JsonFile.h"

namespace pedis::segmentation {

namespace {

// The sidecar FILE.json of FILE.onnx (issue #21), or the defaults of a network without one.
WoundNetInfo readSidecar(const QString& onnxPath) {
    WoundNetInfo info;
    const QFileInfo fi(onnxPath);
    const QString side = fi.dir().filePath(fi.completeBaseName() + QStringLiteral(".json"));
    const QString todo = QStringLiteral(
        "export the network again with tools/wound/train_segmenter.py --export-only (it writes "
        "FILE.onnx and FILE.json together)");
    const std::optional<QJsonObject> j = core::readJsonObjectFile(side, todo);
    if (!j) return info;
    info.sidecarPath = side;
    const auto bad = [&](const QString& what) {
        return Error(QStringLiteral("wound network sidecar '%1': %2; %3").arg(side, what, todo));
    };
    if (j->value("format").toString() != QLatin1String("pedis-wound-net"))
        throw bad(QStringLiteral("its format is not \"pedis-wound-net\""));
    if (j->value("version").toInt() != 1)
        throw bad(QStringLiteral("version %1 is not 1 (a newer Pedis wrote it?)")
                      .arg(j->value("version").toVariant().toString()));
    info.inputPx = j->value("input_px").toInt();
    info.multipleOf = j->value("multiple_of").toInt(8);
    info.members = j->value("members").toInt(1);
    if (info.multipleOf < 1 || info.multipleOf > 256 || info.inputPx < 8 || info.inputPx > 4096 ||
        info.inputPx % info.multipleOf != 0 || info.members < 1)
        throw bad(QStringLiteral("input_px %1, multiple_of %2 or members %3 is out of range")
                      .arg(info.inputPx)
                      .arg(info.multipleOf)
                      .arg(info.members));
    const QString flips = j->value("flips").toString(QStringLiteral("hv"));
    if (flips != QLatin1String("hv") && flips != QLatin1String("h") && flips != QLatin1String("none"))
        throw bad(QStringLiteral("flips \"%1\" is not hv, h or none").arg(flips));
    info.horizontalFlip = flips != QLatin1String("none");
    info.verticalFlip = flips == QLatin1String("hv");
    QFile f(onnxPath);
    if (!f.open(QIODevice::ReadOnly))
        throw Error(QStringLiteral("wound network file '%1' cannot be read (%2); check its permissions")
                        .arg(onnxPath, f.errorString()));
    QCryptographicHash hash(QCryptographicHash::Sha256);
    hash.addData(&f);
    if (QString::fromLatin1(hash.result().toHex()) != j->value("onnx_sha256").toString())
        throw bad(QStringLiteral("its onnx_sha256 is not the SHA-256 of '%1' (the sidecar belongs to "
                                 "another network)")
                      .arg(onnxPath));
    return info;
}

}  // namespace

struct WoundNet::Impl {
    QString path;
    WoundNetInfo info;
    mutable cv::dnn::Net net;  // forward() is not const and not re-entrant: guarded by mutex
    mutable std::mutex mutex;

    // Probability of the photo's pixels at the scaled size (the longer side inputPx, see the
    // header); with `flips`, the mean over the padded square and its flips the sidecar names
    // (default: horizontal, vertical and double; the network was trained on flipped photos).
    cv::Mat run(const cv::Mat& rgb, int inputPx, bool flips) const {
        cv::Mat f, small, square;
        rgb.convertTo(f, CV_32FC3);  // RGB 0-255, as in training
        const double scale = double(inputPx) / std::max(rgb.cols, rgb.rows);
        const cv::Size scaled(std::clamp(int(std::lround(rgb.cols * scale)), 1, inputPx),
                              std::clamp(int(std::lround(rgb.rows * scale)), 1, inputPx));
        cv::resize(f, small, scaled, 0, 0, scale < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
        cv::copyMakeBorder(small, square, 0, inputPx - scaled.height, 0, inputPx - scaled.width,
                           scaled.width > 1 && scaled.height > 1 ? cv::BORDER_REFLECT_101
                                                                 : cv::BORDER_REPLICATE);
        std::vector<int> codes{2};  // code 2 = as is, otherwise cv::flip's code
        if (flips && info.horizontalFlip) codes.push_back(1);
        if (flips && info.verticalFlip) codes.insert(codes.end(), {0, -1});
        cv::Mat sum = cv::Mat::zeros(inputPx, inputPx, CV_32F);
        for (int c : codes) {  // batch 1: the exported graph's shape
            cv::Mat v;  // a new buffer: flipping into a view of `square` would flip it too
            if (c == 2)
                v = square;
            else
                cv::flip(square, v, c);
            const cv::Mat blob =
                cv::dnn::blobFromImage(v, 1.0, cv::Size(), cv::Scalar(), false, false, CV_32F);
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
                                   "give a network written by tools/wound/train_segmenter.py (or "
                                   "set net_input_px to the size it was trained at)")
                        .arg(path)
                        .arg(inputPx));
            const cv::Mat p(inputPx, inputPx, CV_32F, out.ptr<float>());
            cv::Mat back;
            if (c == 2)
                back = p;
            else
                cv::flip(p, back, c);
            sum += back;
        }
        return cv::Mat(sum / double(codes.size()))(cv::Rect(0, 0, scaled.width, scaled.height)).clone();
    }
};

WoundNet::WoundNet(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
WoundNet::~WoundNet() = default;

QString WoundNet::path() const {
    return impl_->path;
}

const WoundNetInfo& WoundNet::info() const {
    return impl_->info;
}

std::shared_ptr<const WoundNet> WoundNet::load(const QString& path) {
    if (!QFileInfo(path).isFile())
        throw Error(
            QStringLiteral("wound network file '%1' does not exist; give the ONNX file written "
                           "by tools/wound/train_segmenter.py (option net_file) or choose another "
                           "method")
                .arg(path));
    auto impl = std::make_unique<Impl>();
    impl->path = path;
    impl->info = readSidecar(path);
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
    if (inputPx == 0) inputPx = impl_->info.inputPx;
    const int multiple = impl_->info.multipleOf;
    if (inputPx < 8 || inputPx % multiple != 0)
        throw Error(QStringLiteral("wound network '%1': net_input_px must be a multiple of %2 of "
                                   "at least 8 (got %3); use 0, the network's own size")
                        .arg(impl_->path)
                        .arg(multiple)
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
