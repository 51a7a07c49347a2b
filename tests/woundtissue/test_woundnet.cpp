// The learned wound segmentation network (method "net", issue #8 item 5): the shipped ONNX file
// (resources/wound/fuseg_unet.onnx) loads in OpenCV dnn, gives a probability of the photo's size
// for photos of any size, the same bytes run after run, and clear messages for a missing or
// unreadable file; the stage and segmentWound select it by option.
#include <QtTest>

#include <QCryptographicHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <algorithm>
#include <tuple>

#include "core/Error.h"
#include "core/Pipeline.h"
#include "io/Images.h"
#include "segmentation/wound/WoundKnowledge.h"
#include "segmentation/wound/WoundNet.h"
#include "segmentation/wound/WoundSegmentation.h"

using namespace pedis;
using namespace pedis::segmentation;

namespace {
const QString kShippedNet = QStringLiteral(PEDIS_SOURCE_DIR "/resources/wound/fuseg_unet.onnx");

// Shaded skin with a deterministic texture and a dark-red elliptic ulcer with a yellow rim.
io::RgbImage syntheticPhoto(int w, int h) {
    io::RgbImage p;
    p.width = w;
    p.height = h;
    p.channels = 3;
    p.pixels.resize(std::size_t(w) * h * 3);
    for (int v = 0; v < h; ++v)
        for (int u = 0; u < w; ++u) {
            const double n = double((u * 7919 + v * 104729) % 17) - 8;
            const double x = (u - 0.55 * w) / (0.18 * w), y = (v - 0.5 * h) / (0.15 * h);
            const double q = x * x + y * y;
            double R = 200 + n, G = 150 + n, B = 125 + n;  // skin
            if (q < 1)
                R = 150 + n, G = 30 + n, B = 35 + n;  // granulation
            else if (q < 1.3)
                R = 210 + n, G = 185 + n, B = 100 + n;  // slough rim
            const std::size_t i = 3 * (std::size_t(v) * w + u);
            p.pixels[i] = std::uint8_t(std::clamp(R, 0.0, 255.0));
            p.pixels[i + 1] = std::uint8_t(std::clamp(G, 0.0, 255.0));
            p.pixels[i + 2] = std::uint8_t(std::clamp(B, 0.0, 255.0));
        }
    return p;
}
}  // namespace

