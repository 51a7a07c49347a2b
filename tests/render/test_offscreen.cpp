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
};

QTEST_GUILESS_MAIN(TestOffscreen)
#include "test_offscreen.moc"
