// Autosave of the review edits under Xvfb (issue #7, safety of data): on a simulated foot capture
// a landmark is moved and a measurement overridden, on a simulated wound session the outline is
// edited and the exudate score set; the autosave fires, the window is destroyed without saving
// (the crash), a new window recovers the session and gets the edits back. The session's files
// stay byte-identical until Save, which writes the edits and removes the autosave.
#include <QDir>
#include <QDirIterator>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPainter>
#include <QProcess>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "FootReviewController.h"
#include "FootReviewTestHelpers.h"
#include "GuiTestMain.h"
#include "MainWindow.h"
#include "TestWound.h"
#include "VtkView.h"
#include "WoundReviewController.h"
#include "core/AtomicFile.h"
#include "core/Pipeline.h"
#include "core/SessionAutosave.h"
#include "measurement/FootDefinitions.h"
#include "simulation/wound/WoundSession.h"

using namespace pedis;
using test::at;
using test::nearestVertex;

namespace {

/// Every file under `folder` but the autosave, with its bytes.
QMap<QString, QByteArray> filesOf(const QString& folder) {
    QMap<QString, QByteArray> files;
    QDirIterator it(folder, QDir::Files | QDir::Hidden, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString path = it.next();
        if (it.fileName() != core::SessionAutosave::kFileName)
            files[QDir(folder).relativeFilePath(path)] = readWholeFile(path);
    }
    return files;
}

QJsonObject autosaveEdits(const QString& folder) {
    const QString path = QDir(folder).filePath(core::SessionAutosave::kFileName);
    if (!QFileInfo::exists(path)) return {};
    return QJsonDocument::fromJson(readWholeFile(path)).object().value("edits").toObject();
}

bool footMeasured(app::MainWindow& w) {
    return w.pipeline()->waitForFinished(300000) && w.review()->feet().contains("left") &&
           w.review()->feet().contains("right") && w.review()->waitForRemeasure();
}

/// Opens `folder`, runs the wound pipeline and waits for the review's measurement.
bool woundMeasured(app::MainWindow& w, const QString& folder) {
    QSignalSpy spy(w.woundReview(), &app::WoundReviewController::measured);
    if (!w.openSession(folder) || !w.pipeline()->waitForFinished(300000)) return false;
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < 120000 && (spy.isEmpty() || w.woundReview()->isMeasuring()))
        QTest::qWait(20);
    return w.woundReview()->result() && w.woundReview()->result()->seconds > 0;
}


app::MainWindow::RecoveryPrompt answer(QStringList* asked) {
    return [asked](const QString& folder, const QString&) {
        *asked << folder;
        return app::MainWindow::RecoveryChoice::Recover;
    };
}

}  // namespace

