#pragma once
// The GUI's open session: open, save (in place or to another folder, asking before replacing
// another session there), the autosave of its edits (a timer, at the preferences' interval) and
// their recovery, and the recent sessions (QSettings "recentSessions"). MainWindow lays out the
// window and owns the pipeline; it gives this controller what it needs through Window.
#include <QJsonObject>
#include <QObject>
#include <QString>
#include <QStringList>
#include <functional>
#include <optional>

#include "core/Session.h"

class QWidget;

namespace pedis::core {
class Pipeline;
class SessionAutosave;
}  // namespace pedis::core

namespace pedis::app {

class FootReviewController;
class WoundReviewController;

class SessionController : public QObject {
    Q_OBJECT
  public:
    /// What the controller needs of the window. Every member is set; the callbacks run on the
    /// GUI thread.
    struct Window {
        QWidget* dialogParent = nullptr;  ///< parent of the file dialogs and message boxes
        FootReviewController* footReview = nullptr;
        WoundReviewController* woundReview = nullptr;
        std::function<core::Pipeline*()> pipeline;  ///< the current pipeline (rebuilt per session)
        std::function<QString()> pipelineId;        ///< MainWindow::pipelineId()
        /// Rebuilds the current pipeline with the open session's stage options (none: defaults).
        std::function<void()> rebuildPipeline;
        /// Shows the workflow of a session of `kind` and rebuilds its pipeline with the open
        /// session's stage options.
        std::function<void(const QString& kind)> showSessionKind;
        std::function<void()> runPipeline;
    };
    enum class RecoveryChoice { Recover, Discard, Later };
    /// Asks whether to recover an autosave (folder "" for a session never saved, time in UTC).
    using RecoveryPrompt =
        std::function<RecoveryChoice(const QString& folder, const QString& autosavedUtc)>;

    /// Autosaves `autosaveSeconds` after an edit (0: never; 1, the preferences' default: half a
    /// second after it, so that a crash a second after an edit loses nothing: issue 20, item 2).
    SessionController(Window window, int autosaveSeconds, QObject* parent = nullptr);
    ~SessionController() override;

    /// The open session; nullptr when none (a new session is created by its first save).
    const core::Session* session() const { return session_ ? &*session_ : nullptr; }
    /// The open session's folder; "" when none is open or it was never saved.
    QString folder() const;

    /// Opens a session folder (offering the recovery of its autosave), shows its workflow and
    /// runs its pipeline when it has its input. Returns false and shows why when it cannot.
    bool open(const QString& folder);
    /// Saves to `folder`; asks before replacing another session there. Returns success.
    bool saveTo(const QString& folder);
    /// File > Open session...: a folder dialog, then open().
    void openWithDialog();
    /// File > Save session: in place when the session has a folder, else as saveAs(). Returns
    /// whether it saved.
    bool save();
    /// File > Save session as...: a folder dialog, then saveTo(). Returns whether it saved.
    bool saveAs();
    /// Edits not saved yet (the window's title shows "*"): an edit since the session was opened
    /// or saved, or an edit of a review never saved (issue 20, item 2).
    bool isModified() const { return modified_; }
    /// Before what would drop unsaved edits (quit, open, another workflow, a new session):
    /// "Save changes?" with Save, Discard and Cancel when isModified(). Returns true when the
    /// caller may go on (saved, discarded: the autosave removed, or nothing to save), false on
    /// Cancel or a failed save. `question` says what follows ("Save the changes before
    /// quitting?"). Tests answer the message box (QApplication::activeModalWidget(), object
    /// name "saveChangesBox").
    bool maybeSave(const QString& question);
    /// No session open (File > New session, another workflow): the pipeline is rebuilt with
    /// its default options and nothing is autosaved.
    void closeSession();

    QStringList recentSessions() const;

    core::SessionAutosave* autosave() const { return autosave_; }
    /// Autosaves `seconds` after an edit from now on (the preferences changed); pending changes
    /// are autosaved first, at the old interval.
    void setAutosaveInterval(int seconds);
    /// Default: a message box (Recover, Discard, Later); tests inject an answer.
    void setRecoveryPrompt(RecoveryPrompt prompt) { recoveryPrompt_ = std::move(prompt); }
    /// At start-up: offers the autosaves newer than their saved sessions (the recent sessions and
    /// sessions never saved); a recovered one becomes the open, unsaved session. Returns it.
    bool offerRecovery();
    /// An edit of the open session (options, landmarks, outline, exudate score...): the stage
    /// options go into the session and the autosave timer starts.
    void noteEdit();

  signals:
    /// The session autosaved and given to the records changed (opened, saved, closed); folder ""
    /// when none or never saved.
    void openSessionChanged(const QString& folder);
    /// A session folder was opened (before its pipeline runs).
    void opened(const QString& folder);
    void saved(const QString& folder);
    void recentSessionsChanged();
    /// For the log.
    void message(const QString& text);
    /// isModified() changed.
    void modifiedChanged(bool modified);

  private:
    void setModified(bool modified);
    void createAutosave(int seconds);
    /// The open session's edits beside session.json, as the autosave keeps them: "foot"
    /// {"landmarks", "measurements"} (the objects Save writes), "wound" {"exudate_score",
    /// "outline_edited", "outline_png" (base64 PNG, photo 1 px)}.
    QJsonObject sessionEdits() const;
    /// Gives recovered edits (sessionEdits()) to the reviews, applied when the pipeline delivers.
    void applyRecoveredEdits(const QJsonObject& edits);
    /// The open session changed: the autosave follows it, no edit since it was opened or saved.
    void sessionOpened();
    void saveReview(const QString& folder);
    void loadReview(const QString& folder);
    void addRecent(const QString& folder);
    RecoveryChoice askRecovery(const QString& folder, const QString& autosavedUtc);

    Window window_;
    std::optional<core::Session> session_;
    core::SessionAutosave* autosave_ = nullptr;
    const core::Session* autosaving_ = nullptr;
    RecoveryPrompt recoveryPrompt_;
    int autosaveSeconds_ = 30;
    bool recoverOnOpen_ = false;    ///< offerRecovery() chose to recover the session being opened
    bool editedSinceSave_ = false;  ///< an edit of the open session since it was opened or saved
    bool modified_ = false;         ///< isModified()
};

}  // namespace pedis::app
