#include "segmentation/wound/WoundKnowledge.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtEndian>
#include <algorithm>
#include <map>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <opencv2/ml.hpp>

#include "segmentation/wound/CvInternal.h"
#include "segmentation/wound/ForestRuntime.h"
#include "core/AtomicFile.h"
#include "core/Error.h"

namespace pedis::segmentation {

std::uint64_t ColourKnowledge::woundTotal() const {
    std::uint64_t s = 0;
    for (auto c : wound) s += c;
    return s;
}
std::uint64_t ColourKnowledge::skinTotal() const {
    std::uint64_t s = 0;
    for (auto c : skin) s += c;
    return s;
}

std::vector<float> ColourKnowledge::membershipTable() const {
    std::vector<float> t(wound.size(), 0.5f);
    const double wt = double(woundTotal()) + double(wound.size());
    const double st = double(skinTotal()) + double(skin.size());
    for (std::size_t i = 0; i < t.size(); ++i) {
        // Laplace smoothing (one count per bin and class), equal class priors.
        if (wound[i] == 0 && skin[i] == 0) continue;  // never seen: 0.5
        const double pw = (wound[i] + 1.0) / wt, ps = (skin[i] + 1.0) / st;
        t[i] = float(pw / (pw + ps));
    }
    return t;
}

// --- Forest runtime -----------------------------------------------------------------------------

std::shared_ptr<ForestRuntime> ForestRuntime::fromYaml(const QByteArray& yaml) {
    auto rt = std::make_shared<ForestRuntime>();
    cv::FileStorage fs(yaml.toStdString(), cv::FileStorage::READ | cv::FileStorage::MEMORY);
    rt->model = cv::ml::RTrees::create();
    rt->model->read(fs["model"]);
    if (!rt->model->isTrained())
        throw Error(QStringLiteral("the wound knowledge's forest model could not be read; train it "
                                   "again with 'pedis-cli wound train'"));
    return rt;
}

cv::Mat ForestRuntime::predict(const cv::Mat& features) const {
    cv::Mat out;
    std::lock_guard<std::mutex> lock(mutex);
    model->predict(features, out);
    return out;
}

namespace {

// Deterministic sampling (splitmix64), independent of the standard library's distributions.
struct SplitMix {
    std::uint64_t s;
    std::uint64_t next() {
        std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
};

// Up to k distinct elements of `v` (partial Fisher-Yates), in a deterministic order.
std::vector<int> pick(std::vector<int> v, int k, SplitMix& rng) {
    const int n = int(v.size());
    k = std::min(k, n);
    for (int i = 0; i < k; ++i) {
        const int j = i + int(rng.next() % std::uint64_t(n - i));
        std::swap(v[std::size_t(i)], v[std::size_t(j)]);
    }
    v.resize(std::size_t(k));
    return v;
}

QByteArray packCounts(const std::vector<std::uint32_t>& c) {
    QByteArray raw(int(c.size() * 4), Qt::Uninitialized);
    for (std::size_t i = 0; i < c.size(); ++i) qToLittleEndian<quint32>(c[i], raw.data() + 4 * i);
    return qCompress(raw, 9).toBase64();
}

std::vector<std::uint32_t> unpackCounts(const QJsonValue& v, std::size_t n, const QString& origin) {
    const QByteArray raw = qUncompress(QByteArray::fromBase64(v.toString().toLatin1()));
    if (raw.size() != qsizetype(n * 4))
        throw Error(QStringLiteral("%1: the colour counts are damaged (expected %2 bins); train the "
                                   "knowledge again with 'pedis-cli wound train'").arg(origin).arg(n));
    std::vector<std::uint32_t> c(n);
    for (std::size_t i = 0; i < n; ++i) c[i] = qFromLittleEndian<quint32>(raw.constData() + 4 * i);
    return c;
}

}  // namespace

void pairImagesAndMasks(const QString& imageDir, const QString& maskDir, QStringList* images,
                        QStringList* masks, int first, int count) {
    const QStringList filters = {"*.png", "*.jpg", "*.jpeg", "*.bmp", "*.tif", "*.tiff",
                                 "*.PNG", "*.JPG", "*.JPEG"};
    const QDir id(imageDir), md(maskDir);
    if (!id.exists())
        throw Error(QStringLiteral("image folder '%1' does not exist; give the folder of the photos").arg(imageDir));
    if (!md.exists())
        throw Error(QStringLiteral("mask folder '%1' does not exist; give the folder of the 0/255 masks").arg(maskDir));
    std::map<QString, QString> maskByBase;
    for (const QFileInfo& f : md.entryInfoList(filters, QDir::Files, QDir::Name))
        maskByBase.emplace(f.completeBaseName(), f.absoluteFilePath());
    QStringList im, ma;
    for (const QFileInfo& f : id.entryInfoList(filters, QDir::Files, QDir::Name)) {
        auto it = maskByBase.find(f.completeBaseName());
        if (it == maskByBase.end()) continue;
        im << f.absoluteFilePath();
        ma << it->second;
    }
    if (im.isEmpty())
        throw Error(QStringLiteral("no photo in '%1' has a mask of the same name in '%2'; masks must "
                                   "share the photos' base names").arg(imageDir, maskDir));
    first = std::clamp(first, 0, int(im.size()));
    const int n = count < 0 ? int(im.size()) - first : std::min(count, int(im.size()) - first);
    if (n <= 0)
        throw Error(QStringLiteral("the selected range (from %1) holds no photo; '%2' has %3 pairs")
                        .arg(first).arg(imageDir).arg(im.size()));
    *images = im.mid(first, n);
    *masks = ma.mid(first, n);
}

WoundKnowledge trainWoundKnowledge(const QStringList& images, const QStringList& masks,
                                   const TrainOptions& o, core::Progress& progress) {
    if (images.isEmpty())
        throw Error(QStringLiteral("wound training: no photos given; give labelled photos and masks"));
    if (images.size() != masks.size())
        throw Error(QStringLiteral("wound training: %1 photos but %2 masks; give one mask per photo")
                        .arg(images.size()).arg(masks.size()));
    if (o.bitsPerChannel < 3 || o.bitsPerChannel > 8)
        throw Error(QStringLiteral("wound training: bits per channel must be 3-8 (got %1)").arg(o.bitsPerChannel));
    const auto report = [&](double f, const QString& m) {
        progress.throwIfCancelled();
        progress.report(f, m);
    };
    WoundKnowledge k;
    k.colour.bitsPerChannel = o.bitsPerChannel;
    const std::size_t bins = std::size_t(1) << (3 * o.bitsPerChannel);
    k.colour.wound.assign(bins, 0);
    k.colour.skin.assign(bins, 0);
    const double forestShare = o.trainForest ? 0.7 : 0.0;
    // Pass 1: colour occurrences (§1.4.1: "the number of occurrences g of each single RGB color
    // in the wound area of the training set"), and of the rest for the membership.
    std::vector<cv::Mat> masksSmall;
    for (int i = 0; i < images.size(); ++i) {
        report((1 - forestShare) * 0.5 * i / images.size(), QStringLiteral("colour statistics %1/%2").arg(i + 1).arg(images.size()));
        const io::RgbImage rgb = io::readRgbImage(images[i]);
        const io::GrayImage mask = io::readGrayImage(masks[i]);
        if (rgb.width != mask.width || rgb.height != mask.height)
            throw Error(QStringLiteral("wound training: mask '%1' is %2x%3 but its photo '%4' is %5x%6; "
                                       "masks must match their photos")
                            .arg(masks[i]).arg(mask.width).arg(mask.height).arg(images[i]).arg(rgb.width).arg(rgb.height));
        for (std::size_t p = 0; p < mask.pixels.size(); ++p) {
            const int bin = k.colour.binOf(rgb.pixels[3 * p], rgb.pixels[3 * p + 1], rgb.pixels[3 * p + 2]);
            (mask.pixels[p] > 127 ? k.colour.wound : k.colour.skin)[std::size_t(bin)]++;
        }
    }
    k.training.images = int(images.size());
    k.training.woundPixels = k.colour.woundTotal();
    k.training.skinPixels = k.colour.skinTotal();
    k.training.imageDir = QFileInfo(images.first()).absolutePath();
    k.training.firstImage = QFileInfo(images.first()).fileName();
    k.training.lastImage = QFileInfo(images.last()).fileName();
    k.training.seed = o.seed;
    k.training.attribution = o.attribution;
    k.training.created = QDateTime::currentDateTimeUtc().date().toString(Qt::ISODate);
    if (k.training.woundPixels == 0)
        throw Error(QStringLiteral("wound training: no mask marks any wound pixel (255); check the masks"));
    if (!o.trainForest) {
        report(1.0, QStringLiteral("done"));
        return k;
    }
    // Pass 2: features of sampled pixels: half of the non-wound samples from a ring round the
    // wound (where the boundary is decided), the rest anywhere else.
    const std::vector<float> table = k.colour.membershipTable();
    cv::Mat samples, responses;
    SplitMix rng{o.seed};
    for (int i = 0; i < images.size(); ++i) {
        report((1 - forestShare) * (0.5 + 0.5 * i / images.size()),
               QStringLiteral("forest features %1/%2").arg(i + 1).arg(images.size()));
        const io::RgbImage rgb = io::readRgbImage(images[i]);
        const io::GrayImage mask = io::readGrayImage(masks[i]);
        const cv::Mat small = detail::toWorkingSize(detail::view(rgb), o.workingSizePx);
        cv::Mat m;
        cv::resize(detail::view(mask), m, small.size(), 0, 0, cv::INTER_AREA);
        m = m > 127;
        cv::Mat ring;
        cv::dilate(m, ring, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(25, 25)));
        ring &= ~m;
        std::vector<int> pos, near, far;
        for (int v = 0, idx = 0; v < m.rows; ++v)
            for (int u = 0; u < m.cols; ++u, ++idx)
                (m.at<std::uint8_t>(v, u) ? pos : ring.at<std::uint8_t>(v, u) ? near : far).push_back(idx);
        const int K = o.samplesPerClass;
        std::vector<int> chosen = pick(pos, K, rng);
        const std::size_t nPos = chosen.size();
        const std::vector<int> a = pick(near, K / 2, rng);
        const std::vector<int> b = pick(far, K - int(a.size()), rng);
        chosen.insert(chosen.end(), a.begin(), a.end());
        chosen.insert(chosen.end(), b.begin(), b.end());
        const cv::Mat f = detail::forestFeatures(small, table, o.bitsPerChannel);
        for (std::size_t j = 0; j < chosen.size(); ++j) {
            samples.push_back(f.row(chosen[j]));
            responses.push_back(j < nPos ? 1.0f : 0.0f);
        }
    }
    report(1 - forestShare, QStringLiteral("training the forest on %1 pixels").arg(samples.rows));
    auto rt = cv::ml::RTrees::create();
    rt->setMaxDepth(o.maxDepth);
    rt->setMinSampleCount(10);
    rt->setRegressionAccuracy(0);
    rt->setUseSurrogates(false);
    rt->setMaxCategories(2);
    rt->setActiveVarCount(0);  // sqrt of the feature count
    rt->setCalculateVarImportance(false);
    rt->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, o.trees, 0));
    cv::setRNGSeed(int(o.seed & 0x7fffffff));
    rt->train(cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, responses));
    cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    fs << "model" << "{";
    rt->write(fs);
    fs << "}";
    k.forest.yaml = QByteArray::fromStdString(fs.releaseAndGetString());
    k.forest.trees = o.trees;
    k.forest.maxDepth = o.maxDepth;
    k.forest.workingSizePx = o.workingSizePx;
    k.forest.samples = std::uint64_t(samples.rows);
    k.forest.runtime = ForestRuntime::fromYaml(k.forest.yaml);
    report(1.0, QStringLiteral("done"));
    return k;
}

