// Line-grid calibration (line-grid document §2.2): eq. 3 on exact matrices, the two linear
// solvers, degenerate input, and the full Hough -> intersections -> M chain on a simulated
// capture against the simulator's exact cameras.
#include <QtTest>
#include <map>
#include <random>

#include "ColourFootTestUtil.h"
#include "calibration/linegrid/LineGridCalibration.h"
#include "geometry/ProjectionMatrix.h"
#include "core/Error.h"
#include "io/Images.h"

using namespace pedis;
using namespace pedis::calibration;
using namespace pedis::geometry;
using namespace pedis::io;

class TestColourCalibration : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    QString session_;

    static std::vector<Correspondence> synthetic(const Matrix34& P, int n, bool coplanar, double noise_px, int seed) {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> U(-100, 100);
        std::normal_distribution<double> N(0, noise_px);
        std::vector<Correspondence> c;
        for (int i = 0; i < n; ++i) {
            const Eigen::Vector3d X(U(rng), coplanar ? 20.0 : U(rng) + 100, U(rng));
            const Eigen::Vector3d h = P.leftCols<3>() * X + P.col(3);
            c.push_back({X, h.head<2>() / h.z() + Eigen::Vector2d(N(rng), N(rng)), i});
        }
        return c;
    }

private slots:
    void initTestCase() {
        QVERIFY(tmp_.isValid());
        session_ = tmp_.filePath("s");
        QVERIFY(test::simulateColourSession(session_, 3));
    }

    void eq3RecoversExactCameras() {
        // Every simulated camera: eq. 3 on the exact P (and on P scaled to m34 = 1, and on -P)
        // recovers K, R, t within 1e-6 relative.
        const QJsonObject gt = test::readJsonObject(session_ + "/ground_truth/projection_matrices.json");
        QCOMPARE(gt.value("cameras").toArray().size(), 5);
        for (const QJsonValue& v : gt.value("cameras").toArray()) {
            const QString name = v.toObject().value("camera").toString();
            const Matrix34 P = test::exactProjection(session_, name);
            const auto mat = [&](const char* key, int rows, int cols) {
                Eigen::MatrixXd m(rows, cols);
                const QJsonArray a = v.toObject().value(key).toArray();
                for (int r = 0; r < rows; ++r)
                    for (int c = 0; c < cols; ++c) m(r, c) = rows == 1 ? a[c].toDouble() : a[r].toArray()[c].toDouble();
                return m;
            };
            const Eigen::Matrix3d K = mat("K", 3, 3), R = mat("R_camera_world", 3, 3);
            const Eigen::Vector3d t = mat("t_camera_world_mm", 1, 3).transpose();
            for (const Matrix34& M : {P, Matrix34(P / P(2, 3)), Matrix34(-3.0 * P)}) {
                const DecomposedProjection d = decomposeProjection(M);
                QVERIFY2((d.K - K).norm() / K.norm() < 1e-6, qPrintable(name));
                QVERIFY2((d.R_camera_world - R).norm() < 1e-6, qPrintable(name));
                QVERIFY2((d.t_camera_world_mm - t).norm() / t.norm() < 1e-6, qPrintable(name));
                QVERIFY(d.orthonormalityError < 1e-9);
                QVERIFY(std::abs(d.R_camera_world.determinant() - 1) < 1e-12);
            }
        }
    }

    void linearSolversAgree() {
        const Matrix34 P = test::exactProjection(session_, "colour_2");
        const auto c = synthetic(P, 60, false, 0.0, 1);
        for (DltMethod m : {DltMethod::M34Lu, DltMethod::NormalisedSvd}) {
            const Matrix34 M = solveProjection(c, m);
            QVERIFY2(((M / M(2, 3)) - P / P(2, 3)).norm() / (P / P(2, 3)).norm() < 1e-6, qPrintable(dltMethodName(m)));
            QVERIFY(reprojectionRms(M, c) < 1e-6);
        }
        // With 0.2 px noise: both near 0.2 px, refinement never worse.
        const auto noisy = synthetic(P, 60, false, 0.2, 2);
        const Matrix34 lu = solveProjection(noisy, DltMethod::M34Lu), svd = solveProjection(noisy, DltMethod::NormalisedSvd);
        const Matrix34 ref = refineProjection(svd, noisy);
        QVERIFY(reprojectionRms(ref, noisy) <= reprojectionRms(svd, noisy) + 1e-12);
        QVERIFY(reprojectionRms(ref, noisy) <= reprojectionRms(lu, noisy) + 1e-12);
        QVERIFY(reprojectionRms(ref, noisy) < 0.3);
    }

    void radialDistortionRefinement() {
        // A simulated camera (colour_2's exact K, R, t) whose lens bends the image (k1 = -0.25,
        // k2 = 0.1, about 12 px at the image corners), 150 points of a 3D pattern filling the
        // view, 0.05 px noise. The 12-parameter matrix alone cannot follow the bending; the
        // radial refinement brings the RMS down to the noise and recovers k1, k2 and K.
        const Matrix34 P = test::exactProjection(session_, "colour_2");
        const DecomposedProjection d = decomposeProjection(P);
        const double k1 = -0.25, k2 = 0.1;
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> U(-1, 1);
        std::normal_distribution<double> N(0, 0.05);
        std::vector<Correspondence> c;
        const Eigen::Matrix3d Rwc = d.R_camera_world.transpose();
        while (c.size() < 150) {
            // Camera-frame points 600-800 mm away filling the 1280 x 960 view, on three planes.
            const double z = 600 + 100 * std::floor(3 * (U(rng) + 1) / 2.0001);
            const Eigen::Vector3d cam(U(rng) * 0.38 * z, U(rng) * 0.28 * z, z);
            const double x = cam.x() / z, y = cam.y() / z, r2 = x * x + y * y, f = 1 + k1 * r2 + k2 * r2 * r2;
            const Eigen::Vector2d px(d.K(0, 0) * f * x + d.K(0, 2) + N(rng), d.K(1, 1) * f * y + d.K(1, 2) + N(rng));
            if (px.x() < 0 || px.y() < 0 || px.x() > 1279 || px.y() > 959) continue;
            c.push_back({Rwc * (cam - d.t_camera_world_mm), px, int(c.size())});
        }
        const Matrix34 linear = refineProjection(solveProjection(c, DltMethod::NormalisedSvd), c);
        const double linearRms = reprojectionRms(linear, c);
        const RadialRefinement r = refineWithRadialDistortion(linear, c, 1280, 960);
        const DecomposedProjection dr = decomposeProjection(r.M);
        qInfo("radial refinement: RMS %.3f px -> %.3f px (max %.3f); k1 %.4f (true %.2f), k2 %.4f (true %.2f), fx %.2f (true %.2f)",
              linearRms, r.rms_px, r.max_px, r.k1, k1, r.k2, k2, dr.K(0, 0), d.K(0, 0));
        QVERIFY(linearRms > 1.0);
        QVERIFY(r.rms_px < 0.08);
        QVERIFY(r.rms_px < linearRms / 10);
        QVERIFY(std::abs(r.k1 - k1) < 0.02 && std::abs(r.k2 - k2) < 0.05);
        QVERIFY((dr.K - d.K).norm() / d.K.norm() < 2e-3);
        QVERIFY((dr.R_camera_world - d.R_camera_world).norm() < 2e-3);
        // Without distortion the refinement changes nothing that matters.
        std::vector<Correspondence> pin = c;
        for (auto& x : pin) {
            const Eigen::Vector3d h = P.leftCols<3>() * x.world_mm + P.col(3);
            x.pixel = h.head<2>() / h.z();
        }
        const RadialRefinement r0 = refineWithRadialDistortion(solveProjection(pin, DltMethod::NormalisedSvd), pin, 1280, 960);
        QVERIFY(r0.rms_px < 1e-3 && std::abs(r0.k1) < 1e-4);
        try {
            refineWithRadialDistortion(linear, std::vector<Correspondence>(c.begin(), c.begin() + 5), 1280, 960);
            QFAIL("5 points accepted");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("at least 8"), qPrintable(e.message()));
        }
    }

    void degenerateInputIsRefused() {
        const Matrix34 P = test::exactProjection(session_, "colour_2");
        try {
            checkCorrespondences(synthetic(P, 40, true, 0.0, 3), "colour_2", 12);
            QFAIL("coplanar points accepted");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("coplanar"), qPrintable(e.message()));
        }
        try {
            checkCorrespondences(synthetic(P, 8, false, 0.0, 4), "colour_2", 12);
            QFAIL("8 points accepted");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("only 8"), qPrintable(e.message()));
        }
        // A plain blue image: pattern not found.
        io::RgbImage blue;
        blue.width = 320;
        blue.height = 240;
        blue.channels = 3;
        for (int i = 0; i < 320 * 240; ++i) blue.pixels.insert(blue.pixels.end(), {97, 155, 204});
        try {
            detectLineGrid(blue, LineGridDetectOptions{}, "colour_1");
            QFAIL("no pattern accepted");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("not found"), qPrintable(e.message()));
        }
    }

    void houghChainOnSimulatedCapture() {
        const LineGridPattern3d pattern = readLineGridPattern(session_ + "/calibration/linegrid_points.json");
        const auto nominal = sessionCameras(session_);
        QCOMPARE(int(nominal.size()), 5);
        const QJsonObject truthPixels = test::readJsonObject(session_ + "/calibration/linegrid_points.json");
        for (const geometry::Camera& cam : nominal) {
            QElapsedTimer timer;
            timer.start();
            const io::RgbImage img = io::readRgbImage(session_ + "/calibration/linegrid_" + cam.name + ".png");
            const GridDetection det = detectLineGrid(img, LineGridDetectOptions{}, cam.name);
            const CameraCalibration cal = calibrateCamera(det, pattern, cam, LineGridCalibOptions{});
            // Against the exact camera: reprojection of the pattern's points.
            const Matrix34 P = test::exactProjection(session_, cam.name);
            double worst = 0;
            for (const PatternPoint& pt : pattern.points) {
                const Eigen::Vector3d a = P.leftCols<3>() * pt.world_mm + P.col(3), b = cal.M.leftCols<3>() * pt.world_mm + cal.M.col(3);
                worst = std::max(worst, (a.head<2>() / a.z() - b.head<2>() / b.z()).norm());
            }
            int truthVisible = 0;
            for (const QJsonValue& v : truthPixels.value("cameras").toArray())
                if (v.toObject().value("camera").toString() == cam.name) truthVisible = v.toObject().value("visible").toArray().size();
            std::map<int, Eigen::Vector2d> truthPx;
            for (const QJsonValue& v : truthPixels.value("cameras").toArray())
                if (v.toObject().value("camera").toString() == cam.name)
                    for (const QJsonValue& o : v.toObject().value("visible").toArray())
                        truthPx[o.toObject().value("id").toInt()] = Eigen::Vector2d(o.toObject().value("pixel_px").toArray()[0].toDouble(),
                                                                                   o.toObject().value("pixel_px").toArray()[1].toDouble());
            double detWorst = 0, detSum = 0;
            int unlisted = 0;
            for (const Correspondence& m : cal.matches) {
                if (!truthPx.count(m.pointId)) { ++unlisted; continue; }
                const double e = (truthPx[m.pointId] - m.pixel).norm();
                detWorst = std::max(detWorst, e);
                detSum += e * e;
            }
            qInfo("  detected vs exact pixels: rms %.3f max %.3f px, %d matched points the simulator does not list",
                  std::sqrt(detSum / std::max<std::size_t>(1, cal.matches.size())), detWorst, unlisted);
            const geometry::Camera exact = cameraFromProjection(P, cam.intrinsics.width, cam.intrinsics.height, cam.name);
            const double centreErr = (cal.calibrated.T_world_camera.translation() - exact.T_world_camera.translation()).norm();
            qInfo("%s: %d lines, %d intersections, %d matched (simulator lists %d visible), RMS %.3f px, max %.3f px, "
                  "pattern reprojection vs exact <= %.3f px, centre %.2f mm off, f %.1f vs %.1f px, %lld ms",
                  qPrintable(cam.name), cal.linesDetected, cal.intersectionsDetected, int(cal.matches.size()), truthVisible,
                  cal.rms_px, cal.max_px, worst, centreErr, cal.calibrated.intrinsics.fx, exact.intrinsics.fx,
                  timer.elapsed());
            QVERIFY2(cal.rms_px <= 0.3, qPrintable(cam.name));
            QVERIFY2(int(cal.matches.size()) >= truthVisible * 6 / 10, qPrintable(cam.name));
            QVERIFY2(worst < 1.0, qPrintable(cam.name));
        }
    }
};

QTEST_GUILESS_MAIN(TestColourCalibration)
#include "test_colour_calibration.moc"
