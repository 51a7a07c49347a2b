// Point-cloud and mesh input that never misreads (issue 19 part 1, issue 18 part 1): files written
// by PCL, Open3D-style and MeshLab-style PLY built byte by byte, and our own writers read back
// through io::readCloud / io::readMesh (io/formats); damaged and lying files are refused with a
// message naming the problem; `--units auto` infers m or mm from the extent.
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <QDir>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <cstring>
#include <functional>
#include <random>

#include "TestMeshes.h"
#include "core/AtomicFile.h"
#include "core/Error.h"
#include "io/CloudFiles.h"
#include "io/CloudIO.h"
#include "io/MeshIO.h"

using namespace pedis;

namespace {

/// What a reader must give back: finite points, unit normals, colours.
struct Expected {
    std::vector<Eigen::Vector3d> points;
    std::vector<Eigen::Vector3f> normals;
    std::vector<geometry::Rgb8> colors;
};

bool near(double got, double want) { return std::abs(got - want) <= 1e-6 * std::abs(want) + 1e-9; }

/// Compares a cloud read with `want` (1e-6 relative), normals and colours included when expected.
QString compare(const geometry::PointCloud& got, const Expected& want, double scale = 1.0) {
    if (got.size() != want.points.size())
        return QStringLiteral("%1 points read, %2 expected").arg(got.size()).arg(want.points.size());
    for (std::size_t i = 0; i < got.size(); ++i)
        for (int a = 0; a < 3; ++a)
            if (!near(got.points_mm[i][a], scale * want.points[i][a]))
                return QStringLiteral("point %1 axis %2: %3, expected %4").arg(i).arg(a).arg(got.points_mm[i][a], 0, 'g', 12).arg(scale * want.points[i][a], 0, 'g', 12);
    if (got.normals.size() != want.normals.size())
        return QStringLiteral("%1 normals read, %2 expected").arg(got.normals.size()).arg(want.normals.size());
    for (std::size_t i = 0; i < got.normals.size(); ++i)
        if ((got.normals[i] - want.normals[i]).norm() > 1e-6f) return QStringLiteral("normal %1 differs").arg(i);
    if (got.colors != want.colors)
        return QStringLiteral("colours differ (%1 read, %2 expected)").arg(got.colors.size()).arg(want.colors.size());
    return {};
}

/// A point of each PCL type for index i (the 7th is NaN: organised clouds mark holes so).
void fill(pcl::PointXYZ& p, int i, Expected& e, std::mt19937& rng) {
    std::uniform_real_distribution<float> u(-300.f, 300.f);
    p.x = u(rng), p.y = u(rng), p.z = u(rng);
    if (i == 7) p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
    else e.points.emplace_back(p.x, p.y, p.z);
}
void fill(pcl::PointXYZRGB& p, int i, Expected& e, std::mt19937& rng) {
    pcl::PointXYZ q;
    fill(q, i, e, rng);
    p.x = q.x, p.y = q.y, p.z = q.z;
    p.r = std::uint8_t(rng()), p.g = std::uint8_t(rng()), p.b = std::uint8_t(rng());
    if (i != 7) e.colors.push_back({p.r, p.g, p.b});
}
void fill(pcl::PointNormal& p, int i, Expected& e, std::mt19937& rng) {
    pcl::PointXYZ q;
    fill(q, i, e, rng);
    p.x = q.x, p.y = q.y, p.z = q.z;
    std::normal_distribution<float> g;
    const Eigen::Vector3f n = Eigen::Vector3f(g(rng), g(rng), g(rng)).normalized();
    p.normal_x = n.x(), p.normal_y = n.y(), p.normal_z = n.z(), p.curvature = 0.25f;
    if (i != 7) e.normals.push_back(n);
}

template <class P>
Expected writeWithPcl(const QString& writer, const QString& path) {
    pcl::PointCloud<P> cloud;
    Expected e;
    std::mt19937 rng(5);
    for (int i = 0; i < 200; ++i) {
        P p;
        fill(p, i, e, rng);
        cloud.push_back(p);
    }
    cloud.is_dense = false;
    const std::string f = path.toStdString();
    int rc = -1;
    if (writer == "pcd_ascii") rc = pcl::io::savePCDFileASCII(f, cloud);
    else if (writer == "pcd_binary") rc = pcl::io::savePCDFileBinary(f, cloud);
    else if (writer == "pcd_compressed") rc = pcl::io::savePCDFileBinaryCompressed(f, cloud);
    else if (writer == "ply_ascii") rc = pcl::io::savePLYFileASCII(f, cloud);
    else if (writer == "ply_binary") rc = pcl::io::savePLYFileBinary(f, cloud);
    if (rc < 0) throw std::runtime_error("PCL could not write " + f);
    return e;
}

void put(QByteArray& b, const void* v, int n, bool bigEndian) {
    const char* c = static_cast<const char*>(v);
    for (int i = 0; i < n; ++i) b.append(c[bigEndian ? n - 1 - i : i]);
}

/// An Open3D-written cloud: header exactly as Open3D writes it, double x/y/z and nx/ny/nz,
/// uchar colours; coordinates in metres with all of a double's digits.
QByteArray open3dPly(const Expected& e, bool bigEndian) {
    QByteArray b = "ply\nformat ";
    b += bigEndian ? "binary_big_endian" : "binary_little_endian";
    b += " 1.0\ncomment Created by Open3D\nelement vertex " + QByteArray::number(qulonglong(e.points.size())) +
         "\nproperty double x\nproperty double y\nproperty double z\nproperty double nx\nproperty double ny\n"
         "property double nz\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
    for (std::size_t i = 0; i < e.points.size(); ++i) {
        for (int a = 0; a < 3; ++a) put(b, &e.points[i][a], 8, bigEndian);
        for (int a = 0; a < 3; ++a) {
            const double n = e.normals[i][a];
            put(b, &n, 8, bigEndian);
        }
        b.append(reinterpret_cast<const char*>(e.colors[i].data()), 3);
    }
    return b;
}

Expected metreCloud(int n) {
    Expected e;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-0.3, 0.3);
    std::normal_distribution<float> g;
    for (int i = 0; i < n; ++i) {
        e.points.emplace_back(u(rng) + 1e-9 * i, std::abs(u(rng)) * 0.5, u(rng));
        e.normals.push_back(Eigen::Vector3f(g(rng), g(rng), g(rng)).normalized());
        e.colors.push_back({std::uint8_t(rng()), std::uint8_t(rng()), std::uint8_t(rng())});
    }
    return e;
}

}  // namespace

