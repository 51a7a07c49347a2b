// The one image codec (io/Images.h): PNG of 1, 3 and 4 channels round trips exactly, whichever
// reader takes it back; JPEG bytes are deterministic; bad images are refused; compareImages. The
// one QImage converter (widgets/ImageConvert.h): formats, pixels and the round trip.
#include <QColor>
#include <QImage>
#include <QTemporaryDir>
#include <QtTest>

#include "ImageConvert.h"
#include "core/Error.h"
#include "io/Images.h"

using namespace pedis;

namespace {

/// A `width` x `height` image of `channels` whose every value differs from its neighbours'.
io::Image<std::uint8_t> pattern(int width, int height, int channels) {
    io::Image<std::uint8_t> img;
    img.width = width;
    img.height = height;
    img.channels = channels;
    img.pixels.resize(std::size_t(width) * height * channels);
    for (std::size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = std::uint8_t((i * 37 + 11) % 256);
    if (channels == 4)  // alpha: some transparent, some opaque, some between
        for (std::size_t i = 3; i < img.pixels.size(); i += 4) img.pixels[i] = std::uint8_t((i / 4) % 3 * 127);
    return img;
}

}  // namespace

class TestImages : public QObject {
    Q_OBJECT
private slots:
    void pngRoundTripsEachChannelCount_data() {
        QTest::addColumn<int>("channels");
        QTest::newRow("grey") << 1;
        QTest::newRow("rgb") << 3;
        QTest::newRow("rgba") << 4;
    }
    void pngRoundTripsEachChannelCount() {
        QFETCH(int, channels);
        const io::Image<std::uint8_t> img = pattern(7, 5, channels);
        const QByteArray png = io::encodePng(img);
        QCOMPARE(io::encodePng(img), png);  // deterministic
        const io::Image<std::uint8_t> back = io::decodePng(png, channels, "test");
        QCOMPARE(back.width, 7);
        QCOMPARE(back.height, 5);
        QCOMPARE(back.channels, channels);
        QVERIFY(back.pixels == img.pixels);

        QTemporaryDir dir;
        const QString path = dir.filePath("x.png");
        io::writePng(path, img);
        const io::RgbaImage rgba = io::readRgbaImage(path);
        QCOMPARE(rgba.channels, 4);
        for (int v = 0; v < 5; ++v)
            for (int u = 0; u < 7; ++u) {
                for (int c = 0; c < 3; ++c)
                    QCOMPARE(int(rgba.at(u, v, c)), int(img.at(u, v, channels == 1 ? 0 : c)));
                QCOMPARE(int(rgba.at(u, v, 3)), channels == 4 ? int(img.at(u, v, 3)) : 255);
            }
        if (channels == 1) QVERIFY(io::readGrayImage(path).pixels == img.pixels);
        if (channels == 3) QVERIFY(io::readRgbImage(path).pixels == img.pixels);
        QCOMPARE(io::compareImages(io::decodePng(png, 4, "test"), rgba).meanAbsDiff, 0.0);
    }

    void jpegIsDeterministic() {
        const io::RgbImage img = pattern(16, 8, 3);
        const QByteArray jpeg = io::encodeJpeg(img, 90);
        QCOMPARE(io::encodeJpeg(img, 90), jpeg);
        QVERIFY(jpeg.startsWith("\xff\xd8"));
        const io::RgbImage back = io::decodePng(jpeg, 3, "jpeg");
        QCOMPARE(back.width, 16);
        QCOMPARE(back.height, 8);
        QVERIFY(io::encodeJpeg(pattern(16, 8, 1), 90).startsWith("\xff\xd8"));
    }

