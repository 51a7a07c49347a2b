// The wound two-view reconstruction on OpenCV's sample pairs (issue 8 acceptance, real photos):
// - leuvenA/B (751 x 563, K from essential_mat_data.txt, no distortion): the relative rotation
//   within 2 degrees of 23.5 degrees, or a clear "too few inliers" refusal (the wide baseline
//   defeats plain Shi-Tomasi + KLT);
// - Blender_Suzanne1/2 (640 x 480, K of OpenCV's panorama_stitching_rotating_camera sample: f 700,
//   centre 320, 240): the camera only rotates, so the pair is refused as having no baseline.
// Skipped when ../shared/data is absent.
#include <QtTest>

#include <QDir>
#include <QFile>
#include <QTextStream>

#include "core/Error.h"
#include "wound/TwoViewReconstruction.h"

using namespace pedis;

namespace {

const QString kDir = QStringLiteral(PEDIS_SHARED_DATA "/stereo/opencv_samples/twoview");

geometry::Intrinsics camera(double fx, double fy, double cx, double cy, int w, int h) {
    geometry::Intrinsics c;
    c.fx = fx;
    c.fy = fy;
    c.cx = cx;
    c.cy = cy;
    c.width = w;
    c.height = h;
    return c;
}

}  // namespace

class TestWoundTwoViewData : public QObject {
    Q_OBJECT
  private slots:
    void leuvenPoseOrTooFewInliers() {
        QFile f(kDir + "/essential_mat_data.txt");
        if (!QDir(kDir).exists() || !f.open(QIODevice::ReadOnly))
            QSKIP("../shared/data/stereo/opencv_samples/twoview is absent");
        // essential_mat_data.txt: the two file names, then the 3 x 3 camera matrix.
        QTextStream in(&f);
        QString a, b;
        in >> a >> b;
        double k[9];
        for (double& v : k) in >> v;
        QCOMPARE(a, QStringLiteral("leuvenA.jpg"));
        const auto cam = camera(k[0], k[4], k[2], k[5], 751, 563);
        wound::TwoViewOptions o;
        o.roi = QStringLiteral("border");
        try {
            const auto r = wound::reconstructTwoView(cam, kDir + "/" + a, kDir + "/" + b, {}, o);
            qInfo("leuven: rotation %.2f deg, %d inliers of %d tracked", r.rotationDeg, r.inliers,
                  r.tracked);
            QVERIFY2(
                std::abs(r.rotationDeg - 23.5) <= 2.0,
                qPrintable(
                    QStringLiteral("leuven pose accepted with a rotation of %1 deg (23.5 expected)")
                        .arg(r.rotationDeg)));
        } catch (const Error& e) {
            qInfo("leuven refused: %s", qPrintable(e.message()));
            QVERIFY2(e.message().contains("too few inliers"), qPrintable(e.message()));
        }
    }

    void suzanneHasNoBaseline() {
        if (!QFile::exists(kDir + "/Blender_Suzanne1.jpg"))
            QSKIP("../shared/data/stereo/opencv_samples/twoview is absent");
        const auto cam = camera(700, 700, 320, 240, 640, 480);
        wound::TwoViewOptions o;
        o.roi = QStringLiteral("border");
        try {
            const auto r = wound::reconstructTwoView(cam, kDir + "/Blender_Suzanne1.jpg",
                                                     kDir + "/Blender_Suzanne2.jpg", {}, o);
            QFAIL(qPrintable(QStringLiteral("the Suzanne pair (pure rotation) was accepted: "
                                            "rotation %1 deg, parallax %2 deg")
                                 .arg(r.rotationDeg)
                                 .arg(r.medianParallaxDeg)));
        } catch (const Error& e) {
            qInfo("Suzanne refused: %s", qPrintable(e.message()));
            QVERIFY2(e.message().contains("no baseline"), qPrintable(e.message()));
        }
    }
};

QTEST_GUILESS_MAIN(TestWoundTwoViewData)
#include "test_wound_twoview_data.moc"
