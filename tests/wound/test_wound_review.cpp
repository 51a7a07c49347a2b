// The wound review's computations (pipeline/wound/WoundReview.h, WoundImport.h) on a simulated
// wound session: re-measuring the automatic outline gives the measure and tissue stages' values,
// an edited outline changes them, bad outlines are refused with a clear message, and photos
// imported into a new session open in the wound workflow.
#include <QtTest>

#include <QJsonObject>
#include <QTemporaryDir>
#include <algorithm>

#include "core/Error.h"
#include "core/Pipeline.h"
#include "io/Images.h"
#include "simulation/wound/WoundSession.h"
#include "workflows/Workflows.h"
#include "wound/WoundData.h"
#include "wound/WoundImport.h"
#include "wound/WoundMeasurement.h"
#include "wound/WoundReview.h"
#include "segmentation/wound/WoundTissue.h"
#include "TestWound.h"

using namespace pedis;

namespace {

template <class T>
std::shared_ptr<const T> result(const core::Pipeline& p, const QString& id) {
    return std::dynamic_pointer_cast<const T>(p.result(id));
}

/// `mask` grown by `r` px (square), for an edit of known effect.
io::GrayImage grown(const io::GrayImage& mask, int r) {
    io::GrayImage out = mask;
    for (int v = 0; v < mask.height; ++v)
        for (int u = 0; u < mask.width; ++u) {
            if (!mask.at(u, v)) continue;
            for (int dv = -r; dv <= r; ++dv)
                for (int du = -r; du <= r; ++du)
                    out.at(std::clamp(u + du, 0, mask.width - 1),
                           std::clamp(v + dv, 0, mask.height - 1)) = 255;
        }
    return out;
}

std::size_t inside(const io::GrayImage& m) {
    return std::size_t(
        std::count_if(m.pixels.begin(), m.pixels.end(), [](auto v) { return v != 0; }));
}

}  // namespace

