// The plausibility flags (issue 19 part 6) beside the measurement table under Xvfb: hidden for a
// clean foot (the parametric phantom measured from a mesh file), shown with the flag's text and
// its figures in the tooltip for a flagged one (a width typed by the orthotist, then a stage
// option), and gone again on undo; the exported measurements.json carries the same flag.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include "FootReviewController.h"
#include "GuiTestMain.h"
#include "MainWindow.h"
#include "QualityBanner.h"
#include "TestFiles.h"
#include "core/Pipeline.h"
#include "io/MeshIO.h"
#include "simulation/FootPhantom.h"

using namespace pedis;

namespace {

QString bannerToolTips(const widgets::QualityBanner& b) {
    QStringList tips;
    for (const auto& r : b.rows()) tips << r.toolTip;
    for (const QLabel* l : b.findChildren<QLabel*>()) tips << l->toolTip();
    return tips.join('\n');
}

}  // namespace

class TestQualityBannerGui : public QObject {
    Q_OBJECT
  private slots:
    void bannerFollowsTheFlags() {
        QTemporaryDir dir;
        simulation::FootPhantomParams foot;
        foot.voxel_mm = 3;
        io::writeMesh(simulation::makeRightFootLocal(foot), dir.filePath("foot.stl"));
        app::MainWindow w;
        w.resize(1200, 800);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto* banner = w.findChild<widgets::QualityBanner*>("qualityBanner");
        QVERIFY(banner);
        w.setWorkflow("foot");
        w.openMesh(dir.filePath("foot.stl"));
        QVERIFY(w.pipeline()->waitForFinished(60000));
        QTRY_VERIFY_WITH_TIMEOUT(w.review()->feet().contains("right"), 30000);

        // Clean: every ratio of the phantom is an adult's, its sole is on the floor.
        QVERIFY2(banner->isHidden(), qPrintable(banner->text()));
        QVERIFY(banner->rows().isEmpty());

        // The orthotist types a width of 60 mm: W/L = 0.231, below the adult range.
        w.review()->overrideMeasurement("right", "foot_width", 60.0);
        QTRY_VERIFY(!banner->isHidden());
        QVERIFY(banner->isVisible());
        QCOMPARE(banner->rows().size(), 1);
        const QString text = banner->text();
        QVERIFY2(text.contains("Right foot") && text.contains("0.231") && text.contains("below the adult range"),
                 qPrintable(text));
        const QString tips = bannerToolTips(*banner);
        QVERIFY2(tips.contains("ratio_out_of_range") && tips.contains("width_length_ratio") &&
                     tips.contains("value 0.231") && tips.contains("limit 0.320"),
                 qPrintable(tips));
        // The exported measurements.json (as Save writes it) carries the same flag.
        const QString exported = dir.filePath("m.json");
        QVERIFY(w.exportMeasurements(exported));
        const QJsonObject q = test::readJson(exported)["quality"].toObject();
        QCOMPARE(q["ok"].toBool(), false);
        QCOMPARE(q["flags"].toArray().size(), 1);
        QCOMPARE(q["flags"].toArray()[0].toObject()["code"].toString(), QString("ratio_out_of_range"));
        QCOMPARE(q["flags"].toArray()[0].toObject()["message"].toString(), banner->rows()[0].messages[0]);

        // Undo: the computed width again, no flag.
        w.undoStack()->undo();
        QTRY_VERIFY(banner->isHidden());

        // A stricter range in the measure stage's options flags the pipeline's own value.
        QVERIFY(w.pipeline()->setOptions("measure", {{"quality_width_ratio_min", 0.45}}).isEmpty());
        w.pipeline()->run();
        QVERIFY(w.pipeline()->waitForFinished(60000));
        QTRY_VERIFY_WITH_TIMEOUT(!banner->isHidden(), 30000);
        QVERIFY2(banner->text().contains("below the adult range"), qPrintable(banner->text()));
    }
};

PEDIS_VTK_GUI_TEST_MAIN(TestQualityBannerGui)
#include "test_quality_banner_gui.moc"
