// `pedis-cli simulate foot-rgbd --realism ...` end to end (issue 19 part 5): --realism none is
// today's session byte for byte; --realism d435 records every fault's actual values in
// ground_truth.json, and --export-clouds writes Open3D-style double PLYs in metres with the
// nominal poses, whose points lie on the true surfaces (true pose, the view's sway).
#include <vtkCellLocator.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <Eigen/Geometry>
#include <QCryptographicHash>
#include <QDirIterator>
#include <QJsonArray>
#include <QJsonDocument>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtEndian>
#include <QtTest>
#include <algorithm>

#include "core/AtomicFile.h"
#include "geometry/Camera.h"
#include "geometry/MeshBuilders.h"
#include "io/MeshIO.h"
#include "render/VtkConvert.h"
#include "simulation/RgbdSession.h"

using namespace pedis;

namespace {

int cli(const QStringList& args, QString* err = nullptr) {
    QProcess p;
    p.start(PEDIS_CLI, args);
    if (!p.waitForFinished(600000)) return -1;
    if (err) *err = QString::fromUtf8(p.readAllStandardError());
    return p.exitCode();
}

QMap<QString, QByteArray> digests(const QString& dir) {
    QMap<QString, QByteArray> out;
    QDirIterator it(dir, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString f = it.next();
        out[QDir(dir).relativeFilePath(f)] = QCryptographicHash::hash(readWholeFile(f), QCryptographicHash::Sha1).toHex();
    }
    return out;
}

QJsonObject readJson(const QString& path) { return QJsonDocument::fromJson(readWholeFile(path)).object(); }

Eigen::Isometry3d matrixFromJson(const QJsonArray& rows) {
    Eigen::Matrix4d M;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) M(r, c) = rows.at(r).toArray().at(c).toDouble();
    Eigen::Isometry3d T;
    T.matrix() = M;
    return T;
}

// An Open3D-style PLY read by hand: the exact header, then N records of 3 doubles + 3 bytes.
// Returns false (with the reason) when the bytes do not match.
bool readOpen3dPly(const QString& path, std::vector<Eigen::Vector3d>* points, QString* why) {
    const QByteArray bytes = readWholeFile(path);
    const qsizetype end = bytes.indexOf("end_header\n");
    if (end < 0) return *why = "no end_header", false;
    const QByteArray header = bytes.left(end + 11);
    const QList<QByteArray> lines = header.split('\n');
    if (lines.size() < 3 || !lines[2].startsWith("comment Created by Open3D")) return *why = "no Open3D comment", false;
    const QByteArray countLine = lines.size() > 3 ? lines[3] : QByteArray();
    bool ok = false;
    const qsizetype n = countLine.mid(15).toLongLong(&ok);
    const QByteArray expected = "ply\nformat binary_little_endian 1.0\ncomment Created by Open3D\nelement vertex " +
                                QByteArray::number(n) +
                                "\nproperty double x\nproperty double y\nproperty double z\nproperty uchar red\n"
                                "property uchar green\nproperty uchar blue\nend_header\n";
    if (!ok || !countLine.startsWith("element vertex ") || header != expected) return *why = "header: " + header, false;
    if (bytes.size() != header.size() + n * 27)
        return *why = QStringLiteral("%1 bytes, %2 expected").arg(bytes.size()).arg(header.size() + n * 27), false;
    points->clear();
    const char* p = bytes.constData() + header.size();
    for (qsizetype i = 0; i < n; ++i, p += 27)
        points->emplace_back(qFromLittleEndian<double>(p), qFromLittleEndian<double>(p + 8),
                             qFromLittleEndian<double>(p + 16));
    return true;
}

Eigen::Matrix4d readPose(const QString& path) {
    const QStringList words = QString::fromUtf8(readWholeFile(path)).split(QRegularExpression("\\s+"), Qt::SkipEmptyParts);
    Eigen::Matrix4d T = Eigen::Matrix4d::Zero();
    for (int i = 0; i < std::min<qsizetype>(16, words.size()); ++i) T(i / 4, i % 4) = words[i].toDouble();
    return T;
}

