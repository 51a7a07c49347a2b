#include "core/Progress.h"

#include <QThreadPool>
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>

#include "core/Error.h"
#include "core/Pipeline.h"

namespace pedis::core {

void Progress::throwIfCancelled() const {
    if (isCancelled()) throw CancelledError();
}

namespace {

class NoProgress final : public Progress {
public:
    void report(double, const QString&) override {}
    bool isCancelled() const override { return false; }
};

// What parallelFor's helpers share with the caller; held by the helpers too, so that the last
// one may signal after the caller stopped waiting.
struct ParallelState {
    std::atomic<int> next{0};
    std::atomic<bool> stop{false};
    std::atomic<bool> cancelled{false};
    std::mutex mutex;
    std::condition_variable idle;
    int helpers = 0;             // started and not yet ended (guarded by mutex)
    std::exception_ptr error;    // the first one (guarded by mutex)
};

}  // namespace

Progress& Progress::none() {
    static NoProgress p;
    return p;
}

void SubProgress::report(double fraction, const QString& message) {
    // NaN passes through: the receiver keeps its last fraction (StageContext does).
    const double f = fraction == fraction ? from_ + (to_ - from_) * std::clamp(fraction, 0.0, 1.0)
                                          : fraction;
    parent_.report(f, message);
}

void CallbackProgress::report(double fraction, const QString& message) {
    if (!report_) return;
    std::lock_guard lock(mutex_);
    report_(fraction, message);
}

void parallelFor(Progress& progress, int n, const std::function<void(int begin, int end)>& body,
                 int grain) {
    if (n <= 0) return;
    grain = std::max(1, grain);
    const int chunks = int((std::int64_t(n) + grain - 1) / grain);
    auto state = std::make_shared<ParallelState>();
    // Takes chunks in order until none is left, the cancel is seen or a chunk failed. Used only
    // while the caller waits below, so `progress` and `body` outlive every use.
    const auto work = [state, &progress, &body, n, grain, chunks] {
        for (int c; !state->stop.load() && (c = state->next.fetch_add(1)) < chunks;) {
            if (progress.isCancelled()) {
                state->cancelled = true;
                state->stop = true;
                return;
            }
            const int begin = c * grain;
            const int end = int(std::min<std::int64_t>(n, std::int64_t(begin) + grain));
            try {
                body(begin, end);
            } catch (...) {
                std::lock_guard lock(state->mutex);
                if (!state->error) state->error = std::current_exception();
                state->stop = true;
                return;
            }
        }
    };
    if (QThreadPool* pool = progress.pool(); pool && chunks > 1) {
        const int wanted = std::min(chunks - 1, std::max(1, pool->maxThreadCount()));
        for (int h = 0; h < wanted; ++h) {
            {
                std::lock_guard lock(state->mutex);
                ++state->helpers;
            }
            const bool started = pool->tryStart([state, work] {
                Pipeline::applyWorkerNice();
                work();
                std::lock_guard lock(state->mutex);
                if (--state->helpers == 0) state->idle.notify_all();
            });
            if (!started) {  // no free thread: the caller (and the helpers so far) do the rest
                std::lock_guard lock(state->mutex);
                --state->helpers;
                break;
            }
        }
    }
    work();
    {
        std::unique_lock lock(state->mutex);
        state->idle.wait(lock, [&] { return state->helpers == 0; });
    }
    if (state->error) std::rethrow_exception(state->error);
    if (state->cancelled.load()) throw CancelledError();
}

}  // namespace pedis::core