class TestWoundReview : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    QString session_;
    core::Pipeline p_;

  private slots:
    void initTestCase() {
        simulation::wound::WoundSimOptions o = test::smallWoundPhotos();
        session_ = tmp_.filePath("s");
        simulation::wound::writeWoundSession(session_, o, 31);
        workflows::buildWorkflow("wound", p_);
        for (const auto& [stage, key] : workflows::inputOptions("wound"))
            QVERIFY(p_.setOptions(stage, {{key, session_}}).isEmpty());
        p_.run();
        QVERIFY(p_.waitForFinished(300000));
        for (const QString& id : p_.stageIds())
            QVERIFY2(p_.state(id).status == core::StageStatus::Done,
                     qPrintable(id + ": " + p_.state(id).message));
    }

    void automaticOutlineGivesTheStagesValues() {
        auto r = result<wound::TwoViewReconstruction>(p_, "dense");
        auto mesh = result<geometry::MeshData>(p_, "mesh");
        auto m = result<wound::WoundMeasurements>(p_, "measure");
        auto t = result<segmentation::WoundTissueData>(p_, "tissue");
        QVERIFY(r && mesh && m && t);
        QElapsedTimer clock;
        clock.start();
        const wound::WoundRemeasurer re(
            r, std::shared_ptr<const geometry::TriangleMesh>(mesh, &mesh->mesh),
            io::readRgbImage(r->photo1), {}, {});
        const double setup = clock.elapsed() / 1000.0;
        const io::GrayImage mask = io::readGrayImage(session_ + "/masks/photo_1_outline.png");
        const wound::WoundReviewResult a = re.measure(mask);
        qInfo("remeasurer set-up %.2f s, measure %.2f s (the measure stage: %.2f s)", setup,
              a.seconds, p_.state("measure").durationMs / 1000.0);
        QVERIFY(a.measurements.metric);
        QCOMPARE(a.measurements.area_cm2, m->area_cm2);
        QCOMPARE(a.measurements.perimeter_mm, m->perimeter_mm);
        QCOMPARE(a.measurements.maxDepth_mm, m->maxDepth_mm);
        QCOMPARE(a.measurements.volume_cm3, m->volume_cm3);
        QCOMPARE(a.measurements.kundin_cm2, m->kundin_cm2);
        QCOMPARE(a.tissue.granulation, t->result.granulation);
        QCOMPARE(a.tissue.necrosis, t->result.necrosis);
        QCOMPARE(a.tissue.wbp, t->result.wbp);
        // Per-vertex depth below the reference: the bed's deepest vertex is about the maximum
        // depth.
        QCOMPARE(a.vertexDepth.size(), mesh->mesh.vertices_mm.size());
        QCOMPARE(a.vertexInWound.size(), a.vertexDepth.size());
        float deepest = -1e9f;
        for (std::size_t i = 0; i < a.vertexDepth.size(); ++i)
            if (a.vertexInWound[i]) deepest = std::max(deepest, a.vertexDepth[i]);
        QVERIFY2(std::abs(deepest - m->maxDepth_mm) < 0.25 * m->maxDepth_mm,
                 qPrintable(QString::number(deepest)));
        // The edge lies on the skin: its points' perimeter is the perimeter.
        double perimeter = 0;
        for (std::size_t i = 0; i < a.edge_camera1.size(); ++i)
            perimeter +=
                (a.edge_camera1[(i + 1) % a.edge_camera1.size()] - a.edge_camera1[i]).norm();
        QVERIFY(std::abs(perimeter - m->perimeter_mm) < 1e-6);

        // Grown by 3 px: the area grows by about the added pixels at the wound's mm per pixel.
        const io::GrayImage big = grown(mask, 3);
        wound::WoundReviewResult b;
        try {
            b = re.measure(big);
        } catch (const Error& e) {
            QFAIL(qPrintable(e.message()));
        }
        const double expected =
            double(inside(big) - inside(mask)) * m->area_cm2 / double(inside(mask));
        qInfo("grown by 3 px: +%.3f cm2 (pixels x cm2 per pixel: %.3f), %.2f s",
              b.measurements.area_cm2 - m->area_cm2, expected, b.seconds);
        QVERIFY(std::abs((b.measurements.area_cm2 - m->area_cm2) / expected - 1) < 0.2);
        QVERIFY(b.measurements.perimeter_mm > m->perimeter_mm);

        // A hole of 61 x 61 px cut out of the wound's middle: the area shrinks by about its pixels.
        io::GrayImage holed = mask;
        double su = 0, sv = 0;
        for (int v = 0; v < mask.height; ++v)
            for (int u = 0; u < mask.width; ++u)
                if (mask.at(u, v)) {
                    su += u;
                    sv += v;
                }
        const int cu = int(su / double(inside(mask))), cv = int(sv / double(inside(mask)));
        for (int v = cv - 30; v <= cv + 30; ++v)
            for (int u = cu - 30; u <= cu + 30; ++u) holed.at(u, v) = 0;
        wound::WoundReviewResult h;
        try {
            h = re.measure(holed);
        } catch (const Error& e) {
            QFAIL(qPrintable(e.message()));
        }
        const double hole =
            double(inside(mask) - inside(holed)) * m->area_cm2 / double(inside(mask));
        qInfo("hole of %zu px: %.3f cm2 (expected -%.3f)", inside(mask) - inside(holed),
              h.measurements.area_cm2 - m->area_cm2, hole);
        QVERIFY(std::abs((m->area_cm2 - h.measurements.area_cm2) / hole - 1) < 0.2);

        // Refusals with what to do.
        io::GrayImage empty = mask;
        std::fill(empty.pixels.begin(), empty.pixels.end(), 0);
        try {
            re.measure(empty);
            QFAIL("an empty outline was measured");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("empty"), qPrintable(e.message()));
        }
        io::GrayImage border = mask;
        border.at(0, 600) = 255;
        try {
            re.measure(border);
            QFAIL("an outline touching the border was measured");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("border"), qPrintable(e.message()));
        }
        io::GrayImage small;
        small.width = 10;
        small.height = 10;
        small.pixels.assign(100, 255);
        QVERIFY_THROWS_EXCEPTION(Error, re.measure(small));

        // wound.json of the review.
        const QJsonObject j =
            wound::reviewedWoundJson(b, 2, "masks/photo_1_outline_edited.png", true);
        QCOMPARE(j["area_cm2"].toDouble(), b.measurements.area_cm2);
        QCOMPARE(j["exudate_score"].toInt(), 2);
        QCOMPARE(j["review"].toObject()["edited"].toBool(), true);
        QCOMPARE(j["wbp_tissue"].toString(), b.tissue.wbp);
    }

    void importPhotos() {
        const wound::WoundSessionFiles s = wound::readWoundSession(session_);
        wound::WoundImportOptions o;
        o.photos = s.photos;
        o.chessboardFolder = s.calibrationFolder;
        o.markerSide_mm = 20;
        const QString folder = wound::createWoundSession(tmp_.filePath("imported"), o);
        const wound::WoundSessionFiles w = wound::readWoundSession(folder);
        QCOMPARE(w.photos.size(), 2);
        QVERIFY(w.photos[0].endsWith("photos/photo_1.jpg"));
        QCOMPARE(w.calibrationFolder, s.calibrationFolder);
        QVERIFY(w.hasMarker && w.markerSide_mm == 20);
        QVERIFY(!w.outline1.isEmpty());
        // The network's outline of photo 1 overlaps the simulator's.
        const io::GrayImage a = io::readGrayImage(w.outline1), b = io::readGrayImage(s.outline1);
        std::size_t both = 0, either = 0;
        for (std::size_t i = 0; i < a.pixels.size(); ++i) {
            both += a.pixels[i] && b.pixels[i];
            either += a.pixels[i] || b.pixels[i];
        }
        qInfo("imported outline IoU with the simulator's: %.3f", double(both) / double(either));
        QVERIFY(double(both) / double(either) > 0.5);
        // Refused: the folder holds a session now; one photo; no calibration.
        QVERIFY_THROWS_EXCEPTION(Error, wound::createWoundSession(folder, o));
        wound::WoundImportOptions one = o;
        one.photos = {s.photos[0]};
        QVERIFY_THROWS_EXCEPTION(Error, wound::createWoundSession(tmp_.filePath("one"), one));
        wound::WoundImportOptions none = o;
        none.chessboardFolder.clear();
        QVERIFY_THROWS_EXCEPTION(Error, wound::createWoundSession(tmp_.filePath("none"), none));
    }
};

QTEST_GUILESS_MAIN(TestWoundReview)
#include "test_wound_review.moc"
