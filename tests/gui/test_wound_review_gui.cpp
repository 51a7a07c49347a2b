// The wound specialist's review under Xvfb, end to end on a simulated wound session: the wound
// pipeline runs in the main window, the outline of photo 1 is edited with the brush through
// QTest mouse events on the 2D view (the area grows by the painted area), undo and redo, a
// polygon subtracted, the exudate score set, save and re-open (the edit and the score are kept,
// the score also in session.json, through undo/redo,
// the automatic outline untouched), and a capture without a marker shows "relative only".
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QToolButton>
#include <QUndoStack>
#include <QtTest>
#include <cmath>
#include <limits>

#include "GuiTestMain.h"
#include "MainWindow.h"
#include "TestWound.h"
#include "VtkView.h"
#include "WoundImageView.h"
#include "WoundMeasurementsPanel.h"
#include "WoundReviewController.h"
#include "WoundReviewPanel.h"
#include "core/AtomicFile.h"
#include "core/Pipeline.h"
#include "render/ColourMap.h"
#include "simulation/wound/WoundSession.h"

using namespace pedis;

namespace {

QString gSession, gNoMarker, gCliCopy;

int countInside(const QImage& mask) {
    int n = 0;
    for (int y = 0; y < mask.height(); ++y) {
        const uchar* row = mask.constScanLine(y);
        for (int x = 0; x < mask.width(); ++x) n += row[x] != 0;
    }
    return n;
}

/// Centroid and horizontal extent of the mask's row through the centroid (photo px).
void rowExtent(const QImage& mask, QPointF* centre, int* right) {
    double sx = 0, sy = 0;
    int n = 0;
    for (int y = 0; y < mask.height(); ++y)
        for (int x = 0; x < mask.width(); ++x)
            if (mask.constScanLine(y)[x]) {
                sx += x;
                sy += y;
                ++n;
            }
    *centre = {sx / n, sy / n};
    const int y = int(std::lround(centre->y()));
    *right = 0;
    for (int x = 0; x < mask.width(); ++x)
        if (mask.constScanLine(y)[x]) *right = x;
}

/// Waits until the review shows a worker's measurement of the current outline.
bool waitMeasured(app::WoundReviewController* c, QSignalSpy& spy, int before, int ms = 60000) {
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < ms) {
        if (spy.count() > before && !c->isMeasuring()) return true;
        QTest::qWait(20);
    }
    return false;
}

/// The depth map on screen is the current result's: range 0 to the deepest vertex inside the
/// outline, every vertex coloured by its depth (render::ColourMap), the deepest red.
void checkDepthMap(app::WoundReviewController* c) {
    const auto& r = c->result();
    const wound::WoundDepthMap& map = c->depthMap();
    QVERIFY(r && map.mesh);
    QCOMPARE(map.mesh->colors.size(), r->vertexDepth.size());
    float deepest = 0;
    std::size_t at = 0;
    for (std::size_t i = 0; i < r->vertexDepth.size(); ++i)
        if (r->vertexInWound[i] && r->vertexDepth[i] > deepest) deepest = r->vertexDepth[i], at = i;
    QVERIFY2(deepest > 0.5f, qPrintable(QString::number(deepest)));  // the simulated ulcer
    QCOMPARE(map.lo, 0.0);
    QCOMPARE(map.hi, double(deepest));
    QCOMPARE(map.mesh->colors[at], (geometry::Rgb8{255, 0, 0}));
    const render::ColourMap colours{map.lo, map.hi};
    for (std::size_t i = 0; i < r->vertexDepth.size(); i += 97)
        QCOMPARE(map.mesh->colors[i], colours.colour(r->vertexDepth[i]));
}

/// Opens `folder`, runs the wound pipeline and waits for the first review measurement.
bool openAndMeasure(app::MainWindow& w, const QString& folder) {
    QSignalSpy spy(w.woundReview(), &app::WoundReviewController::measured);
    if (!w.openSession(folder)) return false;
    if (!w.pipeline()->waitForFinished(300000)) return false;
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < 120000 && (spy.isEmpty() || w.woundReview()->isMeasuring()))
        QTest::qWait(20);
    return w.woundReview()->result() && w.woundReview()->result()->seconds > 0;
}

