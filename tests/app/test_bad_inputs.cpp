// The bad-input matrix of issue 18's acceptance: pedis-cli on missing, empty, truncated and
// lying files, NaN/inf coordinates, 0/1/3 points, non-rigid poses, wrong units, over-limit
// inputs, unwritable or file-typed --out, and results already in --out. Each case asserts the
// exit code (1 bad input, 2 usage), a fragment of the message (a case-insensitive regular
// expression) and that the earlier results in --out (a valid run's, made once) stay
// byte-identical, with no staging folder left beside them.
//
// Cases on the cloud and mesh readers assert generic fragments (the file's name, or words such
// as "truncated|ends|header|vertices|cannot") so that they hold for any clear reader message.
#include <fcntl.h>
#include <unistd.h>

#include <QCryptographicHash>
#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>
#include <cstdint>

#include "core/AtomicFile.h"
#include "io/Images.h"

using namespace pedis;

namespace {

struct Run {
    int code;
    QString err;
};

Run runCli(const QString& program, const QStringList& args) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove("DISPLAY");
    p.setProcessEnvironment(env);
    p.start(program, args);
    if (!p.waitForFinished(300000)) {
        p.kill();
        p.waitForFinished();
        return {-1, "timeout"};
    }
    if (p.exitStatus() != QProcess::NormalExit) return {-2, "crashed: " + QString::fromUtf8(p.readAllStandardError())};
    return {p.exitCode(), QString::fromUtf8(p.readAllStandardError()) + QString::fromUtf8(p.readAllStandardOutput())};
}

Run cli(const QStringList& args) { return runCli(PEDIS_CLI, args); }

/// Every file under `dir` (hidden ones too) by relative path, with its SHA-256.
QMap<QString, QByteArray> hashes(const QString& dir) {
    QMap<QString, QByteArray> out;
    QDirIterator it(dir, QDir::Files | QDir::Hidden | QDir::System, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString f = it.next();
        QFile file(f);
        if (!file.open(QIODevice::ReadOnly)) {
            out.insert(QDir(dir).relativeFilePath(f), "unreadable");
            continue;
        }
        QCryptographicHash h(QCryptographicHash::Sha256);
        h.addData(&file);
        out.insert(QDir(dir).relativeFilePath(f), h.result());
    }
    return out;
}

void write(const QString& path, const QByteArray& bytes) { writeFileAtomically(path, bytes); }

QByteArray asciiPly(const QList<QList<double>>& points, const QString& numbers = {}) {
    QByteArray b = "ply\nformat ascii 1.0\nelement vertex " + QByteArray::number(points.size()) +
                   "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
    for (const auto& p : points) b += QByteArray::number(p[0]) + ' ' + QByteArray::number(p[1]) + ' ' + QByteArray::number(p[2]) + '\n';
    return numbers.isEmpty() ? b : b + numbers.toUtf8();
}

/// Points on the faces of the box [x0, x1] x [y0, y1] x [z0, z1] every `step` (the box's unit).
QList<QList<double>> boxSurface(double x0, double x1, double y0, double y1, double z0, double z1, double step) {
    QList<QList<double>> out;
    for (double x = x0; x <= x1 + 1e-9; x += step)
        for (double y = y0; y <= y1 + 1e-9; y += step)
            for (double z = z0; z <= z1 + 1e-9; z += step) {
                const bool face = x < x0 + step / 2 || x > x1 - step / 2 || y < y0 + step / 2 || y > y1 - step / 2 ||
                                  z < z0 + step / 2 || z > z1 - step / 2;
                if (face) out.append({x, y, z});
            }
    return out;
}

/// A grey PNG (8-bit, one channel) of w x h px, every pixel `value`; with `claimW`/`claimH` the
/// IHDR announces another size (a lying header: the chunk's CRC is then wrong too).
QByteArray png(int w, int h, int value, quint32 claimW = 0, quint32 claimH = 0) {
    io::GrayImage img;
    img.width = w;
    img.height = h;
    img.channels = 1;
    img.pixels.assign(std::size_t(w) * h, std::uint8_t(value));
    QByteArray b = io::encodePng(img);
    if (claimW)
        for (int i = 0; i < 4; ++i) {
            b[16 + i] = char((claimW >> (24 - 8 * i)) & 0xff);  // IHDR width, big-endian
            b[20 + i] = char((claimH >> (24 - 8 * i)) & 0xff);
        }
    return b;
}

