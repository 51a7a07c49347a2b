// Inputs checked before any work (issue 18 parts 1 and 5), function by function: image sizes read
// from the PNG and JPEG headers, non-finite poses, Middlebury cameras, session cameras, the view
// limit and commas in cloud file names, and pedis-cli's staged output folder (app/cli/OutputFolder).
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include "cli/OutputFolder.h"
#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/Limits.h"
#include "geometry/Camera.h"
#include "io/CloudFiles.h"
#include "io/Images.h"
#include "io/MeshIO.h"
#include "io/Middlebury.h"

using namespace pedis;

namespace {

io::GrayImage grey(int w, int h) {
    io::GrayImage img;
    img.width = w;
    img.height = h;
    img.channels = 1;
    img.pixels.assign(std::size_t(w) * h, 200);
    return img;
}

void putBe16(QByteArray& b, qsizetype at, quint32 v) {
    b[at] = char((v >> 8) & 0xff);
    b[at + 1] = char(v & 0xff);
}

/// The error message of `f()`, or "no error".
template <class F>
QString errorOf(F f) {
    try {
        f();
    } catch (const Error& e) {
        return e.message();
    }
    return QStringLiteral("no error");
}

QByteArray asciiCloud(int n) {
    QByteArray b = "ply\nformat ascii 1.0\nelement vertex " + QByteArray::number(n) +
                   "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
    for (int i = 0; i < n; ++i) b += QByteArray::number(i % 10) + ' ' + QByteArray::number(10 + i / 10) + " 3\n";
    return b;
}

}  // namespace

class TestInputChecks : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;

