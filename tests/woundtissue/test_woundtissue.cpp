// Wound segmentation (ulcer document §1.4.1, eq. 1.1 and the gradient method) and tissue
// classes on synthetic photos with exact masks: the knowledge learned from labelled photos, its
// file format, eq. 1.1's neighbourhood count and thresholds, the gradient seeds and the matrix C,
// the learned forest, the clean-up, the tissue colours, fractions and WBP score, and the stages.
#include <QtTest>

#include <QSet>
#include <QTemporaryDir>
#include <cmath>

#include "core/Error.h"
#include "core/Pipeline.h"
#include "io/Images.h"
#include "segmentation/wound/WoundKnowledge.h"
#include "segmentation/wound/WoundSegmentation.h"
#include "segmentation/wound/WoundTissue.h"

using namespace pedis;
using namespace pedis::segmentation;

namespace {

std::uint64_t mix(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

struct Synthetic {
    io::RgbImage photo;
    io::GrayImage mask;   ///< 255 inside the wound
    io::GrayImage tissue; ///< TissueClass values
};

// Skin with noise and a shading ramp; an elliptic wound of red granulation with a yellow slough
// patch and a black necrosis patch; a white "maceration" crescent at the rim.
Synthetic makeSynthetic(std::uint64_t seed, int w = 160, int h = 120) {
    Synthetic s;
    s.photo.width = s.mask.width = s.tissue.width = w;
    s.photo.height = s.mask.height = s.tissue.height = h;
    s.photo.channels = 3;
    s.photo.pixels.resize(std::size_t(w) * h * 3);
    s.mask.pixels.assign(std::size_t(w) * h, 0);
    s.tissue.pixels.assign(std::size_t(w) * h, 0);
    const double cx = w * (0.45 + 0.1 * (mix(seed) % 100) / 100.0), cy = h * 0.5;
    const double ax = w * 0.22, ay = h * 0.25;
    for (int v = 0; v < h; ++v)
        for (int u = 0; u < w; ++u) {
            const std::uint64_t r = mix(seed * 1000003 + std::uint64_t(v) * w + u);
            const double n = double(r % 21) - 10;  // +-10 DN noise
            const double shade = 0.9 + 0.2 * u / w;
            double R = 205 * shade, G = 160 * shade, B = 130 * shade;  // skin
            const double x = (u - cx) / ax, y = (v - cy) / ay, q = x * x + y * y;
            TissueClass t = TissueClass::None;
            if (q < 1) {
                t = TissueClass::Granulation;
                R = 175, G = 45, B = 50;
                if (x > 0.2 && y < -0.1) t = TissueClass::Slough, R = 215, G = 180, B = 95;
                else if (x < -0.3 && y > 0.0) t = TissueClass::Necrosis, R = 45, G = 32, B = 30;
                else if (q > 0.8 && y > 0.6) t = TissueClass::Other, R = 228, G = 220, B = 210;
            }
            const std::size_t i = std::size_t(v) * w + u;
            s.photo.pixels[3 * i] = std::uint8_t(std::clamp(R + n, 0.0, 255.0));
            s.photo.pixels[3 * i + 1] = std::uint8_t(std::clamp(G + n, 0.0, 255.0));
            s.photo.pixels[3 * i + 2] = std::uint8_t(std::clamp(B + n, 0.0, 255.0));
            s.mask.pixels[i] = t == TissueClass::None ? 0 : 255;
            s.tissue.pixels[i] = std::uint8_t(t);
        }
    return s;
}

}  // namespace

class TestWoundTissue : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    QStringList images_, masks_;
    WoundKnowledge knowledge_;

private slots:
    void initTestCase() {
        QVERIFY(tmp_.isValid());
        QDir().mkpath(tmp_.filePath("img"));
        QDir().mkpath(tmp_.filePath("mask"));
        for (int i = 0; i < 4; ++i) {
            const Synthetic s = makeSynthetic(100 + i);
            const QString name = QStringLiteral("s%1.png").arg(i);
            io::writePng(tmp_.filePath("img/" + name), s.photo);
            io::writePng(tmp_.filePath("mask/" + name), s.mask);
        }
        pairImagesAndMasks(tmp_.filePath("img"), tmp_.filePath("mask"), &images_, &masks_);
        QCOMPARE(images_.size(), 4);
        TrainOptions o;
        o.trees = 8;
        o.maxDepth = 8;
        o.samplesPerClass = 200;
        o.workingSizePx = 160;
        knowledge_ = trainWoundKnowledge(images_, masks_, o);
    }

