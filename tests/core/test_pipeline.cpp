// The staged pipeline: cancellation latency, monotone progress, downstream-only re-runs,
// concurrency of independent branches, failures, and an event loop that keeps answering.
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QtTest>

#include "TestStages.h"
#include "core/Pipeline.h"
#include "core/PipelineModel.h"

using namespace pedis;
using namespace pedis::core;
using namespace pedis::test;

class TestPipeline : public QObject {
    Q_OBJECT
    QThreadPool pool_;

    static double valueOf(const Pipeline& p, const QString& id) {
        auto n = std::dynamic_pointer_cast<const Number>(p.result(id));
        return n ? n->value : std::nan("");
    }

private slots:
    void initTestCase() { pool_.setMaxThreadCount(4); }

    void runsDagAndComputesResults() {
        RunLog log;
        Pipeline p(&pool_);
        p.addStage("a", std::make_unique<WorkStage>(&log));
        p.addStage("b", std::make_unique<WorkStage>(&log, 1), {{"a", "a"}});
        QVERIFY(p.setOptions("a", {{"value", 2.0}, {"duration_ms", 10.0}}).isEmpty());
        QSignalSpy finished(&p, &Pipeline::finished);
        p.run();
        QVERIFY(p.waitForFinished(5000));
        QCOMPARE(finished.count(), 1);
        QCOMPARE(finished.first().first().toBool(), true);
        QCOMPARE(valueOf(p, "b"), 3.0);
        QCOMPARE(p.state("b").status, StageStatus::Done);
        QVERIFY(p.state("b").durationMs >= 0);
    }

    void refusesBadConnections() {
        Pipeline p(&pool_);
        p.addStage("a", std::make_unique<WorkStage>());
        QVERIFY_THROWS_EXCEPTION(Error, p.addStage("a", std::make_unique<WorkStage>()));
        QVERIFY_THROWS_EXCEPTION(Error, p.addStage("b", std::make_unique<WorkStage>(nullptr, 1)));
        QVERIFY_THROWS_EXCEPTION(
            Error, p.addStage("c", std::make_unique<WorkStage>(nullptr, 1), {{"a", "missing"}}));
        QVERIFY_THROWS_EXCEPTION(
            Error, p.addStage("d", std::make_unique<WorkStage>(), {{"nosuchport", "a"}}));
        const QString e = p.setOptions("a", {{"duration_ms", -5}});
        QVERIFY2(e.contains("duration_ms") && e.contains("out of range"), qPrintable(e));
    }

    void cancellationTakesEffectWithin200ms() {
        Pipeline p(&pool_);
        p.addStage("long", std::make_unique<WorkStage>());
        p.addStage("after", std::make_unique<WorkStage>(nullptr, 1), {{"a", "long"}});
        p.setOptions("long", {{"duration_ms", 20000.0}});
        p.run();
        QTRY_COMPARE_WITH_TIMEOUT(p.state("long").status, StageStatus::Running, 2000);
        QElapsedTimer t;
        t.start();
        p.cancel();
        QTRY_COMPARE_WITH_TIMEOUT(p.state("long").status, StageStatus::Cancelled, 1000);
        const qint64 ms = t.elapsed();
        QVERIFY2(ms < 200, qPrintable(QString("cancel took %1 ms").arg(ms)));
        QVERIFY(!p.isRunning());
        QVERIFY(!p.result("after"));
        QCOMPARE(p.state("after").status, StageStatus::Idle);
    }

    void progressIsMonotone() {
        Pipeline p(&pool_);
        p.addStage("s", std::make_unique<WorkStage>());
        p.setOptions("s", {{"duration_ms", 300.0}});
        QList<double> seen;
        connect(&p, &Pipeline::stageStateChanged, this, [&](const QString& id) {
            if (p.state(id).status == StageStatus::Running) seen << p.state(id).progress;
        });
        p.run();
        QVERIFY(p.waitForFinished(5000));
        QVERIFY2(seen.size() >= 10, qPrintable(QString("only %1 progress reports").arg(seen.size())));
        for (int i = 1; i < seen.size(); ++i) QVERIFY(seen[i] >= seen[i - 1]);
        QCOMPARE(p.state("s").progress, 1.0);

        // The context itself clamps a stage that reports backwards.
        QList<double> sent;
        StageContext ctx("x", {}, std::make_shared<std::atomic_bool>(false),
                         [&](double f, const QString&) { sent << f; });
        ctx.report(0.5);
        ctx.report(0.2);
        ctx.report(1.7);
        QCOMPARE(sent, QList<double>({0.5, 0.5, 1.0}));
    }

    void optionChangeRerunsExactlyDownstream() {
        // a -> b -> d, c -> d ; e independent
        RunLog log;
        Pipeline p(&pool_);
        p.addStage("a", std::make_unique<WorkStage>(&log));
        p.addStage("b", std::make_unique<WorkStage>(&log, 1), {{"a", "a"}});
        p.addStage("c", std::make_unique<WorkStage>(&log));
        p.addStage("d", std::make_unique<WorkStage>(&log, 2), {{"a", "b"}, {"b", "c"}});
        p.addStage("e", std::make_unique<WorkStage>(&log));
        for (const QString& id : p.stageIds()) p.setOptions(id, {{"duration_ms", 10.0}});
        p.run();
        QVERIFY(p.waitForFinished(5000));
        QCOMPARE(valueOf(p, "d"), 4.0);  // d = b + c + 1 = (a + 1) + 1 + 1
        const DataPtr cBefore = p.result("c");

        QCOMPARE(p.downstreamOf("b"), QStringList({"b", "d"}));
        QVERIFY(p.setOptions("b", {{"value", 10.0}}).isEmpty());
        QVERIFY(p.result("a") && p.result("c") && p.result("e"));
        QVERIFY(!p.result("b") && !p.result("d"));
        p.run();
        QVERIFY(p.waitForFinished(5000));
        QCOMPARE(log.runs.value("a"), 1);
        QCOMPARE(log.runs.value("b"), 2);
        QCOMPARE(log.runs.value("c"), 1);
        QCOMPARE(log.runs.value("d"), 2);
        QCOMPARE(log.runs.value("e"), 1);
        QCOMPARE(p.result("c"), cBefore);  // reused, not recomputed
        QCOMPARE(valueOf(p, "d"), 13.0);  // b = a + 10

        // Setting the same value again invalidates nothing.
        QVERIFY(p.setOptions("b", {{"value", 10.0}}).isEmpty());
        QVERIFY(p.result("d"));
    }