class TestCloudFormats : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;

    QString file(const QString& name, const QByteArray& bytes) {
        const QString path = tmp_.filePath(name);
        writeFileAtomically(path, bytes);
        return path;
    }
    /// `read` must throw pedis::Error naming the file and every fragment.
    void refused(const std::function<void()>& read, const QString& path, const QStringList& fragments) {
        try {
            read();
        } catch (const Error& e) {
            QVERIFY2(e.message().contains(QFileInfo(path).fileName()), qPrintable(e.message()));
            for (const QString& f : fragments) QVERIFY2(e.message().contains(f), qPrintable(e.message() + " lacks: " + f));
            QVERIFY2(!e.message().contains('\n'), qPrintable(e.message()));
            return;
        }
        QFAIL(qPrintable(path + " was read; it must be refused"));
    }
    void cloudRefused(const QString& name, const QByteArray& bytes, const QStringList& fragments) {
        const QString path = file(name, bytes);
        refused([&] { io::readCloud(path); }, path, fragments);
    }
    void meshRefused(const QString& name, const QByteArray& bytes, const QStringList& fragments) {
        const QString path = file(name, bytes);
        refused([&] { io::readMesh(path); }, path, fragments);
    }

private slots:
    void pclWrittenFilesReadBack_data() {
        QTest::addColumn<QString>("writer");
        QTest::addColumn<QString>("type");
        for (const char* w : {"pcd_ascii", "pcd_binary", "pcd_compressed", "ply_ascii", "ply_binary"})
            for (const char* t : {"PointXYZ", "PointXYZRGB", "PointNormal"})
                QTest::newRow(qPrintable(QString("%1 %2").arg(w, t))) << QString(w) << QString(t);
    }
    void pclWrittenFilesReadBack() {
        QFETCH(QString, writer);
        QFETCH(QString, type);
        const QString path = tmp_.filePath(QString("pcl_%1_%2.%3").arg(writer, type, writer.left(3)));
        const Expected e = type == "PointXYZ"      ? writeWithPcl<pcl::PointXYZ>(writer, path)
                           : type == "PointXYZRGB" ? writeWithPcl<pcl::PointXYZRGB>(writer, path)
                                                   : writeWithPcl<pcl::PointNormal>(writer, path);
        QCOMPARE(e.points.size(), std::size_t(199));  // the NaN point is dropped
        const QString diff = compare(io::readCloud(path), e);
        QVERIFY2(diff.isEmpty(), qPrintable(diff));
    }
    void open3dDoublePlyInMetres_data() {
        QTest::addColumn<bool>("bigEndian");
        QTest::newRow("little endian") << false;
        QTest::newRow("big endian") << true;
    }
    void open3dDoublePlyInMetres() {
        QFETCH(bool, bigEndian);
        const Expected e = metreCloud(500);
        const QString path = file(bigEndian ? "o3d_be.ply" : "o3d_le.ply", open3dPly(e, bigEndian));
        QString diff = compare(io::readCloud(path, 1000.0), e, 1000.0);
        QVERIFY2(diff.isEmpty(), qPrintable(diff));
        // Through the stage's loader with --units auto: metres inferred, points in mm.
        io::LoadCloudsOptions o;
        o.files = path;
        const geometry::CameraClouds c = io::loadClouds(o);
        QCOMPARE(c.inputUnits, QString("m"));
        QVERIFY(c.unitsInferred);
        diff = compare(c.clouds.at(0), e, 1000.0);
        QVERIFY2(diff.isEmpty(), qPrintable(diff));
    }
    void meshlabAsciiPlyWithFacesAndExtraProperties() {
        // quality before the colours, a list, then a property after the list; a quad; CRLF.
        const QByteArray ply =
            "ply\r\nformat ascii 1.0\r\ncomment VCGLIB generated\r\nelement vertex 5\r\nproperty float x\r\n"
            "property float y\r\nproperty float z\r\nproperty float quality\r\nproperty uchar red\r\n"
            "property uchar green\r\nproperty uchar blue\r\nproperty uchar alpha\r\nelement face 2\r\n"
            "property list uchar int vertex_indices\r\nproperty uchar flags\r\nend_header\r\n"
            "0 0 0 0.5 10 20 30 255\r\n100 0 0 1.5 40 50 60 255\r\n100 100 0 2 70 80 90 255\r\n"
            "0 100 0 3 1 2 3 255\r\n50 50 80.25 4 4 5 6 255\r\n4 0 1 2 3 7\r\n3 0 1 4 0\r\n";
        const QString path = file("meshlab.ply", ply);
        const geometry::TriangleMesh m = io::readMesh(path);
        QCOMPARE(m.vertices_mm.size(), std::size_t(5));
        QCOMPARE(m.vertices_mm[4], Eigen::Vector3f(50, 50, 80.25f));
        // The quad fan-triangulated, in file order.
        const std::vector<Eigen::Vector3i> tris{{0, 1, 2}, {0, 2, 3}, {0, 1, 4}};
        QCOMPARE(m.triangles, tris);
        QCOMPARE(m.colors.size(), std::size_t(5));
        QCOMPARE(m.colors[2], (geometry::Rgb8{70, 80, 90}));
        // As a cloud: its vertices.
        const geometry::PointCloud c = io::readCloud(path);
        QCOMPARE(c.size(), std::size_t(5));
        QCOMPARE(c.points_mm[1], Eigen::Vector3f(100, 0, 0));
        QCOMPARE(c.colors[4], (geometry::Rgb8{4, 5, 6}));
    }
    void floatColoursAndPackedRgbAreConverted() {
        const QByteArray ply = "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\n"
                               "property double z\nproperty float diffuse_red\nproperty float diffuse_green\n"
                               "property float diffuse_blue\nend_header\n1 2 3 1 0 0.5\n4 5 6 0 1 0.2\n";
        const geometry::PointCloud a = io::readCloud(file("floatcolours.ply", ply));
        QCOMPARE(a.colors, (std::vector<geometry::Rgb8>{{255, 0, 128}, {0, 255, 51}}));
        // PCL's float-packed rgb (0x00RRGGBB bits in a float), binary.
        QByteArray b = "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                       "property float z\nproperty float rgb\nend_header\n";
        const float xyz[3] = {1.5f, -2.f, 3.f};
        const std::uint32_t rgb = (12u << 16) | (34u << 8) | 56u;
        b.append(reinterpret_cast<const char*>(xyz), 12).append(reinterpret_cast<const char*>(&rgb), 4);
        const geometry::PointCloud p = io::readCloud(file("packed.ply", b));
        QCOMPARE(p.points_mm.at(0), Eigen::Vector3f(1.5f, -2.f, 3.f));
        QCOMPARE(p.colors.at(0), (geometry::Rgb8{12, 34, 56}));
        // A float colour outside 0-1 cannot be read exactly: refused, naming the property.
        QByteArray bad = ply;
        bad.replace("1 2 3 1 0 0.5", "1 2 3 200 0 0.5");
        cloudRefused("colour255.ply", bad, {"diffuse_red", "0-1"});
    }
    void ownWritersRoundTrip_data() {
        QTest::addColumn<QString>("ext");
        QTest::newRow("ply") << "ply";
        QTest::newRow("stl") << "stl";
        QTest::newRow("obj") << "obj";
    }
    void ownWritersRoundTrip() {
        QFETCH(QString, ext);
        const geometry::TriangleMesh sphere = test::sphere(40, {5, 6, 7}, 12, 24);
        const QString path = tmp_.filePath("own." + ext);
        io::writeMesh(sphere, path);
        const geometry::TriangleMesh back = io::readMesh(path);
        QCOMPARE(back.triangles.size(), sphere.triangles.size());
        const float tol = ext == "obj" ? 1e-3f : 0.f;  // OBJ is text
        if (ext == "stl") {  // merged by position: each triangle's corners where they were
            QCOMPARE(back.vertices_mm.size(), sphere.vertices_mm.size());
            for (std::size_t t = 0; t < sphere.triangles.size(); ++t)
                for (int k = 0; k < 3; ++k)
                    QCOMPARE(back.vertices_mm[std::size_t(back.triangles[t][k])], sphere.vertices_mm[std::size_t(sphere.triangles[t][k])]);
            return;
        }
        QCOMPARE(back.triangles, sphere.triangles);
        QCOMPARE(back.vertices_mm.size(), sphere.vertices_mm.size());
        for (std::size_t i = 0; i < sphere.vertices_mm.size(); ++i)
            QVERIFY2((back.vertices_mm[i] - sphere.vertices_mm[i]).norm() <= tol, qPrintable(QString::number(i)));
        // VTK's OBJ writer writes normals; its PLY writer only in some versions: when the file
        // holds them, they read back.
        const bool written = ext == "obj" || readWholeFile(path).contains("property float nx");
        QCOMPARE(back.normals.size(), written ? sphere.normals.size() : std::size_t(0));
        for (std::size_t i = 0; i < back.normals.size(); ++i)
            QVERIFY((back.normals[i] - sphere.normals[i]).norm() <= 1e-4f);
        if (ext == "ply") QCOMPARE(back.colors, sphere.colors);
    }
    void ownCloudWriterRoundTrips() {
        geometry::PointCloud c;
        const Expected e = metreCloud(300);
        for (std::size_t i = 0; i < e.points.size(); ++i) {
            c.points_mm.push_back((1000.0 * e.points[i]).cast<float>());
            c.normals.push_back(e.normals[i]);
            c.colors.push_back(e.colors[i]);
        }
        const QString path = tmp_.filePath("own_cloud.ply");
        io::writeCloud(c, path);
        const geometry::PointCloud back = io::readCloud(path);
        QCOMPARE(back.points_mm, c.points_mm);
        QCOMPARE(back.colors, c.colors);
        QCOMPARE(back.normals.size(), c.normals.size());
    }
    void damagedAndLyingFilesAreRefused() {
        const QByteArray o3d = open3dPly(metreCloud(40), false);
        const int body = int(o3d.indexOf("end_header\n")) + 11;
        cloudRefused("truncated.ply", o3d.left(body + 20 * 51 + 7), {"ends after 20 of 40 vertices"});
        meshRefused("truncated_mesh.ply", o3d.left(body + 5), {"ends after 0 of 40 vertices"});
        QByteArray lie = o3d;
        lie.replace("element vertex 40", "element vertex 4294967295");
        cloudRefused("huge.ply", lie, {"4294967295", "50 M points"});
        lie = o3d;
        lie.replace("element vertex 40", "element vertex 20000000");  // under the limit, not in the file
        cloudRefused("lying.ply", lie, {"ends after", "of 20000000 vertices"});
        lie = o3d;
        lie.replace("element vertex 40", "element vertex -3");
        cloudRefused("negative.ply", lie, {"element vertex", "negative count"});
        lie = o3d;
        lie.replace("element vertex 40", "element vertex 4x0");
        cloudRefused("damaged_element.ply", lie, {"damaged element line", "element vertex 4x0"});
        lie = o3d;
        lie.replace("property double nz", "property flt nz");
        cloudRefused("unknown_type.ply", lie, {"property nz", "unknown type 'flt'"});
        const QByteArray quad = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                "property float z\nelement face 2\nproperty list uchar uint vertex_indices\n"
                                "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 9\n";
        meshRefused("face_range.ply", quad, {"face 1", "vertex index 9", "out of range"});
        QByteArray noFaces = quad;
        noFaces.replace("element face 2", "element face 0");
        meshRefused("cloud_as_mesh.ply", noFaces.left(noFaces.indexOf("3 0 1 2")), {"is a point cloud", "no faces"});

        cloudRefused("empty.pcd", "", {"no DATA line"});
        const QByteArray pcd = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
                               "POINTS 2\nDATA ascii\n1 2 3\n4 5 6\n";
        QCOMPARE(io::readCloud(file("ok.pcd", pcd)).size(), std::size_t(2));
        QByteArray bad = pcd;
        cloudRefused("count_neg.pcd", bad.replace("COUNT 1 1 1", "COUNT -1 1 1"), {"COUNT of field x", "-1"});
        bad = pcd;
        cloudRefused("count_max.pcd", bad.replace("COUNT 1 1 1", "COUNT 1 2147483647 1"), {"COUNT of field y", "2147483647"});
        bad = pcd;
        cloudRefused("points_lie.pcd", bad.replace("POINTS 2", "POINTS 3"), {"POINTS (3)", "WIDTH x HEIGHT"});
        bad = pcd;
        cloudRefused("huge.pcd", bad.replace("WIDTH 2", "WIDTH 2000000000").replace("POINTS 2", "POINTS 2000000000"),
                     {"50 M points"});
        // binary_compressed whose sizes lie: a literal-only LZF stream of 2 points (24 bytes).
        QByteArray raw;
        for (float v : {1.f, 4.f, 2.f, 5.f, 3.f, 6.f}) raw.append(reinterpret_cast<const char*>(&v), 4);
        const auto compressed = [&](std::uint32_t packedSize, std::uint32_t rawSize) {
            QByteArray b = pcd.left(pcd.indexOf("DATA")) + "DATA binary_compressed\n";
            b.append(reinterpret_cast<const char*>(&packedSize), 4).append(reinterpret_cast<const char*>(&rawSize), 4);
            return b.append(char(23)).append(raw);  // control byte 23: a literal run of 24 bytes
        };
        const geometry::PointCloud lzf = io::readCloud(file("lzf.pcd", compressed(25, 24)));
        QCOMPARE(lzf.points_mm, (std::vector<Eigen::Vector3f>{{1, 2, 3}, {4, 5, 6}}));  // stored column-wise
        cloudRefused("lzf_packed.pcd", compressed(4000, 24), {"binary_compressed sizes lie", "4000 compressed"});
        cloudRefused("lzf_raw.pcd", compressed(25, 240), {"binary_compressed sizes lie", "240 uncompressed"});
        cloudRefused("lzf_damaged.pcd", compressed(25, 24).replace(char(23) + raw.left(1), QByteArray(1, char(30)) + raw.left(1)),
                     {"LZF"});

        QByteArray stl(80, ' ');
        const std::uint32_t claimed = 1000;
        stl.append(reinterpret_cast<const char*>(&claimed), 4).append(QByteArray(3 * 50, '\0'));
        meshRefused("lying.stl", stl, {"claims 1000 triangles", "234 bytes"});
        meshRefused("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n", {"line 5", "face vertex index 9", "out of range"});
    }
    void fuzzSeedsAreReadAndRegressionsRefused() {
        // tests/fuzz/corpus: every seed is a valid file (big-endian faces with CRLF, packed rgb,
        // LZF back references, organised double PCD with padding, a binary STL that begins with
        // "solid", OBJ colours and relative indices); every regress_* file is refused cleanly.
        const QDir root(QStringLiteral(PEDIS_SOURCE_DIR "/tests/fuzz/corpus"));
        int seeds = 0, regressions = 0;
        for (const QString format : {"ply", "pcd", "stl", "obj"}) {
            for (const QFileInfo& f : QDir(root.filePath(format)).entryInfoList(QDir::Files, QDir::Name)) {
                const bool mesh = format == "stl" || format == "obj";
                const auto read = [&] {
                    if (mesh) QVERIFY(!io::readMesh(f.filePath()).triangles.empty());
                    else QVERIFY(io::readCloud(f.filePath()).size() > 0);
                };
                if (f.fileName().startsWith("regress_")) {
                    refused(read, f.filePath(), {"cannot be read as a " + format.toUpper()});
                    ++regressions;
                } else {
                    try {
                        read();
                    } catch (const Error& e) {
                        QFAIL(qPrintable(e.message()));
                    }
                    ++seeds;
                }
            }
        }
        QVERIFY2(seeds >= 15 && regressions >= 15, qPrintable(QString("%1 seeds, %2 regressions").arg(seeds).arg(regressions)));
    }
    void moreThan64ViewsAreRefused() {
        // Issue 18 part 5: refused before any file is read (these do not exist).
        QStringList files;
        for (int i = 0; i < 65; ++i) files << tmp_.filePath(QString("view%1.ply").arg(i));
        io::LoadCloudsOptions o;
        o.files = files.join(';');
        try {
            io::loadClouds(o);
            QFAIL("65 views accepted");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("65 cloud files") && e.message().contains("64 views"), qPrintable(e.message()));
        }
    }
    void unitsAreInferredFromTheExtent() {
        // A capture in metres: two feet on a 0.6 m floor, plus a few stray points far away.
        std::vector<Eigen::Vector3f> m;
        std::mt19937 rng(3);
        std::uniform_real_distribution<float> u(-0.3f, 0.3f);
        for (int i = 0; i < 2000; ++i) m.emplace_back(u(rng), 0.5f * std::abs(u(rng)), u(rng));
        for (int i = 0; i < 5; ++i) m.emplace_back(80.f, 90.f, 100.f);  // 0.25 %: outside the 1-99 % box
        const double extent_m = io::robustExtent({&m});
        QVERIFY2(extent_m > 0.8 && extent_m < 1.1, qPrintable(QString::number(extent_m)));
        io::InputUnits r = io::resolveUnits("auto", extent_m, "x");
        QCOMPARE(r.units, QString("m"));
        QVERIFY(r.inferred);
        QCOMPARE(r.toMm, 1000.0);
        std::vector<Eigen::Vector3f> mm = m;
        for (auto& p : mm) p *= 1000.f;
        r = io::resolveUnits("auto", io::robustExtent({&mm}), "x");
        QCOMPARE(r.units, QString("mm"));
        QCOMPARE(r.toMm, 1.0);
        // Given units are not second-guessed.
        QCOMPARE(io::resolveUnits("mm", extent_m, "x").toMm, 1.0);
        QVERIFY(!io::resolveUnits("m", 1e6, "x").inferred);
        // Ambiguous (10 units: 10 m or 10 mm?) and absurd extents are refused, naming --units.
        for (double ambiguous : {10.0, 0.001, 1e5}) {
            try {
                io::resolveUnits("auto", ambiguous, "the clouds");
                QFAIL("ambiguous extent accepted");
            } catch (const Error& e) {
                QVERIFY2(e.message().contains("--units m") && e.message().contains("the clouds"), qPrintable(e.message()));
            }
        }
        // Through the loader: a cloud in mm with a pose in mm; an ambiguous one refused.
        geometry::PointCloud c;
        c.points_mm = mm;
        io::writeCloud(c, tmp_.filePath("mm.ply"));
        writeFileAtomically(tmp_.filePath("pose.txt"), "1 0 0 10\n0 1 0 0\n0 0 1 0\n0 0 0 1\n");
        io::LoadCloudsOptions o;
        o.files = tmp_.filePath("mm.ply") + "," + tmp_.filePath("pose.txt");
        const geometry::CameraClouds clouds = io::loadClouds(o);
        QCOMPARE(clouds.inputUnits, QString("mm"));
        QVERIFY(clouds.unitsInferred);
        QCOMPARE(clouds.clouds.at(0).points_mm.at(0), mm.at(0) + Eigen::Vector3f(10, 0, 0));
        QVERIFY(clouds.summary().contains("inferred"));
        for (auto& p : c.points_mm) p *= 0.01f;  // 10 units across
        io::writeCloud(c, tmp_.filePath("ambiguous.ply"));
        o.files = tmp_.filePath("ambiguous.ply");
        try {
            io::loadClouds(o);
            QFAIL("ambiguous cloud accepted");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("--units"), qPrintable(e.message()));
        }
        o.units = "mm";  // given: read as it is
        QCOMPARE(io::loadClouds(o).inputUnits, QString("mm"));
    }
};

QTEST_GUILESS_MAIN(TestCloudFormats)
#include "test_cloud_formats.moc"
