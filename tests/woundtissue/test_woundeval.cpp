// The figures of `pedis-cli wound eval` (issue #21 part 2) on constructed masks whose counts are
// known: Dice over the photos with a small wound (reference under 1 % of the photo), the
// false-positive rate and mean predicted area on photos without wound, and the name-list
// selection of the report split.
#include <QtTest>

#include <QSet>
#include <QTemporaryDir>

#include "core/Error.h"
#include "io/Images.h"
#include "segmentation/wound/WoundSegmentation.h"

using namespace pedis;
using namespace pedis::segmentation;

namespace {

// A 100 x 100 mask (10 000 pixels) with the rectangle [u0, u0 + w) x [v0, v0 + h) set to 255.
io::GrayImage rect(int u0, int v0, int w, int h) {
    io::GrayImage m;
    m.width = m.height = 100;
    m.pixels.assign(10000, 0);
    for (int v = v0; v < v0 + h; ++v)
        for (int u = u0; u < u0 + w; ++u) m.pixels[std::size_t(v) * 100 + u] = 255;
    return m;
}

}  // namespace

class TestWoundEval : public QObject {
    Q_OBJECT

  private slots:
    void smallWoundsAndEmptyPhotos() {
        EvaluationSummary s;
        // 1: a large wound (25 %), predicted exactly: not small.
        s.add(compareMasks(rect(0, 0, 50, 50), rect(0, 0, 50, 50)));
        // 2: a small wound, 50 px = 0.5 %; prediction 10 x 5 shifted by 5 columns: TP 25, FP 25,
        //    FN 25 -> Dice 0.5.
        s.add(compareMasks(rect(5, 0, 10, 5), rect(0, 0, 10, 5)));
        // 3: a small wound of 90 px (0.9 %) missed entirely: Dice 0, FN 90.
        s.add(compareMasks(rect(0, 0, 0, 0), rect(0, 0, 9, 10)));
        // 4: exactly 1 % (100 px) is not under 1 %: not small. Predicted exactly.
        s.add(compareMasks(rect(0, 0, 10, 10), rect(0, 0, 10, 10)));
        // 5: no wound, nothing predicted.
        s.add(compareMasks(rect(0, 0, 0, 0), rect(0, 0, 0, 0)));
        // 6: no wound, 200 px (2 %) predicted: a false positive.
        s.add(compareMasks(rect(0, 0, 20, 10), rect(0, 0, 0, 0)));
        // 7: no wound, 1 px (0.01 %) predicted: a false positive at the default minimum (0).
        s.add(compareMasks(rect(0, 0, 1, 1), rect(0, 0, 0, 0)));
        s.finish();
        QCOMPARE(s.images, 7);
        QCOMPARE(s.smallImages, 2);
        QCOMPARE(s.smallDiceMean, (0.5 + 0.0) / 2);
        QCOMPARE(s.smallDicePooled, 2.0 * 25 / (2.0 * 25 + 25 + (25 + 90)));
        QCOMPARE(s.emptyImages, 3);
        QCOMPARE(s.emptyFalsePositiveRate, 2.0 / 3);
        QCOMPARE(s.emptyMeanPredictedPercent, (0.0 + 2.0 + 0.01) / 3);
        // The existing figures over all seven photos are unchanged by the new ones.
        QCOMPARE(s.diceMean, (1 + 0.5 + 0 + 1 + 1 + 0 + 0) / 7.0);
        QCOMPARE(s.dicePooled, 2.0 * (2500 + 25 + 100) / (2.0 * (2500 + 25 + 100) + 25 + 200 + 1 + 25 + 90));
    }

    void falsePositiveMinimumArea() {
        EvaluationSummary s;
        s.falsePositiveMinPercent = 0.05;  // 5 px of 10 000
        s.add(compareMasks(rect(0, 0, 1, 1), rect(0, 0, 0, 0)));   // 0.01 %: below, not counted
        s.add(compareMasks(rect(0, 0, 2, 3), rect(0, 0, 0, 0)));   // 0.06 %: a false positive
        s.finish();
        QCOMPARE(s.emptyImages, 2);
        QCOMPARE(s.emptyFalsePositiveRate, 0.5);
        QCOMPARE(s.emptyMeanPredictedPercent, (0.01 + 0.06) / 2);
        QCOMPARE(s.smallImages, 0);
        QCOMPARE(s.smallDicePooled, 0.0);  // none: 0 (the CLI prints null)
    }

    void namesSelectPairsInListOrder() {
        QTemporaryDir tmp;
        QStringList images, masks;
        for (const char* n : {"0011.png", "0012.png", "0630.png"}) {
            images << tmp.filePath(QStringLiteral("images/") + n);
            masks << tmp.filePath(QStringLiteral("labels/") + n);
        }
        const QString list = tmp.filePath("report.txt");
        {
            QFile f(list);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("# report split\n0630.png\n\n0011.png  # trailing comment\n");
        }
        const QStringList names = readNameList(list);
        QCOMPARE(names, (QStringList{"0630.png", "0011.png"}));
        QStringList im = images, ma = masks;
        selectPairsByName(&im, &ma, names, list);
        QCOMPARE(im, (QStringList{images[2], images[0]}));
        QCOMPARE(ma, (QStringList{masks[2], masks[0]}));
        im = images;
        ma = masks;
        try {
            selectPairsByName(&im, &ma, {"0999.png"}, list);
            QFAIL("a name without a pair was accepted");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("0999.png"), qPrintable(e.message()));
        }
        QVERIFY_THROWS_EXCEPTION(Error, readNameList(tmp.filePath("absent.txt")));
    }

    void shippedReportSplitListsHundredNamesInOrder() {
        // tools/wound/fuseg_report_split.txt: the names of pairs 500-599 (name order) of the
        // shared FUSeg subset, which train_segmenter.py never reads (test_woundnet_data checks
        // them against the data).
        const QStringList names =
            readNameList(QStringLiteral(PEDIS_SOURCE_DIR "/tools/wound/fuseg_report_split.txt"));
        QCOMPARE(names.size(), 100);
        QStringList sorted = names;
        sorted.sort();
        QCOMPARE(names, sorted);
        QCOMPARE(QSet<QString>(names.begin(), names.end()).size(), 100);
    }
};

QTEST_GUILESS_MAIN(TestWoundEval)
#include "test_woundeval.moc"