void drag(QWidget* w, QPointF from, QPointF to, int steps) {
    QTest::mousePress(w, Qt::LeftButton, Qt::NoModifier, from.toPoint());
    for (int i = 1; i <= steps; ++i) {
        const QPointF p = from + (to - from) * double(i) / steps;
        QMouseEvent move(QEvent::MouseMove, p, w->mapToGlobal(p), Qt::NoButton, Qt::LeftButton,
                         Qt::NoModifier);
        QApplication::sendEvent(w, &move);
    }
    QTest::mouseRelease(w, Qt::LeftButton, Qt::NoModifier, to.toPoint());
}

/// The current outline's area; NaN when it could not be measured.
double area(const app::WoundReviewController* c) {
    return c->result() ? c->result()->measurements.area_cm2
                       : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

class TestWoundReviewGui : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("pedis-test");
        QCoreApplication::setApplicationName("pedis-test-wound-review");
        static QTemporaryDir dir;
        QVERIFY(dir.isValid());
        simulation::wound::WoundSimOptions o = test::smallWoundPhotos();  // the wound pipeline test's photos
        gSession = dir.filePath("wound");
        simulation::wound::writeWoundSession(gSession, o, 31);
        // The same photos as a capture that names no marker: no scale source.
        gNoMarker = dir.filePath("wound-no-marker");
        QVERIFY(QDir().mkpath(gNoMarker));
        for (const QString& sub : {"photos", "calibration", "masks"}) {
            QVERIFY(QDir(gNoMarker).mkpath(sub));
            for (const QString& f : QDir(QDir(gSession).filePath(sub)).entryList(QDir::Files))
                QVERIFY(QFile::copy(QDir(gSession).filePath(sub + "/" + f),
                                    QDir(gNoMarker).filePath(sub + "/" + f)));
        }
        QJsonObject s = QJsonDocument::fromJson(readWholeFile(gSession + "/session.json")).object();
        QJsonObject capture = s["capture"].toObject();
        capture.remove("marker");
        s["capture"] = capture;
        writeFileAtomically(gNoMarker + "/session.json", QJsonDocument(s).toJson());
        // A copy the GUI and the CLI both measure (guiAndCliWriteTheSameResults).
        gCliCopy = dir.filePath("wound-cli");
        QVERIFY(QDir().mkpath(gCliCopy));
        QVERIFY(QFile::copy(gSession + "/session.json", gCliCopy + "/session.json"));
        for (const QString& sub : {"photos", "calibration", "masks"}) {
            QVERIFY(QDir(gCliCopy).mkpath(sub));
            for (const QString& f : QDir(QDir(gSession).filePath(sub)).entryList(QDir::Files))
                QVERIFY(QFile::copy(QDir(gSession).filePath(sub + "/" + f),
                                    QDir(gCliCopy).filePath(sub + "/" + f)));
        }
    }

    void guiAndCliWriteTheSameResults() {
        // One owner of wound.json (workflows/Results): the GUI's Save of an unedited review and
        // `pedis-cli run --out` write the same measurements and mesh for the same session.
        app::MainWindow w;
        w.resize(1600, 1000);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY2(openAndMeasure(w, gCliCopy), "the wound pipeline did not deliver a measured wound");
        QVERIFY(!w.woundReview()->isEdited());
        QVERIFY(w.saveSessionTo(gCliCopy));
        QTemporaryDir out;
        QProcess cli;
        cli.start(PEDIS_CLI, {"run", gCliCopy, "--out", out.filePath("cli")});
        QVERIFY(cli.waitForFinished(240000));
        QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
        QJsonObject guiJson = QJsonDocument::fromJson(readWholeFile(gCliCopy + "/wound.json")).object();
        QJsonObject cliJson = QJsonDocument::fromJson(readWholeFile(out.filePath("cli/wound.json"))).object();
        QVERIFY(!guiJson.isEmpty() && !cliJson.isEmpty());
        for (QJsonObject* o : {&guiJson, &cliJson}) {
            o->remove("timings_ms");
            o->remove("timeline_ms");
        }
        QCOMPARE(QJsonDocument(guiJson).toJson(QJsonDocument::Indented),
                 QJsonDocument(cliJson).toJson(QJsonDocument::Indented));
        QCOMPARE(readWholeFile(gCliCopy + "/wound_mesh.ply"), readWholeFile(out.filePath("cli/wound_mesh.ply")));
    }

    void reviewEndToEnd() {
        QElapsedTimer clock;
        clock.start();
        app::MainWindow w;
        w.resize(1600, 1000);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.setWorkflow("wound");  // its docks (the foot workflow hides the wound photo)
        if (auto* dock = w.findChild<QDockWidget*>("woundPhotoDock"))
            w.resizeDocks({dock}, {800}, Qt::Horizontal);
        QVERIFY2(openAndMeasure(w, gSession),
                 "the wound pipeline did not deliver a measured wound");
        qInfo("pipeline and first review measurement: %.1f s", clock.elapsed() / 1000.0);
        app::WoundReviewController* c = w.woundReview();
        auto* panel = w.findChild<widgets::WoundReviewPanel*>();
        auto* table = w.findChild<widgets::WoundMeasurementsPanel*>();
        widgets::WoundImageView* image = panel->imageView();
        panel->parentWidget()->show();
        QVERIFY(!table->isRelativeOnly());
        QVERIFY(!c->isEdited());
        QVERIFY(table->rowToolTip("area_cm2").contains("peri-wound skin"));
        QVERIFY(!table->value("tissue_granulation").isEmpty());
        // The depth colours are coloured on the review's worker and arrive queued.
        QTRY_VERIFY_WITH_TIMEOUT(!c->isDrawingDepth(), 30000);
        QVERIFY(w.view()->items().contains("wound_edge") &&
                w.view()->items().contains("wound_depth"));
        checkDepthMap(c);
        if (QTest::currentTestFailed()) return;
        {
            // Two requests in a row: the first one's colours, superseded, are dropped.
            QSignalSpy shown(c, &app::WoundReviewController::depthMapShown);
            const quint64 first = c->requestDepthMap(), second = c->requestDepthMap();
            QVERIFY(first > 0 && second > first && c->isDrawingDepth());
            QTRY_VERIFY_WITH_TIMEOUT(!c->isDrawingDepth(), 30000);
            QTest::qWait(50);  // anything else still queued
            QCOMPARE(shown.count(), 1);
            QCOMPARE(shown.first().first().value<quint64>(), second);
            checkDepthMap(c);
            if (QTest::currentTestFailed()) return;
        }
        const double area0 = area(c);
        const QImage automatic = c->mask();
        const int pixels0 = countInside(automatic);
        const double cm2PerPx = area0 / pixels0;
        const QByteArray automaticFile = readWholeFile(gSession + "/masks/photo_1_outline.png");
        qInfo("automatic: %.3f cm2 over %d px, measured in %.2f s", area0, pixels0,
              c->result()->seconds);

        // Brush add: a stroke of radius 25 px from the wound's right edge outwards, on the 2D view.
        QSignalSpy spy(c, &app::WoundReviewController::measured);
        QTest::mouseClick(panel->findChild<QToolButton*>("toolBrushAdd"), Qt::LeftButton);
        QCOMPARE(image->tool(), widgets::WoundImageView::Tool::BrushAdd);
        panel->radiusBox()->setValue(25);
        QPointF centre;
        int right = 0;
        rowExtent(automatic, &centre, &right);
        const QPointF a = image->toWidget({right - 10.0, centre.y()}),
                      b = image->toWidget({right + 60.0, centre.y()});
        int n = spy.count();
        drag(image, a, b, 12);
        QVERIFY(waitMeasured(c, spy, n));
        const int added = countInside(c->mask()) - pixels0;
        QVERIFY2(c->result(), "the brushed outline was not measured");
        const double area1 = area(c);
        qInfo("brush: +%d px, area %.3f -> %.3f cm2 (expected +%.3f), %.2f s", added, area0, area1,
              added * cm2PerPx, c->result()->seconds);
        QVERIFY2(added > 3000,
                 "the brush stroke painted almost nothing");  // about 70 x 50 px outside the wound
        QVERIFY(c->isEdited());
        QVERIFY2(std::abs((area1 - area0) / (added * cm2PerPx) - 1) < 0.25,
                 qPrintable(QStringLiteral("area change %1 vs painted %2 cm2")
                                .arg(area1 - area0)
                                .arg(added * cm2PerPx)));

        // Undo restores the automatic outline and its area exactly; redo the edit.
        n = spy.count();
        w.undoStack()->undo();
        QVERIFY(waitMeasured(c, spy, n));
        QCOMPARE(c->mask(), automatic);
        QVERIFY(std::abs(area(c) - area0) < 1e-9);
        n = spy.count();
        w.undoStack()->redo();
        QVERIFY(waitMeasured(c, spy, n));
        QVERIFY(std::abs(area(c) - area1) < 1e-9);

        // Polygon subtract: a 60 x 60 px square inside the wound, closed on its first vertex.
        QTest::mouseClick(panel->findChild<QToolButton*>("toolPolygonSubtract"), Qt::LeftButton);
        const QPointF corners[4] = {{centre.x() - 30, centre.y() - 30},
                                    {centre.x() + 30, centre.y() - 30},
                                    {centre.x() + 30, centre.y() + 30},
                                    {centre.x() - 30, centre.y() + 30}};
        const int pixels1 = countInside(c->mask());
        n = spy.count();
        QPolygonF clicked;  // the vertices where the clicks land, photo px
        for (const QPointF& p : corners) {
            const QPoint at = image->toWidget(p).toPoint();
            QTest::mouseClick(image, Qt::LeftButton, Qt::NoModifier, at);
            clicked << image->toImage(at);
        }
        QTest::mouseClick(image, Qt::LeftButton, Qt::NoModifier,
                          image->toWidget(corners[0]).toPoint());
        QVERIFY(waitMeasured(c, spy, n));
        const int removed = pixels1 - countInside(c->mask());
        QVERIFY2(c->result(), "the outline with a hole was not measured");
        const double area2 = area(c);
        double polygonPx = 0;
        for (int i = 0; i < 4; ++i)
            polygonPx += clicked[i].x() * clicked[(i + 1) % 4].y() -
                         clicked[(i + 1) % 4].x() * clicked[i].y();
        polygonPx = std::abs(polygonPx) / 2;
        qInfo(
            "polygon: -%d px (polygon %.0f px), area %.3f -> %.3f cm2 (expected -%.3f), wound "
            "pixels measured %d of %d",
            removed, polygonPx, area1, area2, removed * cm2PerPx,
            c->result()->measurements.woundPixels, countInside(c->mask()));
        QVERIFY2(std::abs(removed - polygonPx) < 0.1 * polygonPx,
                 qPrintable(QString::number(removed)));
        QVERIFY(std::abs((area1 - area2) / (removed * cm2PerPx) - 1) < 0.25);

        // Exudate score 2 (undoable), shown in the panel.
        table->exudateBox()->setCurrentIndex(table->exudateBox()->findData(2));
        QCOMPARE(c->exudateScore(), 2);
        QCOMPARE(table->value("exudate_score"), QString("2"));
        w.undoStack()->undo();
        QCOMPARE(c->exudateScore(), 0);
        w.undoStack()->redo();
        QCOMPARE(c->exudateScore(), 2);

        // 3D toggles: the depth map with its bar replaces the texture; the boundary hides.
        panel->findChild<QCheckBox*>("showDepth")->setChecked(true);
        QVERIFY(w.view()->isItemVisible("wound_depth") && !w.view()->isItemVisible("mesh"));
        panel->findChild<QCheckBox*>("showBoundary")->setChecked(false);
        QVERIFY(!w.view()->isItemVisible("wound_edge"));
        panel->findChild<QCheckBox*>("showDepth")->setChecked(false);
        QVERIFY(w.view()->isItemVisible("mesh"));

        // Save: the edited outline beside the automatic one, which is unchanged; wound.json.
        QVERIFY(w.saveSessionTo(gSession));
        QVERIFY(QFile::exists(gSession + "/masks/photo_1_outline_edited.png"));
        QCOMPARE(readWholeFile(gSession + "/masks/photo_1_outline.png"), automaticFile);
        const QJsonObject j =
            QJsonDocument::fromJson(readWholeFile(gSession + "/wound.json")).object();
        QCOMPARE(j["exudate_score"].toInt(), 2);
        QVERIFY(j["review"].toObject()["edited"].toBool());
        QCOMPARE(j["review"].toObject()["outline_mask"].toString(),
                 QString("masks/photo_1_outline_edited.png"));
        QVERIFY(std::abs(j["area_cm2"].toDouble() - area2) < 1e-9);
        const QImage edited = c->mask();

        // Re-open in a new window: the edited outline, its area and the score are back.
        app::MainWindow w2;
        w2.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w2));
        QVERIFY(openAndMeasure(w2, gSession));
        QCOMPARE(w2.woundReview()->mask(), edited);
        QVERIFY(w2.woundReview()->isEdited());
        QCOMPARE(w2.woundReview()->exudateScore(), 2);
        QVERIFY(std::abs(area(w2.woundReview()) - area2) < 1e-9);
        QCOMPARE(w2.findChild<widgets::WoundMeasurementsPanel*>()->exudateScore(), 2);
        // The score is review state of the session: session.json holds it too.
        // A QJsonValue by value: operator[] on the temporary objects would return a
        // QJsonValueRef into them, dangling once the lambda returns.
        const auto sessionScore = []() -> QJsonValue {
            return QJsonDocument::fromJson(readWholeFile(gSession + "/session.json"))
                .object()
                .value("wound_review")
                .toObject()
                .value("exudate_score");
        };
        QCOMPARE(sessionScore().toInt(-1), 2);
        // Score 3, undone to 2 and redone; session.json saves the score shown.
        auto* table2 = w2.findChild<widgets::WoundMeasurementsPanel*>();
        table2->exudateBox()->setCurrentIndex(table2->exudateBox()->findData(3));
        QCOMPARE(w2.woundReview()->exudateScore(), 3);
        w2.undoStack()->undo();
        QCOMPARE(w2.woundReview()->exudateScore(), 2);
        QCOMPARE(table2->exudateScore(), 2);
        w2.undoStack()->redo();
        QCOMPARE(w2.woundReview()->exudateScore(), 3);
        QVERIFY(w2.saveSessionTo(gSession));
        QCOMPARE(sessionScore().toInt(-1), 3);
        // Re-opened from session.json alone (wound.json removed): the score is back.
        QVERIFY(QFile::remove(gSession + "/wound.json"));
        app::MainWindow w3;
        w3.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w3));
        QVERIFY(openAndMeasure(w3, gSession));
        QCOMPARE(w3.woundReview()->exudateScore(), 3);
        QCOMPARE(w3.findChild<widgets::WoundMeasurementsPanel*>()->exudateScore(), 3);
        qInfo("whole review: %.1f s", clock.elapsed() / 1000.0);
    }

    void withoutMarkerRelativeOnly() {
        app::MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(openAndMeasure(w, gNoMarker));
        auto* table = w.findChild<widgets::WoundMeasurementsPanel*>();
        QVERIFY(table->isRelativeOnly());
        QVERIFY(!w.woundReview()->result()->measurements.metric);
        QVERIFY(table->value("area_cm2").isEmpty() && table->value("volume_cm3").isEmpty());
        QVERIFY(!table->value("length_to_width").isEmpty());
        auto* grid = table->findChild<QTableWidget*>("woundMeasurements");
        for (int r = 0; r < grid->rowCount(); ++r) {
            const QString unit = grid->item(r, 2)->text();
            QVERIFY2(unit != "mm" && !unit.startsWith("cm"), qPrintable(grid->item(r, 0)->text()));
        }
    }
};

PEDIS_VTK_GUI_TEST_MAIN(TestWoundReviewGui)
#include "test_wound_review_gui.moc"
