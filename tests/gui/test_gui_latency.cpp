// The GUI never freezes (issue #6, "For both"): a QTimer probe on the GUI thread measures the
// event loop's latency while the RGB-D foot pipeline runs on a simulated capture, while a
// landmark is dragged on the 3D view and while the exact re-measure after a landmark edit runs;
// then while the wound pipeline runs and an outline edit is measured. The target holds
// for every tick: the 3D view renders on its scene thread (a frame in software GL takes 12-90 ms
// there) and the window is composed by raster, so no frame and no repaint of another widget
// stalls the GUI thread. CTest runs this test alone (RUN_SERIAL). PEDIS_LATENCY_TRACE=1 prints
// each gap between ticks longer than 50 ms (PEDIS_LATENCY_TRACE=20: 20 ms) with the events that
// ran in it, and what one frame costs.
#include <QDockWidget>
#include <QElapsedTimer>
#include <QProcess>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>
#include <QWindow>
#include <QtTest>
#include <algorithm>
#include <memory>

#include "FootReviewController.h"
#include "GuiTestMain.h"
#include "MainWindow.h"
#include "TestWound.h"
#include "ViewTestUtil.h"
#include "VtkView.h"
#include "WoundImageView.h"
#include "WoundReviewController.h"
#include "WoundReviewPanel.h"
#include "core/AtomicFile.h"
#include "core/Pipeline.h"
#include "measurement/FootReview.h"
#include "measurement/MeasureFootStage.h"
#include "simulation/wound/WoundSession.h"

using namespace pedis;

namespace {

/// The target for every tick (ms), while a pipeline runs, a landmark is dragged or an
/// edit is re-measured. Measured alone: maxima 12-25 ms (foot pipeline), 14-20 ms (wound),
/// 10-17 ms (drag), 5-21 ms (re-measures). Beside two other GUI tests (load 3) the scheduler
/// alone made one tick of 60-80 ms in some 850, hence RUN_SERIAL.
constexpr double kTargetMs = 50;

/// What the test asserts for every gap between ticks (ms): PEDIS_LATENCY_BOUND_MS, 400 by
/// default. A gap this long means work ran on the GUI thread (a stage, a re-measure, a 3D
/// frame: each takes 0.1-2 s), which this test must catch; the 50 ms target depends on
/// the machine's load, so it is a figure the test prints (ticks over 50 ms, maximum, p99), and
/// asserted only when asked: `PEDIS_LATENCY_BOUND_MS=50 build/tests/test_gui_latency` on an
/// idle machine (README, "GUI latency"). A loaded 2-core machine (stress --cpu 2) passes the
/// default bound.
double assertedMs() {
    bool ok = false;
    const double ms = qEnvironmentVariable("PEDIS_LATENCY_BOUND_MS").toDouble(&ok);
    return ok && ms > 0 ? ms : 400;
}

/// Gaps longer than this are traced: PEDIS_LATENCY_TRACE=N (ms), 50 when it is not a number.
double traceMs() {
    bool ok = false;
    const double ms = qEnvironmentVariable("PEDIS_LATENCY_TRACE").toDouble(&ok);
    return ok && ms > 0 ? ms : 50;
}

/// PEDIS_LATENCY_TRACE: the events the GUI thread dispatched (receiver, type, start), to name
/// the work behind a late tick.
class EventTrace : public QObject {
  public:
    explicit EventTrace(const QElapsedTimer& clock) : clock_(clock) {
        qApp->installEventFilter(this);
    }
    ~EventTrace() override { qApp->removeEventFilter(this); }
    void dump(double fromMs, double toMs) const {
        for (const auto& e : events_)
            if (e.ms >= fromMs - 1 && e.ms <= toMs)
                qInfo("    %.1f ms %s %s type %d", e.ms, e.cls.constData(), e.name.constData(),
                      e.type);
    }

  protected:
    bool eventFilter(QObject* o, QEvent* e) override {
        if (QThread::currentThread() == qApp->thread()) {
            events_.push_back({clock_.nsecsElapsed() / 1e6, o->metaObject()->className(),
                               o->objectName().toUtf8(), int(e->type())});
            if (events_.size() > 4000) events_.erase(events_.begin(), events_.begin() + 2000);
        }
        return false;
    }