    void colourOccurrencesAreCounted() {
        // Every labelled pixel is counted once, in its class.
        std::uint64_t wound = 0, all = 0;
        for (const QString& m : masks_) {
            const io::GrayImage g = io::readGrayImage(m);
            for (auto p : g.pixels) wound += p > 127;
            all += g.pixels.size();
        }
        QCOMPARE(knowledge_.colour.woundTotal(), wound);
        QCOMPARE(knowledge_.colour.woundTotal() + knowledge_.colour.skinTotal(), all);
        const auto table = knowledge_.colour.membershipTable();
        QVERIFY(table[std::size_t(knowledge_.colour.binOf(175, 45, 50))] > 0.9f);   // granulation red
        QVERIFY(table[std::size_t(knowledge_.colour.binOf(205, 160, 130))] < 0.1f); // skin
        QCOMPARE(table[std::size_t(knowledge_.colour.binOf(0, 255, 0))], 0.5f);     // never seen
    }

    void knowledgeMethodFindsTheWound() {
        const Synthetic s = makeSynthetic(7);
        SegmentOptions o;
        o.method = "knowledge";
        const MaskScores k = compareMasks(segmentWound(s.photo, knowledge_, o), s.mask);
        qInfo("knowledge (eq. 1.1) on a synthetic photo: IoU %.3f, Dice %.3f", k.iou(), k.dice());
        QVERIFY2(k.iou() > 0.9, qPrintable(QString::number(k.iou())));
        o.method = "forest";
        const MaskScores f = compareMasks(segmentWound(s.photo, knowledge_, o), s.mask);
        qInfo("forest on a synthetic photo: IoU %.3f", f.iou());
        QVERIFY2(f.iou() > 0.85, qPrintable(QString::number(f.iou())));
        o.method = "combined";
        const MaskScores c = compareMasks(segmentWound(s.photo, knowledge_, o), s.mask);
        qInfo("combined on a synthetic photo: IoU %.3f", c.iou());
        QVERIFY(c.iou() > 0.85);
    }

    void equationOneOneCountsTheNeighbourhood() {
        // Isolated wound-coloured pixels (fewer than rho in any N x N window) are rejected; a
        // block of them is kept, shrunk by the window as eq. 1.1 prescribes.
        io::RgbImage photo;
        photo.width = 60;
        photo.height = 40;
        photo.channels = 3;
        photo.pixels.resize(60 * 40 * 3);
        for (int v = 0; v < 40; ++v)
            for (int u = 0; u < 60; ++u) {
                const bool block = u >= 30 && u < 50 && v >= 10 && v < 30;
                const bool speck = u < 25 && (u % 4 == 0) && (v % 4 == 0);
                const std::uint8_t* c = block || speck ? (const std::uint8_t[]){175, 45, 50}
                                                       : (const std::uint8_t[]){205, 160, 130};
                for (int k = 0; k < 3; ++k) photo.pixels[(std::size_t(v) * 60 + u) * 3 + k] = c[k];
            }
        SegmentOptions o;  // N = 5, rho = 12
        const SegmentationMaps m = documentMaps(photo, knowledge_, o);
        int specks = 0, cells = 0;
        for (int v = 0; v < 40; ++v)
            for (int u = 0; u < 25; ++u) {
                specks += m.knowledge.at(u, v) > 0;
                cells += m.cells.at(u, v) > 0;
            }
        QVERIFY(cells > 20);    // the cells see them ...
        QCOMPARE(specks, 0);    // ... the automaton threshold rejects them
        // Inside the block every 5x5 window is full (25 > 12); at the block's corner a window
        // holds 9 (<= 12): rejected; one pixel outside an edge, 10 (<= 12): rejected; on the
        // edge 15 (> 12): kept.
        QVERIFY(m.knowledge.at(40, 20) > 0);
        QCOMPARE(int(m.knowledge.at(30, 10)), 0);
        QVERIFY(m.knowledge.at(30, 20) > 0);
        QCOMPARE(int(m.knowledge.at(29, 20)), 0);
        o.rho = 24;  // only full windows
        const SegmentationMaps strict = documentMaps(photo, knowledge_, o);
        QCOMPARE(int(strict.knowledge.at(30, 20)), 0);
        QVERIFY(strict.knowledge.at(32, 20) > 0);
        o.rho = 25;
        QVERIFY(!o.validate().isEmpty());  // rho must stay below N^2
    }