class TestWoundNet : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;

  private slots:
    void shippedNetworkIsFound() {
        QVERIFY2(QFileInfo::exists(kShippedNet), "resources/wound/fuseg_unet.onnx is missing");
        QVERIFY2(QFileInfo(kShippedNet).size() < 4 * 1024 * 1024,
                 "the shipped network should stay small");
        // Found from the build tree the same way as the knowledge file.
        const QString found = defaultWoundNetPath();
        QVERIFY2(!found.isEmpty(), "defaultWoundNetPath() found nothing");
        QCOMPARE(QFileInfo(found).fileName(), QString("fuseg_unet.onnx"));
    }

    void probabilityHasThePhotoSizeAndIsDeterministic() {
        const auto net = WoundNet::load(kShippedNet);
        for (const auto& [w, h] : {std::pair{512, 512}, std::pair{333, 250}, std::pair{96, 64}}) {
            const io::RgbImage photo = syntheticPhoto(w, h);
            const std::vector<float> a = net->probability(photo, 256);
            const std::vector<float> b = net->probability(photo, 256);
            QCOMPARE(a.size(), std::size_t(w) * h);
            QVERIFY(a == b);  // bit-identical run to run
            const auto [lo, hi] = std::minmax_element(a.begin(), a.end());
            QVERIFY(*lo >= 0.f && *hi <= 1.f);
            QVERIFY2(*hi - *lo > 0.01f, "the network output does not depend on the photo");
        }
    }

    void sidecarGivesTheInputSizeAndIsChecked() {
        // Issue #21: FILE.json beside FILE.onnx gives the input size and the flips; without one a
        // network is read as the 256 px U-Net; a sidecar of another network is refused.
        QTemporaryDir dir;
        const QString onnx = dir.filePath("net.onnx"), side = dir.filePath("net.json");
        QVERIFY(QFile::copy(kShippedNet, onnx));
        QCOMPARE(WoundNet::load(onnx)->info().inputPx, 256);
        QVERIFY(WoundNet::load(onnx)->info().sidecarPath.isEmpty());
        QFile f(onnx);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QString sha =
            QString::fromLatin1(QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256).toHex());
        const auto writeSidecar = [&](const QString& format, const QString& digest) {
            QFile s(side);
            QVERIFY(s.open(QIODevice::WriteOnly | QIODevice::Truncate));
            s.write(QJsonDocument(QJsonObject{{"format", format}, {"version", 1}, {"input_px", 128},
                                              {"multiple_of", 8}, {"members", 1}, {"flips", "h"},
                                              {"onnx_sha256", digest}})
                        .toJson());
        };
        writeSidecar("pedis-wound-net", sha);
        const auto net = WoundNet::load(onnx);
        QCOMPARE(net->info().inputPx, 128);
        QCOMPARE(net->info().sidecarPath, side);
        QVERIFY(net->info().horizontalFlip && !net->info().verticalFlip);
        const io::RgbImage photo = syntheticPhoto(200, 150);
        const std::vector<float> own = net->probability(photo, 0, true);
        QCOMPARE(own.size(), std::size_t(200) * 150);
        QVERIFY(own == net->probability(photo, 128, true));  // 0 = the sidecar's size
        QVERIFY(own != net->probability(photo, 256, true));
        QVERIFY_THROWS_EXCEPTION(Error, net->probability(photo, 100, false));  // not a multiple of 8
        for (const auto& [format, digest, message] :
             {std::tuple{QString("pedis-wound-net"), QString(64, '0'), QString("belongs to another network")},
              std::tuple{QString("something-else"), sha, QString("pedis-wound-net")}}) {
            writeSidecar(format, digest);
            try {
                WoundNet::load(onnx);
                QFAIL("a wrong sidecar was accepted");
            } catch (const Error& e) {
                QVERIFY2(e.message().contains(message) && e.message().contains(side),
                         qPrintable(e.message()));
            }
        }
    }

    void successorArchitectureRunsInOpenCvAsInTorch() {
        // tests/woundtissue/woundnet_test.onnx: a tiny random 2-member ensemble of the
        // architecture of tools/wound/train_segmenter.py (inverted residuals, depthwise
        // convolutions, transposed convolutions, the members' mean in the graph), written by
        // `train_segmenter.py --export-test-net`, with PyTorch's output on a probe photo in its
        // sidecar: OpenCV dnn must read the graph and give the same probabilities.
        const QString onnx = QStringLiteral(PEDIS_SOURCE_DIR "/tests/woundtissue/woundnet_test.onnx");
        const auto net = WoundNet::load(onnx);
        QCOMPARE(net->info().inputPx, 64);
        QCOMPARE(net->info().multipleOf, 16);
        QCOMPARE(net->info().members, 2);
        QVERIFY(!net->info().horizontalFlip && !net->info().verticalFlip);
        QFile f(net->info().sidecarPath);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject probe = QJsonDocument::fromJson(f.readAll()).object()["probe"].toObject();
        io::RgbImage photo;
        photo.width = photo.height = 64;
        photo.channels = 3;
        photo.pixels.resize(64 * 64 * 3);
        for (int v = 0; v < 64; ++v)
            for (int u = 0; u < 64; ++u)
                for (int c = 0; c < 3; ++c) photo.at(u, v, c) = std::uint8_t((37 * u + 11 * v + 73 * c) % 256);
        const std::vector<float> p = net->probability(photo, 0, true);  // the sidecar: no flips
        QCOMPARE(p.size(), std::size_t(64 * 64));
        double mean = 0;
        for (float x : p) mean += x / p.size();
        QVERIFY2(std::abs(mean - probe["mean"].toDouble()) < 1e-4,
                 qPrintable(QString("mean %1, PyTorch %2").arg(mean).arg(probe["mean"].toDouble())));
        const QJsonArray pixels = probe["pixels_u_v_p"].toArray();
        QCOMPARE(pixels.size(), 6);
        for (const QJsonValue& q : pixels) {
            const QJsonArray a = q.toArray();
            const float got = p[std::size_t(a[1].toInt()) * 64 + a[0].toInt()];
            QVERIFY2(std::abs(got - a[2].toDouble()) < 1e-4,
                     qPrintable(QString("pixel (%1, %2): OpenCV %3, PyTorch %4")
                                    .arg(a[0].toInt()).arg(a[1].toInt()).arg(got).arg(a[2].toDouble())));
        }
    }

    void flipAverageIsFlipSymmetric() {
        // With net_flips the result of a mirrored photo is the mirrored result.
        const auto net = WoundNet::load(kShippedNet);
        const io::RgbImage photo = syntheticPhoto(512, 384);
        io::RgbImage mirrored = photo;
        for (int v = 0; v < photo.height; ++v)
            for (int u = 0; u < photo.width; ++u)
                for (int c = 0; c < 3; ++c)
                    mirrored.at(u, v, c) = photo.at(photo.width - 1 - u, v, c);
        const std::vector<float> a = net->probability(photo, 256, true);
        const std::vector<float> b = net->probability(mirrored, 256, true);
        const std::vector<float> plain = net->probability(photo, 256, false);
        QCOMPARE(a.size(), plain.size());
        double worst = 0, change = 0;
        for (int v = 0; v < photo.height; ++v)
            for (int u = 0; u < photo.width; ++u) {
                const std::size_t i = std::size_t(v) * photo.width + u;
                worst = std::max(worst, double(std::abs(a[i] - b[i + photo.width - 1 - 2 * u])));
                change = std::max(change, double(std::abs(a[i] - plain[i])));
            }
        qInfo("flip average: mirror asymmetry %.2e, largest change from the plain run %.3f", worst,
              change);
        QVERIFY(worst < 1e-4);
        QVERIFY(change > 1e-4);  // the flips are really averaged
    }

    void segmentWoundMethodNet() {
        const io::RgbImage photo = syntheticPhoto(400, 300);
        SegmentOptions o;
        o.method = "net";
        o.netFile = kShippedNet;
        const WoundKnowledge none;  // not needed by the net
        QVERIFY(!methodUsesKnowledge(o.method));
        const io::GrayImage m1 = segmentWound(photo, none, o);
        const io::GrayImage m2 = segmentWound(photo, none, o);
        QCOMPARE(m1.width, 400);
        QCOMPARE(m1.height, 300);
        QCOMPARE(m1.channels, 1);
        QVERIFY(m1.pixels == m2.pixels);
        QVERIFY(std::all_of(m1.pixels.begin(), m1.pixels.end(),
                            [](auto p) { return p == 0 || p == 255; }));
        // The mask is the probability above net_threshold, then cleaned up.
        const auto count = [](const io::GrayImage& m) {
            return std::count(m.pixels.begin(), m.pixels.end(), 255);
        };
        o.netThreshold = 1.0;
        QCOMPARE(count(segmentWound(photo, none, o)), 0);
        o.netThreshold = 0.0;
        const auto nearlyAll = count(segmentWound(photo, none, o));
        QVERIFY2(nearlyAll > 0.99 * 400 * 300 && nearlyAll > count(m1),
                 qPrintable(QString::number(nearlyAll)));
        // The default file is found when net_file is empty.
        o = SegmentOptions{};
        o.method = "net";
        QCOMPARE(segmentWound(photo, none, o).pixels, m1.pixels);
    }

    void missingOrUnreadableFileIsExplained() {
        const QString missing = tmp_.filePath("none.onnx");
        try {
            WoundNet::load(missing);
            QFAIL("a missing file was accepted");
        } catch (const Error& e) {
            QVERIFY2(
                e.message().contains("does not exist") && e.message().contains("train_segmenter.py"),
                qPrintable(e.message()));
        }
        const QString junk = tmp_.filePath("junk.onnx");
        {
            QFile f(junk);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("this is not an ONNX model\n");
        }
        try {
            WoundNet::load(junk);
            QFAIL("a text file was accepted as a network");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("cannot be read as an ONNX model"),
                     qPrintable(e.message()));
        }
        // Through segmentWound and the options.
        SegmentOptions o;
        o.method = "net";
        o.netFile = missing;
        QVERIFY_THROWS_EXCEPTION(Error, segmentWound(syntheticPhoto(64, 64), WoundKnowledge{}, o));
        o.netFile.clear();
        o.netInputPx = 100;
        QVERIFY(!o.validate().isEmpty());  // not a multiple of 8
    }

    void stageRunsTheNet() {
        const QString photoPath = tmp_.filePath("photo.png");
        io::writePng(photoPath, syntheticPhoto(256, 192));
        core::Pipeline p;
        p.addStage("photo", std::make_unique<pedis::io::LoadWoundPhotoStage>());
        p.addStage("segment", std::make_unique<SegmentWoundStage>(), {{"photo", "photo"}});
        QCOMPARE(p.setOptions("photo", {{"path", photoPath}}), QString());
        QCOMPARE(p.setOptions("segment", {{"method", "net"}, {"net_file", kShippedNet}}),
                 QString());
        p.run();
        QVERIFY(p.waitForFinished(30000));
        QCOMPARE(p.state("segment").status, core::StageStatus::Done);
        const auto mask = std::dynamic_pointer_cast<const WoundMaskData>(p.result("segment"));
        QVERIFY(mask);
        QCOMPARE(mask->mask.width, 256);
        QCOMPARE(mask->mask.height, 192);
        QCOMPARE(mask->knowledgeFile, kShippedNet);
        // A missing network fails the stage with the message.
        QCOMPARE(p.setOptions("segment", {{"net_file", tmp_.filePath("gone.onnx")}}), QString());
        p.run();
        p.waitForFinished(30000);
        QCOMPARE(p.state("segment").status, core::StageStatus::Failed);
        QVERIFY2(p.state("segment").message.contains("does not exist"),
                 qPrintable(p.state("segment").message));
    }

    void cliSegmentsWithTheNet() {
        if (!QFileInfo::exists(QStringLiteral(PEDIS_CLI))) QSKIP("pedis-cli is not built");
        const QString photo = tmp_.filePath("cli.png"), mask = tmp_.filePath("cli-mask.png");
        io::writePng(photo, syntheticPhoto(300, 200));
        QProcess p;
        p.start(QStringLiteral(PEDIS_CLI), {"wound", "segment", photo, "--out", mask, "--json"});
        QVERIFY(p.waitForFinished(60000));
        QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
        QVERIFY(p.readAllStandardOutput().contains("\"method\":\"net\""));  // the default
        const io::GrayImage m = io::readGrayImage(mask);
        QCOMPARE(m.width, 300);
        QCOMPARE(m.height, 200);
        // A missing network: exit 1 with the message, and the earlier mask is left as it was.
        p.start(QStringLiteral(PEDIS_CLI), {"wound", "segment", photo, "--out", mask, "--method",
                                            "net", "--net", tmp_.filePath("gone.onnx")});
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 1);
        QVERIFY(p.readAllStandardError().contains("does not exist"));
        QCOMPARE(io::readGrayImage(mask).pixels, m.pixels);
    }
};

QTEST_GUILESS_MAIN(TestWoundNet)
#include "test_woundnet.moc"