  private:
    struct Entry {
        double ms;
        QByteArray cls, name;
        int type;
    };
    const QElapsedTimer& clock_;
    std::vector<Entry> events_;
};

/// Fires every `intervalMs` and records each gap between ticks (ms: the interval when the loop is
/// free, more when it was busy; the latency an input event could meet), and counts the frames of
/// the watched 3D views painted meanwhile (each is one paint event of the view).
class LatencyProbe : public QObject {
  public:
    explicit LatencyProbe(int intervalMs) {
        timer_.setTimerType(Qt::PreciseTimer);
        timer_.setInterval(intervalMs);
        connect(&timer_, &QTimer::timeout, this, [this] {
            const double now = clock_.nsecsElapsed() / 1e6;
            // The whole gap since the last tick, not its lateness (gap - interval): an input
            // event that came just after the last tick waited that long.
            gapMs_.push_back(now - last_);
            if (qEnvironmentVariableIsSet("PEDIS_LATENCY_TRACE") && gapMs_.back() > traceMs()) {
                qInfo("gap %.0f ms at %.0f ms, events that began in it:", gapMs_.back(), now);
                if (trace_) trace_->dump(now - gapMs_.back(), now);
            }
            last_ = now;
        });
    }
    /// Counts the frames of `view` (its paint events) from now on.
    void watchFrames(QWidget* view) { view->installEventFilter(this); }
    void start() {
        gapMs_.clear();
        frames_ = 0;
        clock_.start();
        if (qEnvironmentVariableIsSet("PEDIS_LATENCY_TRACE"))
            trace_ = std::make_unique<EventTrace>(clock_);
        last_ = 0;
        timer_.start();
    }
    void stop() {
        timer_.stop();
        trace_.reset();
    }
    double maxMs() const {
        return gapMs_.empty() ? 0 : *std::max_element(gapMs_.begin(), gapMs_.end());
    }
    std::size_t ticks() const { return gapMs_.size(); }
    double percentileMs(double q) const {
        if (gapMs_.empty()) return 0;
        std::vector<double> v = gapMs_;
        std::sort(v.begin(), v.end());
        return v[std::min(v.size() - 1, std::size_t(q * double(v.size())))];
    }
    double p99Ms() const { return percentileMs(0.99); }
    /// Frames of the watched views while the probe ran.
    std::size_t frames() const { return frames_; }
    /// Why the asserted bound was missed while `what` ran, empty when every tick was within it.
    QString problem(const QString& what) const {
        if (maxMs() < assertedMs()) return {};
        return QString("%1 of %2 gaps between ticks longer than %3 ms while %4 ran (max %5 ms)")
            .arg(ticksOver(assertedMs()))
            .arg(ticks())
            .arg(assertedMs())
            .arg(what)
            .arg(maxMs(), 0, 'f', 1);
    }
    std::size_t ticksOver(double ms) const {
        return std::size_t(
            std::count_if(gapMs_.begin(), gapMs_.end(), [ms](double late) { return late > ms; }));
    }

  protected:
    bool eventFilter(QObject*, QEvent* e) override {
        if (e->type() == QEvent::Paint && timer_.isActive()) ++frames_;
        return false;
    }