    void gradientMethodSeedsTheEdges() {
        // A flat red disc on flat skin: the only gradients are at the disc's edge, so every seed
        // (normalised gradient > 0.75) lies within 2 px of it, and the weighted, averaged and
        // filled seeds cover the disc.
        io::RgbImage photo;
        photo.width = photo.height = 100;
        photo.channels = 3;
        photo.pixels.resize(100 * 100 * 3);
        io::GrayImage truth;
        truth.width = truth.height = 100;
        truth.pixels.assign(100 * 100, 0);
        for (int v = 0; v < 100; ++v)
            for (int u = 0; u < 100; ++u) {
                const bool in = std::hypot(u - 50.0, v - 50.0) < 25;
                const std::uint8_t c[3] = {std::uint8_t(in ? 175 : 205), std::uint8_t(in ? 45 : 160),
                                           std::uint8_t(in ? 50 : 130)};
                for (int k = 0; k < 3; ++k) photo.pixels[(std::size_t(v) * 100 + u) * 3 + k] = c[k];
                truth.pixels[std::size_t(v) * 100 + u] = in ? 255 : 0;
            }
        SegmentOptions o;
        o.method = "gradient";
        const SegmentationMaps m = documentMaps(photo, knowledge_, o);
        int seeds = 0, far = 0;
        for (int v = 0; v < 100; ++v)
            for (int u = 0; u < 100; ++u)
                if (m.seeds.at(u, v)) {
                    ++seeds;
                    far += std::abs(std::hypot(u - 50.0, v - 50.0) - 25) > 2.5;
                }
        QVERIFY(seeds > 50);
        QCOMPARE(far, 0);
        const MaskScores s = compareMasks(segmentWound(photo, knowledge_, o), truth);
        // The averaging spreads the edge zone outwards by about half its window: the disc is
        // covered, with a margin round it.
        const double recall = double(s.tp) / double(s.tp + s.fn);
        qInfo("gradient method on a flat disc: IoU %.3f, recall %.3f", s.iou(), recall);
        QVERIFY2(recall > 0.98, qPrintable(QString::number(recall)));
        QVERIFY2(s.iou() > 0.65, qPrintable(QString::number(s.iou())));
    }

    void cleanUpDropsSmallComponents() {
        Synthetic s = makeSynthetic(9);
        // A small red blot far from the wound (20 px < 0.15 % of 19200 px = 29 px) is dropped.
        for (int v = 5; v < 9; ++v)
            for (int u = 5; u < 10; ++u)
                for (int k = 0; k < 3; ++k) s.photo.pixels[(std::size_t(v) * 160 + u) * 3 + k] = k ? 45 : 175;
        SegmentOptions o;
        o.method = "knowledge";
        o.neighbourhoodN = 1;
        o.rho = 0;
        o.openRadiusPx = 0;
        io::GrayImage m = segmentWound(s.photo, knowledge_, o);
        QCOMPARE(int(m.at(7, 7)), 0);
        o.minAreaPercent = 0;
        m = segmentWound(s.photo, knowledge_, o);
        QCOMPARE(int(m.at(7, 7)), 255);
    }

    void knowledgeFileRoundTrips() {
        const QString path = tmp_.filePath("k.json");
        saveWoundKnowledge(knowledge_, path);
        const WoundKnowledge back = loadWoundKnowledge(path);
        QCOMPARE(back.colour.wound, knowledge_.colour.wound);
        QCOMPARE(back.colour.skin, knowledge_.colour.skin);
        QCOMPARE(back.training.images, 4);
        QCOMPARE(back.forest.trees, 8);
        const Synthetic s = makeSynthetic(8);
        SegmentOptions o;
        o.method = "forest";
        QCOMPARE(segmentWound(s.photo, back, o).pixels, segmentWound(s.photo, knowledge_, o).pixels);
        // Deterministic training: the same photos give the same file.
        TrainOptions t;
        t.trees = 8;
        t.maxDepth = 8;
        t.samplesPerClass = 200;
        t.workingSizePx = 160;
        QCOMPARE(knowledgeToJson(trainWoundKnowledge(images_, masks_, t)), knowledgeToJson(knowledge_));
    }

