// The wound workflow end to end (calibration -> two views -> marker scale -> dense matching ->
// mesh -> measurements) as `pedis-cli run wound` builds it, the relative-only result without a
// scale source, the refusals with clear messages, and the CLI commands.
#include <QtTest>

#include <QFile>
#include <QJsonDocument>
#include <QProcess>
#include <QTemporaryDir>

#include "core/Error.h"
#include "core/Pipeline.h"
#include "simulation/wound/WoundSession.h"
#include "workflows/Workflows.h"
#include "calibration/chessboard/ChessboardCalibration.h"
#include "wound/TwoViewReconstruction.h"
#include "wound/WoundData.h"
#include "workflows/Results.h"
#include "TestFiles.h"
#include "TestWound.h"

using namespace pedis;

namespace {

using test::readJson;

void runAll(core::Pipeline& p) {
    p.run();
    QVERIFY(p.waitForFinished(120000));
    for (const QString& id : p.stageIds())
        QVERIFY2(p.state(id).status == core::StageStatus::Done, qPrintable(id + ": " + p.state(id).message));
}

}  // namespace

class TestWoundPipeline : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    QString session_;

private slots:
    void initTestCase() {
        simulation::wound::WoundSimOptions o = test::smallWoundPhotos();
        session_ = tmp_.filePath("s");
        simulation::wound::writeWoundSession(session_, o, 31);
    }

    void workflowWritesWoundJson() {
        QCOMPARE(workflows::pipelineForSessionKind("wound"), QStringLiteral("wound"));
        core::Pipeline p;
        workflows::buildWorkflow("wound", p);
        QCOMPARE(p.stageIds(), (QStringList{"calibration", "two_view", "scale", "bundle", "dense",
                                            "mesh", "measure", "tissue"}));
        for (const auto& [stage, key] : workflows::inputOptions("wound")) QVERIFY(p.setOptions(stage, {{key, session_}}).isEmpty());
        runAll(p);
        const QString out = tmp_.filePath("out");
        const QStringList files = workflows::writeWoundResults(p, out);
        QVERIFY(files.contains(out + "/wound.json"));
        QVERIFY(QFile::exists(out + "/wound_mesh.ply"));
        QVERIFY(QFile::exists(out + "/wound_points_overlay.png"));
        const QJsonObject j = readJson(out + "/wound.json");
        const QJsonObject gt = readJson(session_ + "/ground_truth.json");
        QCOMPARE(j["scale_source"].toString(), QStringLiteral("marker"));
        for (const char* key : {"area_cm2", "perimeter_mm", "length_mm", "width_mm", "max_depth_mm", "volume_cm3", "kundin_area_cm2"})
            QVERIFY2(j[key].toDouble() > 0 && std::abs(j[key].toDouble() / gt[key].toDouble() - 1) < 0.15, key);
        // Tissue fractions within 5 points of the simulator's (the wound issue's acceptance), the
        // WBP score as the truth's, and the tissue map written.
        const QJsonObject tissue = j["tissue"].toObject(), gtTissue = gt["tissue"].toObject();
        for (const char* key : {"granulation", "slough", "necrosis", "other"})
            QVERIFY2(std::abs(tissue[key].toDouble() - gtTissue[key].toDouble()) <= 0.05,
                     qPrintable(QStringLiteral("%1: %2 vs %3").arg(key).arg(tissue[key].toDouble()).arg(gtTissue[key].toDouble())));
        QCOMPARE(j["wbp_tissue"].toString(), gt["wbp_tissue"].toString());
        QVERIFY(files.contains(out + "/wound_tissue.png"));
        const QJsonObject rec = j["reconstruction"].toObject();
        for (const char* key : {"corners", "tracked", "inliers", "dense_points"}) QVERIFY2(rec[key].toInt() > 0, key);
        QVERIFY(rec["inliers"].toInt() <= rec["tracked"].toInt() && rec["tracked"].toInt() <= rec["corners"].toInt());

        // Without a scale source: relative shape only, no mm, cm2 or cm3.
        QVERIFY(p.setOptions("scale", {{"source", "none"}}).isEmpty());
        runAll(p);
        auto m = std::dynamic_pointer_cast<const wound::WoundMeasurements>(p.result("measure"));
        QVERIFY(m && !m->metric);
        const QJsonObject rel = m->toJson();
        QCOMPARE(rel["scale_source"].toString(), QStringLiteral("none"));
        for (const char* key : {"area_cm2", "perimeter_mm", "length_mm", "width_mm", "max_depth_mm", "volume_cm3", "kundin_area_cm2"})
            QVERIFY2(!rel.contains(key), key);
        QVERIFY(rel["message"].toString().contains("relative shape only"));
        const double lw = gt["length_mm"].toDouble() / gt["width_mm"].toDouble();
        QVERIFY(std::abs(rel["relative"].toObject()["length_to_width"].toDouble() / lw - 1) < 0.1);

        // A marker id that is not in the photos: relative only with "auto", refused with "marker".
        QVERIFY(p.setOptions("scale", {{"source", "marker"}, {"marker_id", 7}}).isEmpty());
        p.run();
        QVERIFY(p.waitForFinished(120000));
        QCOMPARE(p.state("scale").status, core::StageStatus::Failed);
        QVERIFY2(p.state("scale").message.contains("not seen in the photos"), qPrintable(p.state("scale").message));
    }

    void refusesAPairWithoutBaseline() {
        // The same photo twice: a pure rotation (the identity), as when the camera turns on the spot.
        const auto s = wound::readWoundSession(session_);
        const auto cal = calibration::calibrateChessboard(calibration::chessboardPhotos(s.calibrationFolder), calibration::ChessboardOptions{});
        try {
            wound::reconstructTwoView(cal.intrinsics, s.photos[0], s.photos[0], s.outline1, wound::TwoViewOptions{});
            QFAIL("a pair without baseline was accepted");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("no baseline"), qPrintable(e.message()));
        }
        // Photos from another camera (resolution) than the calibration.
        geometry::Intrinsics other = cal.intrinsics;
        other.width = 1000;
        try {
            wound::reconstructTwoView(other, s.photos[0], s.photos[1], s.outline1, wound::TwoViewOptions{});
            QFAIL("photos of another size than the calibration were accepted");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("calibrated"), qPrintable(e.message()));
        }
    }

    void commandLine() {
        const QString camera = tmp_.filePath("camera.json");
        QProcess cal;
        cal.start(PEDIS_CLI, {"calibrate", "chessboard", "--images", session_ + "/calibration", "--squares-mm", "10", "--out", camera});
        QVERIFY(cal.waitForFinished(60000));
        QVERIFY2(cal.exitCode() == 0, cal.readAllStandardError().constData());
        const QJsonObject cam = readJson(camera);
        QVERIFY(std::abs(cam["intrinsics"].toObject()["fx_px"].toDouble() / 2000 - 1) < 0.01);
        QVERIFY(cam["calibration"].toObject()["rms_px"].toDouble() > 0);

        QProcess usage;
        usage.start(PEDIS_CLI, {"calibrate", "chessboard", "--out", camera});
        QVERIFY(usage.waitForFinished(30000));
        QCOMPARE(usage.exitCode(), 2);

        QProcess run;
        const QString out = tmp_.filePath("cli");
        run.start(PEDIS_CLI, {"measure-wound", "--session", session_, "--camera", camera, "--out", out, "--json"});
        QVERIFY(run.waitForFinished(120000));
        QVERIFY2(run.exitCode() == 0, run.readAllStandardError().constData());
        const QJsonObject j = QJsonDocument::fromJson(run.readAllStandardOutput()).object();
        QCOMPARE(j["scale_source"].toString(), QStringLiteral("marker"));
        QVERIFY(j["area_cm2"].toDouble() > 0);
        QVERIFY(QFile::exists(out + "/wound.json"));
    }
};

QTEST_GUILESS_MAIN(TestWoundPipeline)
#include "test_wound_pipeline.moc"
