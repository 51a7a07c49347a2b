// Wound segmentation and tissue classes on real photos (../shared/data; skipped when absent):
// - FUSeg 2021 subset (600 images, 0/255 masks; CC BY-NC 4.0, Wang et al.): the shipped
//   knowledge (resources/wound/fuseg_knowledge.json, learned on images 0-499 in name order) is
//   scored on the held-out images 500-599 as FUSeg scores (dice_mean: an empty prediction on an
//   empty mask counts 1); a knowledge learned here from a handful of photos must already work.
// - WoundTissue subset (13 photos with tissue label images; CC BY-NC-SA 4.0, Kabir et al.): the
//   tissue classes on the labelled wound pixels against the labels.
#include <QtTest>

#include <QTemporaryDir>
#include <cmath>

#include "io/Images.h"
#include "segmentation/wound/WoundKnowledge.h"
#include "segmentation/wound/WoundSegmentation.h"
#include "segmentation/wound/WoundTissue.h"

using namespace pedis;
using namespace pedis::segmentation;

// Bars just under the figures measured on this machine (report / ATTRIBUTION.md).
// Measured: forest dice_mean 0.487, pooled 0.622; tissue agreement 88.7 %, fraction error 9.0 points.
#define FOREST_DICE_BAR 0.46
#define FOREST_POOLED_BAR 0.59
#define TISSUE_AGREEMENT_BAR 0.85
#define TISSUE_FRACTION_BAR 0.11

namespace {
const QString kData = QStringLiteral(PEDIS_SHARED_DATA "/wounds");
const QString kShipped = QStringLiteral(PEDIS_SOURCE_DIR "/resources/wound/fuseg_knowledge.json");

EvaluationSummary evaluate(const WoundKnowledge& k, const SegmentOptions& o, const QStringList& images,
                           const QStringList& masks) {
    EvaluationSummary s;
    QElapsedTimer t;
    t.start();
    for (int i = 0; i < images.size(); ++i)
        s.add(compareMasks(segmentWound(io::readRgbImage(images[i]), k, o), io::readGrayImage(masks[i])));
    s.finish();
    s.secondsPerImage = t.elapsed() / 1000.0 / std::max(1, s.images);
    qInfo("FUSeg held-out, %-9s: dice_mean %.3f, dice_pooled %.3f, iou_mean %.3f, precision %.3f, recall %.3f, "
          "%d images, %.3f s/image",
          qPrintable(o.method), s.diceMean, s.dicePooled, s.iouMean, s.precision, s.recall, s.images, s.secondsPerImage);
    return s;
}
}  // namespace

class TestWoundTissueData : public QObject {
    Q_OBJECT
    QStringList heldImages_, heldMasks_;

private slots:
    void initTestCase() {
        if (!QFileInfo::exists(kData + "/fuseg_train_subset/images"))
            QSKIP("../shared/data/wounds is absent");
        pairImagesAndMasks(kData + "/fuseg_train_subset/images", kData + "/fuseg_train_subset/labels",
                           &heldImages_, &heldMasks_, 500, 100);
        QCOMPARE(heldImages_.size(), 100);
    }

    void shippedKnowledgeOnHeldOutFuseg() {
        QVERIFY2(QFileInfo::exists(kShipped), "resources/wound/fuseg_knowledge.json is missing");
        const WoundKnowledge k = loadWoundKnowledge(kShipped);
        QCOMPARE(k.training.images, 500);
        QVERIFY(k.training.lastImage < QFileInfo(heldImages_.first()).fileName());  // disjoint
        QVERIFY(!k.forest.empty());
        SegmentOptions o;
        o.method = "forest";
        const EvaluationSummary forest = evaluate(k, o, heldImages_, heldMasks_);
        o.method = "knowledge";
        const EvaluationSummary colour = evaluate(k, o, heldImages_, heldMasks_);
        o.method = "combined";
        const EvaluationSummary combined = evaluate(k, o, heldImages_, heldMasks_);
        // Issue #8 asks dice_mean >= 0.70 of the best shipped method (FUSeg's best published
        // 0.888): that is the net (test_woundnet_data). Honest bars at the forest's figures.
        QVERIFY2(forest.diceMean >= FOREST_DICE_BAR, qPrintable(QString::number(forest.diceMean)));
        QVERIFY2(forest.dicePooled >= FOREST_POOLED_BAR, qPrintable(QString::number(forest.dicePooled)));
        // The document's colour knowledge alone is far below on full-foot photos.
        QVERIFY(colour.diceMean < forest.diceMean);
        QVERIFY(combined.diceMean < forest.diceMean);
        QVERIFY(colour.dicePooled > 0.05);  // but it does find wound colour
    }

