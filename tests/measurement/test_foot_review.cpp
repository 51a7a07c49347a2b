// The foot review (pipeline/measurement/FootReview, FootDefinitions): the definitions table,
// recomputation from a moved landmark (the fast path agrees with the full measurement, only
// dependent measurements change, moving back restores the values), overrides, the session files
// landmarks.json / measurements.json and the CSV export.
#include <QJsonArray>
#include <QJsonDocument>
#include <QtTest>
#include <cmath>

#include "FootShapes.h"
#include "core/Error.h"
#include "measurement/FootDefinitions.h"
#include "measurement/FootReview.h"

using namespace pedis;
using namespace pedis::measurement;

namespace {

struct Fixture {
    geometry::TriangleMesh mesh = test::loftFoot(260, test::footLikeProfile());
    FootMeasurements m = measureFoot(mesh, detectLandmarks(mesh, FootSide::Right));
};

const Fixture& fixture() {
    static const Fixture f;
    return f;
}

double valueOf(const FootMeasurements& m, const QString& key) {
    return measurementValue(m, key);
}

}  // namespace

class TestFootReview : public QObject {
    Q_OBJECT
  private slots:
    void definitionsTable() {
        const auto defs = footMeasurementDefinitions();
        QCOMPARE(defs.size(), 8);
        const QJsonObject json = toJson(fixture().m);
        for (const auto& d : defs) {
            QVERIFY2(json.contains(d.key), qPrintable(d.key));  // the keys of measurements.json
            QVERIFY(!d.name.isEmpty() && d.definition.size() > 20 && d.unit == "mm");
            QCOMPARE(valueOf(fixture().m, d.key), json.value(d.key).toDouble());
        }
        QCOMPARE(footLandmarkDefinitions().size(), 9);
        QCOMPARE(measurementsDependingOn("P6"), QStringList({"instep_girth", "tarsus_height"}));
        QCOMPARE(measurementsDependingOn("P8"), QStringList({"short_heel_girth"}));
        MeasureOptions literal;
        literal.instepRule = "p6_p7";
        QVERIFY(measurementsDependingOn("P7", literal).contains("instep_girth"));
        QVERIFY(!measurementsDependingOn("P7").contains("instep_girth"));
        QVERIFY_THROWS_EXCEPTION(Error, footMeasurementDefinition("arch_height"));
        QVERIFY_THROWS_EXCEPTION(Error, measurementsDependingOn("P9"));
    }

    void interactiveAgreesWithExactAndTouchesOnlyDependents_data() {
        QTest::addColumn<QString>("key");
        QTest::addColumn<double>("along_mm");  // along the foot axis
        for (const char* k : {"P1", "P2", "P3", "P4", "P5", "P6", "P7", "P8", "toe"})
            QTest::newRow(k) << QString(k) << 3.0;
    }
    void interactiveAgreesWithExactAndTouchesOnlyDependents() {
        QFETCH(QString, key);
        QFETCH(double, along_mm);
        const Fixture& f = fixture();
        const Eigen::Vector3d p = landmarkPosition(f.m.landmarks, key) +
                                  along_mm * f.m.landmarks.footAxis + Eigen::Vector3d(0, 1.5, 0) +
                                  2.0 * Eigen::Vector3d::UnitY().cross(f.m.landmarks.footAxis);
        const MeasureOptions o;
        const FootMeasurements fast =
            remeasureWithLandmark(f.mesh, f.m, key, p, o, RemeasureMode::Interactive);
        const FootMeasurements exact =
            remeasureWithLandmark(f.mesh, f.m, key, p, o, RemeasureMode::Exact);
        QCOMPARE(landmarkPosition(fast.landmarks, key), p);
        const QStringList deps = measurementsDependingOn(key, o);
        bool someChanged = false;
        for (const auto& d : footMeasurementDefinitions()) {
            const double before = valueOf(f.m, d.key), now = valueOf(fast, d.key);
            QVERIFY2(std::abs(now - valueOf(exact, d.key)) < 0.05,
                     qPrintable(QString("%1: interactive %2, exact %3")
                                    .arg(d.key)
                                    .arg(now)
                                    .arg(valueOf(exact, d.key))));
            if (!deps.contains(d.key))
                QVERIFY2(now == before,
                         qPrintable(d.key + " changed but does not depend on " + key));
            someChanged = someChanged || std::abs(now - before) > 0.01;
        }
        QVERIFY2(someChanged, qPrintable("moving " + key + " changed nothing"));
        // Moving it back gives the automatic values again (P3 and P4 also turned the axis,
        // which undo restores with the whole landmark set).
        if (key == "P3" || key == "P4") return;
        const FootMeasurements back = remeasureWithLandmark(
            f.mesh, exact, key, landmarkPosition(f.m.landmarks, key), o, RemeasureMode::Exact);
        for (const auto& d : footMeasurementDefinitions())
            QVERIFY2(std::abs(valueOf(back, d.key) - valueOf(f.m, d.key)) < 1e-6,
                     qPrintable(d.key));
    }

    void movingTheHeelTurnsTheAxis() {
        const Fixture& f = fixture();
        // P4 10 mm towards +X: the axis turns by atan(10 / |P3 - P4|).
        const Eigen::Vector3d p4 = f.m.landmarks.P4 + Eigen::Vector3d(10, 0, 0);
        const FootMeasurements m =
            remeasureWithLandmark(f.mesh, f.m, "P4", p4, {}, RemeasureMode::Interactive);
        const Eigen::Vector3d d = m.landmarks.P3 - p4;
        const double expected = std::atan2(d.x(), d.z()) * 180 / M_PI;
        QVERIFY(std::abs(m.landmarks.axisAngle_deg - expected) < 1e-9);
        QVERIFY(std::abs(m.landmarks.footAxis.norm() - 1) < 1e-12);
        QVERIFY(std::abs(m.footLength_mm - std::abs(m.landmarks.footAxis.dot(
                                               m.landmarks.longestToeTip - p4))) < 1e-9);
    }

