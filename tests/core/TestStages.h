#pragma once
// Small stages for pipeline tests: they sleep, count, throw or record their run times.
#include <QThread>
#include <atomic>
#include <chrono>
#include <mutex>

#include "core/Stage.h"

namespace pedis::test {

using Clock = std::chrono::steady_clock;

struct Number : core::Data {
    double value = 0;
    QString summary() const override { return QString::number(value); }
};

/// Records the [start, end] of every run and how many runs each stage id had.
struct RunLog {
    std::mutex mutex;
    QMap<QString, int> runs;
    QMap<QString, QPair<Clock::time_point, Clock::time_point>> spans;
    void record(const QString& id, Clock::time_point a, Clock::time_point b) {
        std::lock_guard lock(mutex);
        ++runs[id];
        spans[id] = {a, b};
    }
};

struct WorkOptions {
    double durationMs = 100;   // total work time
    double value = 1;          // added to the sum of the inputs
    bool fail = false;         // throw a pedis::Error halfway
    static void describe(core::OptionBinder<WorkOptions>& b) {
        b.real("duration_ms", &WorkOptions::durationMs, "ms", 0, 60000, "Work time");
        b.real("value", &WorkOptions::value, "", -1e9, 1e9, "Added to the inputs' sum");
        b.flag("fail", &WorkOptions::fail, "Throw halfway");
    }
};

/// Works for duration_ms in 5 ms steps (checking cancel, reporting progress), then returns
/// value + the sum of its inputs "a" and "b" (when connected).
class WorkStage : public core::TypedStage<WorkStage, WorkOptions, Number> {
public:
    explicit WorkStage(RunLog* log = nullptr, int inputCount = 0) : log_(log), inputCount_(inputCount) {}
    QString typeName() const override { return "test.work"; }
    QList<core::InputPort> inputs() const override {
        QList<core::InputPort> p;
        if (inputCount_ > 0) p << core::port<Number>("a");
        if (inputCount_ > 1) p << core::port<Number>("b");
        return p;
    }
    std::shared_ptr<const Number> compute(core::StageContext& ctx) const override {
        const auto start = Clock::now();
        const int steps = std::max(1, int(options_.durationMs / 5));
        for (int i = 0; i < steps; ++i) {
            ctx.throwIfCancelled();
            if (options_.fail && i >= steps / 2)
                throw Error(QStringLiteral("simulated failure in %1").arg(ctx.stageId()));
            QThread::msleep(5);
            ctx.report(double(i + 1) / steps, QStringLiteral("step %1").arg(i + 1));
        }
        auto out = std::make_shared<Number>();
        out->value = options_.value;
        if (inputCount_ > 0) out->value += ctx.input<Number>("a")->value;
        if (inputCount_ > 1) out->value += ctx.input<Number>("b")->value;
        if (log_) log_->record(ctx.stageId(), start, Clock::now());
        return out;
    }

private:
    RunLog* log_;
    int inputCount_;
};

}  // namespace pedis::test
