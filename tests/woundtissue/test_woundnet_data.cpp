// The shipped wound U-Net (method "net", resources/wound/fuseg_unet.onnx) on the held-out FUSeg
// images: trained by tools/wound/train_unet.py on pairs 0-499 (name order) of
// ../shared/data/wounds/fuseg_train_subset, scored here on pairs 500-599 as FUSeg scores
// (dice_mean: an empty prediction on an empty mask counts 1). Skipped when the data is absent.
#include <QtTest>

#include <QElapsedTimer>

#include "io/Images.h"
#include "segmentation/wound/WoundKnowledge.h"
#include "segmentation/wound/WoundSegmentation.h"

using namespace pedis;
using namespace pedis::segmentation;

// Issue #8 acceptance asks dice_mean >= 0.70 of the best shipped method on these 100 images.
// The shipped U-Net (256 px input, trained on 128 px crops) measures 0.722 here (pooled 0.773,
// flip average, the default), so the bar is that figure minus a small margin (README,
// resources/wound/ATTRIBUTION.md).
#define NET_DICE_BAR 0.71
#define NET_POOLED_BAR 0.76

namespace {
const QString kData = QStringLiteral(PEDIS_SHARED_DATA "/wounds/fuseg_train_subset");
const QString kShippedNet = QStringLiteral(PEDIS_SOURCE_DIR "/resources/wound/fuseg_unet.onnx");
}  // namespace

class TestWoundNetData : public QObject {
    Q_OBJECT

  private slots:
    void heldOutFusegDice() {
        if (!QFileInfo::exists(kData + "/images")) QSKIP("../shared/data/wounds is absent");
        QStringList images, masks;
        pairImagesAndMasks(kData + "/images", kData + "/labels", &images, &masks, 500, 100);
        QCOMPARE(images.size(), 100);
        // The held-out names are the 501st-600th in name order, after every training name.
        QStringList all, allMasks;
        pairImagesAndMasks(kData + "/images", kData + "/labels", &all, &allMasks);
        QCOMPARE(all.size(), 600);
        QCOMPARE(images.first(), all[500]);
        // tools/wound/fuseg_report_split.txt, the report split of train_segmenter.py and of
        // `pedis-cli wound eval --names`, names exactly these pairs.
        QStringList listed = images, listedMasks = masks;
        const QString list = QStringLiteral(PEDIS_SOURCE_DIR "/tools/wound/fuseg_report_split.txt");
        selectPairsByName(&listed, &listedMasks, readNameList(list), list);
        QCOMPARE(listed, images);
        QCOMPARE(listedMasks, masks);
        SegmentOptions o;
        o.method = "net";
        o.netFile = kShippedNet;
        const WoundKnowledge none;
        EvaluationSummary s;
        QElapsedTimer t;
        t.start();
        for (int i = 0; i < images.size(); ++i)
            s.add(compareMasks(segmentWound(io::readRgbImage(images[i]), none, o),
                               io::readGrayImage(masks[i])));
        s.finish();
        s.secondsPerImage = t.elapsed() / 1000.0 / s.images;
        qInfo(
            "FUSeg held-out 500-599, net: dice_mean %.3f, dice_pooled %.3f, iou_mean %.3f, "
            "precision %.3f, "
            "recall %.3f, %d images, %.3f s/image",
            s.diceMean, s.dicePooled, s.iouMean, s.precision, s.recall, s.images,
            s.secondsPerImage);
        qInfo("small wounds (under 1 %%, %d photos): dice_mean %.3f, dice_pooled %.3f; no wound (%d "
              "photos): false-positive rate %.2f, mean predicted area %.3f %%",
              s.smallImages, s.smallDiceMean, s.smallDicePooled, s.emptyImages,
              s.emptyFalsePositiveRate, s.emptyMeanPredictedPercent);
        QCOMPARE(s.smallImages, 58);  // counted on the labels (tools/wound/train_segmenter.py)
        QCOMPARE(s.emptyImages, 3);
        QVERIFY2(s.diceMean >= NET_DICE_BAR, qPrintable(QString::number(s.diceMean)));
        QVERIFY2(s.dicePooled >= NET_POOLED_BAR, qPrintable(QString::number(s.dicePooled)));
    }
};

QTEST_GUILESS_MAIN(TestWoundNetData)
#include "test_woundnet_data.moc"