    void independentStagesOverlapInTime() {
        RunLog log;
        Pipeline p(&pool_);
        p.addStage("left", std::make_unique<WorkStage>(&log));
        p.addStage("right", std::make_unique<WorkStage>(&log));
        p.setOptions("left", {{"duration_ms", 300.0}});
        p.setOptions("right", {{"duration_ms", 300.0}});
        p.run();
        QVERIFY(p.waitForFinished(5000));
        const auto l = log.spans["left"], r = log.spans["right"];
        const auto overlapStart = std::max(l.first, r.first), overlapEnd = std::min(l.second, r.second);
        const double overlapMs =
            std::chrono::duration<double, std::milli>(overlapEnd - overlapStart).count();
        QVERIFY2(overlapMs > 150, qPrintable(QString("overlap only %1 ms").arg(overlapMs)));
    }

    void throwingStageFailsWithItsMessage() {
        Pipeline p(&pool_);
        PipelineModel model(&p);
        p.addStage("ok", std::make_unique<WorkStage>());
        p.addStage("bad", std::make_unique<WorkStage>(nullptr, 1), {{"a", "ok"}});
        p.addStage("after", std::make_unique<WorkStage>(nullptr, 1), {{"a", "bad"}});
        p.addStage("other", std::make_unique<WorkStage>());
        p.setOptions("bad", {{"fail", true}, {"duration_ms", 20.0}});
        QSignalSpy finished(&p, &Pipeline::finished);
        p.run();
        QVERIFY(p.waitForFinished(5000));
        QCOMPARE(finished.first().first().toBool(), false);
        QCOMPARE(p.state("bad").status, StageStatus::Failed);
        QVERIFY2(p.state("bad").message.contains("simulated failure in bad"),
                 qPrintable(p.state("bad").message));
        QCOMPARE(p.state("after").status, StageStatus::Idle);
        QVERIFY(p.state("after").message.contains("bad"));
        QCOMPARE(p.state("other").status, StageStatus::Done);  // the rest of the pipeline ran
        // The model shows it.
        const int row = model.rowOf("bad");
        QCOMPARE(model.data(model.index(row, PipelineModel::StatusColumn)).toString(), QString("failed"));
        QVERIFY(model.data(model.index(row, PipelineModel::MessageColumn)).toString().contains("simulated"));
        // Fixing the option and running again recovers.
        p.setOptions("bad", {{"fail", false}});
        p.run();
        QVERIFY(p.waitForFinished(5000));
        QCOMPARE(p.state("after").status, StageStatus::Done);
    }

    void eventLoopKeepsAnsweringDuringLongStage() {
        Pipeline p(&pool_);
        p.addStage("slow", std::make_unique<WorkStage>());
        p.setOptions("slow", {{"duration_ms", 2000.0}});
        QElapsedTimer clock;
        qint64 last = 0, worstGap = 0;
        QTimer tick;
        tick.setInterval(5);
        connect(&tick, &QTimer::timeout, this, [&] {
            const qint64 now = clock.elapsed();
            worstGap = std::max(worstGap, now - last);
            last = now;
        });
        clock.start();
        tick.start();
        p.run();
        QVERIFY(p.waitForFinished(10000));
        tick.stop();
        QCOMPARE(p.state("slow").status, StageStatus::Done);
        QVERIFY(clock.elapsed() >= 1900);
        QVERIFY2(worstGap < 50, qPrintable(QString("event loop stalled %1 ms").arg(worstGap)));
    }

    void invalidatingARunningStageRestartsItWithNewOptions() {
        Pipeline p(&pool_);
        p.addStage("s", std::make_unique<WorkStage>());
        p.setOptions("s", {{"duration_ms", 2000.0}, {"value", 1.0}});
        p.run();
        QTRY_COMPARE_WITH_TIMEOUT(p.state("s").status, StageStatus::Running, 2000);
        p.setOptions("s", {{"duration_ms", 20.0}, {"value", 5.0}});
        QVERIFY(p.waitForFinished(5000));
        QCOMPARE(valueOf(p, "s"), 5.0);
    }

    void destroyingARunningPipelineIsSafe() {
        auto p = std::make_unique<Pipeline>(&pool_);
        p->addStage("s", std::make_unique<WorkStage>());
        p->setOptions("s", {{"duration_ms", 5000.0}});
        p->run();
        QTRY_COMPARE_WITH_TIMEOUT(p->state("s").status, StageStatus::Running, 2000);
        QElapsedTimer t;
        t.start();
        p.reset();
        QVERIFY(t.elapsed() < 500);
        QCoreApplication::processEvents();  // queued posts to the dead pipeline are dropped
    }
};

QTEST_GUILESS_MAIN(TestPipeline)
#include "test_pipeline.moc"
