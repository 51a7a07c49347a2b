#include "core/Pipeline.h"

#ifdef Q_OS_LINUX
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

#include <QElapsedTimer>
#include <algorithm>
#include <atomic>

#include <QEventLoop>
#include <QMutex>
#include <QPointer>
#include <QSet>
#include <QTimer>
#include <QWaitCondition>

namespace pedis::core {
namespace {
// Milliseconds on the monotonic clock (the reference of QElapsedTimer).
qint64 monotonicMs() {
    QElapsedTimer t;
    t.start();
    return t.msecsSinceReference();
}
}  // namespace


QString statusName(StageStatus s) {
    switch (s) {
        case StageStatus::Idle: return QStringLiteral("idle");
        case StageStatus::Queued: return QStringLiteral("queued");
        case StageStatus::Running: return QStringLiteral("running");
        case StageStatus::Done: return QStringLiteral("done");
        case StageStatus::Failed: return QStringLiteral("failed");
        case StageStatus::Cancelled: return QStringLiteral("cancelled");
    }
    return {};
}

struct Pipeline::Node {
    QString id;
    std::unique_ptr<Stage> stage;
    QMap<QString, QString> inputs;  // port -> upstream id
    StageState state;
    DataPtr result;
    quint64 generation = 0;         // bumped on every invalidation and start
    std::shared_ptr<std::atomic_bool> cancel;  // of the task in flight
};

// State shared with workers: lets them post to the pipeline only while it exists, and lets the
// destructor wait for them.
struct Pipeline::Shared {
    QMutex mutex;
    QWaitCondition allDone;
    Pipeline* receiver = nullptr;  // null once the pipeline is being destroyed
    int running = 0;

