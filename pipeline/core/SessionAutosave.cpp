#include "core/SessionAutosave.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QStandardPaths>
#include <algorithm>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/JsonFile.h"

namespace pedis::core {
namespace {

QString unsavedFolder() {
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
        .filePath("autosave");
}

/// The JSON object at `path`; nothing when the file is missing, unreadable or not an object.
std::optional<QJsonObject> readObject(const QString& path) {
    try {
        return readJsonObjectFile(path, QString());
    } catch (const Error&) {
        return std::nullopt;
    }
}

// Session content without the save stamps, for "same as saved" comparisons.
QJsonObject content(QJsonObject doc) {
    doc.remove("modified_utc");
    doc.remove("written_by");
    return doc;
}

std::optional<SessionAutosave::Recovery> readAutosave(const QString& path, const QString& folder) {
    const auto wrapper = readObject(path);
    if (!wrapper || !wrapper->value("session").isObject()) return std::nullopt;  // not an autosave
    try {
        return SessionAutosave::Recovery{
            path, wrapper->value("autosaved_utc").toString(),
            Session::fromDocument(wrapper->value("session").toObject(), folder),
            wrapper->value("edits").toObject()};
    } catch (const Error&) {
        return std::nullopt;  // not a session, or written by a newer Pedis: leave it alone
    }
}

}  // namespace

QString SessionAutosave::pathFor(const Session& s) {
    if (!s.folder().isEmpty()) return QDir(s.folder()).filePath(kFileName);
    return QDir(unsavedFolder()).filePath(s.id() + ".autosave.json");
}

QString SessionAutosave::write(const Session& s, const QJsonObject& edits) {
    const QString path = pathFor(s);
    if (!QDir().mkpath(QFileInfo(path).path()))
        throw Error(
            QStringLiteral("cannot create the autosave folder '%1'; check that you may write there")
                .arg(QFileInfo(path).path()));
    const QJsonObject wrapper{
        {"autosave_format", 1},
        {"session_id", s.id()},
        {"autosaved_utc", QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs)},
        {"session", s.json()},
        // The saved version these changes build on ("" for a session never saved).
        {"saved_utc", s.json().value("modified_utc").toString()},
        {"edits", edits}};
    writeFileAtomically(path, QJsonDocument(wrapper).toJson(QJsonDocument::Compact));
    return path;
}

std::optional<SessionAutosave::Recovery> SessionAutosave::pending(const QString& folder) {
    const QString path = QDir(folder).filePath(kFileName);
    if (!QFileInfo::exists(path)) return std::nullopt;
    auto r = readAutosave(path, QFileInfo(folder).absoluteFilePath());
    if (!r) return std::nullopt;
    const auto saved = readObject(QDir(folder).filePath(Session::kFileName));
    if (saved) {
        if (saved->value("session_id").toString() != r->session.id()) return std::nullopt;
        QJsonObject savedDoc = *saved;
        try {
            Session::migrate(savedDoc);
        } catch (const Error&) {
            return std::nullopt;  // a newer Pedis saved it since: do not offer an older copy
        }
        // Edits count while session.json is still the save they were made on (a later save
        // wrote them); the session's own content counts when it differs from session.json.
        const QJsonObject wrapper = readObject(path).value_or(QJsonObject());
        const bool editsUnsaved =
            !r->edits.isEmpty() &&
            wrapper.value("saved_utc").toString() == saved->value("modified_utc").toString();
        if (!editsUnsaved && content(savedDoc) == content(r->session.json())) {
            discard(path);  // nothing unsaved
            return std::nullopt;
        }
    }
    return r;
}

QList<SessionAutosave::Recovery> SessionAutosave::pendingUnsaved() {
    QList<Recovery> list;
    const QDir dir(unsavedFolder());
    for (const QString& name : dir.entryList({"*.autosave.json"}, QDir::Files))
        if (auto r = readAutosave(dir.filePath(name), {})) list << *r;
    std::sort(list.begin(), list.end(),
              [](const Recovery& a, const Recovery& b) { return a.autosavedUtc > b.autosavedUtc; });
    return list;
}

void SessionAutosave::discard(const QString& path) {
    if (QFileInfo::exists(path) && !QFile::remove(path))
        throw Error(
            QStringLiteral("cannot remove the autosave '%1'; check the folder's permissions")
                .arg(path));
}

SessionAutosave::SessionAutosave(int interval_ms, QObject* parent) : QObject(parent) {
    timer_.setSingleShot(true);
    timer_.setInterval(interval_ms);
    connect(&timer_, &QTimer::timeout, this, [this] { autosaveNow(); });
}

void SessionAutosave::setSession(const Session* session) {
    session_ = session;
    changed_ = false;
    timer_.stop();
}

void SessionAutosave::markChanged() {
    changed_ = true;
    if (session_ && !timer_.isActive()) timer_.start();
}

QString SessionAutosave::autosaveNow() {
    if (!session_ || !changed_) return {};
    try {
        const QString path = write(*session_, edits_ ? edits_() : QJsonObject());
        changed_ = false;
        emit autosaved(path);
        return {};
    } catch (const Error& e) {
        emit failed(e.message());
        return e.message();
    }
}

}  // namespace pedis::core
