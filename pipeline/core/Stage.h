#pragma once
// A pipeline stage: named, with typed options, typed immutable inputs and one typed output.
//
//   class SmoothStage : public TypedStage<SmoothStage, SmoothOptions, MeshData> {
//   public:
//       QString typeName() const override { return "surface.smooth"; }
//       QList<InputPort> inputs() const override { return {port<MeshData>("mesh")}; }
//       std::shared_ptr<const MeshData> compute(StageContext& ctx) const override {
//           auto mesh = ctx.input<MeshData>("mesh");
//           for (...) { ctx.throwIfCancelled(); ctx.report(i / double(n)); }
//           return surface::smooth(*mesh, options_, ctx);  // algorithms take the context last
//       }
//   };
//
// run() executes on a QThreadPool worker, on a clone of the stage: it may read its options and
// inputs freely and must not touch the GUI. The StageContext is the stage's core::Progress
// (core/Progress.h): it is passed as the last argument to the algorithms the stage calls, which
// run their parallel parts on its pool(). Cancel contract (core/Progress.h, the only one): check
// at least every 50 ms of work; a cancelled stage ends with CancelledError within 200 ms, but
// for the uninterruptible library calls listed there.
#include <QCoreApplication>
#include <QList>
#include <QMap>
#include <QString>
#include <QVariantMap>
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <typeindex>

#include "core/Error.h"
#include "core/Options.h"
#include "core/Progress.h"

class QThreadPool;

namespace pedis::core {

/// Base of every data product passed between stages. Products are immutable once published.
struct Data {
    virtual ~Data() = default;
    /// One line for logs and the CLI, e.g. "mesh: 12034 vertices, 24064 triangles".
    virtual QString summary() const { return {}; }
};
using DataPtr = std::shared_ptr<const Data>;

struct InputPort {
    QString name;
    std::type_index type;
    QString typeLabel;  ///< for error messages
};

template <class T>
InputPort port(const QString& name) {
    return InputPort{name, std::type_index(typeid(T)), QString::fromLatin1(typeid(T).name())};
}

/// What a running stage sees: its inputs, and, as its core::Progress, the progress sink, the
/// cancel token and the pool its algorithms may borrow threads of.
class StageContext : public Progress {
public:
    using ProgressSink = std::function<void(double fraction, const QString& message)>;
    /// `pool`: what pool() returns (Pipeline passes its own; nullptr: algorithms run serially).
    StageContext(QString stageId, QMap<QString, DataPtr> inputs,
                 std::shared_ptr<std::atomic_bool> cancelFlag, ProgressSink sink,
                 QThreadPool* pool = nullptr);

    const QString& stageId() const { return stageId_; }

    /// The input on port `name`, as T. Throws pedis::Error when it is missing or of another type.
    template <class T>
    std::shared_ptr<const T> input(const QString& name) const {
        auto p = std::dynamic_pointer_cast<const T>(rawInput(name));
        if (!p)
            throw Error(QStringLiteral("stage '%1': input '%2' has the wrong type")
                            .arg(stageId_, name));
        return p;
    }
    DataPtr rawInput(const QString& name) const;

    /// Reports progress in [0, 1]; values are clamped so that progress never goes backwards (NaN
    /// keeps the last value). Thread-safe: calls are serialised.
    void report(double fraction, const QString& message = {}) override;
    bool isCancelled() const override { return cancel_->load(std::memory_order_relaxed); }
    QThreadPool* pool() const override { return pool_; }

private:
    QString stageId_;
    QMap<QString, DataPtr> inputs_;
    std::shared_ptr<std::atomic_bool> cancel_;
    ProgressSink sink_;
    QThreadPool* pool_ = nullptr;
    std::mutex reportMutex_;
    double lastFraction_ = 0.0;
};

class Stage {
public:
    virtual ~Stage() = default;
    /// Stable identifier of the algorithm, e.g. "io.load_mesh" (used in session.json and the CLI).
    virtual QString typeName() const = 0;
    /// Short translated title for the stage list.
    virtual QString title() const { return typeName(); }
    virtual QList<InputPort> inputs() const { return {}; }
    virtual std::type_index outputType() const = 0;

    virtual QList<OptionSpec> optionSchema() const = 0;
    virtual QVariantMap options() const = 0;
    /// Merges `values` into the options; returns an empty string or a message naming the problem.
    virtual QString setOptions(const QVariantMap& values) = 0;
    /// Checks, before each run, what single-value range checks cannot: relations between
    /// options and required values. Returns "" or a message saying what to change.
    virtual QString validate() const { return {}; }

    virtual std::unique_ptr<Stage> clone() const = 0;
    virtual DataPtr run(StageContext& ctx) const = 0;
};

/// Implements the option plumbing and cloning for a stage with options struct O and output Out.
template <class Derived, class O, class Out>
class TypedStage : public Stage {
public:
    using Options = O;
    std::type_index outputType() const override { return std::type_index(typeid(Out)); }
    QList<OptionSpec> optionSchema() const override { return schemaOf<O>(); }
    QVariantMap options() const override { return toVariantMap(options_); }
    QString setOptions(const QVariantMap& values) override {
        return applyVariantMap(options_, values);
    }
    const O& typedOptions() const { return options_; }
    std::unique_ptr<Stage> clone() const override {
        return std::make_unique<Derived>(static_cast<const Derived&>(*this));
    }
    DataPtr run(StageContext& ctx) const final { return compute(ctx); }
    virtual std::shared_ptr<const Out> compute(StageContext& ctx) const = 0;

protected:
    O options_;
};

/// Options struct of a stage that has none.
struct NoOptions {
    static void describe(OptionBinder<NoOptions>&) {}
};

}  // namespace pedis::core
