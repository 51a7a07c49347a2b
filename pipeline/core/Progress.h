#pragma once
// The one progress and cancel interface of every algorithm (CCCoreLib style): an algorithm takes
// `core::Progress& progress = core::Progress::none()` as its last parameter, reports a fraction
// in [0, 1] with an optional message, polls isCancelled() (or calls throwIfCancelled()) and runs
// its parallel parts with parallelFor() on progress.pool(); it starts no threads of its own.
//
//   geometry::TriangleMesh m = surface::hoppeSurface(cloud, o);             // no progress, no cancel
//   m = surface::hoppeSurface(cloud, o, ctx);                               // a stage: its StageContext
//   core::SubProgress step(ctx, 0.2, 0.6);                                  // one step of a stage
//   m = surface::hoppeSurface(cloud, o, step);                              // (a named object: the
//   core::CallbackProgress cli([](double f, const QString& msg) { ... });   //  parameter is Progress&)
//
// The cancel contract (the only one; core/Stage.h and core/Pipeline.h refer to it):
// - An algorithm checks isCancelled() at least every 50 ms of its work (between frames, views,
//   rows, chunks, solver iterations) and then throws pedis::CancelledError (core/Error.h).
// - A cancelled stage therefore ends, with CancelledError, within 200 ms of the request on an
//   idle machine (the check interval plus unwinding and the queued report; more when the cores
//   are busy).
// - Except inside the few library calls that cannot be interrupted; each is checked right before
//   and right after, so the latency is at most the rest of that one call:
//     * one PCL call: a NormalEstimation::compute, VoxelGrid::filter or one
//       MovingLeastSquares::process chunk (FeetRegistration.cpp runs MLS in chunks of points),
//       an ICP iteration (the check is in the correspondence search, once per iteration);
//     * PCL's Poisson reconstruction when it runs in this process (only when no one can cancel,
//       Progress::none(), or when the worker process cannot be started): otherwise it runs in a
//       forked worker (surface/PoissonWorker.h) that is killed on cancel;
//     * one cv::StereoSGBM::compute (wound/DenseStereo.cpp; 0.1-1 s on the working image);
//     * one VTK filter update: the contour, triangle and connectivity filters of the Hoppe
//       surface, vtkSurfaceReconstructionFilter (orientation "propagate": tens of seconds on a
//       foot; the default "normals" is interruptible), vtkFillHolesFilter after Poisson;
//     * one OpenCV call elsewhere (a chessboard search on one photo, cv::calibrateCamera, a
//       random forest's training).
//   tests/core/test_cancel_latency.cpp measures the latency of the slow stages (registration
//   with MLS, Poisson, Hoppe, dense stereo, bundle adjustment) and prints it.
//
// Threads: isCancelled() and report() may be called from any thread an algorithm runs on
// (parallelFor bodies included); StageContext and CallbackProgress serialise report().
#include <QString>
#include <functional>
#include <mutex>

class QThreadPool;

namespace pedis::core {

class Progress {
public:
    virtual ~Progress() = default;
    /// Progress in [0, 1] of the whole call; `message` says which step runs (may be empty).
    virtual void report(double fraction, const QString& message = {}) = 0;
    /// True once the caller asked the algorithm to stop (thread-safe, cheap: poll it freely).
    virtual bool isCancelled() const = 0;
    /// Throws pedis::CancelledError when isCancelled().
    void throwIfCancelled() const;
    /// The pool whose free threads parallelFor() may borrow; nullptr: run serially. For stages,
    /// the pipeline's pool (Pipeline::defaultPool()).
    virtual QThreadPool* pool() const { return nullptr; }
    /// Reports nowhere, never cancelled, no pool: the default of every algorithm's last parameter.
    static Progress& none();
};

/// One step of a longer call: fractions [0, 1] of the step map onto [from, to] of `parent`;
/// cancel and pool are the parent's.
class SubProgress : public Progress {
public:
    SubProgress(Progress& parent, double from, double to) : parent_(parent), from_(from), to_(to) {}
    void report(double fraction, const QString& message = {}) override;
    bool isCancelled() const override { return parent_.isCancelled(); }
    QThreadPool* pool() const override { return parent_.pool(); }

private:
    Progress& parent_;
    double from_, to_;
};

/// Progress through lambdas (the CLI, tests, tools). Either may be empty: no report, never
/// cancelled. report() calls are serialised (the lambda needs no lock of its own); `cancelled`
/// may be called from several threads at once (let it read an atomic flag).
class CallbackProgress : public Progress {
public:
    using ReportFunction = std::function<void(double fraction, const QString& message)>;
    using CancelledFunction = std::function<bool()>;
    explicit CallbackProgress(ReportFunction report = {}, CancelledFunction cancelled = {},
                              QThreadPool* pool = nullptr)
        : report_(std::move(report)), cancelled_(std::move(cancelled)), pool_(pool) {}
    void report(double fraction, const QString& message = {}) override;
    bool isCancelled() const override { return cancelled_ && cancelled_(); }
    QThreadPool* pool() const override { return pool_; }

private:
    ReportFunction report_;
    CancelledFunction cancelled_;
    QThreadPool* pool_;
    std::mutex mutex_;
};

/// Runs body(begin, end) over [0, n) in chunks of `grain` items (the last one shorter), handed
/// out in order to the calling thread and to the free threads of progress.pool() (borrowed with
/// QThreadPool::tryStart, never waited for: a stage already runs on that pool, so the call never
/// blocks on it; without a pool or a free thread everything runs on the caller, in order).
/// Cancel is polled before every chunk (throws CancelledError once the running chunks end). The
/// first exception a chunk throws is rethrown here once the other running chunks have ended; no
/// further chunk starts after it. Chunks must write disjoint outputs; results that are merged
/// (per-chunk lists, sums) must be merged by the caller in chunk order, so that they do not
/// depend on which thread ran which chunk.
void parallelFor(Progress& progress, int n, const std::function<void(int begin, int end)>& body,
                 int grain = 1);

}  // namespace pedis::core