QByteArray knowledgeToJson(const WoundKnowledge& k) {
    QJsonObject training{{"images", k.training.images},
                         {"wound_pixels", double(k.training.woundPixels)},
                         {"skin_pixels", double(k.training.skinPixels)},
                         {"image_dir", k.training.imageDir},
                         {"first_image", k.training.firstImage},
                         {"last_image", k.training.lastImage},
                         {"seed", double(k.training.seed)},
                         {"created", k.training.created},
                         {"attribution", k.training.attribution}};
    QJsonObject colour{{"bits_per_channel", k.colour.bitsPerChannel},
                       {"index", "(r >> (8-bits)) << 2*bits | (g >> (8-bits)) << bits | (b >> (8-bits))"},
                       {"encoding", "base64 of Qt qCompress() of little-endian uint32 counts"},
                       {"wound_counts", QString::fromLatin1(packCounts(k.colour.wound))},
                       {"skin_counts", QString::fromLatin1(packCounts(k.colour.skin))}};
    QJsonObject root{{"format", "pedis-wound-knowledge"}, {"version", kKnowledgeVersion},
                     {"training", training}, {"colour", colour}};
    if (!k.forest.empty()) {
        root.insert("forest", QJsonObject{{"features", k.forest.features},
                                          {"working_size_px", k.forest.workingSizePx},
                                          {"trees", k.forest.trees},
                                          {"max_depth", k.forest.maxDepth},
                                          {"samples", double(k.forest.samples)},
                                          {"threshold", k.forest.threshold},
                                          {"encoding", "base64 of Qt qCompress() of OpenCV RTrees YAML"},
                                          {"model", QString::fromLatin1(qCompress(k.forest.yaml, 9).toBase64())}});
    }
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

WoundKnowledge knowledgeFromJson(const QByteArray& json, const QString& origin) {
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &pe);
    if (doc.isNull() || !doc.isObject())
        throw Error(QStringLiteral("%1 is not a wound knowledge file (JSON error: %2); give a file "
                                   "written by 'pedis-cli wound train'").arg(origin, pe.errorString()));
    const QJsonObject root = doc.object();
    if (root.value("format").toString() != QLatin1String("pedis-wound-knowledge"))
        throw Error(QStringLiteral("%1 is not a wound knowledge file (format '%2'); give a file "
                                   "written by 'pedis-cli wound train'").arg(origin, root.value("format").toString()));
    const int version = root.value("version").toInt(-1);
    if (version < 1 || version > kKnowledgeVersion)
        throw Error(QStringLiteral("%1 has knowledge format version %2; this Pedis reads versions 1-%3. "
                                   "Update Pedis or train the knowledge again")
                        .arg(origin).arg(version).arg(kKnowledgeVersion));
    WoundKnowledge k;
    const QJsonObject t = root.value("training").toObject();
    k.training.images = t.value("images").toInt();
    k.training.woundPixels = std::uint64_t(t.value("wound_pixels").toDouble());
    k.training.skinPixels = std::uint64_t(t.value("skin_pixels").toDouble());
    k.training.imageDir = t.value("image_dir").toString();
    k.training.firstImage = t.value("first_image").toString();
    k.training.lastImage = t.value("last_image").toString();
    k.training.seed = std::uint64_t(t.value("seed").toDouble());
    k.training.created = t.value("created").toString();
    k.training.attribution = t.value("attribution").toString();
    const QJsonObject c = root.value("colour").toObject();
    k.colour.bitsPerChannel = c.value("bits_per_channel").toInt();
    if (k.colour.bitsPerChannel < 3 || k.colour.bitsPerChannel > 8)
        throw Error(QStringLiteral("%1: bits_per_channel %2 is outside 3-8; the file is damaged")
                        .arg(origin).arg(k.colour.bitsPerChannel));
    const std::size_t bins = std::size_t(1) << (3 * k.colour.bitsPerChannel);
    k.colour.wound = unpackCounts(c.value("wound_counts"), bins, origin);
    k.colour.skin = unpackCounts(c.value("skin_counts"), bins, origin);
    if (root.contains("forest")) {
        const QJsonObject f = root.value("forest").toObject();
        k.forest.features = f.value("features").toString();
        if (k.forest.features != QLatin1String("pedis-wound-features-1"))
            throw Error(QStringLiteral("%1: forest features '%2' are unknown to this Pedis; train the "
                                       "knowledge again").arg(origin, k.forest.features));
        k.forest.workingSizePx = f.value("working_size_px").toInt(256);
        k.forest.trees = f.value("trees").toInt();
        k.forest.maxDepth = f.value("max_depth").toInt();
        k.forest.samples = std::uint64_t(f.value("samples").toDouble());
        k.forest.threshold = f.value("threshold").toDouble(0.5);
        k.forest.yaml = qUncompress(QByteArray::fromBase64(f.value("model").toString().toLatin1()));
        if (k.forest.yaml.isEmpty())
            throw Error(QStringLiteral("%1: the forest model is damaged; train the knowledge again").arg(origin));
        k.forest.runtime = ForestRuntime::fromYaml(k.forest.yaml);
    }
    return k;
}