private slots:
    void imageHeadersAreCheckedBeforeDecoding() {
        // PNG: IHDR width and height at bytes 16 and 20.
        QByteArray png = io::encodePng(grey(64, 48));
        io::checkImageHeader(png, "ok.png");  // no throw
        QCOMPARE(io::decodePng(png, 1, "ok.png").width, 64);
        for (int i = 0; i < 4; ++i) png[16 + i] = char((20000u >> (24 - 8 * i)) & 0xff), png[20 + i] = png[16 + i];
        const QString m = errorOf([&] { io::checkImageHeader(png, "big.png"); });
        QVERIFY2(m.contains("big.png") && m.contains("20000 x 20000") && m.contains("limit of 100 MP"), qPrintable(m));
        QVERIFY(errorOf([&] { io::decodePng(png, 1, "big.png"); }).contains("limit of 100 MP"));
        // JPEG: the SOF0 segment (after APP0 and the tables) holds height then width.
        QByteArray jpeg = io::encodeJpeg(grey(64, 48), 90);
        const qsizetype sof = jpeg.indexOf(QByteArray("\xFF\xC0", 2));
        QVERIFY(sof > 0);
        QCOMPARE((quint8(jpeg[sof + 5]) << 8) | quint8(jpeg[sof + 6]), 48);
        QCOMPARE((quint8(jpeg[sof + 7]) << 8) | quint8(jpeg[sof + 8]), 64);
        io::checkImageHeader(jpeg, "ok.jpg");
        putBe16(jpeg, sof + 5, 6200);  // 16384 x 6200 = 101.6 MP: each side within 16384
        putBe16(jpeg, sof + 7, 16384);
        QVERIFY2(errorOf([&] { io::checkImageHeader(jpeg, "wide.jpg"); }).contains("16384 x 6200"),
                 qPrintable(errorOf([&] { io::checkImageHeader(jpeg, "wide.jpg"); })));
        putBe16(jpeg, sof + 5, 6000);  // 98 MP: accepted
        io::checkImageHeader(jpeg, "98mp.jpg");
        putBe16(jpeg, sof + 5, 20000);  // a side over 16384 px
        putBe16(jpeg, sof + 7, 100);
        QVERIFY(errorOf([&] { io::checkImageHeader(jpeg, "tall.jpg"); }).contains("16384 px per side"));
        // Other bytes are the decoder's to judge.
        io::checkImageHeader(QByteArray("not an image at all"), "text.png");
        // A file on disk goes through the same check.
        writeFileAtomically(tmp_.filePath("big.png"), png);
        QVERIFY(errorOf([&] { io::readRgbImage(tmp_.filePath("big.png")); }).contains("limit of 100 MP"));
    }

    void posesMustBeFinite() {
        const auto pose = [&](const QByteArray& text) {
            const QString path = tmp_.filePath("pose.txt");
            writeFileAtomically(path, text);
            return errorOf([&] { io::readPose4x4(path); });
        };
        QCOMPARE(pose("1 0 0 5\n0 1 0 6\n0 0 1 7\n0 0 0 1\n"), QStringLiteral("no error"));
        for (const char* bad : {"nan", "inf", "-inf", "1e308"}) {
            const QString m = pose(QByteArray("1 0 0 ") + bad + "\n0 1 0 0\n0 0 1 0\n0 0 0 1\n");
            QVERIFY2(m.contains("pose.txt") && m.contains("not a finite") && m.contains("row 1, column 4"), qPrintable(m));
        }
        QVERIFY(pose("nan 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n").contains("not a finite"));
        QVERIFY(pose("1 0 0 0\n0 1 0 0\n0 0 -1 0\n0 0 0 1\n").contains("not a rigid"));  // a reflection
    }

    void middleburyCamerasAreChecked() {
        const auto par = [&](const QString& text) {
            const QString path = tmp_.filePath("set_par.txt");
            writeFileAtomically(path, text.toUtf8());
            return errorOf([&] { io::readMiddleburyPar(path); });
        };
        const QString R = "1 0 0 0 1 0 0 0 1", t = "0 0 5";
        QCOMPARE(par("1\na.png 100 0 32 0 100 24 0 0 1 " + R + ' ' + t + '\n'), QStringLiteral("no error"));
        QVERIFY(par("1\na.png 100 0 32 0 nan 24 0 0 1 " + R + ' ' + t + '\n').contains("'nan' is not a finite"));
        QVERIFY(par("1\na.png 100 0 32 0 100 24 0 0 1 " + R + " 0 inf 5\n").contains("'inf' is not a finite"));
        QVERIFY(par("1\na.png 100 0 32 200 0 24 0 0 0 " + R + ' ' + t + '\n').contains("not invertible"));
        QVERIFY(par("1\na.png 100 0 32 0 100 24 0 0 1 2 0 0 0 1 0 0 0 1 " + t + '\n').contains("not a rotation"));
        QString many = "65\n";
        for (int i = 0; i < 65; ++i) many += "a.png 100 0 32 0 100 24 0 0 1 " + R + ' ' + t + '\n';
        QVERIFY(par(many).contains("over the limit of 64 views"));
    }

    void sessionCamerasAreBounded() {
        geometry::Camera c;
        c.name = "camera_1";
        c.intrinsics = geometry::Intrinsics::fromFov(640, 480, 70, 55);
        QJsonObject j = geometry::toJson(c);
        QCOMPARE(geometry::cameraFromJson(j).intrinsics.width, 640);
        QJsonObject k = j["intrinsics"].toObject();
        k["width_px"] = 20000;
        k["height_px"] = 20000;
        j["intrinsics"] = k;
        const QString m = errorOf([&] { geometry::cameraFromJson(j); });
        QVERIFY2(m.contains("camera_1") && m.contains("20000 x 20000") && m.contains("100 MP"), qPrintable(m));
        k["width_px"] = 1e30;  // no int overflow on the way
        k["height_px"] = 480;
        j["intrinsics"] = k;
        QVERIFY(errorOf([&] { geometry::cameraFromJson(j); }).contains("outside the limits"));
    }

    void cloudNamesWithCommasAndTheViewLimit() {
        const QString dir = tmp_.filePath("clouds");
        QVERIFY(QDir().mkpath(dir));
        writeFileAtomically(dir + "/a,b.ply", asciiCloud(120));
        writeFileAtomically(dir + "/plain.ply", asciiCloud(120));
        writeFileAtomically(dir + "/shift.txt", "1 0 0 100\n0 1 0 0\n0 0 1 0\n0 0 0 1\n");
        io::LoadCloudsOptions o;
        o.units = QStringLiteral("mm");  // a small test cloud: its extent tells no units
        // An existing name with a comma, unescaped and escaped; the escaped one with a pose.
        o.files = dir + "/a,b.ply";
        QCOMPARE(io::loadClouds(o).cameras, std::vector<QString>{"a,b"});
        o.files = io::escapeViewFile(dir + "/a,b.ply") + "," + io::escapeViewFile(dir + "/shift.txt");
        geometry::CameraClouds c = io::loadClouds(o);
        QCOMPARE(c.cameras, std::vector<QString>{"a,b"});
        QCOMPARE(c.clouds[0].points_mm[0].x(), 100.f);  // moved by the pose
        // FILE,POSE as before; the part before the last comma an existing file.
        o.files = dir + "/a,b.ply," + dir + "/shift.txt;" + dir + "/plain.ply," + dir + "/shift.txt";
        c = io::loadClouds(o);
        QCOMPARE(c.cameras, (std::vector<QString>{"a,b", "plain"}));
        QCOMPARE(c.clouds[1].points_mm[0].x(), 100.f);
        // Commas that fit no reading.
        o.files = dir + "/x,y.ply," + dir + "/shift.txt";
        QVERIFY(errorOf([&] { io::loadClouds(o); }).contains("FILE,POSE"));
        // 65 views: refused before any file is read (the files do not exist).
        QStringList many;
        for (int i = 0; i < 65; ++i) many << dir + QStringLiteral("/missing_%1.ply").arg(i);
        o.files = many.join(';');
        QVERIFY(errorOf([&] { io::loadClouds(o); }).contains("over the limit of 64 views"));
    }

    void outputFolderIsStagedAndMovedAtTheEnd() {
        const QString target = tmp_.filePath("results");
        QVERIFY(QDir().mkpath(target + "/sub"));
        writeFileAtomically(target + "/old.json", "old");
        writeFileAtomically(target + "/sub/keep.png", "keep");
        {
            // A failed run: its files never reach the folder, the staging folder goes.
            cli::OutputFolder f(target);
            QVERIFY(f.path() != target && !f.path().startsWith(target + '/'));
            writeFileAtomically(f.path() + "/old.json", "new");
        }
        QCOMPARE(readWholeFile(target + "/old.json"), QByteArray("old"));
        QCOMPARE(QDir(tmp_.path()).entryList({"*.partial-*"}, QDir::AllEntries | QDir::Hidden).size(), 0);
        {
            cli::OutputFolder f(target);
            writeFileAtomically(f.path() + "/old.json", "new");
            QVERIFY(QDir().mkpath(f.path() + "/sub"));
            writeFileAtomically(f.path() + "/sub/new.png", "png");
            QVERIFY(!QFile::exists(target + "/sub/new.png"));
            f.commit();
        }
        QCOMPARE(readWholeFile(target + "/old.json"), QByteArray("new"));  // replaced
        QCOMPARE(readWholeFile(target + "/sub/keep.png"), QByteArray("keep"));  // kept
        QCOMPARE(readWholeFile(target + "/sub/new.png"), QByteArray("png"));
        QCOMPARE(QDir(tmp_.path()).entryList({"*.partial-*"}, QDir::AllEntries | QDir::Hidden).size(), 0);
        // A missing folder (two levels): created at the commit only.
        const QString fresh = tmp_.filePath("new/deeper");
        {
            cli::OutputFolder f(fresh);
            writeFileAtomically(f.path() + "/a.txt", "a");
            QVERIFY(!QFileInfo::exists(tmp_.filePath("new")));
            f.commit();
        }
        QCOMPARE(readWholeFile(fresh + "/a.txt"), QByteArray("a"));
        // Refused at once.
        writeFileAtomically(tmp_.filePath("file"), "x");
        QVERIFY(errorOf([&] { cli::OutputFolder f(tmp_.filePath("file")); }).contains("is a file"));
        QVERIFY(errorOf([&] { cli::checkOutputFolder(tmp_.filePath("file/sub")); }).contains("is a file"));
        QVERIFY(errorOf([&] { cli::checkOutputFolder("/proc/pedis-test"); }).contains("cannot"));
        QVERIFY(errorOf([&] { cli::checkOutputFile(target); }).contains("is a folder"));
        QCOMPARE(errorOf([&] { cli::checkOutputFile(tmp_.filePath("new/report.pdf")); }), QStringLiteral("no error"));
        QVERIFY(!QFileInfo::exists("/proc/pedis-test"));
    }
};

QTEST_GUILESS_MAIN(TestInputChecks)
#include "test_input_checks.moc"