    void badEditsAreRefused() {
        const Fixture& f = fixture();
        const double nan = std::nan("");
        QVERIFY_THROWS_EXCEPTION(Error, remeasureWithLandmark(f.mesh, f.m, "P6", {nan, 0, 0}, {},
                                                              RemeasureMode::Interactive));
        QVERIFY_THROWS_EXCEPTION(Error, remeasureWithLandmark(f.mesh, f.m, "Q1", f.m.landmarks.P1,
                                                              {}, RemeasureMode::Interactive));
        try {  // P3 straight above P4: no axis
            remeasureWithLandmark(f.mesh, f.m, "P3", f.m.landmarks.P4 + Eigen::Vector3d(0, 30, 0),
                                  {}, RemeasureMode::Interactive);
            QFAIL("no error");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("foot axis"), qPrintable(e.message()));
        }
    }

    void overridesAndSources() {
        const Fixture& f = fixture();
        FootReview r = FootReview::fromAutomatic(f.m);
        QVERIFY(!r.isRecomputed("ball_girth") && !r.isOverridden("ball_girth"));
        r.overrides_mm["ball_girth"] = 250;
        QCOMPARE(r.value("ball_girth"), 250.0);
        QCOMPARE(r.value("instep_girth"), f.m.instepGirth.convex_mm);
        r.measurements = remeasureWithLandmark(f.mesh, r.measurements, "P6",
                                               f.m.landmarks.P6 + 4 * f.m.landmarks.footAxis, {},
                                               RemeasureMode::Exact);
        QVERIFY(r.isLandmarkEdited("P6") && !r.isLandmarkEdited("P5"));
        QVERIFY(r.isRecomputed("instep_girth") && !r.isRecomputed("ball_girth"));
        const QString csv = QString::fromUtf8(measurementsCsv({{"right", r}}));
        const QStringList lines = csv.trimmed().split('\n');
        QCOMPARE(lines.size(), 9);
        QCOMPARE(lines[0], QString("foot,key,symbol,name,value_mm,computed_mm,source"));
        QVERIFY2(lines[3].startsWith("right,ball_girth,C1,Ball girth,250.00,") &&
                     lines[3].endsWith(",edited"),
                 qPrintable(lines[3]));
        QVERIFY2(lines[4].endsWith(",recomputed"), qPrintable(lines[4]));
        QVERIFY2(lines[1].endsWith(",automatic"), qPrintable(lines[1]));
    }

    void sessionFilesRoundTrip() {
        const Fixture& f = fixture();
        FootReview r = FootReview::fromAutomatic(f.m);
        const Eigen::Vector3d p8 = f.m.landmarks.P8 - 5 * f.m.landmarks.footAxis;
        r.measurements =
            remeasureWithLandmark(f.mesh, r.measurements, "P8", p8, {}, RemeasureMode::Exact);
        r.overrides_mm["foot_width"] = 101.5;
        const QMap<QString, FootReview> feet{{"right", r}};
        const QJsonObject lj = QJsonDocument::fromJson(landmarksJson(feet)).object();
        const QJsonObject mj = QJsonDocument::fromJson(reviewMeasurementsJson(feet)).object();
        QCOMPARE(lj["units"].toString(), QString("mm"));
        QCOMPARE(lj["right"]["edited"].toArray(), QJsonArray({"P8"}));
        QCOMPARE(mj["right"]["reported"]["foot_width"].toDouble(), 101.5);
        QCOMPARE(mj["right"]["short_heel_girth"].toDouble(),
                 r.measurements.shortHeelGirth.convex_mm);
        // measurements.json of a review still reads as a plain measurement file.
        QCOMPARE(fromJson(mj["right"].toObject()).landmarks.P8, p8);

        // A fresh pipeline result plus the saved files gives the reviewed state back.
        FootReview again = FootReview::fromAutomatic(f.m);
        applySavedReview(again, f.mesh, lj["right"].toObject(), mj["right"].toObject(), {});
        QVERIFY((again.measurements.landmarks.P8 - p8).norm() < 1e-9);
        QVERIFY(std::abs(again.measurements.shortHeelGirth.convex_mm -
                         r.measurements.shortHeelGirth.convex_mm) < 1e-9);
        QCOMPARE(again.value("foot_width"), 101.5);
        QVERIFY(again.isLandmarkEdited("P8") && !again.isLandmarkEdited("P1"));

        QJsonObject bad = mj["right"].toObject();
        bad["overrides"] = QJsonObject{{"ball_girth", -3}};
        QVERIFY_THROWS_EXCEPTION(Error, applySavedReview(again, f.mesh, {}, bad, {}));
        QJsonObject badL = lj["right"].toObject();
        badL["current"] = QJsonObject{{"P1", QJsonArray{1, 2}}};
        QVERIFY_THROWS_EXCEPTION(Error, applySavedReview(again, f.mesh, badL, {}, {}));
    }

    void planePatchSurroundsTheSection() {
        const GirthResult& g = fixture().m.ballGirth;
        const auto patch = girthPlanePatch(g, 15);
        QCOMPARE(patch.size(), g.hull_mm.size());
        for (const auto& p : patch)  // in the plane
            QVERIFY(std::abs((p - g.hull_mm[0]).dot(g.planeNormal)) < 1e-6);
        QVERIFY(girthPlanePatch(GirthResult{}, 15).empty());
    }
};

QTEST_GUILESS_MAIN(TestFootReview)
#include "test_foot_review.moc"
