// Benchmark (not a test): learns the wound knowledge on the first 500 FUSeg images of
// ../shared/data/wounds/fuseg_train_subset (name order) and prints every method's figures on
// the other 100, as `pedis-cli wound train` and `pedis-cli wound eval` would.
//   bench_woundtissue_fuseg [--out knowledge.json] [--knowledge existing.json]
// With --knowledge the training is skipped. Figures go to stdout (README, ATTRIBUTION.md).
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTextStream>

#include "io/Images.h"
#include "segmentation/wound/WoundKnowledge.h"
#include "segmentation/wound/WoundSegmentation.h"

using namespace pedis;
using namespace pedis::segmentation;

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    const QStringList args = app.arguments();
    const auto value = [&](const QString& key) {
        const int i = int(args.indexOf(key));
        return i >= 0 && i + 1 < args.size() ? args[i + 1] : QString();
    };
    QTextStream out(stdout);
    const QString root = QStringLiteral(PEDIS_SHARED_DATA "/wounds/fuseg_train_subset");
    QStringList trainImages, trainMasks, testImages, testMasks;
    pairImagesAndMasks(root + "/images", root + "/labels", &trainImages, &trainMasks, 0, 500);
    pairImagesAndMasks(root + "/images", root + "/labels", &testImages, &testMasks, 500, 100);
    WoundKnowledge k;
    QElapsedTimer t;
    t.start();
    if (!value("--knowledge").isEmpty()) {
        k = loadWoundKnowledge(value("--knowledge"));
    } else {
        TrainOptions o;
        o.attribution = QStringLiteral(
            "Learned from images 0-499 (name order) of a 600-image subset of the FUSeg 2021 training "
            "set (Foot Ulcer Segmentation Challenge, MICCAI 2021; Wang et al.), CC BY-NC 4.0");
        core::CallbackProgress progress([&](double f, const QString& m) {
            QTextStream(stderr) << QStringLiteral("\r%1 % %2").arg(int(f * 100), 3).arg(m, -50) << Qt::flush;
        });
        k = trainWoundKnowledge(trainImages, trainMasks, o, progress);
        out << "\ntrained on " << trainImages.size() << " images in " << t.elapsed() / 1000.0 << " s\n";
        if (!value("--out").isEmpty()) saveWoundKnowledge(k, value("--out"));
    }
    if (args.contains("--tune")) {
        // The forest is trained on balanced samples, so 0.5 over-segments: the vote threshold is
        // chosen on training images 450-499 (never on the held-out ones) and stored in the file.
        QStringList tuneImages, tuneMasks;
        pairImagesAndMasks(root + "/images", root + "/labels", &tuneImages, &tuneMasks, 450, 50);
        double best = -1, bestThr = 0.5;
        for (double thr : {0.5, 0.6, 0.65, 0.7, 0.75, 0.8}) {
            SegmentOptions o;
            o.method = "forest";
            o.forestThreshold = thr;
            EvaluationSummary s;
            for (int i = 0; i < tuneImages.size(); ++i)
                s.add(compareMasks(segmentWound(io::readRgbImage(tuneImages[i]), k, o), io::readGrayImage(tuneMasks[i])));
            s.finish();
            out << QStringLiteral("tune threshold %1 on 450-499: dice_mean %2\n").arg(thr).arg(s.diceMean, 0, 'f', 3);
            out.flush();
            if (s.diceMean > best) best = s.diceMean, bestThr = thr;
        }
        k.forest.threshold = bestThr;
        out << "chosen forest threshold " << bestThr << "\n";
        if (!value("--out").isEmpty()) saveWoundKnowledge(k, value("--out"));
    }
    for (const QString method : {"net", "forest", "knowledge", "combined", "gradient"}) {
        SegmentOptions o;
        o.method = method;
        EvaluationSummary s;
        t.restart();
        for (int i = 0; i < testImages.size(); ++i)
            s.add(compareMasks(segmentWound(io::readRgbImage(testImages[i]), k, o), io::readGrayImage(testMasks[i])));
        s.finish();
        out << QStringLiteral("%1: dice_mean %2 dice_pooled %3 iou_mean %4 precision %5 recall %6 images %7 (%8 s/image)\n")
                   .arg(method, -9).arg(s.diceMean, 0, 'f', 3).arg(s.dicePooled, 0, 'f', 3).arg(s.iouMean, 0, 'f', 3)
                   .arg(s.precision, 0, 'f', 3).arg(s.recall, 0, 'f', 3).arg(s.images)
                   .arg(t.elapsed() / 1000.0 / s.images, 0, 'f', 3);
        out.flush();
    }
    return 0;
}
