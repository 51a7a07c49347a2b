// Wound segmentation and tissue classes on the wound simulator (pipeline/simulation/wound), whose
// sessions carry the exact outline (masks/photo_N_outline.png, 255 inside) and tissue map
// (masks/photo_N_tissue.png, Tissue values 0-4) of every photo: the knowledge is learned on three
// simulated captures and checked on two others (other seeds: other skin tones, wound shapes,
// tissue patches and camera poses).
#include <QtTest>

#include <QTemporaryDir>
#include <cmath>

#include "io/Images.h"
#include "simulation/wound/WoundSession.h"
#include "segmentation/wound/WoundKnowledge.h"
#include "segmentation/wound/WoundSegmentation.h"
#include "segmentation/wound/WoundTissue.h"

using namespace pedis;
using namespace pedis::segmentation;
namespace sw = pedis::simulation::wound;

class TestWoundTissueSim : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    WoundKnowledge knowledge_;
    QStringList testPhotos_, testOutlines_, testTissue_;
    std::vector<sw::WoundGroundTruth> truths_;

    static sw::WoundSimOptions small() {
        sw::WoundSimOptions o;
        o.imageWidthPx = 800;
        o.imageHeightPx = 600;
        o.focalPx = 600;
        o.chessboardPhotos = 10;
        return o;
    }

private slots:
    void initTestCase() {
        QVERIFY(tmp_.isValid());
        QStringList images, masks;
        for (std::uint64_t seed : {101, 102, 103, 104, 105}) {
            const QString dir = tmp_.filePath(QStringLiteral("s%1").arg(seed));
            const sw::WoundSessionResult r = sw::writeWoundSession(dir, small(), seed);
            for (int photo : {1, 2}) {
                const QString p = dir + QStringLiteral("/photos/photo_%1.jpg").arg(photo);
                const QString m = dir + QStringLiteral("/masks/photo_%1_outline.png").arg(photo);
                if (seed <= 103) {
                    images << p;
                    masks << m;
                } else {
                    testPhotos_ << p;
                    testOutlines_ << m;
                    testTissue_ << dir + QStringLiteral("/masks/photo_%1_tissue.png").arg(photo);
                    truths_.push_back(r.truth);
                }
            }
        }
        TrainOptions o;
        o.trees = 20;
        o.maxDepth = 12;
        o.samplesPerClass = 1500;
        o.workingSizePx = 400;
        QElapsedTimer t;
        t.start();
        knowledge_ = trainWoundKnowledge(images, masks, o);
        qInfo("knowledge learned from %d simulated photos in %.1f s", int(images.size()), t.elapsed() / 1000.0);
    }

    void segmentationMatchesTheOutline() {
        for (const QString method : {"forest", "knowledge", "combined"}) {
            SegmentOptions o;
            o.method = method;
            double worst = 1;
            QString line;
            for (int i = 0; i < testPhotos_.size(); ++i) {
                const io::RgbImage photo = io::readRgbImage(testPhotos_[i]);
                const io::GrayImage mask = segmentWound(photo, knowledge_, o);
                QCOMPARE(mask.width, photo.width);
                QCOMPARE(mask.height, photo.height);
                const MaskScores s = compareMasks(mask, io::readGrayImage(testOutlines_[i]));
                worst = std::min(worst, s.iou());
                line += QStringLiteral(" %1").arg(s.iou(), 0, 'f', 3);
            }
            qInfo("simulated wounds, %s: IoU per photo%s", qPrintable(method), qPrintable(line));
            // Measured: forest 0.96-0.97, knowledge 0.80-0.95, combined 0.62-0.87 (the gradient
            // zone spreads past the edge).
            const double bar = method == QLatin1String("forest") ? 0.90 : method == QLatin1String("knowledge") ? 0.70 : 0.55;
            QVERIFY2(worst > bar, qPrintable(QStringLiteral("%1: worst IoU %2").arg(method).arg(worst)));
        }
    }

    void tissueFractionsMatchTheTissueMap() {
        for (int i = 0; i < testPhotos_.size(); ++i) {
            const io::RgbImage photo = io::readRgbImage(testPhotos_[i]);
            const io::GrayImage outline = io::readGrayImage(testOutlines_[i]);
            const io::GrayImage truthMap = io::readGrayImage(testTissue_[i]);
            double truth[5] = {0, 0, 0, 0, 0}, n = 0;
            for (std::size_t p = 0; p < outline.pixels.size(); ++p)
                if (outline.pixels[p] > 127 && truthMap.pixels[p] > 0) truth[truthMap.pixels[p]] += 1, n += 1;
            for (double& t : truth) t /= n;
            // On the exact outline, and on the segmented one.
            SegmentOptions so;
            so.method = "forest";  // the forest of the knowledge learned on simulated photos
            const io::GrayImage segmented = segmentWound(photo, knowledge_, so);
            for (const io::GrayImage* mask : {&outline, &segmented}) {
                const TissueResult r = classifyTissue(photo, *mask, TissueOptions{});
                std::uint64_t agree = 0, both = 0;
                for (std::size_t p = 0; p < outline.pixels.size(); ++p)
                    if (r.labels.pixels[p] && truthMap.pixels[p]) {
                        ++both;
                        agree += r.labels.pixels[p] == truthMap.pixels[p];
                    }
                const bool exact = mask == &outline;
                qInfo("photo %d (%s outline): granulation %.3f (map %.3f), slough %.3f (%.3f), necrosis %.3f "
                      "(%.3f), other %.3f (%.3f); pixel agreement %.1f %%; WBP %s (truth %s)",
                      i, exact ? "exact" : "segmented", r.granulation, truth[1], r.slough, truth[2],
                      r.necrosis, truth[3], r.other, truth[4], 100.0 * agree / std::max<std::uint64_t>(both, 1),
                      qPrintable(r.wbp), qPrintable(truths_[std::size_t(i)].wbp_tissue));
                const double tol = exact ? 0.05 : 0.08;  // issue #8: within 5 points
                QVERIFY(std::abs(r.granulation - truth[1]) < tol);
                QVERIFY(std::abs(r.slough - truth[2]) < tol);
                QVERIFY(std::abs(r.necrosis - truth[3]) < tol);
                QVERIFY(std::abs(r.other - truth[4]) < tol);
                QCOMPARE(r.wbp, truths_[std::size_t(i)].wbp_tissue);
            }
        }
    }
};

QTEST_GUILESS_MAIN(TestWoundTissueSim)
#include "test_woundtissue_sim.moc"