    void badKnowledgeFilesAreRefused() {
        const auto refuses = [](const QByteArray& json, const char* what) {
            try {
                knowledgeFromJson(json, "test.json");
            } catch (const Error& e) {
                QVERIFY2(e.message().contains(what), qPrintable(e.message()));
                return;
            }
            QFAIL("accepted");
        };
        refuses("not json", "not a wound knowledge file");
        refuses(R"({"format":"something-else","version":1})", "format 'something-else'");
        refuses(R"({"format":"pedis-wound-knowledge","version":99})", "version 99");
        refuses(R"({"format":"pedis-wound-knowledge","version":1,"colour":{"bits_per_channel":5,"wound_counts":"AAAA"}})",
                "damaged");
        // A file without the forest cannot run the forest method, and says what to do.
        WoundKnowledge colourOnly = knowledge_;
        colourOnly.forest = {};
        SegmentOptions o;
        o.method = "forest";
        QVERIFY_THROWS_EXCEPTION(Error, segmentWound(makeSynthetic(1).photo, colourOnly, o));
        QVERIFY_THROWS_EXCEPTION(Error, resolveKnowledgePath(tmp_.filePath("missing.json")));
        QVERIFY_THROWS_EXCEPTION(Error, trainWoundKnowledge(images_, masks_.mid(1), TrainOptions{}));
    }

    void tissueColoursFractionsAndScore() {
        const Synthetic s = makeSynthetic(21);
        const TissueResult r = classifyTissue(s.photo, s.mask, TissueOptions{});
        std::uint64_t agree = 0, n = 0;
        double truth[5] = {0, 0, 0, 0, 0};
        for (std::size_t i = 0; i < s.mask.pixels.size(); ++i) {
            if (!s.mask.pixels[i]) {
                QCOMPARE(int(r.labels.pixels[i]), 0);
                continue;
            }
            ++n;
            truth[s.tissue.pixels[i]] += 1;
            agree += r.labels.pixels[i] == s.tissue.pixels[i];
        }
        qInfo("synthetic tissue: %.1f %% of wound pixels agree; granulation %.3f (true %.3f), slough %.3f "
              "(%.3f), necrosis %.3f (%.3f), other %.3f (%.3f)",
              100.0 * agree / n, r.granulation, truth[1] / n, r.slough, truth[2] / n, r.necrosis,
              truth[3] / n, r.other, truth[4] / n);
        QVERIFY(double(agree) / n > 0.97);
        QVERIFY(std::abs(r.granulation - truth[1] / n) < 0.02);
        QVERIFY(std::abs(r.slough - truth[2] / n) < 0.02);
        QVERIFY(std::abs(r.necrosis - truth[3] / n) < 0.02);
        QVERIFY(std::abs(r.other - truth[4] / n) < 0.02);
        QCOMPARE(r.granulation + r.slough + r.necrosis + r.other, 1.0);
        QCOMPARE(r.wbp, QString("D"));  // necrosis present
        QCOMPARE(r.woundPixels, n);
        // WBP rules (domain.md).
        QCOMPARE(wbpTissueScore(1.0, 0.0), QString("A"));
        QCOMPARE(wbpTissueScore(0.7, 0.0), QString("B"));
        QCOMPARE(wbpTissueScore(0.3, 0.0), QString("C"));
        QCOMPARE(wbpTissueScore(0.9, 0.05), QString("D"));
        QCOMPARE(wbpTissueScore(0.9, 0.005), QString("B"));  // a few dark pixels are not necrosis
        QCOMPARE(exudateScoreText(2), QString("partially controlled"));
        // An empty mask gives no score; a mask of another size is refused.
        io::GrayImage empty = s.mask;
        std::fill(empty.pixels.begin(), empty.pixels.end(), 0);
        QVERIFY(classifyTissue(s.photo, empty, TissueOptions{}).wbp.isEmpty());
        empty.width = 10;
        QVERIFY_THROWS_EXCEPTION(Error, classifyTissue(s.photo, empty, TissueOptions{}));
    }