void saveWoundKnowledge(const WoundKnowledge& k, const QString& path) {
    writeFileAtomically(path, knowledgeToJson(k));
}

WoundKnowledge loadWoundKnowledge(const QString& path) {
    return knowledgeFromJson(readWholeFile(path), path);
}

std::shared_ptr<const WoundKnowledge> loadWoundKnowledgeCached(const QString& path) {
    return loadCachedByFile<WoundKnowledge>(path, [](const QString& p) {
        return std::make_shared<const WoundKnowledge>(loadWoundKnowledge(p));
    });
}

QString findWoundResource(const QString& fileName) {
    const QString name = QStringLiteral("wound/") + fileName;
    QStringList roots;
    const QString env = qEnvironmentVariable("PEDIS_RESOURCE_DIR");
    if (!env.isEmpty()) roots << env;
    if (QCoreApplication::instance()) {
        QDir d(QCoreApplication::applicationDirPath());
        roots << d.absoluteFilePath("../share/pedis");
        for (int up = 0; up < 5; ++up) {
            roots << d.absoluteFilePath("resources");
            if (!d.cdUp()) break;
        }
    }
    for (const QString& r : roots) {
        const QString p = QDir(r).absoluteFilePath(name);
        if (QFileInfo::exists(p)) return QDir::cleanPath(p);
    }
    return {};
}

QString defaultKnowledgePath() { return findWoundResource(QStringLiteral("fuseg_knowledge.json")); }

QString resolveKnowledgePath(const QString& path) {
    if (!path.isEmpty()) {
        if (!QFileInfo::exists(path))
            throw Error(QStringLiteral("wound knowledge file '%1' does not exist; give a file written "
                                       "by 'pedis-cli wound train'").arg(path));
        return path;
    }
    const QString p = defaultKnowledgePath();
    if (p.isEmpty())
        throw Error(QStringLiteral("the shipped wound knowledge (resources/wound/fuseg_knowledge.json) "
                                   "was not found beside the program, in ../share/pedis or in "
                                   "$PEDIS_RESOURCE_DIR; set the option knowledge_file"));
    return p;
}

}  // namespace pedis::segmentation