class TestAutosaveEditsGui : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    QString foot_, wound_;

  private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName("pedis-test");
        QCoreApplication::setApplicationName("pedis-test-autosave-edits");
        QSettings().clear();
        QSettings().setValue("autosave/interval_s", 1);
        QVERIFY(tmp_.isValid());
        foot_ = tmp_.filePath("foot");
        QProcess sim;
        sim.start(PEDIS_CLI, {"simulate", "foot-rgbd", "--out", foot_, "--frames", "5", "--set",
                              "voxel_mm=2"});
        QVERIFY(sim.waitForFinished(240000));
        QVERIFY2(sim.exitCode() == 0, sim.readAllStandardError().constData());
        wound_ = tmp_.filePath("wound");
        simulation::wound::writeWoundSession(wound_, test::smallWoundPhotos(), 31);
    }

    void cleanupTestCase() { QSettings().clear(); }

    void footLandmarkAndOverrideRecovered() {
        const QString autosave = QDir(foot_).filePath(core::SessionAutosave::kFileName);
        Eigen::Vector3d moved;
        double override_mm = 0, instep = 0;
        QMap<QString, QByteArray> saved;
        {
            auto* w = new app::MainWindow;
            w->resize(1400, 900);
            w->show();
            QVERIFY(w->openSession(foot_));
            QVERIFY2(footMeasured(*w), "the foot pipeline did not measure both feet");
            QVERIFY(w->saveSessionTo(foot_));  // a saved review to keep intact
            QVERIFY(QFileInfo::exists(QDir(foot_).filePath("landmarks.json")));
            saved = filesOf(foot_);
            QVERIFY(!QFileInfo::exists(autosave));

            // The edits: P6 of the right foot 12 mm towards the toes (on the surface), the ball
            // girth of the left foot typed.
            const measurement::FootReview right = w->review()->feet().value("right");
            const Eigen::Vector3d p6 =
                measurement::landmarkPosition(right.measurements.landmarks, "P6");
            moved = nearestVertex(*w, "right", p6 + Eigen::Vector3d(0, 0, 12));
            QVERIFY2((moved - p6).norm() > 5, "no surface point away from P6");
            w->review()->moveLandmark("right", "P6", moved);
            QVERIFY(w->review()->waitForRemeasure());
            instep = w->review()->feet().value("right").value("instep_girth");
            QVERIFY(std::abs(instep - right.value("instep_girth")) > 0.1);
            override_mm = std::round(w->review()->feet().value("left").value("ball_girth")) + 7;
            w->review()->overrideMeasurement("left", "ball_girth", override_mm);
            QCOMPARE(w->review()->feet().value("left").value("ball_girth"), override_mm);

            // The autosave holds both edits (after the exact re-measure landed).
            QTRY_VERIFY_WITH_TIMEOUT(at(autosaveEdits(foot_),
                                        {"foot", "measurements", "left", "overrides", "ball_girth"})
                                             .toDouble() == override_mm,
                                     10000);
            QTRY_VERIFY_WITH_TIMEOUT(
                at(autosaveEdits(foot_), {"foot", "landmarks", "right", "edited"})
                    .toArray()
                    .contains(QJsonValue("P6")),
                10000);
            QCOMPARE(filesOf(foot_), saved);  // nothing saved yet
            delete w;                         // the crash: no save, no close
        }
        QVERIFY(QFileInfo::exists(autosave));
        QCOMPARE(filesOf(foot_), saved);

        app::MainWindow w;
        QStringList asked;
        w.setRecoveryPrompt(answer(&asked));
        w.resize(1400, 900);
        w.show();
        QVERIFY(w.openSession(foot_));
        QCOMPARE(asked, QStringList{QFileInfo(foot_).absoluteFilePath()});
        QVERIFY2(footMeasured(w), "the recovered foot session was not measured");
        const measurement::FootReview right = w.review()->feet().value("right");
        const measurement::FootReview left = w.review()->feet().value("left");
        QVERIFY(right.isLandmarkEdited("P6"));
        QVERIFY((measurement::landmarkPosition(right.measurements.landmarks, "P6") - moved).norm() <
                1e-3);
        QVERIFY2(std::abs(right.value("instep_girth") - instep) < 1e-6,
                 qPrintable(QString("instep %1, before the crash %2")
                                .arg(right.value("instep_girth"))
                                .arg(instep)));
        QVERIFY(left.isOverridden("ball_girth"));
        QCOMPARE(left.value("ball_girth"), override_mm);
        QCOMPARE(filesOf(foot_), saved);  // recovered, still unsaved
        QVERIFY(QFileInfo::exists(autosave));

        QVERIFY(w.saveSessionTo(foot_));
        QVERIFY(!QFileInfo::exists(autosave));
        const QJsonObject m =
            QJsonDocument::fromJson(readWholeFile(foot_ + "/measurements.json")).object();
        QCOMPARE(at(m, {"left", "overrides", "ball_girth"}).toDouble(), override_mm);
        const QJsonObject l =
            QJsonDocument::fromJson(readWholeFile(foot_ + "/landmarks.json")).object();
        QVERIFY(at(l, {"right", "edited"}).toArray().contains(QJsonValue("P6")));
        QVERIFY(!core::SessionAutosave::pending(foot_));
    }

    void woundOutlineAndExudateRecovered() {
        const QString autosave = QDir(wound_).filePath(core::SessionAutosave::kFileName);
        QImage edited;
        double area = 0;
        QMap<QString, QByteArray> saved;
        {
            auto* w = new app::MainWindow;
            w->resize(1400, 900);
            w->show();
            QVERIFY2(woundMeasured(*w, wound_), "the wound pipeline did not measure the wound");
            saved = filesOf(wound_);
            app::WoundReviewController* c = w->woundReview();
            const double area0 = c->result()->measurements.area_cm2;
            QSignalSpy spy(c, &app::WoundReviewController::measured);
            // The outline grown by a 60 x 40 px rectangle at its bounding box's right edge.
            const QImage before = c->mask();
            edited = before.copy();
            int right = 0, top = edited.height(), bottom = 0;
            for (int y = 0; y < edited.height(); ++y)
                for (int x = 0; x < edited.width(); ++x)
                    if (edited.constScanLine(y)[x]) {
                        right = std::max(right, x);
                        top = std::min(top, y);
                        bottom = std::max(bottom, y);
                    }
            {
                QPainter p(&edited);
                p.fillRect(QRect(right - 20, (top + bottom) / 2 - 20, 60, 40), Qt::white);
            }
            c->editMask(before, edited, "test");
            c->setExudateScore(2);
            QTRY_VERIFY_WITH_TIMEOUT(!spy.isEmpty() && !c->isMeasuring(), 60000);
            QVERIFY(c->isEdited());
            area = c->result()->measurements.area_cm2;
            QVERIFY2(area > area0 + 0.05,
                     qPrintable(QString("area %1 -> %2 cm2").arg(area0).arg(area)));
            edited = c->mask();
            QTRY_VERIFY_WITH_TIMEOUT(
                at(autosaveEdits(wound_), {"wound", "exudate_score"}).toInt() == 2 &&
                    at(autosaveEdits(wound_), {"wound", "outline_edited"}).toBool(),
                10000);
            QCOMPARE(filesOf(wound_), saved);
            delete w;  // the crash
        }
        QVERIFY(QFileInfo::exists(autosave));
        QCOMPARE(filesOf(wound_), saved);

        app::MainWindow w;
        QStringList asked;
        w.setRecoveryPrompt(answer(&asked));
        w.resize(1400, 900);
        w.show();
        QVERIFY2(woundMeasured(w, wound_), "the recovered wound session was not measured");
        QCOMPARE(asked, QStringList{QFileInfo(wound_).absoluteFilePath()});
        app::WoundReviewController* c = w.woundReview();
        QVERIFY(c->isEdited());
        QCOMPARE(c->mask(), edited);
        QCOMPARE(c->exudateScore(), 2);
        QVERIFY2(std::abs(c->result()->measurements.area_cm2 - area) < 1e-9,
                 qPrintable(QString("area %1, before the crash %2")
                                .arg(c->result()->measurements.area_cm2)
                                .arg(area)));
        QCOMPARE(filesOf(wound_), saved);

        QVERIFY(w.saveSessionTo(wound_));
        QVERIFY(!QFileInfo::exists(autosave));
        QVERIFY(QFileInfo::exists(wound_ + "/masks/photo_1_outline_edited.png"));
        const QJsonObject j =
            QJsonDocument::fromJson(readWholeFile(wound_ + "/wound.json")).object();
        QCOMPARE(j["exudate_score"].toInt(), 2);
        QVERIFY(at(j, {"review", "edited"}).toBool());
    }
};

PEDIS_VTK_GUI_TEST_MAIN(TestAutosaveEditsGui)
#include "test_autosave_edits_gui.moc"
