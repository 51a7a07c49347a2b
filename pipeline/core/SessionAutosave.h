#pragma once
// Autosave and recovery of an open session. While a session is edited, its current
// session.json content, with the edits the application keeps beside it (landmarks, overrides,
// outlines: an opaque "edits" object from setEdits()), is written atomically to an autosave file
// beside it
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
#include <QJsonObject>
#include <QList>
#include <QObject>
#include <QString>
#include <QTimer>
#include <functional>
#include <optional>

#include "core/Session.h"

namespace pedis::core {

class SessionAutosave : public QObject {
    Q_OBJECT
  public:
    static constexpr const char* kFileName = "session.autosave.json";

    /// Where `s`'s autosave goes (see the file comment).
    static QString pathFor(const Session& s);
    /// Writes `s` and `edits` (the application's unsaved edits beside session.json; {} when
    /// none) to its autosave file atomically; the saved files are not touched. Returns the path.
    /// Throws pedis::Error.
    static QString write(const Session& s, const QJsonObject& edits = {});

    struct Recovery {
        QString path;          ///< the autosave file
        QString autosavedUtc;  ///< when it was written
        Session session;       ///< the autosaved content, with folder() = the session folder
        QJsonObject edits;     ///< the edits given to write() ({} when none)
    };
    /// The autosave of the session in `folder` when it holds changes that were never saved:
    /// edits made since the saved session.json was written (the autosave names that save), or
    /// a session content that differs from session.json. An autosave holding nothing unsaved
    /// (a crash between saving and removing it) is removed. One of another session is ignored.
    static std::optional<Recovery> pending(const QString& folder);
    /// Autosaves of sessions that were never saved, newest first.
    static QList<Recovery> pendingUnsaved();
    /// Removes an autosave file (after the user declined the recovery).
    static void discard(const QString& path);

    /// A timer that autosaves the given session `interval_ms` after it was marked changed.
    explicit SessionAutosave(int interval_ms = 30000, QObject* parent = nullptr);
    /// The session to autosave (not owned; nullptr stops autosaving).
    void setSession(const Session* session);
    /// What write() stores as the edits at each autosave (called on this object's thread).
    void setEdits(std::function<QJsonObject()> edits) { edits_ = std::move(edits); }
    void markChanged();
    /// Autosaves now if changed; returns the error message, or "" on success.
    QString autosaveNow();

  signals:
    void autosaved(const QString& path);
    void failed(const QString& message);

  private:
    const Session* session_ = nullptr;
    std::function<QJsonObject()> edits_;
    QTimer timer_;
    bool changed_ = false;
};

}  // namespace pedis::core
