#include "core/Stage.h"

#include <algorithm>

namespace pedis::core {

StageContext::StageContext(QString stageId, QMap<QString, DataPtr> inputs,
                           std::shared_ptr<std::atomic_bool> cancelFlag, ProgressSink sink,
                           QThreadPool* pool)
    : stageId_(std::move(stageId)),
      inputs_(std::move(inputs)),
      cancel_(std::move(cancelFlag)),
      sink_(std::move(sink)),
      pool_(pool) {}

DataPtr StageContext::rawInput(const QString& name) const {
    auto it = inputs_.find(name);
    if (it == inputs_.end() || !it.value())
        throw Error(QStringLiteral("stage '%1': input '%2' is missing").arg(stageId_, name));
    return it.value();
}

void StageContext::report(double fraction, const QString& message) {
    std::lock_guard lock(reportMutex_);
    if (fraction == fraction) lastFraction_ = std::clamp(fraction, lastFraction_, 1.0);  // NaN kept out
    if (sink_) sink_(lastFraction_, message);
}

}  // namespace pedis::core
