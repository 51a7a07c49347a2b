// MainWindow's records, preferences, autosave and recovery (issue #7): the members declared
// under "Records, preferences, autosave and recovery" in MainWindow.h, kept out of
// MainWindow.cpp.
#include <QActionGroup>
#include <QDateTime>
#include <QDir>
#include <QJsonDocument>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <algorithm>

#include "FootReviewController.h"
#include "MainWindow.h"
#include "WoundReviewController.h"
#include "core/Error.h"
#include "core/SessionAutosave.h"
#include "measurement/FootReview.h"
#include "records/MainWindowRecords.h"
#include "records/PreferencesDialog.h"
#include "records/RecordsPage.h"
#include "records/SessionLink.h"
#include "report/ReportFollowUp.h"
#include "workflows/Workflows.h"

namespace pedis::app {

MainWindow::RecoveryChoice askRecovery(QWidget* parent, const QString& folder, const QString& utc) {
    QMessageBox box(
        QMessageBox::Question, MainWindow::tr("Recover unsaved changes?"),
        MainWindow::tr("Pedis found changes autosaved at %1 (UTC) that were never saved, to %2.\n\n"
                       "Recover them? The saved session stays as it is until you save.")
            .arg(QDateTime::fromString(utc, Qt::ISODateWithMs).toLocalTime().toString(Qt::ISODate),
                 folder.isEmpty()
                     ? MainWindow::tr("a session never saved")
                     : MainWindow::tr("the session in %1").arg(QDir::toNativeSeparators(folder))),
        QMessageBox::NoButton, parent);
    QPushButton* recover = box.addButton(MainWindow::tr("Recover"), QMessageBox::AcceptRole);
    QPushButton* discard = box.addButton(MainWindow::tr("Discard"), QMessageBox::DestructiveRole);
    box.addButton(MainWindow::tr("Later"), QMessageBox::RejectRole);
    box.setDefaultButton(recover);
    box.exec();
    return box.clickedButton() == recover   ? MainWindow::RecoveryChoice::Recover
           : box.clickedButton() == discard ? MainWindow::RecoveryChoice::Discard
                                            : MainWindow::RecoveryChoice::Later;
}

report::ReportFollowUps recordsFollowUps(RecordsPage* records, const core::Session& s,
                                         const std::function<void(const QString&)>& log) {
    if (!records || !records->ensureConnected().isEmpty()) return {};
    try {
        if (const auto link = records::scanOfSession(*records->db(), s.folder()))
            return report::followUpsForKind(*records->db(), link->patientId, s.kind());
    } catch (const Error& e) {
        log(MainWindow::tr("The report has no follow-up plot: %1").arg(e.message()));
    }
    return {};
}

void MainWindow::createAutosave(int seconds) {
    autosave_ = new core::SessionAutosave(1000 * std::max(1, seconds), this);
    autosave_->setEdits([this] { return sessionEdits(); });
    connect(autosave_, &core::SessionAutosave::failed, this,
            [this](const QString& m) { log(tr("Autosave failed: %1").arg(m)); });
}

QJsonObject MainWindow::sessionEdits() {
    QJsonObject edits;
    // Only reviews the user edited: automatic landmarks come again from the (possibly changed)
    // options, so they are no edit to recover.
    bool footEdited = false;
    for (const measurement::FootReview& f : review_->feet()) {
        footEdited = footEdited || !f.overrides_mm.isEmpty();
        for (const auto& d : measurement::footLandmarkDefinitions())
            footEdited = footEdited || f.isLandmarkEdited(d.key);
    }
    if (footEdited)
        edits["foot"] = QJsonObject{
            {"landmarks",
             QJsonDocument::fromJson(measurement::landmarksJson(review_->feet())).object()},
            {"measurements",
             QJsonDocument::fromJson(measurement::reviewMeasurementsJson(review_->feet()))
                 .object()}};
    const QJsonObject wound = wound_->edits();
    if (!wound.isEmpty()) edits["wound"] = wound;
    return edits;
}

void MainWindow::applyRecoveredEdits(const QJsonObject& edits) {
    const QJsonObject foot = edits.value("foot").toObject();
    if (!foot.isEmpty())
        review_->setSavedReview(foot.value("landmarks").toObject(),
                                foot.value("measurements").toObject());
    const QJsonObject wound = edits.value("wound").toObject();
    if (!wound.isEmpty()) wound_->restoreEdits(wound);
}

void MainWindow::sessionOpened() {
    editedSinceSave_ = false;
    autosaving_ = session_ ? &*session_ : nullptr;
    if (autosave_) autosave_->setSession(autosaving_);
    if (records_) records_->setOpenSession(session_ ? session_->folder() : QString());
}

void MainWindow::noteSessionEdit() {
    if (!session_) return;  // nothing to autosave before a session is opened or saved
    for (const QString& id : pipeline_->stageIds())
        session_->setStageOptions(id, pipeline_->stage(id).options());
    if (autosaving_ != &*session_) sessionOpened();
    editedSinceSave_ = true;
    if (autosaveSeconds_ > 0) autosave_->markChanged();
}

bool MainWindow::offerRecovery() {
    QList<core::SessionAutosave::Recovery> found;
    for (const QString& folder : recentSessions()) {
        try {
            if (auto r = core::SessionAutosave::pending(folder)) found << *r;
        } catch (const Error& e) {
            log(tr("An autosave was not read: %1").arg(e.message()));
        }
    }
    found += core::SessionAutosave::pendingUnsaved();
    std::stable_sort(found.begin(), found.end(),
                     [](const auto& a, const auto& b) { return a.autosavedUtc > b.autosavedUtc; });
    for (const auto& r : found) {
        const QString folder = r.session.folder();
        const RecoveryChoice c = recoveryPrompt_ ? recoveryPrompt_(folder, r.autosavedUtc)
                                                 : askRecovery(this, folder, r.autosavedUtc);
        if (c == RecoveryChoice::Later) continue;
        if (c == RecoveryChoice::Discard) {
            try {
                core::SessionAutosave::discard(r.path);
            } catch (const Error& e) {
                log(e.message());
            }
            continue;
        }
        if (!folder.isEmpty()) {
            recoverOnOpen_ = true;
            return openSession(folder);
        }
        // A session never saved: it becomes the open session, still to be saved.
        session_ = r.session;
        workflow_ = session_->kind() == "wound" ? QStringLiteral("wound") : QStringLiteral("foot");
        pipelineId_ = workflows::pipelineForSessionKind(session_->kind());
        for (QAction* a : workflowGroup_->actions())
            a->setChecked(a->data().toString() == workflow_);
        rebuildPipeline();
        applyRecoveredEdits(r.edits);
        sessionOpened();
        editedSinceSave_ = true;
        if (autosaveSeconds_ > 0) autosave_->markChanged();
        log(tr("Recovered an autosaved session that was never saved; save it to keep it."));
        return true;
    }
    return false;
}

void MainWindow::showPreferences() {
    PreferencesDialog dialog(this);
    QSettings settings;
    dialog.load(settings, recordsPassword_);
    if (dialog.exec() != QDialog::Accepted) return;
    const QString language = settings.value("language").toString();
    dialog.save(settings);
    settings.sync();
    applyPreferences(dialog.connection().password);
    if (dialog.language() != language) chooseLanguage(dialog.language());
}

void MainWindow::applyPreferences(const QString& password) {
    recordsPassword_ = password;
    QSettings settings;
    try {
        records::ConnectionSettings c = records::ConnectionSettings::fromSettings(settings);
        c.password = password;
        records_->connectInBackground(c);  // failures reach the log through message()
    } catch (const Error& e) {
        log(tr("Records: %1").arg(e.message()));
    }
    const int seconds = PreferencesDialog::autosaveSeconds(settings);
    if (seconds != autosaveSeconds_) {
        autosave_->autosaveNow();  // pending changes first, at the old pace
        delete autosave_;
        autosaveSeconds_ = seconds;
        createAutosave(seconds);
        autosaving_ = nullptr;
        const bool edited = editedSinceSave_;
        sessionOpened();
        editedSinceSave_ = edited;
    }
}

}  // namespace pedis::app