    void tissueClassTableHasFourDistinctClasses() {
        // The one table read by the review, the PDF report and wound_tissue.png.
        const auto classes = tissueClasses();
        QCOMPARE(int(classes.size()), 4);
        QSet<QString> keys, names, colours;
        for (std::size_t i = 0; i < classes.size(); ++i) {
            const TissueClassInfo& c = classes[i];
            QCOMPARE(int(c.cls), int(i) + 1);  // label order: the label values 1-4
            QVERIFY(tissueClassInfo(c.cls) == &c);
            QCOMPARE(tissueClassName(c.cls), QString::fromLatin1(c.key));
            keys.insert(QString::fromLatin1(c.key));
            names.insert(QString::fromUtf8(c.name));
            colours.insert(QStringLiteral("%1,%2,%3").arg(c.r).arg(c.g).arg(c.b));
        }
        QVERIFY(keys == (QSet<QString>{"granulation", "slough", "necrosis", "other"}));
        QCOMPARE(names.size(), 4);
        QCOMPARE(colours.size(), 4);
        QVERIFY(tissueClassInfo(TissueClass::None) == nullptr);
        QCOMPARE(tissueClassName(TissueClass::None), QString("none"));
        // Other is white, as its name says.
        const TissueClassInfo* other = tissueClassInfo(TissueClass::Other);
        QVERIFY(other && other->r > 240 && other->g > 240 && other->b > 240);

        // The colour map: transparent outside the wound, the table's colours inside.
        io::GrayImage labels;
        labels.width = 5;
        labels.height = 1;
        labels.pixels = {0, 1, 2, 3, 4};
        const io::RgbaImage map = tissueColourMap(labels);
        QCOMPARE(map.width, 5);
        QCOMPARE(map.height, 1);
        QCOMPARE(map.channels, 4);
        QCOMPARE(int(map.at(0, 0, 3)), 0);
        for (int u = 1; u < 5; ++u) {
            const TissueClassInfo* c = tissueClassInfo(TissueClass(u));
            QVERIFY(c);
            QCOMPARE(int(map.at(u, 0, 0)), int(c->r));
            QCOMPARE(int(map.at(u, 0, 1)), int(c->g));
            QCOMPARE(int(map.at(u, 0, 2)), int(c->b));
            QCOMPARE(int(map.at(u, 0, 3)), 255);
        }
    }

    void stagesRunInThePipeline() {
        const QString kpath = tmp_.filePath("stage.json");
        saveWoundKnowledge(knowledge_, kpath);
        const Synthetic s = makeSynthetic(33);
        const QString photo = tmp_.filePath("photo.png");
        io::writePng(photo, s.photo);
        // (StageRegistry lists these three; the CLI's 'stages' command shows them.)
        QCOMPARE(pedis::io::LoadWoundPhotoStage().typeName(), QString("io.load_wound_photo"));
        QCOMPARE(WoundTissueStage().typeName(), QString("segmentation.tissue"));
        auto seg = std::make_unique<SegmentWoundStage>();
        const QVariantMap defaults = seg->options();
        QCOMPARE(defaults.value("gradient_threshold").toDouble(), 0.75);
        QCOMPARE(defaults.value("method").toString(), QString("net"));  // the learned U-Net
        QVERIFY(defaults.contains("theta") && defaults.contains("rho") && defaults.contains("neighbourhood_n"));
        QVERIFY(!seg->setOptions({{"neighbourhood_n", 4}}).isEmpty() || !seg->validate().isEmpty());

        core::Pipeline p;
        p.addStage("photo", std::make_unique<pedis::io::LoadWoundPhotoStage>());
        p.addStage("segment", std::make_unique<SegmentWoundStage>(), {{"photo", "photo"}});
        p.addStage("tissue", std::make_unique<WoundTissueStage>(), {{"photo", "photo"}, {"mask", "segment"}});
        QCOMPARE(p.setOptions("photo", {{"path", photo}}), QString());
        QCOMPARE(p.setOptions("segment", {{"knowledge_file", kpath}, {"method", "knowledge"}}), QString());
        QCOMPARE(p.setOptions("tissue", {{"exudate_score", 2}}), QString());
        p.run();
        QVERIFY(p.waitForFinished(30000));
        QCOMPARE(p.state("tissue").status, core::StageStatus::Done);
        const auto mask = std::dynamic_pointer_cast<const WoundMaskData>(p.result("segment"));
        const auto tissue = std::dynamic_pointer_cast<const WoundTissueData>(p.result("tissue"));
        QVERIFY(mask && tissue);
        QCOMPARE(mask->mask.width, s.photo.width);
        QCOMPARE(mask->mask.height, s.photo.height);
        QVERIFY(compareMasks(mask->mask, s.mask).iou() > 0.9);
        QCOMPARE(tissue->exudateScore, 2);
        QCOMPARE(tissue->result.wbp, QString("D"));
        qInfo("%s | %s", qPrintable(mask->summary()), qPrintable(tissue->summary()));
        // A missing knowledge file fails the stage with a message saying what to do.
        QCOMPARE(p.setOptions("segment", {{"knowledge_file", tmp_.filePath("none.json")}}), QString());
        p.run();
        p.waitForFinished(30000);
        QCOMPARE(p.state("segment").status, core::StageStatus::Failed);
        QVERIFY2(p.state("segment").message.contains("does not exist"), qPrintable(p.state("segment").message));
    }
};

QTEST_GUILESS_MAIN(TestWoundTissue)
#include "test_woundtissue.moc"