  private:
    QTimer timer_;
    QElapsedTimer clock_;
    double last_ = 0;
    std::vector<double> gapMs_;
    std::size_t frames_ = 0;
    std::unique_ptr<EventTrace> trace_;
};

/// Runs an event loop as the application's (it sleeps until an event comes) until `done`, checked
/// every 20 ms, or `timeoutMs`. Not processEvents() in a loop: that spins a core at 100 % and
/// starves Mesa's rendering threads; not QTest::qWait: it sleeps up to 10 ms between rounds.
bool spinUntil(const std::function<bool()>& done, int timeoutMs) {
    if (done()) return true;
    QEventLoop loop;
    QTimer check;
    check.setInterval(20);
    QObject::connect(&check, &QTimer::timeout, &loop, [&] {
        if (done()) loop.quit();
    });
    check.start();
    QTimer::singleShot(timeoutMs, &loop, &QEventLoop::quit);
    loop.exec();
    return done();
}

/// The event loop for `ms` milliseconds.
void spinFor(int ms) {
    QEventLoop loop;
    QTimer::singleShot(ms, &loop, &QEventLoop::quit);
    loop.exec();
}

/// Shows `w` at a workstation's size and lets it settle (first frames, shader warm-up).
bool showIdle(app::MainWindow& w) {
    w.resize(1400, 900);
    w.show();
    if (!QTest::qWaitForWindowExposed(&w)) return false;
    spinFor(200);
    return true;
}

/// Opens `session` in `w` and runs its foot pipeline (`what`: "foot" or "colour") to both
/// feet measured with `probe` on, and prints the figures. Empty when the feet were measured
/// with every gap within the target, openSession (on the GUI thread) too, and the 3D view
/// painting frames meanwhile; else what failed.
QString footPipelineProblem(app::MainWindow& w, const QString& session, LatencyProbe& probe,
                            const QString& what) {
    QElapsedTimer clock;
    clock.start();
    if (!w.openSession(session)) return QString("the %1 session did not open").arg(what);
    const double openMs = clock.elapsed();
    QMetaObject::Connection trace;
    if (qEnvironmentVariableIsSet("PEDIS_LATENCY_TRACE"))  // which stage a long gap belongs to
        trace = QObject::connect(w.pipeline(), &core::Pipeline::stageStateChanged, &w,
                                 [&](const QString& id) {
                                     qInfo("%.0f ms: %s %d", clock.nsecsElapsed() / 1e6,
                                           qPrintable(id), int(w.pipeline()->state(id).status));
                                 });
    probe.start();
    const bool finished = spinUntil([&] { return !w.pipeline()->isRunning(); }, 240000);
    probe.stop();
    QObject::disconnect(trace);
    qInfo(
        "%s pipeline %.1f s (openSession %.0f ms): %zu ticks (%zu over 50 ms; %zu 3D frames "
        "painted), event-loop latency max %.1f ms, p99 %.1f ms, p95 %.1f ms",
        qPrintable(what), clock.elapsed() / 1000.0, openMs, probe.ticks(),
        probe.ticksOver(kTargetMs), probe.frames(), probe.maxMs(), probe.p99Ms(),
        probe.percentileMs(0.95));
    if (!finished) return QString("the %1 pipeline did not finish").arg(what);
    if (!w.review()->feet().contains("left") || !w.review()->feet().contains("right"))
        return QString("the %1 pipeline did not measure both feet").arg(what);
    if (probe.ticks() <= 50) return QString("only %1 ticks").arg(probe.ticks());
    if (openMs >= assertedMs()) return QString("openSession took %1 ms").arg(openMs);
    if (probe.frames() < 2)
        return QString("the 3D view showed nothing while the %1 pipeline ran").arg(what);
    return probe.problem(QString("the %1 pipeline").arg(what));
}

}  // namespace

