#pragma once
// The wound "knowledge" of the Wound Viewer (ulcer document §1.4.1): colour occurrence
// statistics learned from labelled photos (wound vs. the rest), and optionally a learned
// per-pixel segmenter (random forest on colour and texture features, OpenCV ml) for photos where
// colour alone is not enough (issue #8 item 5).
//
//   WoundKnowledge k = trainWoundKnowledge(images, masks, TrainOptions{});  // deterministic
//   saveWoundKnowledge(k, "knowledge.json");
//   auto shared = loadWoundKnowledgeCached("knowledge.json");               // for stages
//
// File format (JSON, UTF-8), version 1:
//   {"format": "pedis-wound-knowledge", "version": 1,
//    "training": {"images": n, "wound_pixels": n, "skin_pixels": n, "image_dir": "...",
//                 "first_image": "0011.png", "last_image": "...", "seed": 1, "created": "ISO date",
//                 "attribution": "free text (data set, licence, citation)"},
//    "colour": {"bits_per_channel": 5,
//               "index": "(r >> (8-bits)) << 2*bits | (g >> (8-bits)) << bits | (b >> (8-bits))",
//               "wound_counts": "<base64 of qCompress() of 2^(3*bits) little-endian uint32>",
//               "skin_counts": "<same layout>"},
//    "forest": {"features": "pedis-wound-features-1", "working_size_px": 256, "trees": 40,
//               "max_depth": 14, "threshold": 0.5, "samples": n,
//               "model": "<base64 of qCompress()ed OpenCV RTrees YAML>"}}   (optional)
// "skin" counts every labelled pixel outside the wound mask (skin, dressing, background).
// Readers refuse other formats and newer versions with a message saying so.
#include <QByteArray>
#include <QString>
#include <QStringList>
#include <QDateTime>
#include <QFileInfo>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <memory>
#include <vector>

#include "core/Progress.h"
#include "io/Images.h"

namespace pedis::segmentation {

inline constexpr int kKnowledgeVersion = 1;

struct ColourKnowledge {
    int bitsPerChannel = 5;
    std::vector<std::uint32_t> wound, skin;  ///< 2^(3 bits) bins each
    std::uint64_t woundTotal() const;
    std::uint64_t skinTotal() const;
    int binOf(std::uint8_t r, std::uint8_t g, std::uint8_t b) const {
        const int s = 8 - bitsPerChannel;
        return ((r >> s) << (2 * bitsPerChannel)) | ((g >> s) << bitsPerChannel) | (b >> s);
    }
    /// g(I) of eq. 1.1 as a wound membership in [0, 1]: the share of the colour's (Laplace
    /// smoothed) occurrences that were wound, with the two classes weighted equally
    /// (P(wound | colour) under equal priors). 0.5 for a colour never seen.
    std::vector<float> membershipTable() const;
};

struct ForestRuntime;  // parsed OpenCV model (WoundKnowledge.cpp)

struct ForestModel {
    QString features = QStringLiteral("pedis-wound-features-1");
    int workingSizePx = 256;  ///< photos are resampled so that the longer side has this size
    int trees = 40, maxDepth = 14;
    std::uint64_t samples = 0;  ///< training pixels
    double threshold = 0.5;   ///< vote share above which a pixel is wound
    QByteArray yaml;          ///< OpenCV RTrees (regression on 0/1), YAML text, uncompressed
    bool empty() const { return yaml.isEmpty(); }
    /// The parsed model, built on first use and shared by copies (internal).
    std::shared_ptr<ForestRuntime> runtime;
};

struct TrainingInfo {
    int images = 0;
    std::uint64_t woundPixels = 0, skinPixels = 0;
    QString imageDir, firstImage, lastImage, created, attribution;
    std::uint64_t seed = 1;
};

struct WoundKnowledge {
    ColourKnowledge colour;
    ForestModel forest;
    TrainingInfo training;
};

struct TrainOptions {
    int bitsPerChannel = 5;        ///< colour bins per channel: 2^bits
    bool trainForest = true;       ///< also learn the random-forest segmenter
    int samplesPerClass = 400;     ///< forest: pixels sampled per class and image
    int trees = 40;                ///< forest size
    int maxDepth = 14;             ///< forest depth
    int workingSizePx = 256;       ///< forest: longer side of the resampled photo
    std::uint64_t seed = 1;        ///< pixel sampling and forest (deterministic)
    QString attribution;           ///< stored in the file (data set, licence, citation)
};

/// Learns the knowledge from photos and 0/255 masks of the same size (paired by position).
/// Throws pedis::Error for no images, unequal list lengths, unreadable files or size mismatches.
/// Progress per photo, the cancel polled with each report (CancelledError); the forest's
/// training is one uninterruptible OpenCV call.
WoundKnowledge trainWoundKnowledge(const QStringList& images, const QStringList& masks,
                                   const TrainOptions& options,
                                   core::Progress& progress = core::Progress::none());

/// Pairs DIR images with MASKDIR masks by file base name (any of png/jpg/jpeg/bmp/tif), sorted by
/// name; `first` and `count` (-1 = all) select a contiguous range. Throws pedis::Error when a
/// folder is missing or holds no pairs.
void pairImagesAndMasks(const QString& imageDir, const QString& maskDir, QStringList* images,
                        QStringList* masks, int first = 0, int count = -1);

QByteArray knowledgeToJson(const WoundKnowledge& knowledge);
/// Throws pedis::Error naming `origin` for a file of another format, a newer version or bad data.
WoundKnowledge knowledgeFromJson(const QByteArray& json, const QString& origin);
void saveWoundKnowledge(const WoundKnowledge& knowledge, const QString& path);  ///< atomic
WoundKnowledge loadWoundKnowledge(const QString& path);
/// Loads once per (path, modification time) and shares the result between stages and threads.
std::shared_ptr<const WoundKnowledge> loadWoundKnowledgeCached(const QString& path);

/// A shipped file of resources/wound (`fileName` without folder): searched beside the executable's
/// folder and its parents (build tree), in ../share/pedis/wound (installed), and in
/// $PEDIS_RESOURCE_DIR/wound. Returns "" when none is found.
QString findWoundResource(const QString& fileName);

/// What `load(path)` gives, kept per absolute path while the file's modification time is
/// unchanged (stages re-run without reading a large resource again). Thread-safe.
template <class T>
std::shared_ptr<const T> loadCachedByFile(const QString& path,
                                          const std::function<std::shared_ptr<const T>(const QString&)>& load) {
    static std::mutex mutex;
    static std::map<QString, std::pair<QDateTime, std::shared_ptr<const T>>> cache;
    const QFileInfo fi(path);
    const QString key = fi.absoluteFilePath();
    const QDateTime stamp = fi.lastModified();
    {
        std::lock_guard<std::mutex> lock(mutex);
        auto it = cache.find(key);
        if (it != cache.end() && it->second.first == stamp) return it->second.second;
    }
    auto loaded = load(path);
    std::lock_guard<std::mutex> lock(mutex);
    cache[key] = {stamp, loaded};
    return loaded;
}
/// The shipped knowledge file (resources/wound/fuseg_knowledge.json): searched beside the
/// executable's folder and its parents (build tree), in ../share/pedis/wound (installed), and in
/// $PEDIS_RESOURCE_DIR/wound. Returns "" when none is found.
QString defaultKnowledgePath();
/// `path`, or defaultKnowledgePath() when `path` is empty; throws pedis::Error saying where it
/// looked when there is none.
QString resolveKnowledgePath(const QString& path);

}  // namespace pedis::segmentation
