// Headless rendering with no display at all (DISPLAY is unset by CTest): OSMesa renders a
// scene that matches a committed baseline within a tolerance, and a changed scene does not.
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <QDir>
#include <QtTest>

#include "TestMeshes.h"
#include "io/Images.h"
#include "render/OffscreenRenderer.h"
#include "render/SnapshotCamera.h"
#include "render/VtkConvert.h"

using namespace pedis;

namespace {

io::RgbaImage renderScene(double boxRed) {
    render::OffscreenRenderer r(320, 240);
    r.renderer()->SetBackground(0.1, 0.1, 0.15);
    r.renderer()->AddActor(render::makeMeshActor(test::sphere(40, {-30, 0, 0})));
    const double boxColor[3] = {boxRed, 0.6, 0.2};
    auto box = render::makeMeshActor(test::box(50, 50, 50), boxColor);
    box->SetPosition(20, -25, -25);
    r.renderer()->AddActor(box);
    vtkCamera* cam = r.renderer()->GetActiveCamera();
    cam->SetPosition(60, 120, 300);
    cam->SetFocalPoint(10, 0, 0);
    cam->SetViewUp(0, 1, 0);
    r.renderer()->ResetCameraClippingRange();
    return r.render();
}

const QString kBaseline = QStringLiteral(PEDIS_SOURCE_DIR "/tests/render/baselines/sphere_box.png");

}  // namespace

class TestOffscreen : public QObject {
    Q_OBJECT
private slots:
    void runsWithoutDisplay() {
        QVERIFY2(qEnvironmentVariableIsEmpty("DISPLAY"), "render tests must run with DISPLAY unset");
    }
    void matchesBaseline() {
        const io::RgbaImage img = renderScene(0.9);
        QCOMPARE(img.width, 320);
        QCOMPARE(img.height, 240);
        if (!QFile::exists(kBaseline)) {
            io::writePng(kBaseline, img);
            QFAIL(qPrintable("no baseline: wrote " + kBaseline + "; look at it and commit it"));
        }
        const io::RgbaImage baseline = io::readRgbaImage(kBaseline);
        const auto diff = io::compareImages(img, baseline);
        if (diff.fractionDifferent > 0.01 || diff.meanAbsDiff > 2.0) {
            const QString actual = QDir::current().filePath("sphere_box.actual.png");
            io::writePng(actual, img);
            QFAIL(qPrintable(QString("differs from baseline: %1 % pixels, mean %2; actual in %3")
                                 .arg(diff.fractionDifferent * 100)
                                 .arg(diff.meanAbsDiff)
                                 .arg(actual)));
        }
    }
    void detectsAChangedScene() {
        const auto diff = io::compareImages(renderScene(0.1), io::readRgbaImage(kBaseline));
        QVERIFY2(diff.fractionDifferent > 0.05, "a recoloured box must not match the baseline");
    }
    void sceneIsActuallyDrawn() {
        const io::RgbaImage img = renderScene(0.9);
        int nonBackground = 0;
        for (std::size_t i = 0; i < img.pixels.size(); i += 4)
            if (img.pixels[i] > 60 || img.pixels[i + 1] > 60) ++nonBackground;
        QVERIFY2(nonBackground > img.width * img.height / 10, "too few object pixels");
    }
    void pngRoundTrip() {
        const io::RgbaImage img = renderScene(0.9);
        const QString path = QDir::current().filePath("roundtrip.png");
        io::writePng(path, img);
        const auto back = io::readRgbaImage(path);
        QCOMPARE(io::compareImages(img, back).meanAbsDiff, 0.0);
    }
    void framesTheReportView() {
        // The report's snapshot camera (GUI and pedis-cli): at the visible props' centre, looking
        // along -direction with `up` up; a hidden prop is not framed.
        render::OffscreenRenderer r(320, 240);
        r.renderer()->AddActor(render::makeMeshActor(test::sphere(30, {100, 0, 0})));
        auto hidden = render::makeMeshActor(test::sphere(30, {-500, 0, 0}));
        hidden->VisibilityOff();
        r.renderer()->AddActor(hidden);
        const Eigen::Vector3d direction(0, 2, 2), up(0, 1, -1);
        render::frameForReport(r.renderer(), direction, up);
        vtkCamera* cam = r.renderer()->GetActiveCamera();
        Eigen::Vector3d position, focal, viewUp;
        cam->GetPosition(position.data());
        cam->GetFocalPoint(focal.data());
        cam->GetViewUp(viewUp.data());
        QVERIFY2((focal - Eigen::Vector3d(100, 0, 0)).norm() < 1.0, "focal point at the sphere");
        QVERIFY((position - focal).normalized().dot(direction.normalized()) > 0.9999);
        QVERIFY(viewUp.normalized().dot(up.normalized()) > 0.9999);
        const io::RgbaImage img = r.render();
        QCOMPARE(img.width, 320);
    }
};

QTEST_GUILESS_MAIN(TestOffscreen)
#include "test_offscreen.moc"