class TestGuiLatency : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("pedis-test");
        QCoreApplication::setApplicationName("pedis-test-latency");
        QVERIFY(dir_.isValid());
        session_ = dir_.filePath("visit");
        QProcess sim;
        sim.start(PEDIS_CLI, {"simulate", "foot-rgbd", "--out", session_, "--frames", "5", "--set",
                              "voxel_mm=2"});
        QVERIFY(sim.waitForFinished(240000));
        QVERIFY2(sim.exitCode() == 0, sim.readAllStandardError().constData());
    }

    void pipelineAndRemeasureKeepTheEventLoopResponsive() {
        app::MainWindow w;
        QVERIFY(showIdle(w));
        // Composed by raster: an OpenGL widget anywhere in the window (a QOpenGLWidget) would make
        // Qt compose all of it with OpenGL on every repaint (30-70 ms a progress-bar update here).
        QVERIFY(w.windowHandle());
        QCOMPARE(w.windowHandle()->surfaceType(), QSurface::RasterSurface);
        LatencyProbe probe(10);
        for (auto* view : w.findChildren<widgets::VtkView*>()) probe.watchFrames(view);

        // The whole foot pipeline (calibration to both feet measured) on the workers. The view
        // drew the stages' clouds and meshes meanwhile (its frames do not count on the GUI
        // thread). History: with the stages on QThreadPool::globalInstance() (Qt's raster
        // painting waits on it) the GUI froze 7-10 s during Poisson; with a QOpenGLWidget the
        // window was composed in OpenGL on every repaint (max 119-439 ms); with the frames
        // rendered on the GUI thread one frame took 45-280 ms.
        const QString problem = footPipelineProblem(w, session_, probe, "foot");
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
        qInfo("foot meshes of %zu and %zu triangles",
              w.review()->mesh("left")->mesh.triangles.size(),
              w.review()->mesh("right")->mesh.triangles.size());
        QElapsedTimer clock;

        if (qEnvironmentVariableIsSet("PEDIS_LATENCY_TRACE")) {  // what one frame costs
            widgets::VtkView* v = w.view();
            const auto frameMs = [&](const char* what) {
                v->grabImage();
                QElapsedTimer t;
                t.start();
                for (int i = 0; i < 5; ++i) v->grabImage();
                const double grab = t.nsecsElapsed() / 5e6;
                t.restart();
                for (int i = 0; i < 5; ++i) w.repaint();
                qInfo("frame cost, %s: view %.1f ms, window repaint %.1f ms (load %s)", what, grab,
                      t.nsecsElapsed() / 5e6, qPrintable(QString(readWholeFile("/proc/loadavg"))));
            };
            frameMs("whole scene");
            QStringList planes;
            for (const QString& item : v->items())
                if (item.contains("_plane_")) planes << item;
            for (const QString& item : planes) v->setItemVisible(item, false);
            frameMs("no girth planes");
            for (const QString& item : v->items())
                if (item.contains("_girth_")) v->setItemVisible(item, false);
            frameMs("no planes or curves");
            for (const QString& item : {"left_mesh", "right_mesh"}) v->setItemVisible(item, false);
            frameMs("handles only");
            for (const QString& item : v->items()) v->setItemVisible(item, true);
            qInfo("view %dx%d px", v->width(), v->height());
        }

        // P6 of the right foot dragged at a hand's pace (a move every 16 ms) on the 3D view: each
        // move recomputes the girths that depend on it and draws them; the release starts the
        // exact re-measure on the worker.
        widgets::VtkView* view = w.view();
        test::lookDownOn(view, *view->handlePosition("right", "P6"));
        spinFor(100);
        const QPoint grab = *view->handleScreenPosition("right", "P6");
        const double beforeDrag = w.review()->feet()["right"].value("instep_girth");
        std::vector<double> dragMs;
        probe.start();
        test::dragWithMoves(view, grab, grab + QPoint(0, -25), 12, [&](int) {
            dragMs.push_back(w.review()->lastDragRemeasureMs());
            spinFor(16);
        });
        // Released after the drag's last pick (scene thread); then the exact re-measure.
        QVERIFY(spinUntil([&] { return w.undoStack()->count() > 0; }, 10000));
        QVERIFY(w.review()->waitForRemeasure());
        spinFor(100);
        probe.stop();
        const double slowestMove = *std::max_element(dragMs.begin(), dragMs.end());
        qInfo(
            "landmark drag (12 moves, girths recomputed in %.1f ms at most per move) and "
            "exact re-measure: %zu ticks, max latency %.1f ms, median %.1f ms",
            slowestMove, probe.ticks(), probe.maxMs(), probe.percentileMs(0.5));
        QVERIFY2(w.review()->feet()["right"].value("instep_girth") != beforeDrag,
                 "the drag did not change the instep girth");
        QVERIFY2(slowestMove < assertedMs(),
                 qPrintable(QString("a drag step's recomputation took %1 ms").arg(slowestMove)));
        // Each move's pick runs on the scene thread (after a frame in progress there) without
        // the GUI thread waiting; its result moves the handle and recomputes the girths.
        const QString dragProblem = probe.problem(QStringLiteral("a landmark was dragged"));
        QVERIFY2(dragProblem.isEmpty(), qPrintable(dragProblem));

        // The exact re-measure after a landmark release (0.6-2 s) runs on a worker; its result
        // equals the synchronous measurement.
        const auto& right = w.review()->feet()["right"];
        const Eigen::Vector3d p6 =
            measurement::landmarkPosition(right.measurements.landmarks, "P6");
        const Eigen::Vector3d to = p6 + Eigen::Vector3d(0, 0, 8);
        const double before = right.value("instep_girth");
        measurement::MeasureFootOptions options;  // as MainWindow hands them to the review
        core::applyVariantMap(options, w.pipeline()->stage("right_measure").options());
        const measurement::FootLandmarks expectedLandmarks =
            measurement::withLandmarkMoved(right.measurements.landmarks, "P6", to);
        const measurement::FootMeasurements expected =
            measurement::measureFoot(w.review()->mesh("right")->mesh, expectedLandmarks, options);
        probe.start();
        clock.restart();
        w.review()->moveLandmark("right", "P6", to);
        const double callMs = clock.elapsed();
        QVERIFY(w.review()->isRemeasuring());
        QVERIFY(spinUntil([&] { return !w.review()->isRemeasuring(); }, 60000));
        const double remeasureMs = clock.elapsed();
        spinFor(100);
        probe.stop();
        qInfo("exact re-measure %.0f ms (moveLandmark returned after %.1f ms): max latency %.1f ms",
              remeasureMs, callMs, probe.maxMs());
        // The re-measure itself (0.6-2 s) must not run here.
        QVERIFY2(callMs < assertedMs(),
                 qPrintable(QString("moveLandmark blocked the GUI thread %1 ms").arg(callMs)));
        const QString remeasureProblem = probe.problem(QStringLiteral("the re-measure"));
        QVERIFY2(remeasureProblem.isEmpty(), qPrintable(remeasureProblem));
        const auto& after = w.review()->feet()["right"];
        QCOMPARE(after.value("instep_girth"), expected.instepGirth.convex_mm);
        QVERIFY(after.value("instep_girth") != before);
        QCOMPARE(after.value("ball_girth"), expected.ballGirth.convex_mm);
        QCOMPARE(after.value("foot_length"), expected.footLength_mm);
    }

    void colourPipelineKeepsTheEventLoopResponsive() {
        // The colour rig: line-grid calibration, HSI silhouettes (their five overlays shown in
        // the Segmentation dock), carving, Hoppe surfaces, measurements.
        const QString session = dir_.filePath("colour");
        QProcess sim;
        sim.start(PEDIS_CLI, {"simulate", "foot-color", "--out", session, "--seed", "1"});
        QVERIFY(sim.waitForFinished(240000));
        QVERIFY2(sim.exitCode() == 0, sim.readAllStandardError().constData());
        app::MainWindow w;
        QVERIFY(showIdle(w));
        LatencyProbe probe(10);
        for (auto* view : w.findChildren<widgets::VtkView*>()) probe.watchFrames(view);
        const QString problem = footPipelineProblem(w, session, probe, "colour");
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
    }

    void woundPipelineAndOutlineEditKeepTheEventLoopResponsive() {
        const QString session = dir_.filePath("wound");
        simulation::wound::writeWoundSession(session, test::smallWoundPhotos(), 31);
        app::MainWindow w;
        QVERIFY(showIdle(w));
        LatencyProbe probe(10);
        for (auto* view : w.findChildren<widgets::VtkView*>()) probe.watchFrames(view);
        w.setWorkflow("wound");  // its docks (the foot workflow hides the wound photo)
        if (auto* dock = w.findChild<QDockWidget*>("woundPhotoDock"))
            w.resizeDocks({dock}, {700}, Qt::Horizontal);
        app::WoundReviewController* review = w.woundReview();
        QSignalSpy measured(review, &app::WoundReviewController::measured);
        connect(review, &app::WoundReviewController::message, this,
                [](const QString& text) { qWarning("wound review: %s", qPrintable(text)); });

        // The wound pipeline (two-view reconstruction, mesh, measure) and the review's first
        // measurement of the outline (tissue map, depth colours, boundary) on the workers.
        QElapsedTimer clock;
        clock.start();
        QVERIFY(w.openSession(session));
        probe.start();
        QVERIFY2(spinUntil(
                     [&] {
                         return !w.pipeline()->isRunning() && !measured.isEmpty() &&
                                !review->isMeasuring();
                     },
                     300000),
                 "the wound pipeline did not deliver a measured wound");
        spinFor(100);
        probe.stop();
        QVERIFY(review->result());
        qInfo(
            "wound pipeline %.1f s: %zu ticks (%zu over 50 ms; %zu 3D frames painted), event-loop "
            "latency max %.1f ms, p99 %.1f ms, p95 %.1f ms",
            clock.elapsed() / 1000.0, probe.ticks(), probe.ticksOver(kTargetMs), probe.frames(),
            probe.maxMs(), probe.p99Ms(), probe.percentileMs(0.95));
        QVERIFY(probe.ticks() > 50);
        QVERIFY2(probe.frames() >= 2, "the 3D view showed nothing while the wound pipeline ran");
        const QString problem = probe.problem(QStringLiteral("the wound pipeline"));
        QVERIFY2(problem.isEmpty(), qPrintable(problem));

        // A brush stroke on photo 1 from inside the outline's right edge outwards; the re-measure
        // runs on the review's worker and its depth colours and boundary are drawn in the 3D view.
        auto* panel = w.findChild<widgets::WoundReviewPanel*>();
        QVERIFY(panel);
        panel->parentWidget()->show();
        QTest::mouseClick(panel->findChild<QToolButton*>("toolBrushAdd"), Qt::LeftButton);
        panel->radiusBox()->setValue(25);
        const QImage mask = review->mask();
        QRect box;
        for (int y = 0; y < mask.height(); ++y)
            for (int x = 0; x < mask.width(); ++x)
                if (mask.constScanLine(y)[x]) box |= QRect(x, y, 1, 1);
        QVERIFY(!box.isEmpty());
        widgets::WoundImageView* image = panel->imageView();
        const QPoint from =
            image->toWidget(QPointF(box.right() - 10.0, box.center().y())).toPoint();
        const QPoint to = image->toWidget(QPointF(box.right() + 60.0, box.center().y())).toPoint();
        const double areaBefore = review->result()->measurements.area_cm2;
        const qsizetype n = measured.count();
        probe.start();
        clock.restart();
        QTest::mousePress(image, Qt::LeftButton, Qt::NoModifier, from);
        for (int i = 1; i <= 12; ++i) {
            const QPointF p = QPointF(from) + QPointF(to - from) * i / 12.0;
            QMouseEvent move(QEvent::MouseMove, p, image->mapToGlobal(p), Qt::NoButton,
                             Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(image, &move);
            spinFor(16);  // a hand's pace: the loop turns between the moves
        }
        QTest::mouseRelease(image, Qt::LeftButton, Qt::NoModifier, to);
        QVERIFY(spinUntil([&] { return measured.count() > n && !review->isMeasuring(); }, 60000));
        const double editMs = clock.elapsed();
        spinFor(100);
        probe.stop();
        QVERIFY(review->result());
        const double areaAfter = review->result()->measurements.area_cm2;
        qInfo("outline edit and re-measure %.0f ms: area %.3f -> %.3f cm2, max latency %.1f ms",
              editMs, areaBefore, areaAfter, probe.maxMs());
        QVERIFY2(areaAfter > areaBefore, "the brush stroke did not grow the outline");
        const QString editProblem =
            probe.problem(QStringLiteral("the edited outline was measured"));
        QVERIFY2(editProblem.isEmpty(), qPrintable(editProblem));
    }

  private:
    QTemporaryDir dir_;
    QString session_;
};

PEDIS_VTK_GUI_TEST_MAIN(TestGuiLatency)

#include "test_gui_latency.moc"
