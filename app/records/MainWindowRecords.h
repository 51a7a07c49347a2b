#pragma once
// Helpers of MainWindow's records wiring (MainWindowRecords.cpp), shared with MainWindow.cpp.
#include <QString>
#include <functional>
#include <optional>

#include "MainWindow.h"
#include "io/export/SessionRecord.h"

namespace pedis::app {

class RecordsPage;

/// The default recovery prompt: Recover, Discard or Later (folder "" = never saved; time UTC).
MainWindow::RecoveryChoice askRecovery(QWidget* parent, const QString& folder, const QString& utc);

/// The report's follow-up plot of the wound area from the records, when `s` is a wound scan
/// attached to a patient there; none otherwise (why goes to `log`, without patient data).
std::optional<exports::FollowUpSeries> recordsFollowUp(
    RecordsPage* records, const core::Session& s, const std::function<void(const QString&)>& log);

}  // namespace pedis::app
