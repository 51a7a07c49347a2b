// Tower-block calibration (RGB-D document §3.3) against the simulation's ground truth: marks found
// in the document's order, exact poses recovered (not the nominal ones of session.json), §5.1
// residuals, Horn vs Eigen::umeyama, JSON round trip, applyCalibration, the stage, bad input.
#include <Eigen/Geometry>
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QtTest>
#include <random>

#include "calibration/tower/TowerCalibration.h"
#include "core/AtomicFile.h"
#include "simulation/RgbdSession.h"

using namespace pedis;
using calibration::TowerCalibration;

namespace {
Eigen::Isometry3d poseFromJson(const QJsonArray& rows) {
    Eigen::Matrix4d M;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) M(r, c) = rows[r].toArray()[c].toDouble();
    Eigen::Isometry3d T;
    T.matrix() = M;
    return T;
}
double angleDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
    return Eigen::AngleAxisd(a.transpose() * b).angle() * 180 / M_PI;
}
}  // namespace

class TestTowerCalibration : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    acquisition::AveragedCapture capture_;
    QJsonObject gt_;
    TowerCalibration cal_;

    Eigen::Isometry3d exactPose(const QString& camera) const {
        for (const auto& c : gt_["calibration"].toObject()["cameras"].toArray())
            if (c.toObject()["name"].toString() == camera) return poseFromJson(c.toObject()["T_world_camera_mm"].toArray());
        return Eigen::Isometry3d::Identity();
    }
    QJsonObject gtMarks(const QString& camera) const {
        for (const auto& c : gt_["calibration"].toObject()["tower_marks"].toArray())
            if (c.toObject()["camera"].toString() == camera) return c.toObject();
        return {};
    }

