#include "SessionController.h"

#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QJsonDocument>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QWidget>
#include <algorithm>

#include "FootReviewController.h"
#include "WoundReviewController.h"
#include "core/Error.h"
#include "core/Pipeline.h"
#include "core/SessionAutosave.h"
#include "core/SessionFiles.h"
#include "measurement/FootReview.h"
#include "workflows/Results.h"
#include "workflows/StageIds.h"
#include "workflows/Workflows.h"

namespace pedis::app {

namespace {
constexpr int kMaxRecent = 8;
}  // namespace

SessionController::SessionController(Window window, int autosaveSeconds, QObject* parent)
    : QObject(parent), window_(std::move(window)), autosaveSeconds_(autosaveSeconds) {
    createAutosave(autosaveSeconds_);
    // The exudate score is review state of the session: session.json keeps it (and autosaves it).
    connect(window_.woundReview, &WoundReviewController::sessionStateChanged, this, [this] {
        if (!session_ || window_.pipelineId() != "wound") return;
        session_->json()["wound_review"] = window_.woundReview->sessionState();
        noteEdit();
    });
    // A landmark's exact re-measure lands after its edit: autosaved again.
    connect(window_.footReview, &FootReviewController::remeasured, this, [this] {
        if (editedSinceSave_ && autosaveSeconds_ > 0) autosave_->markChanged();
    });
}

SessionController::~SessionController() = default;

QString SessionController::folder() const {
    return session_ ? session_->folder() : QString();
}

void SessionController::createAutosave(int seconds) {
    // The default, 1 s, autosaves half a second after an edit (at most that after the first of
    // a burst): a crash (kill -9) a second after an edit loses nothing (issue 20, item 2).
    autosave_ = new core::SessionAutosave(seconds <= 1 ? 500 : 1000 * seconds, this);
    autosave_->setEdits([this] { return sessionEdits(); });
    connect(autosave_, &core::SessionAutosave::failed, this,
            [this](const QString& m) { emit message(tr("Autosave failed: %1").arg(m)); });
}

void SessionController::setAutosaveInterval(int seconds) {
    if (seconds == autosaveSeconds_) return;
    autosave_->autosaveNow();  // pending changes first, at the old pace
    delete autosave_;
    autosaveSeconds_ = seconds;
    createAutosave(seconds);
    autosaving_ = nullptr;
    const bool edited = editedSinceSave_, modified = modified_;
    sessionOpened();
    editedSinceSave_ = edited;
    setModified(modified);
}

QJsonObject SessionController::sessionEdits() const {
    QJsonObject edits;
    // With the landmarks of an edit still being re-measured (recovery re-measures them).
    const QMap<QString, measurement::FootReview> feet = window_.footReview->feetWithPendingLandmarks();
    // Only reviews the user edited: automatic landmarks come again from the (possibly changed)
    // options, so they are no edit to recover.
    bool footEdited = false;
    for (const measurement::FootReview& f : feet) {
        footEdited = footEdited || !f.overrides_mm.isEmpty();
        for (const auto& d : measurement::footLandmarkDefinitions())
            footEdited = footEdited || f.isLandmarkEdited(d.key);
    }
    if (footEdited)
        edits["foot"] = QJsonObject{
            {"landmarks",
             QJsonDocument::fromJson(measurement::landmarksJson(feet)).object()},
            {"measurements",
             QJsonDocument::fromJson(measurement::reviewMeasurementsJson(feet)).object()}};
    const QJsonObject wound = window_.woundReview->edits();
    if (!wound.isEmpty()) edits["wound"] = wound;
    return edits;
}

void SessionController::applyRecoveredEdits(const QJsonObject& edits) {
    const QJsonObject foot = edits.value("foot").toObject();
    if (!foot.isEmpty())
        window_.footReview->setSavedReview(foot.value("landmarks").toObject(),
                                           foot.value("measurements").toObject());
    const QJsonObject wound = edits.value("wound").toObject();
    if (!wound.isEmpty()) window_.woundReview->restoreEdits(wound);
}

void SessionController::setModified(bool modified) {
    if (modified == modified_) return;
    modified_ = modified;
    emit modifiedChanged(modified);
}

void SessionController::sessionOpened() {
    editedSinceSave_ = false;
    setModified(false);
    autosaving_ = session_ ? &*session_ : nullptr;
    if (autosave_) autosave_->setSession(autosaving_);
    emit openSessionChanged(folder());
}

void SessionController::noteEdit() {
    if (!session_) {  // nothing to autosave before a session is opened or saved; still unsaved
        setModified(true);
        return;
    }
    core::Pipeline* pipeline = window_.pipeline();
    for (const QString& id : pipeline->stageIds())
        session_->setStageOptions(id, pipeline->stage(id).options());
    if (autosaving_ != &*session_) sessionOpened();
    editedSinceSave_ = true;
    setModified(true);
    if (autosaveSeconds_ > 0) autosave_->markChanged();
}

bool SessionController::maybeSave(const QString& question) {
    if (!modified_) return true;
    QMessageBox box(QMessageBox::Warning, tr("Save changes?"), question,
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
                    window_.dialogParent);
    box.setObjectName("saveChangesBox");
    box.setInformativeText(
        session_ && !session_->folder().isEmpty()
            ? tr("The session in %1 has changes that are not saved. Discard loses them.")
                  .arg(QDir::toNativeSeparators(session_->folder()))
            : tr("The review on screen was never saved. Discard loses it."));
    box.setDefaultButton(QMessageBox::Save);
    const int answer = box.exec();
    if (answer == QMessageBox::Save) return save();
    if (answer != QMessageBox::Discard) return false;
    // Discarded: no recovery is offered for them at the next start.
    window_.footReview->waitForRemeasure();
    if (autosave_) autosave_->setSession(nullptr);
    autosaving_ = nullptr;
    if (session_) {
        const QString path = core::SessionAutosave::pathFor(*session_);
        try {
            if (QFileInfo::exists(path)) core::SessionAutosave::discard(path);
        } catch (const Error& e) {
            emit message(e.message());
        }
    }
    editedSinceSave_ = false;
    setModified(false);
    emit message(tr("Unsaved changes discarded."));
    return true;
}

void SessionController::closeSession() {
    session_.reset();
    window_.rebuildPipeline();
    sessionOpened();
}

SessionController::RecoveryChoice SessionController::askRecovery(const QString& folder,
                                                                 const QString& utc) {
    if (recoveryPrompt_) return recoveryPrompt_(folder, utc);
    QMessageBox box(
        QMessageBox::Question, tr("Recover unsaved changes?"),
        tr("Pedis found changes autosaved at %1 (UTC) that were never saved, to %2.\n\n"
           "Recover them? The saved session stays as it is until you save.")
            .arg(QDateTime::fromString(utc, Qt::ISODateWithMs).toLocalTime().toString(Qt::ISODate),
                 folder.isEmpty() ? tr("a session never saved")
                                  : tr("the session in %1").arg(QDir::toNativeSeparators(folder))),
        QMessageBox::NoButton, window_.dialogParent);
    QPushButton* recover = box.addButton(tr("Recover"), QMessageBox::AcceptRole);
    QPushButton* discard = box.addButton(tr("Discard"), QMessageBox::DestructiveRole);
    box.addButton(tr("Later"), QMessageBox::RejectRole);
    box.setDefaultButton(recover);
    box.exec();
    return box.clickedButton() == recover   ? RecoveryChoice::Recover
           : box.clickedButton() == discard ? RecoveryChoice::Discard
                                            : RecoveryChoice::Later;
}

bool SessionController::offerRecovery() {
    QList<core::SessionAutosave::Recovery> found;
    for (const QString& folder : recentSessions()) {
        try {
            if (auto r = core::SessionAutosave::pending(folder)) found << *r;
        } catch (const Error& e) {
            emit message(tr("An autosave was not read: %1").arg(e.message()));
        }
    }
    found += core::SessionAutosave::pendingUnsaved();
    std::stable_sort(found.begin(), found.end(),
                     [](const auto& a, const auto& b) { return a.autosavedUtc > b.autosavedUtc; });
    for (const auto& r : found) {
        const QString folder = r.session.folder();
        const RecoveryChoice c = askRecovery(folder, r.autosavedUtc);
        if (c == RecoveryChoice::Later) continue;
        if (c == RecoveryChoice::Discard) {
            try {
                core::SessionAutosave::discard(r.path);
            } catch (const Error& e) {
                emit message(e.message());
            }
            continue;
        }
        if (!folder.isEmpty()) {
            recoverOnOpen_ = true;
            return open(folder);
        }
        // A session never saved: it becomes the open session, still to be saved.
        session_ = r.session;
        window_.showSessionKind(session_->kind());
        applyRecoveredEdits(r.edits);
        sessionOpened();
        editedSinceSave_ = true;
        setModified(true);
        if (autosaveSeconds_ > 0) autosave_->markChanged();
        emit message(tr("Recovered an autosaved session that was never saved; save it to keep it."));
        return true;
    }
    return false;
}

bool SessionController::open(const QString& folder) {
    bool recovered = false;
    QJsonObject recoveredEdits;
    try {
        core::Session s = core::Session::load(folder);
        // Changes autosaved but never saved (a crash): recover them or not, the user says.
        if (auto r = core::SessionAutosave::pending(folder)) {
            const RecoveryChoice c = recoverOnOpen_ ? RecoveryChoice::Recover
                                                    : askRecovery(r->session.folder(), r->autosavedUtc);
            if (c == RecoveryChoice::Recover) {
                s = r->session;
                recoveredEdits = r->edits;
                recovered = true;
            } else if (c == RecoveryChoice::Discard) {
                core::SessionAutosave::discard(r->path);
            }
        }
        session_ = std::move(s);
    } catch (const Error& e) {
        recoverOnOpen_ = false;
        QMessageBox::warning(window_.dialogParent, tr("Open session"), e.message());
        return false;
    }
    recoverOnOpen_ = false;
    window_.showSessionKind(session_->kind());
    loadReview(session_->folder());
    if (recovered) applyRecoveredEdits(recoveredEdits);
    core::Pipeline* pipeline = window_.pipeline();
    bool hasInput = true;
    for (const auto& [stage, key] : workflows::inputOptions(window_.pipelineId())) {
        if (key == "session" && pipeline->stage(stage).options().value(key).toString().isEmpty())
            pipeline->setOptions(stage, {{key, session_->folder()}});  // a capture is its own input
        hasInput = hasInput && !pipeline->stage(stage).options().value(key).toString().isEmpty();
    }
    addRecent(session_->folder());
    sessionOpened();
    if (recovered) {
        editedSinceSave_ = true;
        setModified(true);
        if (autosaveSeconds_ > 0) autosave_->markChanged();  // still unsaved: the files untouched
        emit message(tr("Recovered the autosaved changes; save the session to keep them."));
    }
    emit opened(session_->folder());
    emit message(tr("Opened session %1").arg(QDir::toNativeSeparators(session_->folder())));
    if (hasInput) window_.runPipeline();
    return true;
}

bool SessionController::saveTo(const QString& folder) {
    const QString pipelineId = window_.pipelineId();
    core::Pipeline* pipeline = window_.pipeline();
    QWidget* parent = window_.dialogParent;
    if (!session_) session_ = core::Session::create(pipelineId == "foot" ? "foot-rgbd" : pipelineId);
    for (const QString& id : pipeline->stageIds())
        session_->setStageOptions(id, pipeline->stage(id).options());
    if (pipelineId == "wound" && window_.woundReview->hasWound())
        session_->json()["wound_review"] = window_.woundReview->sessionState();
    // Saving in place: the review files first, so that the autosave (removed by the session's
    // save) outlives every file it holds edits for.
    const bool inPlace = !session_->folder().isEmpty() &&
                         QFileInfo(folder).absoluteFilePath() == session_->folder() &&
                         QFileInfo::exists(QDir(folder).filePath(core::Session::kFileName));
    if (inPlace) {
        try {
            saveReview(folder);
        } catch (const Error& e) {
            QMessageBox::warning(parent, tr("Save session"), e.message());
            return false;
        }
    }
    try {
        try {
            session_->save(folder);
        } catch (const Error& e) {
            // Another session lives there: replace it only if the user says so.
            if (!QFileInfo::exists(QDir(folder).filePath(core::Session::kFileName))) throw;
            const auto answer = QMessageBox::question(
                parent, tr("Replace session?"),
                tr("%1\n\nReplace the session in this folder? This cannot be undone.").arg(e.message()),
                QMessageBox::Yes | QMessageBox::Cancel, QMessageBox::Cancel);
            if (answer != QMessageBox::Yes) return false;
            session_->save(folder, core::Session::Overwrite::Allow);
        }
    } catch (const Error& e) {
        QMessageBox::warning(parent, tr("Save session"), e.message());
        return false;
    }
    try {
        if (!inPlace) saveReview(session_->folder());
    } catch (const Error& e) {
        QMessageBox::warning(parent, tr("Save session"), e.message());
        return false;
    }
    addRecent(session_->folder());
    sessionOpened();
    emit message(tr("Saved session %1").arg(QDir::toNativeSeparators(session_->folder())));
    emit saved(session_->folder());
    return true;
}

void SessionController::openWithDialog() {
    const QString dir =
        QFileDialog::getExistingDirectory(window_.dialogParent, tr("Open session folder"));
    if (!dir.isEmpty()) open(dir);
}

bool SessionController::save() {
    if (session_ && !session_->folder().isEmpty()) return saveTo(session_->folder());
    return saveAs();
}

bool SessionController::saveAs() {
    const QString dir =
        QFileDialog::getExistingDirectory(window_.dialogParent, tr("Save session in folder"));
    return !dir.isEmpty() && saveTo(dir);
}

void SessionController::saveReview(const QString& folder) {
    window_.footReview->waitForRemeasure();
    const core::Pipeline& pipeline = *window_.pipeline();
    // One results folder per session: SESSION/results when `run --out` wrote one there.
    const QString results = core::files::resultsFolderOf(folder);
    if (window_.pipelineId() == QLatin1String(workflows::ids::kWoundPipeline)) {
        if (const auto state = window_.woundReview->reviewToSave(results))
            workflows::writeWoundResults(pipeline, results, &*state,
                                         {.woundPointsOverlay = false});  // 1 s for a 12 MP PNG
        return;
    }
    if (window_.footReview->feet().isEmpty()) return;
    const workflows::FootReviews feet = window_.footReview->feet();
    workflows::writeFootResults(pipeline, results, &feet);
}

void SessionController::loadReview(const QString& folder) {
    const QString results = core::files::resultsFolderOf(folder);
    try {
        const workflows::FootReviewFiles saved = workflows::readFootReviewFiles(results);
        window_.footReview->setSavedReview(saved.landmarks, saved.measurements);
        window_.woundReview->loadSaved(results);
        if (session_)
            window_.woundReview->setSessionState(session_->json().value("wound_review").toObject());
    } catch (const Error& e) {
        emit message(tr("The saved landmarks were not read: %1").arg(e.message()));
    }
}

QStringList SessionController::recentSessions() const {
    return QSettings().value("recentSessions").toStringList();
}

void SessionController::addRecent(const QString& folder) {
    QStringList list = recentSessions();
    list.removeAll(folder);
    list.prepend(folder);
    while (list.size() > kMaxRecent) list.removeLast();
    QSettings().setValue("recentSessions", list);
    emit recentSessionsChanged();
}

}  // namespace pedis::app
