// Benchmark (not a test): time of the wound network (segmentation.wound method "net", issue #21:
// under 1.5 s per 512 px photo on this 2-core machine) through segmentWound with its default
// options (the network's sidecar size and flips, clean-up included), and of one plain network
// call. Prints the network's sidecar figures, the median and worst of the runs, and the verdict.
//
//   build/tests/bench_woundnet [--net FILE.onnx] [--photo FILE.png] [--runs 5] [--no-flips]
//
// Without --net the shipped resources/wound/fuseg_unet.onnx; without --photo the first photo of
// ../shared/data/wounds/fuseg_train_subset/images, or a synthetic 512 x 512 photo when absent.
#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <algorithm>
#include <cstdio>
#include <vector>

#include "core/Error.h"
#include "io/Images.h"
#include "segmentation/wound/WoundKnowledge.h"
#include "segmentation/wound/WoundNet.h"
#include "segmentation/wound/WoundSegmentation.h"

using namespace pedis;

namespace {

// Skin with a deterministic texture and a dark-red ellipse (only when no real photo is found).
io::RgbImage syntheticPhoto(int w, int h) {
    io::RgbImage p;
    p.width = w;
    p.height = h;
    p.channels = 3;
    p.pixels.resize(std::size_t(w) * h * 3);
    for (int v = 0; v < h; ++v)
        for (int u = 0; u < w; ++u) {
            const int n = (u * 7919 + v * 104729) % 17 - 8;
            const double x = (u - 0.55 * w) / (0.18 * w), y = (v - 0.5 * h) / (0.15 * h);
            const bool ulcer = x * x + y * y < 1;
            const std::size_t i = 3 * (std::size_t(v) * w + u);
            p.pixels[i] = std::uint8_t((ulcer ? 150 : 200) + n);
            p.pixels[i + 1] = std::uint8_t((ulcer ? 30 : 150) + n);
            p.pixels[i + 2] = std::uint8_t((ulcer ? 35 : 125) + n);
        }
    return p;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    const QStringList a = app.arguments();
    const auto value = [&](const QString& key, const QString& def) {
        const int i = a.indexOf(key);
        return i >= 0 && i + 1 < a.size() ? a[i + 1] : def;
    };
    try {
        const QString netPath = segmentation::resolveWoundNetPath(value("--net", ""));
        const int runs = std::max(1, value("--runs", "5").toInt());
        QString photoPath = value("--photo", "");
        if (photoPath.isEmpty()) {
            const QDir d(QStringLiteral(PEDIS_SHARED_DATA "/wounds/fuseg_train_subset/images"));
            const QStringList names = d.entryList({"*.png"}, QDir::Files, QDir::Name);
            if (!names.isEmpty()) photoPath = d.filePath(names.first());
        }
        const io::RgbImage photo =
            photoPath.isEmpty() ? syntheticPhoto(512, 512) : io::readRgbImage(photoPath);
        std::printf("photo: %s (%d x %d)\n",
                    photoPath.isEmpty() ? "synthetic" : qPrintable(photoPath), photo.width,
                    photo.height);

        QElapsedTimer t;
        t.start();
        const auto net = segmentation::loadWoundNetCached(netPath);
        const segmentation::WoundNetInfo& info = net->info();
        std::printf(
            "network: %s, loaded in %.2f s; input %d px (%s), %d member(s) averaged in the graph, "
            "flips averaged: %s\n",
            qPrintable(netPath), t.elapsed() / 1000.0, info.inputPx,
            info.sidecarPath.isEmpty() ? "no sidecar: the 256 px default"
                                       : qPrintable("sidecar " + info.sidecarPath),
            info.members,
            info.verticalFlip ? "horizontal, vertical, both" : info.horizontalFlip ? "horizontal" : "none");

        segmentation::SegmentOptions o;  // the defaults: method net, the network's own size
        o.method = QStringLiteral("net");
        o.netFile = netPath;
        o.netFlips = !a.contains("--no-flips");
        const segmentation::WoundKnowledge none;
        // One plain network call (no flips, no clean-up), then the stage's work, `runs` times.
        std::vector<double> plain, full;
        for (int r = 0; r <= runs; ++r) {  // run 0 warms up (OpenCV allocates its buffers)
            t.restart();
            net->probability(photo, 0, false);
            const double p = t.elapsed() / 1000.0;
            t.restart();
            const io::GrayImage mask = segmentation::segmentWound(photo, none, o);
            const double f = t.elapsed() / 1000.0;
            if (r == 0) {
                std::printf("warm-up: one call %.3f s, segmentWound %.3f s\n", p, f);
                continue;
            }
            plain.push_back(p);
            full.push_back(f);
        }
        const double worst = *std::max_element(full.begin(), full.end());
        std::printf("one network call: median %.3f s over %d runs\n", median(plain), runs);
        std::printf(
            "segmentWound (net_flips %s): median %.3f s, worst %.3f s per %d x %d photo "
            "(target 1.5 s per 512 px photo: %s)\n",
            o.netFlips ? "on" : "off", median(full), worst, photo.width, photo.height,
            median(full) <= 1.5 ? "met" : "NOT met");
        return 0;
    } catch (const Error& e) {
        std::fprintf(stderr, "bench_woundnet: %s\n", qPrintable(e.message()));
        return 1;
    }
}