    void badImagesAreRefused() {
        QVERIFY_THROWS_EXCEPTION(Error, io::encodePng(io::GrayImage{}));
        QVERIFY_THROWS_EXCEPTION(Error, io::encodePng(pattern(4, 4, 2)));
        QVERIFY_THROWS_EXCEPTION(Error, io::encodeJpeg(pattern(4, 4, 4), 90));  // no alpha in JPEG
        io::Image<std::uint8_t> short_ = pattern(4, 4, 3);
        short_.pixels.pop_back();
        QVERIFY_THROWS_EXCEPTION(Error, io::encodePng(short_));
        QVERIFY_THROWS_EXCEPTION(Error, io::decodePng(QByteArray("not a png"), 3, "junk"));
        QVERIFY_THROWS_EXCEPTION(Error, io::decodePng(QByteArray(), 1, "nothing"));
        QVERIFY_THROWS_EXCEPTION(Error, io::decodePng(io::encodePng(pattern(4, 4, 3)), 2, "two"));
        QTemporaryDir dir;
        QVERIFY_THROWS_EXCEPTION(Error, io::writePng(dir.filePath("e.png"), io::GrayImage{}));
        QVERIFY_THROWS_EXCEPTION(Error, io::readRgbaImage(dir.filePath("missing.png")));
    }

    void compareImagesMeasuresTheDifference() {
        const io::RgbaImage a = pattern(10, 10, 4);
        io::RgbaImage b = a;
        QVERIFY(io::compareImages(a, b).sameSize);
        QCOMPARE(io::compareImages(a, b).fractionDifferent, 0.0);
        b.pixels[0] = std::uint8_t(b.pixels[0] ^ 0xff);  // one channel of one pixel, by >= 1
        const auto d = io::compareImages(a, b, 0);
        QVERIFY(d.meanAbsDiff > 0);
        QCOMPARE(d.fractionDifferent, 0.01);
        b.pixels[3] = std::uint8_t(b.pixels[3] ^ 0xff);  // alpha is ignored
        QCOMPARE(io::compareImages(a, b, 0).fractionDifferent, 0.01);
        QVERIFY(!io::compareImages(a, pattern(10, 9, 4)).sameSize);
        QCOMPARE(io::compareImages(a, pattern(10, 9, 4)).fractionDifferent, 1.0);
    }

    void qimageConversion_data() {
        QTest::addColumn<int>("channels");
        QTest::addColumn<int>("format");
        QTest::newRow("grey") << 1 << int(QImage::Format_Grayscale8);
        QTest::newRow("rgb") << 3 << int(QImage::Format_RGB888);
        QTest::newRow("rgba") << 4 << int(QImage::Format_RGBA8888);
    }
    void qimageConversion() {
        QFETCH(int, channels);
        QFETCH(int, format);
        const io::Image<std::uint8_t> img = pattern(5, 3, channels);  // odd width: padded rows
        const QImage q = widgets::toQImage(img);
        QCOMPARE(int(q.format()), format);
        QCOMPARE(q.width(), 5);
        QCOMPARE(q.height(), 3);
        const int c1 = channels == 1 ? 0 : 1, c2 = channels == 1 ? 0 : 2;
        const QColor p = q.pixelColor(4, 2);
        QCOMPARE(p.red(), int(img.at(4, 2, 0)));
        QCOMPARE(p.green(), int(img.at(4, 2, c1)));
        QCOMPARE(p.blue(), int(img.at(4, 2, c2)));
        if (channels == 4) QCOMPARE(p.alpha(), int(img.at(4, 2, 3)));
        const io::Image<std::uint8_t> back = widgets::fromQImage(q, channels);
        QCOMPARE(back.width, 5);
        QCOMPARE(back.height, 3);
        QCOMPARE(back.channels, channels);
        QVERIFY(back.pixels == img.pixels);
    }

    void qimageConversionOfOtherFormatsAndNothing() {
        QImage argb(3, 2, QImage::Format_ARGB32);
        argb.fill(QColor(10, 20, 30, 255));
        const io::RgbImage rgb = widgets::fromQImage(argb, 3);
        QCOMPARE(rgb.channels, 3);
        QCOMPARE(int(rgb.at(2, 1, 0)), 10);
        QCOMPARE(int(rgb.at(2, 1, 1)), 20);
        QCOMPARE(int(rgb.at(2, 1, 2)), 30);
        QVERIFY(widgets::fromQImage(QImage(), 3).empty());
        QVERIFY(widgets::fromQImage(argb, 2).empty());
        QVERIFY(widgets::toQImage(io::RgbImage{}).isNull());
        QVERIFY(widgets::toQImage(pattern(4, 4, 2)).isNull());
    }
};

QTEST_GUILESS_MAIN(TestImages)
#include "test_images.moc"
