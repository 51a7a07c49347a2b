#pragma once
// Autosave and recovery of an open session. While a session is edited, its current
// session.json content is written atomically to an autosave file beside it
// (FOLDER/session.autosave.json; a session never saved goes to
// <AppDataLocation>/autosave/<session id>.autosave.json). A clean Session::save() removes it.
// At the next open an autosave left by a crash is offered for recovery:
//
//   if (auto r = SessionAutosave::pending(folder))      // newer than the saved session.json
//       if (userAccepts(r->autosavedUtc)) session = r->session;   // then save() it
//       else SessionAutosave::discard(r->path);
//
//   SessionAutosave autosave(30000);                    // every 30 s while changed
//   autosave.setSession(&session);  autosave.markChanged();
#include <QList>
#include <QObject>
#include <QString>
#include <QTimer>
#include <optional>

#include "core/Session.h"

namespace pedis::core {

class SessionAutosave : public QObject {
    Q_OBJECT
  public:
    static constexpr const char* kFileName = "session.autosave.json";

    /// Where `s`'s autosave goes (see the file comment).
    static QString pathFor(const Session& s);
    /// Writes `s` to its autosave file atomically; the saved session.json is not touched.
    /// Returns the path. Throws pedis::Error.
    static QString write(const Session& s);

    struct Recovery {
        QString path;          ///< the autosave file
        QString autosavedUtc;  ///< when it was written
        Session session;       ///< the autosaved content, with folder() = the session folder
    };
    /// The autosave of the session in `folder` when it holds changes that were never saved
    /// (its content differs from session.json). An autosave equal to session.json (a crash
    /// between saving and removing it) is removed. An autosave of another session id is ignored.
    static std::optional<Recovery> pending(const QString& folder);
    /// Autosaves of sessions that were never saved, newest first.
    static QList<Recovery> pendingUnsaved();
    /// Removes an autosave file (after the user declined the recovery).
    static void discard(const QString& path);

    /// A timer that autosaves the given session `interval_ms` after it was marked changed.
    explicit SessionAutosave(int interval_ms = 30000, QObject* parent = nullptr);
    /// The session to autosave (not owned; nullptr stops autosaving).
    void setSession(const Session* session);
    void markChanged();
    /// Autosaves now if changed; returns the error message, or "" on success.
    QString autosaveNow();

  signals:
    void autosaved(const QString& path);
    void failed(const QString& message);

  private:
    const Session* session_ = nullptr;
    QTimer timer_;
    bool changed_ = false;
};

}  // namespace pedis::core