/// A Middlebury _par.txt line: name K R t (R identity turned about y by `turn` quarter turns).
QString parLine(const QString& name, const QString& K, int turn) {
    static const char* R[] = {"1 0 0 0 1 0 0 0 1", "0 0 1 0 1 0 -1 0 0", "-1 0 0 0 1 0 0 0 -1", "0 0 -1 0 1 0 1 0 0"};
    return name + ' ' + K + ' ' + R[turn % 4] + " 0 0 5\n";
}

const QString kK = QStringLiteral("100 0 32 0 100 24 0 0 1");

}  // namespace

class TestBadInputs : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    QString session_, results_;

    QString f(const QString& name) const { return tmp_.filePath(name); }

    /// Replaces @T/ (the test folder), @S (the valid session), @R (the earlier results).
    QStringList expand(const QStringList& args) const {
        QStringList out;
        for (QString a : args)
            out << a.replace("@T/", tmp_.path() + '/').replace("@S", session_).replace("@R", results_);
        return out;
    }

private slots:
    void initTestCase() {
        QVERIFY(tmp_.isValid());
        session_ = f("session");
        results_ = f("results");
        // One small valid session and its results: the earlier run every case must leave alone.
        Run r = cli({"simulate", "foot-rgbd", "--frames", "2", "--seed", "1", "--out", session_});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        r = cli({"run", session_, "--out", results_});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(QFile::exists(results_ + "/measurements.json"));

        // Clouds (reconstruct).
        write(f("empty.ply"), {});
        write(f("empty.pcd"), {});
        std::uint32_t seed = 12345;
        QByteArray noise(4096, 0);
        for (char& c : noise) c = char((seed = seed * 1664525u + 1013904223u) >> 24);
        write(f("random.pcd"), noise);
        const QByteArray binHeader = "ply\nformat binary_little_endian 1.0\nelement vertex %1\nproperty float x\n"
                                     "property float y\nproperty float z\nend_header\n";
        write(f("truncated.ply"), QByteArray(binHeader).replace("%1", "1000") + QByteArray(10, '\1'));
        write(f("lying.ply"), QByteArray(binHeader).replace("%1", "4294967295") + QByteArray(12, '\0'));
        write(f("lying_ascii.ply"), "ply\nformat ascii 1.0\nelement vertex 200000000\nproperty float x\nproperty float y\n"
                                    "property float z\nend_header\n1 2 3\n4 5 6\n");
        const QByteArray pcd = "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT %c\nWIDTH %n\n"
                               "HEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS %n\nDATA ascii\n1 2 3\n";
        write(f("count.pcd"), QByteArray(pcd).replace("%c", "-1 1 1").replace("%n", "1"));
        write(f("points.pcd"), QByteArray(pcd).replace("%c", "1 1 1").replace("%n", "2147483647").replace("ascii", "binary"));
        QList<QList<double>> nanPts, infPts;
        for (int i = 0; i < 100; ++i) nanPts.append({double(i), 10, 0}), infPts.append({double(i), 10, 0});
        QByteArray nanPly = asciiPly({}), infPly = asciiPly({});
        nanPly.replace("element vertex 0", "element vertex 100");
        infPly.replace("element vertex 0", "element vertex 100");
        for (int i = 0; i < 100; ++i) nanPly += "nan nan nan\n", infPly += QByteArray::number(i) + " inf 1\n";
        write(f("nan.ply"), nanPly);
        write(f("inf.ply"), infPly);
        write(f("zero.ply"), asciiPly({}));
        write(f("one.ply"), asciiPly({{50, 20, 0}}));
        write(f("three.ply"), asciiPly({{50, 20, 0}, {60, 20, 0}, {50, 30, 0}}));
        // A foot-sized box in metres, read as mm: 0.1 mm tall, under the platform cut.
        write(f("metres.ply"), asciiPly(boxSurface(0.03, 0.13, 0.0, 0.08, -0.12, 0.12, 0.004)));
        // One foot-sized box in mm with points 5 mm apart: every point isolated (3 mm radius).
        write(f("sparse_left.ply"), asciiPly(boxSurface(30, 130, 5, 80, -120, 120, 5)));
        write(f("a,b.ply"), {});
        // Poses.
        write(f("pose_nan.txt"), "1 0 0 0\n0 1 0 0\n0 0 1 nan\n0 0 0 1\n");
        write(f("pose_inf.txt"), "1 0 0 inf\n0 1 0 0\n0 0 1 0\n0 0 0 1\n");
        write(f("pose_big.txt"), "1 0 0 1e308\n0 1 0 0\n0 0 1 0\n0 0 0 1\n");
        write(f("pose_scaled.txt"), "2 0 0 0\n0 2 0 0\n0 0 2 0\n0 0 0 1\n");
        write(f("pose_short.txt"), "1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0\n");
        write(f("a_file"), "not a folder\n");
        QVERIFY(QDir().mkpath(f("readonly")));
        QVERIFY(QFile::setPermissions(f("readonly"), QFile::ReadOwner | QFile::ExeOwner));
        // A name that is not UTF-8 (Latin-1 "cafe" with e-acute): an empty cloud, to be found.
        const QByteArray latin1 = QFile::encodeName(tmp_.path()) + "/caf\xe9.ply";
        const int fd = ::open(latin1.constData(), O_CREAT | O_WRONLY | O_TRUNC, 0644);
        QVERIFY(fd >= 0);
        ::close(fd);

        // Meshes (measure, snapshot).
        write(f("empty.stl"), {});
        QByteArray stl(80, ' ');
        const quint32 triangles = 1000;
        stl += QByteArray(reinterpret_cast<const char*>(&triangles), 4) + QByteArray(50, '\0');
        write(f("truncated.stl"), stl);
        write(f("faces.ply"), "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                              "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
        write(f("lying_mesh.ply"), "ply\nformat ascii 1.0\nelement vertex 4294967295\nproperty float x\nproperty float y\n"
                                   "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                                   "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
        write(f("negative.ply"), "ply\nformat ascii 1.0\nelement vertex -5\nproperty float x\nproperty float y\n"
                                 "property float z\nend_header\n0 0 0\n");
        write(f("garbage.obj"), "v 1 2\nf 1 2 3 4 5\n\x01\x02 nonsense\n");

        // Image sets (carve) and chessboard photos (calibrate).
        for (const QString& d : {"par", "tiny", "huge", "chess"}) QVERIFY(QDir().mkpath(f(d)));
        write(f("par/a.png"), png(64, 48, 255));
        write(f("par/b.png"), png(64, 48, 255));
        write(f("par/nan_par.txt"), ("2\n" + parLine("a.png", kK, 0) + parLine("b.png", "100 0 32 0 nan 24 0 0 1", 1)).toUtf8());
        write(f("par/inf_par.txt"), ("2\n" + parLine("a.png", kK, 0) + parLine("b.png", "100 0 inf 0 100 24 0 0 1", 1)).toUtf8());
        write(f("par/singular_par.txt"), ("2\n" + parLine("a.png", kK, 0) + parLine("b.png", "0 0 0 0 0 0 0 0 0", 1)).toUtf8());
        write(f("par/truncated_par.txt"), ("3\n" + parLine("a.png", kK, 0)).toUtf8());
        QString many = "65\n";
        for (int i = 0; i < 65; ++i) many += parLine(i % 2 ? "a.png" : "b.png", kK, i);
        write(f("par/many_par.txt"), many.toUtf8());
        write(f("tiny/a.png"), png(1, 1, 255));
        write(f("tiny/b.png"), png(1, 1, 255));
        write(f("tiny/p_par.txt"), ("2\n" + parLine("a.png", kK, 0) + parLine("b.png", kK, 1)).toUtf8());
        write(f("huge/a.png"), png(64, 48, 255, 20000, 20000));  // the header claims 400 MP
        write(f("huge/b.png"), png(64, 48, 255));
        write(f("huge/p_par.txt"), ("2\n" + parLine("a.png", kK, 0) + parLine("b.png", kK, 1)).toUtf8());
        for (int i = 0; i < 3; ++i) write(f("chess/board_%1.png").arg(i), png(1, 1, 128));

        // Sessions: a camera of 20000 x 20000 px; a truncated depth image.
        QVERIFY(QProcess::execute("cp", {"-r", session_, f("session_huge_camera")}) == 0);
        QFile json(f("session_huge_camera/session.json"));
        QVERIFY(json.open(QIODevice::ReadOnly));
        QByteArray text = json.readAll();
        json.close();
        const qsizetype at = text.indexOf("\"width_px\": 640");
        QVERIFY(at > 0);
        text.replace(at, int(strlen("\"width_px\": 640")), "\"width_px\": 20000");
        const qsizetype h = text.indexOf("\"height_px\": 480");
        QVERIFY(h > 0);
        text.replace(h, int(strlen("\"height_px\": 480")), "\"height_px\": 20000");
        write(f("session_huge_camera/session.json"), text);
        // A rig of 65 cameras (the session's first camera repeated): over the 64-view limit.
        QVERIFY(QProcess::execute("cp", {"-r", session_, f("session_65_cameras")}) == 0);
        QJsonObject doc = QJsonDocument::fromJson(readWholeFile(f("session_65_cameras/session.json"))).object();
        QJsonObject rig = doc["rig"].toObject();
        QJsonArray cams = rig["cameras"].toArray();
        QVERIFY(!cams.isEmpty());
        while (cams.size() < 65) cams.append(cams.first());
        rig["cameras"] = cams;
        doc["rig"] = rig;
        write(f("session_65_cameras/session.json"), QJsonDocument(doc).toJson());
        QVERIFY(QProcess::execute("cp", {"-r", session_, f("session_truncated")}) == 0);
        const QString depth = f("session_truncated/frames/camera_1/depth_000.png");
        QByteArray d = readWholeFile(depth);
        write(depth, d.left(60));
    }

    void matrix_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<int>("code");
        QTest::addColumn<QString>("message");  // regular expression, case-insensitive
        QTest::addColumn<QString>("notMessage");  // must not match (empty: no check)

        const auto recon = [](const QStringList& more) { return QStringList{"reconstruct", "--out", "@R"} + more; };
        const QString file = "does not exist|no such|missing|not found";
        const QString reader = "truncated|ends|end of|header|vertices|vertex|points|cannot|not a|invalid|damaged|empty";
        // reconstruct: missing, empty, damaged, lying headers.
        QTest::newRow("cloud missing") << recon({"--cloud", "@T/missing.ply"}) << 1 << "missing\\.ply.*(" + file + ")|(" + file + ").*missing\\.ply" << "";
        QTest::newRow("cloud empty ply") << recon({"--cloud", "@T/empty.ply"}) << 1 << "empty\\.ply" << "";
        QTest::newRow("cloud empty pcd") << recon({"--cloud", "@T/empty.pcd"}) << 1 << "empty\\.pcd" << "";
        QTest::newRow("cloud random bytes pcd") << recon({"--cloud", "@T/random.pcd"}) << 1 << "random\\.pcd" << "";
        QTest::newRow("cloud truncated binary ply") << recon({"--cloud", "@T/truncated.ply"}) << 1 << "truncated\\.ply.*(" + reader + ")" << "bad_alloc";
        QTest::newRow("cloud ply claims 4294967295 vertices") << recon({"--cloud", "@T/lying.ply"}) << 1 << "lying\\.ply.*(" + reader + ")" << "bad_alloc";
        QTest::newRow("cloud ascii ply claims 2e8 vertices") << recon({"--cloud", "@T/lying_ascii.ply"}) << 1 << "lying_ascii\\.ply" << "bad_alloc";
        QTest::newRow("cloud pcd COUNT -1") << recon({"--cloud", "@T/count.pcd"}) << 1 << "count\\.pcd" << "bad_alloc";
        QTest::newRow("cloud pcd claims 2147483647 points") << recon({"--cloud", "@T/points.pcd"}) << 1 << "points\\.pcd" << "bad_alloc";
        // Coordinates and point counts.
        QTest::newRow("cloud of NaN") << recon({"--cloud", "@T/nan.ply"}) << 1 << "finite|nan|not a number" << "";
        QTest::newRow("cloud with inf") << recon({"--cloud", "@T/inf.ply"}) << 1 << "finite|inf|not a number" << "";
        QTest::newRow("cloud of 0 points") << recon({"--cloud", "@T/zero.ply"}) << 1 << "zero\\.ply|no (finite )?point|empty" << "";
        QTest::newRow("cloud of 1 point") << recon({"--cloud", "@T/one.ply"}) << 1 << "point|foot" << "";
        QTest::newRow("cloud of 3 points") << recon({"--cloud", "@T/three.ply"}) << 1 << "point|foot" << "";
        QTest::newRow("cloud in metres read as mm") << recon({"--units", "mm", "--cloud", "@T/metres.ply"}) << 1 << "no foot|units|points" << "";
        QTest::newRow("single sparse foot, --foot left") << recon({"--foot", "left", "--set", "register.floor=nominal", "--cloud", "@T/sparse_left.ply"}) << 1
                                                          << "kept none.*left foot|sparse|isolated|outlier|only 1 of its 1 views" << "'feet' option leaves it out";
        // Poses.
        QTest::newRow("pose with NaN") << recon({"--cloud", "@T/sparse_left.ply,@T/pose_nan.txt"}) << 1 << "pose_nan\\.txt.*not a finite" << "depth";
        QTest::newRow("pose with inf (--pose)") << recon({"--cloud", "@T/sparse_left.ply", "--pose", "@T/pose_inf.txt"}) << 1 << "pose_inf\\.txt.*not a finite" << "";
        QTest::newRow("pose with 1e308") << recon({"--cloud", "@T/sparse_left.ply,@T/pose_big.txt"}) << 1 << "pose_big\\.txt.*not a finite" << "";
        QTest::newRow("non-rigid pose") << recon({"--cloud", "@T/sparse_left.ply,@T/pose_scaled.txt"}) << 1 << "pose_scaled\\.txt.*not a rigid" << "";
        QTest::newRow("pose of 15 numbers") << recon({"--cloud", "@T/sparse_left.ply,@T/pose_short.txt"}) << 1 << "pose_short\\.txt.*15 numbers" << "";
        QTest::newRow("--pose without its --cloud") << recon({"--pose", "@T/pose_nan.txt", "--cloud", "@T/one.ply"}) << 2 << "--pose.*must follow" << "";
        // File names.
        QTest::newRow("comma in a cloud name") << recon({"--cloud", "@T/a,b.ply"}) << 1 << "a,b\\.ply" << file;
        QTest::newRow("comma in a cloud name, --pose") << recon({"--cloud", "@T/a,b.ply", "--pose", "@T/pose_scaled.txt"}) << 1 << "a,b\\.ply" << file;
        // Limits.
        QStringList views;
        for (int i = 0; i < 65; ++i) views << "--cloud" << "@T/three.ply";
        QTest::newRow("65 views") << recon(views) << 1 << "65 views.*limit of 64" << "";
        // --out.
        QTest::newRow("reconstruct --out a file") << QStringList{"reconstruct", "--cloud", "@T/three.ply", "--out", "@T/a_file"} << 1 << "a_file.*is a file" << "";
        QTest::newRow("reconstruct --out under a file") << QStringList{"reconstruct", "--cloud", "@T/three.ply", "--out", "@T/a_file/sub"} << 1 << "a_file.*is a file" << "";
        QTest::newRow("reconstruct --out under /proc") << QStringList{"reconstruct", "--cloud", "@T/three.ply", "--out", "/proc/pedis-test"} << 1 << "/proc/pedis-test.*cannot" << "";
        if (::geteuid() != 0)  // no rights (root writes anywhere: the case needs another user)
            QTest::newRow("reconstruct --out in a read-only folder")
                << QStringList{"reconstruct", "--cloud", "@T/three.ply", "--out", "@T/readonly/out"} << 1 << "readonly.*cannot" << "";
        QTest::newRow("reconstruct --units cm") << recon({"--cloud", "@T/three.ply", "--units", "cm"}) << 2 << "--units" << "";

        // measure / snapshot: meshes.
        QTest::newRow("mesh missing") << QStringList{"measure", "@T/missing.stl"} << 1 << "missing\\.stl" << "";
        QTest::newRow("mesh empty stl") << QStringList{"measure", "@T/empty.stl"} << 1 << "empty\\.stl" << "";
        QTest::newRow("mesh truncated binary stl") << QStringList{"measure", "@T/truncated.stl"} << 1 << "truncated\\.stl" << "bad_alloc";
        QTest::newRow("mesh face index out of range") << QStringList{"measure", "@T/faces.ply"} << 1 << "faces\\.ply" << "";
        QTest::newRow("mesh ply claims 4294967295 vertices") << QStringList{"measure", "@T/lying_mesh.ply"} << 1 << "lying_mesh\\.ply" << "bad_alloc";
        QTest::newRow("mesh ply negative count") << QStringList{"measure", "@T/negative.ply"} << 1 << "negative\\.ply" << "";
        QTest::newRow("mesh obj garbage") << QStringList{"measure", "@T/garbage.obj"} << 1 << "garbage\\.obj" << "";
        QTest::newRow("snapshot --out under /proc") << QStringList{"snapshot", "@T/faces.ply", "--out", "/proc/pedis-test.png"} << 1 << "/proc/pedis-test\\.png" << "faces";
        QTest::newRow("snapshot --out a folder") << QStringList{"snapshot", "@T/faces.ply", "--out", "@R"} << 1 << "is a folder" << "";

        // carve: cameras and images.
        const auto carve = [](const QString& images, const QString& par) {
            return QStringList{"carve", "--images", "@T/" + images, "--par", "@T/" + images + "/" + par, "--threshold", "0.5", "--out", "@R"};
        };
        QTest::newRow("carve NaN in _par.txt") << carve("par", "nan_par.txt") << 1 << "nan_par\\.txt.*line 3.*not a finite" << "";
        QTest::newRow("carve inf in _par.txt") << carve("par", "inf_par.txt") << 1 << "inf_par\\.txt.*not a finite" << "";
        QTest::newRow("carve singular K") << carve("par", "singular_par.txt") << 1 << "singular_par\\.txt.*not invertible" << "";
        QTest::newRow("carve truncated _par.txt") << carve("par", "truncated_par.txt") << 1 << "truncated" << "";
        QTest::newRow("carve 65 views") << carve("par", "many_par.txt") << 1 << "65 images.*limit of 64" << "";
        QTest::newRow("carve 1x1 images") << carve("tiny", "p_par.txt") << 1 << "1 x 1 px.*at least 16" << "";
        QTest::newRow("carve image header of 400 MP") << carve("huge", "p_par.txt") << 1 << "20000 x 20000.*limit of 100 MP" << "";
        QTest::newRow("carve --out under /proc") << QStringList{"carve", "--images", "@T/par", "--par", "@T/par/nan_par.txt", "--out", "/proc/pedis-test"} << 1 << "/proc/pedis-test" << "nan_par";

        // run: sessions and --out.
        QTest::newRow("run camera of 20000 x 20000") << QStringList{"run", "@T/session_huge_camera", "--out", "@R"} << 1 << "20000 x 20000.*limits" << "";
        QTest::newRow("run 65 cameras") << QStringList{"run", "@T/session_65_cameras", "--out", "@R"} << 1 << "65 cameras.*limit of 64" << "";
        QTest::newRow("run truncated depth image") << QStringList{"run", "@T/session_truncated", "--out", "@R"} << 1 << "depth_000\\.png" << "";
        QTest::newRow("run --out a file") << QStringList{"run", "@S", "--out", "@T/a_file"} << 1 << "a_file.*is a file" << "";
        QTest::newRow("run --out under /proc") << QStringList{"run", "@S", "--out", "/proc/pedis-test"} << 1 << "/proc/pedis-test.*cannot" << "";
        QTest::newRow("run --snapshot under /proc") << QStringList{"run", "@S", "--out", "@R", "--snapshot", "/proc/pedis-test.png"} << 1 << "--snapshot.*/proc/pedis-test\\.png" << "";
        QTest::newRow("run unknown pipeline") << QStringList{"run", "no-such-pipeline", "--out", "@R"} << 2 << "no-such-pipeline|pipeline" << "";

        // simulate, calibrate.
        QTest::newRow("simulate --out a file") << QStringList{"simulate", "foot-rgbd", "--frames", "1", "--out", "@T/a_file"} << 1 << "a_file.*is a file" << "";
        QTest::newRow("simulate --out a session") << QStringList{"simulate", "foot-rgbd", "--frames", "1", "--out", "@S"} << 1 << "already holds a session" << "";
        QTest::newRow("simulate --frames 0") << QStringList{"simulate", "foot-rgbd", "--frames", "0", "--out", "@R"} << 2 << "--frames" << "";
        QTest::newRow("calibrate 1x1 chessboard photos") << QStringList{"calibrate", "chessboard", "--images", "@T/chess", "--out", "@R/camera.json"} << 1
                                                          << "too small for a board" << "assert|error: \\(-";
        QTest::newRow("calibrate --out a folder") << QStringList{"calibrate", "chessboard", "--images", "@T/chess", "--out", "@R"} << 1 << "is a folder" << "";
    }

    void matrix() {
        QFETCH(QStringList, args);
        QFETCH(int, code);
        QFETCH(QString, message);
        QFETCH(QString, notMessage);
        const QMap<QString, QByteArray> before = hashes(results_);
        const QStringList parentBefore = QDir(tmp_.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot);
        const Run r = cli(expand(args));
        QVERIFY2(r.code == code, qPrintable(QStringLiteral("exit %1, expected %2: %3").arg(r.code).arg(code).arg(r.err)));
        const QRegularExpression re(message, QRegularExpression::CaseInsensitiveOption | QRegularExpression::DotMatchesEverythingOption);
        QVERIFY2(re.match(r.err).hasMatch(), qPrintable("'" + message + "' not in: " + r.err));
        if (!notMessage.isEmpty())
            QVERIFY2(!QRegularExpression(notMessage, QRegularExpression::CaseInsensitiveOption).match(r.err).hasMatch(),
                     qPrintable("'" + notMessage + "' in: " + r.err));
        // A bad input is refused in one line (the stage tables of `run` aside: the last line).
        QVERIFY2(!r.err.trimmed().isEmpty(), "no message");
        QCOMPARE(hashes(results_), before);  // earlier results byte-identical, nothing added
        QCOMPARE(QDir(tmp_.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot), parentBefore);
        QVERIFY(!QFileInfo::exists("/proc/pedis-test"));
    }

    void nonUtf8NameIsFound() {
        // The shell passes the Latin-1 bytes as they are (QProcess would encode them as UTF-8).
        const QMap<QString, QByteArray> before = hashes(results_);
        const Run r = runCli("/bin/sh", {"-c", "exec \"$0\" reconstruct --cloud \"$1/$(printf 'caf\\351.ply')\" --out \"$2\"",
                                         PEDIS_CLI, tmp_.path(), results_});
        QCOMPARE(r.code, 1);
        QVERIFY2(!QRegularExpression("does not exist|no such file", QRegularExpression::CaseInsensitiveOption).match(r.err).hasMatch(),
                 qPrintable(r.err));
        QVERIFY2(r.err.contains("caf"), qPrintable(r.err));
        QCOMPARE(hashes(results_), before);
    }

    void successReplacesSameNamesAndKeepsOthers() {
        // A successful run moves its files over their namesakes and leaves other files alone
        // (app/cli/OutputFolder.h); nothing staged is left beside the folder.
        const QString out = f("rerun");
        QVERIFY(QProcess::execute("cp", {"-r", results_, out}) == 0);
        write(out + "/measurements.json", "{\"stale\": true}");
        write(out + "/notes.txt", "the user's own file\n");
        const Run r = cli({"run", session_, "--out", out});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        // (measurements.json holds the run's timings: compared by its feet, not byte for byte.)
        const QJsonObject now = QJsonDocument::fromJson(readWholeFile(out + "/measurements.json")).object(),
                          first = QJsonDocument::fromJson(readWholeFile(results_ + "/measurements.json")).object();
        QVERIFY(!now.contains("stale"));
        QCOMPARE(now["left"], first["left"]);
        QCOMPARE(now["right"], first["right"]);
        QCOMPARE(readWholeFile(out + "/notes.txt"), QByteArray("the user's own file\n"));
        for (const QString& e : QDir(tmp_.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot))
            QVERIFY2(!e.contains(".partial-"), qPrintable(e));
    }
};

QTEST_GUILESS_MAIN(TestBadInputs)
#include "test_bad_inputs.moc"
