// The RGB-D rig's segmentation overlays (issue #6, foot workflow part 6): on a simulated
// four-camera capture the Segmentation dock shows one IR mask per camera (RGB-D document §4.2),
// the pixels the reflection filter removed in red, in the same number as the stage removed, and
// the removed fraction on each tile; the status bar shows the tower calibration the pipeline
// computed from the session's own frames.
#include <QElapsedTimer>
#include <QLabel>
#include <QProcess>
#include <QRegularExpression>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>

#include "GuiTestMain.h"
#include "MainWindow.h"
#include "SegmentationView.h"
#include "acquisition/RgbdCapture.h"
#include "core/Pipeline.h"

using namespace pedis;

class TestSegmentationOverlaysGui : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("pedis-test");
        QCoreApplication::setApplicationName("pedis-test-segmentation-overlays");
        QSettings().clear();
        QVERIFY(dir_.isValid());
        session_ = dir_.filePath("visit");
        QProcess sim;
        sim.start(PEDIS_CLI, {"simulate", "foot-rgbd", "--out", session_, "--frames", "5"});
        QVERIFY(sim.waitForFinished(240000));
        QVERIFY2(sim.exitCode() == 0, sim.readAllStandardError().constData());
    }
    void cleanupTestCase() { QSettings().clear(); }

    void irMasksMatchTheReflectionFilter() {
        app::MainWindow w;
        w.resize(1400, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QElapsedTimer clock;
        clock.start();
        QVERIFY(w.openSession(session_));
        core::Pipeline* p = w.pipeline();
        // The overlays need the reflection filter and the band-pass (stage "clouds") only.
        QTRY_VERIFY_WITH_TIMEOUT(
            p->state("clouds").status == core::StageStatus::Done || !p->isRunning(), 240000);
        QCOMPARE(p->state("clouds").status, core::StageStatus::Done);
        const double cloudsS = clock.elapsed() / 1000.0;
        p->cancel();
        QTRY_VERIFY_WITH_TIMEOUT(!p->isRunning(), 60000);

        const auto before =
            std::dynamic_pointer_cast<const acquisition::AveragedCapture>(p->result("calibrated"));
        const auto after =
            std::dynamic_pointer_cast<const acquisition::AveragedCapture>(p->result("reflections"));
        QVERIFY(before && after);
        QCOMPARE(int(after->views.size()), 4);
        widgets::SegmentationView* seg = w.segmentation();
        QCOMPARE(seg->cameras().size(), 4);
        const QRegularExpression percent(QStringLiteral("^([0-9.]+) % removed"));
        std::size_t removedAll = 0;
        for (std::size_t k = 0; k < after->views.size(); ++k) {
            const auto& b = before->views[k];
            const auto& a = after->views[k];
            const QString camera = a.camera.name;
            QCOMPARE(seg->cameras()[int(k)], camera);
            // The stage's mask: depth pixels it zeroed.
            std::size_t depth = 0, removed = 0;
            for (std::size_t i = 0; i < b.depth_mm.size(); ++i) {
                depth += b.depth_mm[i] > 0;
                removed += b.depth_mm[i] > 0 && a.depth_mm[i] <= 0;
            }
            QVERIFY(depth > 0);
            // The tile: its red pixels are exactly those, its note the fraction.
            const QImage img = seg->image(camera).convertToFormat(QImage::Format_RGB888);
            QCOMPARE(img.size(), QSize(a.width, a.height));
            std::size_t red = 0;
            for (int y = 0; y < img.height(); ++y)
                for (int x = 0; x < img.width(); ++x) {
                    const QColor c = img.pixelColor(x, y);
                    red += c.red() > c.green() + 60 && c.red() > c.blue() + 60;
                }
            QCOMPARE(red, removed);
            const auto m = percent.match(seg->note(camera));
            QVERIFY2(m.hasMatch(), qPrintable(seg->note(camera)));
            const double expected = 100.0 * double(removed) / double(depth);
            QVERIFY2(std::abs(m.captured(1).toDouble() - expected) <= 0.005 + 1e-9,
                     qPrintable(QStringLiteral("%1: tile %2, mask %3 %")
                                    .arg(camera, m.captured(1))
                                    .arg(expected)));
            qInfo("%s: %zu of %zu depth pixels removed (%.2f %%)", qPrintable(camera), removed,
                  depth, expected);
            removedAll += removed;
        }
        QVERIFY2(removedAll > 0, "the simulated platform reflections were not removed");
        QVERIFY(seg->legend().contains("IR"));
        qInfo("IR masks shown %.1f s after opening the session", cloudsS);

        // The status bar: the tower calibration the pipeline computed from the session's frames.
        auto* label = w.findChild<QLabel*>("lastCalibration");
        QVERIFY(label && label->isVisible());
        QVERIFY2(label->text().contains("Tower block calibration from this session's frames") &&
                     label->text().contains("4 cameras") &&
                     !label->text().contains("No calibration"),
                 qPrintable(label->text()));
    }

  private:
    QTemporaryDir dir_;
    QString session_;
};

PEDIS_VTK_GUI_TEST_MAIN(TestSegmentationOverlaysGui)
#include "test_segmentation_overlays_gui.moc"