private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        simulation::RgbdSimOptions o;
        o.frames = 10;
        o.phantom.voxel_mm = 3;
        simulation::writeRgbdSession(dir_.filePath("s"), o, 5);
        acquisition::AverageOptions a;
        a.session = dir_.filePath("s");
        a.capture = "calibration/tower";
        a.maxFrames = 10;
        capture_ = acquisition::averageCapture(a);
        QCOMPARE(int(capture_.views.size()), 4);
        gt_ = QJsonDocument::fromJson(readWholeFile(dir_.filePath("s/ground_truth.json"))).object();
        QElapsedTimer t;
        t.start();
        cal_ = calibration::calibrateTower(capture_, {});
        qInfo("calibration of 4 cameras: %lld ms", t.elapsed());
        qInfo("%s", qPrintable(cal_.summary()));
    }

    void findsTheFiveMarksInTheDocumentsOrder() {
        for (const auto& c : cal_.cameras) {
            geometry::Camera exact = capture_.views[0].camera;
            exact.T_world_camera = exactPose(c.camera);
            const QJsonObject g = gtMarks(c.camera);
            QCOMPARE(c.side, g["side"].toInt());
            const QJsonArray gm = g["marks_world_mm"].toArray();
            for (int k = 0; k < 5; ++k) {
                const auto& m = c.marks[std::size_t(k)];
                QCOMPARE(m.number, k + 1);
                // The same physical mark as the ground truth lists (as a set: see below).
                double nearest = 1e9;
                for (const auto& p : gm) {
                    const Eigen::Vector3d w(p[0].toDouble(), p[1].toDouble(), p[2].toDouble());
                    nearest = std::min(nearest, (*exact.projectWorld(w) - m.pixel).norm());
                }
                QVERIFY2(nearest < 2, qPrintable(QString("%1 mark %2: %3 px").arg(c.camera).arg(k + 1).arg(nearest)));
                // Numbered as the document does: the drawn mark k projects onto the found mark k.
                const Eigen::Vector2d drawn = *exact.projectWorld(m.world_mm);
                const double err = (drawn - m.pixel).norm();
                qInfo("%s mark %d at (%.2f, %.2f) px, r %.1f px, %.2f px from the projection", qPrintable(c.camera),
                      k + 1, m.pixel.x(), m.pixel.y(), m.radius_px, err);
                QVERIFY2(err < 2, qPrintable(QString("%1 mark %2").arg(c.camera).arg(k + 1)));
            }
            // 1 top; 2-3 and 4-5 left to right in the image.
            const auto& m = c.marks;
            QVERIFY(m[0].pixel.y() < m[1].pixel.y() && m[0].pixel.y() < m[2].pixel.y());
            QVERIFY(m[1].pixel.y() < m[3].pixel.y() && m[2].pixel.y() < m[4].pixel.y());
            QVERIFY(m[1].pixel.x() < m[2].pixel.x() && m[3].pixel.x() < m[4].pixel.x());
        }
    }

    void groundTruthNumbering() {
        // calibration::TowerBlock::markCentre numbers 2/3 and 4/5 mirrored with respect to the
        // document (its "left" is the camera's right): report, do not depend on it.
        int mirrored = 0;
        for (const auto& c : cal_.cameras) {
            const QJsonArray gm = gtMarks(c.camera)["marks_world_mm"].toArray();
            const Eigen::Vector3d g2(gm[1][0].toDouble(), gm[1][1].toDouble(), gm[1][2].toDouble());
            if ((g2 - c.marks[2].world_mm).norm() < 1e-6) ++mirrored;
            else QVERIFY((g2 - c.marks[1].world_mm).norm() < 1e-6);
        }
        qInfo("ground_truth.json numbers marks 2-5 mirrored for %d of 4 cameras", mirrored);
    }

    void recoversTheExactPoses() {
        for (const auto& c : cal_.cameras) {
            const Eigen::Isometry3d exact = exactPose(c.camera);
            const double dt = (c.T_world_camera.translation() - exact.translation()).norm();
            const double da = angleDeg(c.T_world_camera.linear(), exact.linear());
            qInfo("%s: pose error %.3f mm, %.4f deg", qPrintable(c.camera), dt, da);
            QVERIFY2(dt < 1.0, qPrintable(c.camera));
            QVERIFY2(da < 0.3, qPrintable(c.camera));
        }
    }

    void doesNotAnswerWithTheNominalPoses() {
        double worstNominal = 0;
        for (std::size_t i = 0; i < capture_.views.size(); ++i) {
            const auto& v = capture_.views[i];
            const Eigen::Isometry3d exact = exactPose(v.camera.name);
            const double nt = (v.camera.T_world_camera.translation() - exact.translation()).norm();
            const double na = angleDeg(v.camera.T_world_camera.linear(), exact.linear());
            const auto* c = cal_.find(v.camera.name);
            QVERIFY(c);
            const double ct = (c->T_world_camera.translation() - exact.translation()).norm();
            const double ca = angleDeg(c->T_world_camera.linear(), exact.linear());
            qInfo("%s: nominal off by %.2f mm, %.3f deg; calibrated %.3f mm, %.4f deg", qPrintable(v.camera.name),
                  nt, na, ct, ca);
            worstNominal = std::max(worstNominal, nt);
            QVERIFY(ct < nt && ca < na);
        }
        QVERIFY(worstNominal > 2);  // the nominal poses really are off
    }

    void residualsAsInSection5_1() {
        for (const auto& c : cal_.cameras) {
            QString per;
            for (const auto& m : c.marks) per += QString(" %1").arg(m.residual_mm, 0, 'f', 3);
            qInfo("%s: residuals%s mm, mean %.3f mm, max %.3f mm", qPrintable(c.camera), qPrintable(per),
                  c.meanResidual_mm, c.maxResidual_mm);
            QVERIFY(c.meanResidual_mm <= 0.5);
        }
        qInfo("overall mean residual %.3f mm (document §5.1: 0.91-0.95 mm)", cal_.meanResidual_mm);
        QVERIFY(cal_.meanResidual_mm <= 0.5);
    }

    void failsAboveTheResidualLimit() {
        calibration::TowerCalibrationOptions o;
        o.maxMeanResidual_mm = 0.01;
        try {
            calibration::calibrateCamera(capture_.views[1], o);
            QFAIL("no error");
        } catch (const Error& e) {
            QVERIFY2(e.message().startsWith("camera_2: the tower marks fit the block with a mean residual of"),
                     qPrintable(e.message()));
        }
    }

    void blankIrIsAClearError() {
        acquisition::AveragedCapture bad = capture_;
        std::fill(bad.views[2].ir.begin(), bad.views[2].ir.end(), std::uint8_t(0));
        try {
            calibration::calibrateTower(bad, {});
            QFAIL("no error");
        } catch (const Error& e) {
            QCOMPARE(e.message(), QString("camera_3: only 0 of 5 tower marks found in the IR image; check "
                                          "that the block faces the camera"));
        }
        // A view with only two marks left: paint the others white.
        acquisition::AveragedCapture partial = capture_;
        auto& v = partial.views[2];
        const auto* c = cal_.find("camera_3");
        for (int k = 2; k < 5; ++k) {
            const Eigen::Vector2d p = c->marks[std::size_t(k)].pixel;
            for (int y = int(p.y()) - 35; y <= int(p.y()) + 35; ++y)
                for (int x = int(p.x()) - 35; x <= int(p.x()) + 35; ++x)
                    if (x >= 0 && y >= 0 && x < v.width && y < v.height) v.ir[std::size_t(y * v.width + x)] = 200;
        }
        try {
            calibration::calibrateTower(partial, {});
            QFAIL("no error");
        } catch (const Error& e) {
            QCOMPARE(e.message(), QString("camera_3: only 2 of 5 tower marks found in the IR image; check "
                                          "that the block faces the camera"));
        }
    }

    void ignoresRingsThatAreNotTheBlocksSide() {
        // Two extra black rings on the platform (a sticker, a reflection): the five that fit the
        // block's side are still chosen.
        acquisition::AveragedCapture extra = capture_;
        auto& v = extra.views[0];
        for (const Eigen::Vector2d c : {Eigen::Vector2d(110, 430), Eigen::Vector2d(530, 430), Eigen::Vector2d(319.5, 110)})
            for (int y = int(c.y()) - 24; y <= int(c.y()) + 24; ++y)
                for (int x = int(c.x()) - 24; x <= int(c.x()) + 24; ++x) {
                    const double r = std::hypot(x - c.x(), y - c.y());
                    if (r > 23) continue;
                    v.ir[std::size_t(y * v.width + x)] = (r >= 10 && r <= 16) ? 8 : 200;
                    auto& z = v.depth_mm[std::size_t(y * v.width + x)];
                    if (z <= 0) z = 400;
                }
        const auto c = calibration::calibrateCamera(v, {});
        qInfo("rings found: %d without, %d with the extra rings", cal_.find("camera_1")->ringsFound, c.ringsFound);
        QCOMPARE(c.ringsFound, cal_.find("camera_1")->ringsFound + 3);
        const auto* ref = cal_.find("camera_1");
        for (int k = 0; k < 5; ++k) QVERIFY((c.marks[std::size_t(k)].pixel - ref->marks[std::size_t(k)].pixel).norm() < 1e-9);
    }

    void hornAgreesWithUmeyama() {
        std::mt19937 rng(3);
        std::normal_distribution<double> g(0, 100);
        for (int trial = 0; trial < 20; ++trial) {
            Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
            T.linear() = Eigen::Quaterniond(Eigen::Vector4d(g(rng), g(rng), g(rng), g(rng)).normalized()).toRotationMatrix();
            T.translation() = Eigen::Vector3d(g(rng), g(rng), g(rng)) * 5;
            const int n = 5 + trial;
            std::vector<Eigen::Vector3d> a, b;
            Eigen::Matrix3Xd A(3, n), B(3, n);
            for (int i = 0; i < n; ++i) {
                a.emplace_back(g(rng), g(rng), g(rng));
                b.push_back(T * a.back() + Eigen::Vector3d(g(rng), g(rng), g(rng)) * 0.01);
                A.col(i) = a.back(), B.col(i) = b.back();
            }
            const Eigen::Matrix4d h = calibration::hornAbsoluteOrientation(a, b).matrix();
            const Eigen::Matrix4d u = Eigen::umeyama(A, B, false);
            QVERIFY2((h - u).cwiseAbs().maxCoeff() < 1e-9, qPrintable(QString::number((h - u).cwiseAbs().maxCoeff())));
        }
        // And on the calibration's own point pairs.
        for (const auto& c : cal_.cameras) {
            std::vector<Eigen::Vector3d> a, b;
            Eigen::Matrix3Xd A(3, 5), B(3, 5);
            for (int k = 0; k < 5; ++k) {
                a.push_back(c.marks[std::size_t(k)].camera_mm), b.push_back(c.marks[std::size_t(k)].world_mm);
                A.col(k) = a.back(), B.col(k) = b.back();
            }
            const Eigen::Matrix4d d = calibration::hornAbsoluteOrientation(a, b).matrix() - Eigen::umeyama(A, B, false);
            QVERIFY(d.cwiseAbs().maxCoeff() < 1e-9);
            QVERIFY((c.T_world_camera.matrix() - Eigen::umeyama(A, B, false)).cwiseAbs().maxCoeff() < 1e-9);
        }
    }

    void documentEquation1OnlyWithoutIntrinsics() {
        geometry::Camera cam;
        cam.intrinsics = {};  // fx = 0: unknown
        calibration::TowerCalibrationOptions o;
        const Eigen::Vector3d c = calibration::backProjectMark(cam, 320, 240, 500, o);
        QVERIFY(c.head<2>().norm() < 1e-12);
        const Eigen::Vector3d r = calibration::backProjectMark(cam, 640, 480, 500, o);
        QVERIFY(std::abs(r.x() - 500 * std::tan(71.5 / 2 * M_PI / 180)) < 1e-9);
        QVERIFY(std::abs(r.y() - 500 * std::tan(55.0 / 2 * M_PI / 180)) < 1e-9);
        cam.intrinsics = geometry::Intrinsics::fromFov(640, 480, 71.5, 55);
        QVERIFY((calibration::backProjectMark(cam, 100, 50, 400, o) - cam.backProject(100, 50, 400)).norm() < 1e-12);
    }

    void jsonRoundTripAndApply() {
        const QJsonObject j = calibration::toJson(cal_);
        const QByteArray bytes = QJsonDocument(j).toJson();
        const TowerCalibration back = calibration::towerCalibrationFromJson(QJsonDocument::fromJson(bytes).object());
        QCOMPARE(back.cameras.size(), cal_.cameras.size());
        QCOMPARE(back.meanResidual_mm, cal_.meanResidual_mm);
        for (std::size_t i = 0; i < back.cameras.size(); ++i) {
            QCOMPARE(back.cameras[i].camera, cal_.cameras[i].camera);
            QVERIFY((back.cameras[i].T_world_camera.matrix() - cal_.cameras[i].T_world_camera.matrix()).norm() < 1e-12);
            QCOMPARE(back.cameras[i].marks[3].pixel, cal_.cameras[i].marks[3].pixel);
        }
        QJsonObject broken = j;
        broken.remove("cameras");
        QVERIFY_THROWS_EXCEPTION(Error, calibration::towerCalibrationFromJson(broken));

        acquisition::AveragedCapture feet = capture_;  // stands in for the feet capture
        calibration::applyCalibration(feet, back);
        for (const auto& v : feet.views)
            QVERIFY((v.camera.T_world_camera.matrix() - back.find(v.camera.name)->T_world_camera.matrix()).norm() < 1e-12);
        feet.views[0].camera.name = "camera_9";
        try {
            calibration::applyCalibration(feet, back);
            QFAIL("no error");
        } catch (const Error& e) {
            QVERIFY(e.message().startsWith("camera_9: no tower calibration"));
        }
    }

    void savedCalibrationErrorsNameTheFileAndWhatToDo() {
        QTemporaryDir session;
        QVERIFY(!calibration::readSavedTowerCalibration(session.path()).has_value());  // none saved
        QVERIFY(QDir(session.path()).mkpath("calibration"));
        const QString path = session.filePath("calibration/tower_calibration.json");
        const auto expectError = [&](const QByteArray& content, const QString& part) {
            writeFileAtomically(path, content);
            try {
                calibration::readSavedTowerCalibration(session.path());
                QFAIL("no error");
            } catch (const Error& e) {
                QVERIFY2(
                    e.message().contains(path) && e.message().contains(part) &&
                        e.message().endsWith("calibrate the rig again (the wizard rewrites it)"),
                    qPrintable(e.message()));
            }
        };
        expectError("{ not json", "is not a JSON object");
        QJsonObject broken = calibration::toJson(cal_);
        broken.remove("cameras");
        expectError(QJsonDocument(broken).toJson(), "cameras");
        writeFileAtomically(path, QJsonDocument(calibration::toJson(cal_)).toJson());
        const auto saved = calibration::readSavedTowerCalibration(session.path());
        QVERIFY(saved.has_value());
        QCOMPARE(saved->source, QStringLiteral("saved"));
        QCOMPARE(saved->cameras.size(), cal_.cameras.size());
    }

    void stage() {
        calibration::TowerCalibrationStage s;
        QCOMPARE(s.typeName(), QString("calibration.tower"));
        QCOMPARE(s.inputs().size(), 1);
        QCOMPARE(s.inputs()[0].name, QString("capture"));
        QCOMPARE(s.options()["min_radius_px"].toInt(), 12);
        QCOMPARE(s.options()["max_radius_px"].toInt(), 30);
        QCOMPARE(s.options()["max_mean_residual_mm"].toDouble(), 3.0);
        QVERIFY(s.setOptions({{"min_radius_px", 40}}).isEmpty());
        QVERIFY(!s.validate().isEmpty());
        QVERIFY(s.setOptions({{"min_radius_px", 12}}).isEmpty());
        QVERIFY(s.validate().isEmpty());
        auto in = std::make_shared<acquisition::AveragedCapture>(capture_);
        core::StageContext ctx("tower", {{"capture", in}}, std::make_shared<std::atomic_bool>(false), {});
        auto out = std::dynamic_pointer_cast<const TowerCalibration>(s.run(ctx));
        QVERIFY(out);
        QCOMPARE(out->cameras.size(), std::size_t(4));
        QVERIFY(out->summary().contains("mean residual"));
    }
};

QTEST_GUILESS_MAIN(TestTowerCalibration)
#include "test_tower_calibration.moc"