    void knowledgeFromAHandfulOfPhotos() {
        QStringList images, masks;
        pairImagesAndMasks(kData + "/fuseg_train_subset/images", kData + "/fuseg_train_subset/labels",
                           &images, &masks, 0, 30);
        TrainOptions t;
        t.trees = 10;
        t.maxDepth = 10;
        t.samplesPerClass = 300;
        QElapsedTimer timer;
        timer.start();
        const WoundKnowledge k = trainWoundKnowledge(images, masks, t);
        qInfo("knowledge from 30 FUSeg photos in %.1f s", timer.elapsed() / 1000.0);
        SegmentOptions o;
        o.method = "forest";
        const EvaluationSummary s = evaluate(k, o, heldImages_.mid(0, 30), heldMasks_.mid(0, 30));
        QVERIFY2(s.dicePooled > 0.30, qPrintable(QString::number(s.dicePooled)));
        QVERIFY2(s.diceMean > 0.33, qPrintable(QString::number(s.diceMean)));
    }

    void tissueClassesOnWoundTissueLabels() {
        const QString dir = kData + "/woundtissue_subset";
        if (!QFileInfo::exists(dir + "/images")) QSKIP("woundtissue_subset is absent");
        const QStringList names = QDir(dir + "/images").entryList({"*.png"}, QDir::Files, QDir::Name);
        QCOMPARE(names.size(), 13);
        // Label colours: red granulation, yellow slough, black necrosis, white maceration (the
        // "other" class); sky-blue tendon, cream bone and blue background are not scored.
        const auto classOf = [](int r, int g, int b) -> int {
            if (r == 255 && g == 0 && b == 0) return 1;
            if (r == 255 && g == 255 && b == 0) return 2;
            if (r == 0 && g == 0 && b == 0) return 3;
            if (r == 255 && g == 255 && b == 255) return 4;
            return 0;
        };
        std::uint64_t agree = 0, total = 0;
        double fractionError = 0;
        int wbpAgree = 0;
        std::uint64_t confusion[5][5] = {};
        for (const QString& name : names) {
            const io::RgbImage photo = io::readRgbImage(dir + "/images/" + name);
            const io::RgbImage label = io::readRgbImage(dir + "/labels/" + name);
            QCOMPARE(label.width, photo.width);
            io::GrayImage mask, truth;
            mask.width = truth.width = photo.width;
            mask.height = truth.height = photo.height;
            mask.pixels.assign(std::size_t(photo.width) * photo.height, 0);
            truth.pixels = mask.pixels;
            double tf[5] = {0, 0, 0, 0, 0}, n = 0;
            for (std::size_t p = 0; p < mask.pixels.size(); ++p) {
                const int c = classOf(label.pixels[3 * p], label.pixels[3 * p + 1], label.pixels[3 * p + 2]);
                truth.pixels[p] = std::uint8_t(c);
                mask.pixels[p] = c ? 255 : 0;
                if (c) tf[c] += 1, n += 1;
            }
            if (n == 0) continue;
            TissueOptions to;
            to.majorityFilter = false;  // score the colour classes themselves
            const TissueResult r = classifyTissue(photo, mask, to);
            std::uint64_t a = 0;
            for (std::size_t p = 0; p < mask.pixels.size(); ++p)
                if (truth.pixels[p]) {
                    a += r.labels.pixels[p] == truth.pixels[p];
                    ++confusion[truth.pixels[p]][r.labels.pixels[p]];
                }
            agree += a;
            total += std::uint64_t(n);
            const double err = (std::abs(r.granulation - tf[1] / n) + std::abs(r.slough - tf[2] / n) +
                                std::abs(r.necrosis - tf[3] / n) + std::abs(r.other - tf[4] / n)) / 4;
            fractionError += err;
            const QString truthWbp = wbpTissueScore(tf[1] / n, tf[3] / n);
            wbpAgree += truthWbp == r.wbp;
            qInfo("%s: agreement %.1f %%; granulation %.2f (label %.2f), slough %.2f (%.2f), necrosis %.2f "
                  "(%.2f), other %.2f (%.2f); WBP %s (label %s)",
                  qPrintable(name), 100.0 * a / n, r.granulation, tf[1] / n, r.slough, tf[2] / n, r.necrosis,
                  tf[3] / n, r.other, tf[4] / n, qPrintable(r.wbp), qPrintable(truthWbp));
        }
        const double agreement = double(agree) / double(total);
        fractionError /= names.size();
        qInfo("WoundTissue subset: pixel agreement %.1f %%, mean absolute fraction error %.1f points, WBP "
              "agreement %d/%d", 100 * agreement, 100 * fractionError, wbpAgree, int(names.size()));
        for (int t = 1; t <= 4; ++t)
            qInfo("  label %s -> granulation %llu, slough %llu, necrosis %llu, other %llu",
                  qPrintable(tissueClassName(TissueClass(t))), (unsigned long long)confusion[t][1],
                  (unsigned long long)confusion[t][2], (unsigned long long)confusion[t][3],
                  (unsigned long long)confusion[t][4]);
        QVERIFY2(agreement > TISSUE_AGREEMENT_BAR, qPrintable(QString::number(agreement)));
        QVERIFY2(fractionError < TISSUE_FRACTION_BAR, qPrintable(QString::number(fractionError)));
    }
};

QTEST_GUILESS_MAIN(TestWoundTissueData)
#include "test_woundtissue_data.moc"
