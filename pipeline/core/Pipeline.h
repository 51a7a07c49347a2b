#pragma once
// The staged pipeline: a DAG of stages run as tasks on a QThreadPool.
//
//   Pipeline p;
//   p.addStage("load", std::make_unique<LoadMeshStage>());
//   p.addStage("check", std::make_unique<MeshCheckStage>(), {{"mesh", "load"}});
//   connect(&p, &Pipeline::finished, ...);
//   p.run();                       // returns at once; results arrive through queued signals
//   p.setOptions("load", {{"path", "/tmp/foot.stl"}});  // invalidates "load" and "check" only
//
// The Pipeline lives on one thread (the GUI's); it never blocks it. Workers run clones of the
// stages and post progress and results back through queued calls. Each stage's StageContext
// hands the pool to its algorithms (core::Progress::pool(), core::parallelFor), which borrow its
// free threads and start none of their own.
//
// Cancel contract (core/Progress.h, the only one): stages check at least every 50 ms of work; a
// cancelled stage ends with CancelledError within 200 ms, but for the uninterruptible library
// calls listed in core/Progress.h (each at most the rest of that one call).
#include <QElapsedTimer>
#include <QObject>
#include <QStringList>
#include <QSet>
#include <QThreadPool>
#include <memory>

#include "core/Stage.h"

namespace pedis::core {

enum class StageStatus { Idle, Queued, Running, Done, Failed, Cancelled };
QString statusName(StageStatus s);  ///< "idle", "queued", ... (CLI and JSON)

struct StageState {
    StageStatus status = StageStatus::Idle;
    double progress = 0.0;      ///< [0, 1], monotone within one run
    qint64 durationMs = -1;     ///< of the last finished run, -1 when none
    qint64 startedAtMs = -1;    ///< of the last finished run, on the monotonic clock of
    qint64 finishedAtMs = -1;   ///< QElapsedTimer's reference, ms (critical paths)
    QString message;            ///< last progress message or the failure reason
};

class Pipeline : public QObject {
    Q_OBJECT
public:
    explicit Pipeline(QThreadPool* pool = defaultPool(), QObject* parent = nullptr);
    /// The stages' pool, not QThreadPool::globalInstance(): Qt 6.4's raster painting splits
    /// fills over the global pool and waits for them on the GUI thread, so a stage holding a
    /// global-pool thread for seconds (Poisson) froze the GUI for as long.
    static QThreadPool* defaultPool();
    /// Niceness of the stage threads (Linux; 0-19, default 0). The GUI sets 10 so that its
    /// thread and Mesa's rendering threads win the cores while stages run; the CLI keeps 0.
    static void setWorkerNice(int nice);
    /// Applies setWorkerNice's value to the calling thread (Linux; once per change and thread).
    /// Every task on the stages' pool calls it: the stages and parallelFor's helpers.
    static void applyWorkerNice();
    /// Cancels running stages and waits for their workers to stop (the cancel contract of
    /// core/Progress.h: within 200 ms, but for one uninterruptible library call).
    ~Pipeline() override;

    /// Adds a stage fed by earlier stages: connections map the stage's input port to an upstream
    /// stage id. Throws pedis::Error on a duplicate id, unknown port or stage, or a type mismatch.
    void addStage(const QString& id, std::unique_ptr<Stage> stage,
                  const QMap<QString, QString>& connections = {});

    QStringList stageIds() const { return order_; }  ///< in insertion (topological) order
    bool hasStage(const QString& id) const { return nodes_.contains(id); }
    const Stage& stage(const QString& id) const;
    StageState state(const QString& id) const;
    DataPtr result(const QString& id) const;
    QStringList downstreamOf(const QString& id) const;  ///< the stage and all that depend on it

    /// Validates and applies options. When they change, the stage and its downstream are
    /// invalidated (a running one is cancelled); nothing else is touched. Returns "" or an error.
    QString setOptions(const QString& id, const QVariantMap& values);

    /// Runs every stage that has no valid result (or only `targets` and their upstream).
    void run(const QStringList& targets = {});
    /// Asks running stages to stop and drops queued ones; they end as "cancelled".
    void cancel();
    bool isRunning() const;
    /// Spins an event loop until the run ends (CLI and tests only; never from the GUI).
    bool waitForFinished(int timeoutMs = -1);

signals:
    void stageStateChanged(const QString& id);
    void stageFinished(const QString& id, pedis::core::StageStatus status);
    void logMessage(const QString& text);
    /// The run ended; ok when every requested stage is done.
    void finished(bool ok);

private:
    struct Node;
    struct Shared;
    void schedule();
    void startTask(Node& node);
    void invalidate(const QString& id);
    void setState(Node& node, StageStatus status, const QString& message = {});
    void onTaskStarted(const QString& id, quint64 generation);
    void onTaskProgress(const QString& id, quint64 generation, double fraction, const QString& msg);
    void onTaskEnded(const QString& id, quint64 generation, DataPtr result, StageStatus status,
                     const QString& message, qint64 startedAtMs, qint64 finishedAtMs);
    void finishIfIdle();

    QThreadPool* pool_;
    std::shared_ptr<Shared> shared_;
    QMap<QString, std::shared_ptr<Node>> nodes_;
    QStringList order_;
    QSet<QString> requested_;
    bool runActive_ = false;
};

}  // namespace pedis::core

Q_DECLARE_METATYPE(pedis::core::StageStatus)