// Distances (mm) of the exported points of every view to the true surfaces (feet, legs,
// background, the floor y = 0), each point taken to the world through the view's TRUE pose and,
// in `nominal` (when given), through its NOMINAL pose; the subject as the view saw it (its sway).
// Every `step`-th point; with `subjectOnly`, only points that the true pose puts on the subject
// (within 250 mm of the centre, above 3 mm).
std::vector<double> distances(const QString& session, const QString& clouds, int step, bool subjectOnly,
                              std::vector<double>* nominal = nullptr) {
    const QJsonObject gt = readJson(session + "/ground_truth.json");
    const QJsonObject sj = readJson(session + "/session.json");
    geometry::TriangleMesh subject = io::readMesh(session + "/ground_truth/left.ply");
    geometry::appendMesh(subject, io::readMesh(session + "/ground_truth/right.ply"));
    const QJsonObject surfaces = gt["surfaces"].toObject();
    if (surfaces.contains("legs")) geometry::appendMesh(subject, io::readMesh(session + "/" + surfaces["legs"].toString()));
    geometry::TriangleMesh background;
    if (surfaces.contains("background")) background = io::readMesh(session + "/" + surfaces["background"].toString());
    const QJsonArray trueCams = gt["calibration"].toObject()["cameras"].toArray();
    const QJsonArray nominalCams = sj["rig"].toObject()["cameras"].toArray();
    const QJsonArray sway = gt["realism"].toObject()["sway"].toArray();
    std::vector<double> out;
    for (int v = 0; v < trueCams.size(); ++v) {
        // The subject as view v saw it (S_v x true), the background as it stands.
        const Eigen::Isometry3d S = matrixFromJson(sway.at(v).toObject()["T_view_true"].toArray());
        geometry::TriangleMesh scene = subject;
        for (auto& p : scene.vertices_mm) p = (S * p.cast<double>()).cast<float>();
        geometry::appendMesh(scene, background);
        vtkNew<vtkCellLocator> locator;
        auto pd = render::meshToPolyData(scene, false).poly;
        locator->SetDataSet(pd);
        locator->BuildLocator();
        const auto distance = [&](const Eigen::Vector3d& pw) {
            double closest[3], d2;
            vtkIdType cell;
            int sub;
            Eigen::Vector3d q = pw;
            locator->FindClosestPoint(q.data(), closest, cell, sub, d2);
            return std::min(std::sqrt(d2), std::abs(pw.y()));
        };
        const geometry::Camera cam = geometry::cameraFromJson(trueCams.at(v).toObject());
        const geometry::Camera rough = geometry::cameraFromJson(nominalCams.at(v).toObject());
        std::vector<Eigen::Vector3d> points;
        QString why;
        const QString name = QStringLiteral("%1/view_%2.ply").arg(clouds).arg(v + 1, 2, 10, QLatin1Char('0'));
        if (!readOpen3dPly(name, &points, &why)) qFatal("%s: %s", qPrintable(name), qPrintable(why));
        for (std::size_t i = 0; i < points.size(); i += std::size_t(step)) {
            const Eigen::Vector3d p_mm = points[i] * 1000.0;
            const Eigen::Vector3d pw = cam.T_world_camera * p_mm;
            if (subjectOnly && (pw.y() <= 3 || std::hypot(pw.x(), pw.z()) >= 250)) continue;
            out.push_back(distance(pw));
            if (nominal) nominal->push_back(distance(rough.T_world_camera * p_mm));
        }
    }
    return out;
}

double quantile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[std::size_t(q * double(v.size() - 1))];
}

const QStringList kSmall = {"--set", "voxel_mm=2", "--set", "turntable_width_px=212", "--set", "turntable_height_px=120"};

}  // namespace

class TestRgbdRealismSession : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    QString d435_, d435Clouds_;