    template <class F>
    void post(F&& f) {
        QMutexLocker lock(&mutex);
        if (receiver) QMetaObject::invokeMethod(receiver, std::forward<F>(f), Qt::QueuedConnection);
    }
};

Q_GLOBAL_STATIC(QThreadPool, pipelinePool)

namespace {
std::atomic_int workerNice{0};
}  // namespace

void Pipeline::applyWorkerNice() {
#ifdef Q_OS_LINUX
    thread_local int applied = 0;
    const int nice = workerNice.load();
    if (nice != applied) {
        setpriority(PRIO_PROCESS, id_t(syscall(SYS_gettid)), nice);
        applied = nice;
    }
#endif
}

void Pipeline::setWorkerNice(int nice) { workerNice.store(std::clamp(nice, 0, 19)); }

QThreadPool* Pipeline::defaultPool() {
    QThreadPool* p = pipelinePool();
    if (p->objectName().isEmpty()) p->setObjectName(QStringLiteral("pedis pipeline"));
    return p;
}

Pipeline::Pipeline(QThreadPool* pool, QObject* parent)
    : QObject(parent), pool_(pool), shared_(std::make_shared<Shared>()) {
    qRegisterMetaType<pedis::core::StageStatus>();
    shared_->receiver = this;
}

Pipeline::~Pipeline() {
    for (auto& n : nodes_)
        if (n->cancel) n->cancel->store(true);
    QMutexLocker lock(&shared_->mutex);
    shared_->receiver = nullptr;
    while (shared_->running > 0) shared_->allDone.wait(&shared_->mutex);
}

void Pipeline::addStage(const QString& id, std::unique_ptr<Stage> stage,
                        const QMap<QString, QString>& connections) {
    if (id.isEmpty() || nodes_.contains(id))
        throw Error(QStringLiteral("pipeline: stage id '%1' is empty or already used").arg(id));
    if (!stage) throw Error(QStringLiteral("pipeline: stage '%1' is null").arg(id));
    const QList<InputPort> ports = stage->inputs();
    for (const InputPort& p : ports) {
        if (!connections.contains(p.name))
            throw Error(QStringLiteral("pipeline: input '%1' of stage '%2' is not connected")
                            .arg(p.name, id));
        const QString up = connections.value(p.name);
        if (!nodes_.contains(up))
            throw Error(QStringLiteral("pipeline: stage '%1' reads '%2' from unknown stage '%3' "
                                       "(add upstream stages first)")
                            .arg(id, p.name, up));
        if (nodes_[up]->stage->outputType() != p.type)
            throw Error(QStringLiteral("pipeline: stage '%1' input '%2' expects %3 but '%4' "
                                       "produces another type")
                            .arg(id, p.name, p.typeLabel, up));
    }
    for (auto it = connections.begin(); it != connections.end(); ++it) {
        const bool known = std::any_of(ports.begin(), ports.end(),
                                       [&](const InputPort& p) { return p.name == it.key(); });
        if (!known)
            throw Error(QStringLiteral("pipeline: stage '%1' has no input named '%2'")
                            .arg(id, it.key()));
    }
    auto node = std::make_shared<Node>();
    node->id = id;
    node->stage = std::move(stage);
    node->inputs = connections;
    nodes_.insert(id, node);
    order_.append(id);
    emit stageStateChanged(id);
}

const Stage& Pipeline::stage(const QString& id) const {
    auto it = nodes_.find(id);
    if (it == nodes_.end()) throw Error(QStringLiteral("pipeline: no stage '%1'").arg(id));
    return *it.value()->stage;
}

StageState Pipeline::state(const QString& id) const {
    auto it = nodes_.find(id);
    return it == nodes_.end() ? StageState{} : it.value()->state;
}

DataPtr Pipeline::result(const QString& id) const {
    auto it = nodes_.find(id);
    return it == nodes_.end() ? nullptr : it.value()->result;
}

QStringList Pipeline::downstreamOf(const QString& id) const {
    QSet<QString> hit{id};
    QStringList out;
    for (const QString& s : order_) {  // insertion order is topological
        const auto& n = nodes_[s];
        bool depends = s == id;
        for (const QString& up : n->inputs) depends = depends || hit.contains(up);
        if (depends) {
            hit.insert(s);
            out.append(s);
        }
    }
    return out;
}

QString Pipeline::setOptions(const QString& id, const QVariantMap& values) {
    auto it = nodes_.find(id);
    if (it == nodes_.end()) return QStringLiteral("no stage '%1'").arg(id);
    Node& n = *it.value();
    const QVariantMap before = n.stage->options();
    const QString error = n.stage->setOptions(values);
    if (!error.isEmpty()) return QStringLiteral("stage '%1': %2").arg(id, error);
    if (n.stage->options() != before) invalidate(id);
    return {};
}

void Pipeline::invalidate(const QString& id) {
    for (const QString& s : downstreamOf(id)) {
        Node& n = *nodes_[s];
        if (n.cancel) n.cancel->store(true);  // a stale task stops; its result will be dropped
        ++n.generation;
        n.result.reset();
        n.state.progress = 0;
        setState(n, StageStatus::Idle, tr("options changed; needs to run again"));
    }
    if (runActive_) schedule();  // a run in progress picks the new options up
    finishIfIdle();
}

void Pipeline::setState(Node& n, StageStatus status, const QString& message) {
    n.state.status = status;
    if (!message.isNull()) n.state.message = message;
    emit stageStateChanged(n.id);
}

void Pipeline::run(const QStringList& targets) {
    QSet<QString> wanted;
    const QStringList roots = targets.isEmpty() ? order_ : targets;
    // Requested stages plus everything upstream of them.
    QStringList stack = roots;
    while (!stack.isEmpty()) {
        const QString s = stack.takeLast();
        if (!nodes_.contains(s) || wanted.contains(s)) continue;
        wanted.insert(s);
        for (const QString& up : nodes_[s]->inputs) stack.append(up);
    }
    requested_ = wanted;
    for (const QString& s : wanted) {
        Node& n = *nodes_[s];
        if (!n.result && (n.state.status == StageStatus::Failed ||
                          n.state.status == StageStatus::Cancelled))
            setState(n, StageStatus::Idle);
    }
    runActive_ = true;
    schedule();
    finishIfIdle();
}

void Pipeline::schedule() {
    for (const QString& s : order_) {
        if (!requested_.contains(s)) continue;
        Node& n = *nodes_[s];
        // Each requested stage is tried once per run: a failure is not retried until run() again.
        if (n.result || n.state.status != StageStatus::Idle) continue;
        bool ready = true;
        QString blockedBy;
        for (const QString& up : n.inputs) {
            const Node& u = *nodes_[up];
            if (!u.result) ready = false;
            if (u.state.status == StageStatus::Failed || u.state.status == StageStatus::Cancelled)
                blockedBy = up;
        }
        if (!blockedBy.isEmpty()) {
            const QString why = tr("not run: input stage '%1' did not finish").arg(blockedBy);
            if (n.state.message != why) setState(n, StageStatus::Idle, why);
            continue;
        }
        if (ready) startTask(n);
    }
}

void Pipeline::startTask(Node& n) {
    const QString message = n.stage->validate();
    if (!message.isEmpty()) {
        setState(n, StageStatus::Failed, message);
        emit logMessage(tr("%1 failed: %2").arg(n.id, message));
        emit stageFinished(n.id, StageStatus::Failed);
        return;
    }
    QMap<QString, DataPtr> inputs;
    for (auto it = n.inputs.begin(); it != n.inputs.end(); ++it)
        inputs.insert(it.key(), nodes_[it.value()]->result);
    const quint64 generation = ++n.generation;
    n.cancel = std::make_shared<std::atomic_bool>(false);
    n.state.progress = 0;
    n.state.durationMs = -1;
    setState(n, StageStatus::Queued, tr("waiting for a worker"));

    std::shared_ptr<const Stage> stage = n.stage->clone();  // options snapshot for the worker
    auto shared = shared_;
    auto cancel = n.cancel;
    const QString id = n.id;
    {
        QMutexLocker lock(&shared->mutex);
        ++shared->running;
    }
    QThreadPool* pool = pool_;
    pool_->start([=]() {
        applyWorkerNice();
        const qint64 startedAt = monotonicMs();
        shared->post([=] { onTaskStarted(id, generation); });
        DataPtr result;
        StageStatus status = StageStatus::Done;
        QString message;
        if (cancel->load()) {
            status = StageStatus::Cancelled;
        } else {
            // Progress is throttled to changes of at least 0.5 % or a new message.
            double lastSent = -1;
            QString lastMessage;
            StageContext ctx(id, inputs, cancel, [&](double f, const QString& m) {
                if (f - lastSent < 0.005 && m == lastMessage && f < 1.0) return;
                lastSent = f;
                lastMessage = m;
                shared->post([=] { onTaskProgress(id, generation, f, m); });
            }, pool);
            try {
                result = stage->run(ctx);
                if (!result) {
                    status = StageStatus::Failed;
                    message = QStringLiteral("produced no result (an internal error of this stage; please report it with the session)");
                }
            } catch (const CancelledError&) {
                status = StageStatus::Cancelled;
            } catch (const std::exception& e) {
                status = StageStatus::Failed;
                message = QString::fromUtf8(e.what());
            } catch (...) {
                status = StageStatus::Failed;
                message = QStringLiteral("failed with an unknown error (please report it with the session)");
            }
        }
        const qint64 finishedAt = monotonicMs();
        shared->post([=, this] { onTaskEnded(id, generation, result, status, message, startedAt, finishedAt); });
        QMutexLocker lock(&shared->mutex);
        if (--shared->running == 0) shared->allDone.wakeAll();
    });
}

void Pipeline::onTaskStarted(const QString& id, quint64 generation) {
    Node& n = *nodes_[id];
    if (n.generation != generation || n.state.status != StageStatus::Queued) return;
    setState(n, StageStatus::Running, tr("running"));
}

void Pipeline::onTaskProgress(const QString& id, quint64 generation, double fraction,
                              const QString& msg) {
    Node& n = *nodes_[id];
    if (n.generation != generation || n.state.status != StageStatus::Running) return;
    n.state.progress = std::max(n.state.progress, fraction);
    setState(n, StageStatus::Running, msg.isEmpty() ? n.state.message : msg);
}

void Pipeline::onTaskEnded(const QString& id, quint64 generation, DataPtr result,
                           StageStatus status, const QString& message, qint64 startedAtMs,
                           qint64 finishedAtMs) {
    const qint64 durationMs = finishedAtMs - startedAtMs;
    Node& n = *nodes_[id];
    const bool current = n.generation == generation;
    if (current) {
        n.cancel.reset();
        n.state.durationMs = durationMs;
        n.state.startedAtMs = startedAtMs;
        n.state.finishedAtMs = finishedAtMs;
        if (status == StageStatus::Done) {
            n.result = result;
            n.state.progress = 1.0;
            const QString summary = result->summary();
            setState(n, status, summary.isEmpty() ? tr("done") : summary);
            emit logMessage(tr("%1 done in %2 s%3")
                                .arg(id)
                                .arg(durationMs / 1000.0, 0, 'f', 2)
                                .arg(summary.isEmpty() ? QString() : QStringLiteral(": ") + summary));
        } else if (status == StageStatus::Cancelled) {
            setState(n, status, tr("cancelled"));
            emit logMessage(tr("%1 cancelled").arg(id));
        } else {
            setState(n, status, message);
            emit logMessage(tr("%1 failed: %2").arg(id, message));
        }
        emit stageFinished(id, status);
        if (runActive_) schedule();
    }
    finishIfIdle();
}

void Pipeline::cancel() {
    for (const QString& s : order_) {
        Node& n = *nodes_[s];
        if (n.state.status == StageStatus::Running) {
            n.cancel->store(true);  // the worker stops at its next check and reports back
        } else if (n.state.status == StageStatus::Queued) {
            n.cancel->store(true);
            ++n.generation;  // its task, when it starts, ends at once and is ignored
            n.cancel.reset();
            setState(n, StageStatus::Cancelled, tr("cancelled"));
            emit stageFinished(n.id, StageStatus::Cancelled);
        }
    }
    requested_.clear();  // nothing new starts
    finishIfIdle();
}

bool Pipeline::isRunning() const {
    return std::any_of(nodes_.begin(), nodes_.end(), [](const std::shared_ptr<Node>& n) {
        return n->state.status == StageStatus::Queued || n->state.status == StageStatus::Running;
    });
}

void Pipeline::finishIfIdle() {
    if (!runActive_ || isRunning()) return;  // stale (invalidated) tasks do not count
    runActive_ = false;
    bool ok = !requested_.isEmpty();
    for (const QString& s : requested_) ok = ok && nodes_[s]->result;
    emit finished(ok);
}

bool Pipeline::waitForFinished(int timeoutMs) {
    if (!runActive_) return true;
    QEventLoop loop;
    bool ended = false;
    auto c = connect(this, &Pipeline::finished, &loop, [&] {
        ended = true;
        loop.quit();
    });
    if (timeoutMs >= 0) QTimer::singleShot(timeoutMs, &loop, &QEventLoop::quit);
    loop.exec();
    disconnect(c);
    return ended;
}

}  // namespace pedis::core
