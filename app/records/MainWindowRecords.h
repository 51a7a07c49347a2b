#pragma once
// Helpers of MainWindow's records wiring (MainWindowRecords.cpp), shared with MainWindow.cpp.
#include <QString>
#include <functional>
#include <optional>

#include "MainWindow.h"
#include "io/export/SessionRecord.h"
#include "report/ReportFollowUp.h"

namespace pedis::app {

class RecordsPage;

/// The default recovery prompt: Recover, Discard or Later (folder "" = never saved; time UTC).
MainWindow::RecoveryChoice askRecovery(QWidget* parent, const QString& folder, const QString& utc);

/// The report's follow-up from the records (report::followUpsForKind: wound area, depth and
/// volume plots, or the foot measurements' table), when `s` is a scan attached to a patient
/// there; none otherwise (why goes to `log`, without patient data).
report::ReportFollowUps recordsFollowUps(RecordsPage* records, const core::Session& s,
                                         const std::function<void(const QString&)>& log);

}  // namespace pedis::app