private slots:
    void initTestCase() {
        QVERIFY(tmp_.isValid());
        d435_ = tmp_.filePath("d435");
        d435Clouds_ = tmp_.filePath("d435-clouds");
        QString err;
        QCOMPARE(cli(QStringList{"simulate", "foot-rgbd", "--realism", "d435", "--out", d435_, "--seed", "3",
                                 "--frames", "2", "--export-clouds", d435Clouds_} + kSmall, &err),
                 0);
    }

    void realismNoneIsTodaysSession() {
        const QString a = tmp_.filePath("default"), b = tmp_.filePath("none");
        QString err;
        QCOMPARE(cli({"simulate", "foot-rgbd", "--out", a, "--seed", "4", "--frames", "1", "--set", "voxel_mm=2"}, &err), 0);
        QCOMPARE(cli({"simulate", "foot-rgbd", "--realism", "none", "--out", b, "--seed", "4", "--frames", "1", "--set",
                      "voxel_mm=2"}, &err), 0);
        // And the library's defaults, no preset applied (the simulator the other tests use).
        const QString lib = tmp_.filePath("library");
        simulation::RgbdSimOptions o;
        o.frames = 1;
        o.phantom.voxel_mm = 2;
        simulation::writeRgbdSession(lib, o, 4);
        const auto da = digests(a), db = digests(b), dl = digests(lib);
        QVERIFY(da.contains("ground_truth.json") && da.contains("frames/camera_1/depth_000.png"));
        QCOMPARE(da, db);
        QCOMPARE(da, dl);
        QVERIFY(!readJson(a + "/ground_truth.json").contains("realism"));
        QVERIFY(!readJson(a + "/session.json")["capture"].toObject().contains("realism"));
        // An unknown preset is refused and writes nothing.
        const QString c = tmp_.filePath("bad");
        QCOMPARE(cli({"simulate", "foot-rgbd", "--realism", "kinect", "--out", c}, &err), 2);  // usage error
        QVERIFY2(err.contains("--realism") && err.contains("d435"), qPrintable(err));
        QVERIFY(!QFileInfo::exists(c + "/session.json"));
    }

    void d435SessionRecordsEveryFault() {
        const QJsonObject gt = readJson(d435_ + "/ground_truth.json"), sj = readJson(d435_ + "/session.json");
        QCOMPARE(sj["rig"].toObject()["type"].toString(), QStringLiteral("simulated D435 turntable x8"));
        const QJsonArray nominal = sj["rig"].toObject()["cameras"].toArray();
        const QJsonArray exact = gt["calibration"].toObject()["cameras"].toArray();
        QCOMPARE(nominal.size(), 8);
        QCOMPARE(exact.size(), 8);
        QVERIFY(QFileInfo::exists(d435_ + "/frames/camera_8/depth_001.png"));
        const QJsonObject realism = gt["realism"].toObject();
        const QJsonArray views = realism["views"].toArray();
        QCOMPARE(views.size(), 8);
        for (int v = 0; v < 8; ++v) {
            // Nominal (session.json) against true (ground truth): 10-30 mm and 3-10°, as recorded.
            const geometry::Camera n = geometry::cameraFromJson(nominal.at(v).toObject());
            const geometry::Camera t = geometry::cameraFromJson(exact.at(v).toObject());
            const double offset = (n.T_world_camera.translation() - t.T_world_camera.translation()).norm();
            const double angle = Eigen::AngleAxisd(n.T_world_camera.linear() * t.T_world_camera.linear().transpose()).angle() * 180 / M_PI;
            QVERIFY2(offset >= 10 - 1e-6 && offset <= 30 + 1e-6, qPrintable(QString::number(offset)));
            QVERIFY2(angle >= 3 - 1e-4 && angle <= 10 + 1e-4, qPrintable(QString::number(angle)));
            const QJsonObject e = views.at(v).toObject();
            QVERIFY(std::abs(e["offset_norm_mm"].toDouble() - offset) < 1e-6);
            QVERIFY(std::abs(e["rotation_deg"].toDouble() - angle) < 1e-4);
            QCOMPARE(std::hypot(t.T_world_camera.translation().x(), t.T_world_camera.translation().z()), 490.0);
        }
        // Feet: yaw within ±25° each, apart within the preset's range, legs, objects, sway.
        const QJsonObject feet = realism["feet"].toObject();
        for (const char* side : {"left", "right"}) {
            const double yaw = feet[side].toObject()["yaw_deg"].toDouble();
            QVERIFY(std::abs(yaw) <= 25);
            // The truth's landmarks are of the true (posed) feet: the pternion and the longest
            // toe tip, ends of the sole outline, lie on the true foot's outline seen from above.
            const geometry::TriangleMesh mesh = io::readMesh(d435_ + "/ground_truth/" + side + ".ply");
            for (const char* lm : {"pternion", "longest_toe_tip"}) {
                const QJsonArray a = gt[side].toObject()["landmarks"].toObject()[lm].toArray();
                const Eigen::Vector2f p(float(a.at(0).toDouble()), float(a.at(2).toDouble()));
                float best = 1e9f;
                for (const auto& q : mesh.vertices_mm) best = std::min(best, (Eigen::Vector2f(q.x(), q.z()) - p).norm());
                QVERIFY2(best < 3, qPrintable(QStringLiteral("%1 %2 is %3 mm off the true foot").arg(side, lm).arg(best)));
            }
        }
        const double gap = realism["feet_gap_mm"].toDouble();
        QVERIFY2(gap >= 14 && gap <= 151, qPrintable(QString::number(gap)));
        QVERIFY(realism["legs"].toObject()["present"].toBool());
        QVERIFY(QFileInfo::exists(d435_ + "/ground_truth/legs.ply"));
        QCOMPARE(realism["objects"].toArray().size(), 5);  // four objects and the backdrop
        const QJsonArray sway = realism["sway"].toArray();
        QCOMPARE(sway.size(), 8);
        QCOMPARE(sway.at(0).toObject()["max_displacement_mm"].toDouble(), 0.0);
        for (const auto& w : sway) {
            const double d = w.toObject()["max_displacement_mm"].toDouble();
            QVERIFY(d >= 0 && d <= 5 + 1e-9);
        }
        QCOMPARE(sj["capture"].toObject()["realism"].toObject()["rig"].toString(), QStringLiteral("turntable8"));
    }

    void exportedCloudsAreOpen3dPlysWithNominalPoses() {
        const QJsonArray nominal = readJson(d435_ + "/session.json")["rig"].toObject()["cameras"].toArray();
        for (int v = 0; v < 8; ++v) {
            const QString base = QStringLiteral("%1/view_%2").arg(d435Clouds_).arg(v + 1, 2, 10, QLatin1Char('0'));
            std::vector<Eigen::Vector3d> points;
            QString why;
            QVERIFY2(readOpen3dPly(base + ".ply", &points, &why), qPrintable(why));
            QVERIFY(points.size() > 5000);
            for (std::size_t i = 0; i < points.size(); i += 97)  // metres, camera frame: in front, < 3 m
                QVERIFY(points[i].z() > 0.15 && points[i].z() <= 3.0);
            const Eigen::Matrix4d T = readPose(base + ".pose.txt");
            Eigen::Matrix4d expected = geometry::cameraFromJson(nominal.at(v).toObject()).T_world_camera.matrix();
            expected.topRightCorner<3, 1>() /= 1000.0;
            QVERIFY2((T - expected).norm() < 1e-9, qPrintable(base));
        }
        // Another export into the same folder is refused: nothing is overwritten.
        QString err;
        QCOMPARE(cli(QStringList{"simulate", "foot-rgbd", "--realism", "d435", "--out", tmp_.filePath("again"),
                                 "--frames", "1", "--export-clouds", d435Clouds_} + kSmall, &err),
                 1);
        QVERIFY2(err.contains("already holds exported clouds"), qPrintable(err));
    }

    void exportedPointsLieOnTheTrueSurfaces() {
        // Noise-free sensor, all rig faults on: the averaged whole-mm depths put every point on
        // the surfaces to the depth rounding (0.5 mm along the ray).
        const QString s = tmp_.filePath("exact"), clouds = tmp_.filePath("exact-clouds");
        QString err;
        const QStringList quiet = {"--set", "depth_sigma_at_1m_mm=0", "--set", "axial_sigma_at_500_mm=0",
                                   "--set", "flying_pixel_probability=0", "--set", "dropout_probability=0",
                                   "--set", "disparity_subpixel_px=0", "--set", "speckle_holes_per_100k_px=0",
                                   "--set", "multipath_mm=0"};
        QCOMPARE(cli(QStringList{"simulate", "foot-rgbd", "--realism", "d435", "--out", s, "--seed", "8", "--frames",
                                 "2", "--export-clouds", clouds} + kSmall + quiet, &err),
                 0);
        const std::vector<double> exact = distances(s, clouds, 3, false);
        QVERIFY(exact.size() > 20000);
        QVERIFY2(quantile(exact, 0.999) < 1.0, qPrintable(QString::number(quantile(exact, 0.999))));
        // The D435 session's subject: on the surfaces within its noise (σ ≈ 2-3 mm at 0.5-0.65 m
        // over two frames, 4-5 mm disparity steps at this image size, flying pixels at the
        // edges, multipath near the floor); the same points through the nominal poses far off.
        std::vector<double> rough;
        const std::vector<double> noisy = distances(d435_, d435Clouds_, 2, true, &rough);
        QVERIFY(noisy.size() > 3000);
        QVERIFY2(quantile(noisy, 0.5) < 3.0, qPrintable(QString::number(quantile(noisy, 0.5))));
        QVERIFY2(quantile(rough, 0.5) > quantile(noisy, 0.5) + 3,
                 qPrintable(QStringLiteral("%1 mm through the nominal poses, %2 mm through the true ones")
                                .arg(quantile(rough, 0.5))
                                .arg(quantile(noisy, 0.5))));
    }
};

QTEST_GUILESS_MAIN(TestRgbdRealismSession)
#include "test_rgbd_realism_session.moc"
