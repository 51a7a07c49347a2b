#include "core/Session.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QUuid>
#include <functional>
#include <map>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/JsonFile.h"
#include "core/Limits.h"
#include "core/SessionAutosave.h"

namespace pedis::core {
namespace {

QString nowUtc() { return QDateTime::currentDateTimeUtc().toString(Qt::ISODate); }

// Migrations from schema version k to k + 1. Add one entry per schema change; never edit an
// existing one (files written by released versions depend on it).
const std::map<int, std::function<void(QJsonObject&)>>& migrations() {
    static const std::map<int, std::function<void(QJsonObject&)>> table = {};
    return table;
}

}  // namespace

Session Session::create(const QString& kind) {
    Session s;
    s.doc_ = QJsonObject{
        {"schema_version", kSchemaVersion},
        {"session_id", QUuid::createUuid().toString(QUuid::WithoutBraces)},
        {"kind", kind},
        {"created_utc", nowUtc()},
        {"written_by", QCoreApplication::applicationVersion()},
        {"patient_id", QString()},
        {"visit_id", QString()},
        {"rig", QJsonObject()},
        {"capture", QJsonObject()},
        {"stage_options", QJsonObject()},
        {"files", QJsonObject()},
    };
    return s;
}

Session Session::createReproducible(const QString& kind, const QString& id) {
    Session s = create(kind);
    s.doc_["session_id"] = id;
    s.doc_.remove("created_utc");
    s.doc_["written_by"] = QStringLiteral(PEDIS_VERSION);
    s.stampTimes_ = false;
    return s;
}

void Session::migrate(QJsonObject& doc) {
    int version = doc.value("schema_version").toInt(-1);
    if (version < 0)
        throw Error(QStringLiteral("session.json has no schema_version; it is not a Pedis session"));
    if (version > kSchemaVersion)
        throw Error(QStringLiteral("this session was written with schema version %1 by a newer "
                                   "Pedis; this version reads up to %2. Update Pedis to open it.")
                        .arg(version)
                        .arg(kSchemaVersion));
    while (version < kSchemaVersion) {
        auto it = migrations().find(version);
        if (it == migrations().end())
            throw Error(QStringLiteral("no migration from session schema %1").arg(version));
        it->second(doc);
        doc["schema_version"] = ++version;
    }
}

Session Session::load(const QString& folder) {
    const QString path = QDir(folder).filePath(kFileName);
    if (!QFileInfo(folder).isDir())
        throw Error(QStringLiteral("'%1' is not a folder; choose a session folder").arg(folder));
    if (!QFileInfo::exists(path))
        throw Error(QStringLiteral("'%1' has no %2; it is not a Pedis session folder")
                        .arg(folder, kFileName));
    Session s;
    s.doc_ = readRequiredJsonObjectFile(
        path, QStringLiteral("the session file is damaged: restore it from a backup"));
    migrate(s.doc_);
    if (s.doc_.value("session_id").toString().isEmpty())
        throw Error(QStringLiteral("'%1' has no session_id; it is not a Pedis session").arg(path));
    // Resource limit (issue 18 part 5): a rig of more views is refused before any work.
    if (const qsizetype views = s.doc_.value("rig").toObject().value("cameras").toArray().size();
        views > limits::kMaxViews)
        throw Error(QStringLiteral("'%1' lists %2 cameras, over the limit of %3 views; remove the extra cameras "
                                   "from rig.cameras")
                        .arg(path)
                        .arg(views)
                        .arg(limits::kMaxViews));
    s.folder_ = QFileInfo(folder).absoluteFilePath();
    return s;
}

void Session::save(const QString& folder, Overwrite overwrite) {
    QDir dir(folder);
    if (!dir.exists() && !QDir().mkpath(folder))
        throw Error(QStringLiteral("cannot create the session folder '%1'; check the path and that you may write there").arg(folder));
    const QString path = dir.filePath(kFileName);
    if (QFileInfo::exists(path) && overwrite == Overwrite::Refuse) {
        QString otherId;
        try {
            otherId = load(folder).id();
        } catch (const Error&) {
            otherId = QStringLiteral("(unreadable)");
        }
        if (otherId != id())
            throw Error(QStringLiteral("'%1' already holds another session; choose an empty "
                                       "folder or confirm that it may be replaced")
                            .arg(folder));
    }
    if (stampTimes_) {
        doc_["modified_utc"] = nowUtc();
        doc_["written_by"] = QCoreApplication::applicationVersion();
    }
    const QString previousAutosave = SessionAutosave::pathFor(*this);  // old folder, or unsaved
    writeFileAtomically(path, QJsonDocument(doc_).toJson(QJsonDocument::Indented));
    folder_ = QFileInfo(folder).absoluteFilePath();
    // Saved cleanly: the autosaves are obsolete (a failure to remove one is harmless: recovery
    // compares it with session.json).
    QFile::remove(SessionAutosave::pathFor(*this));
    QFile::remove(previousAutosave);
}

Session Session::fromDocument(QJsonObject doc, const QString& folder) {
    migrate(doc);
    if (doc.value("session_id").toString().isEmpty())
        throw Error(QStringLiteral("the document has no session_id; it is not a Pedis session"));
    Session s;
    s.doc_ = doc;
    s.folder_ = folder.isEmpty() ? QString() : QFileInfo(folder).absoluteFilePath();
    return s;
}

QString Session::id() const { return doc_.value("session_id").toString(); }
QString Session::kind() const { return doc_.value("kind").toString(); }

QVariantMap Session::stageOptions(const QString& stageId) const {
    return doc_.value("stage_options").toObject().value(stageId).toObject().toVariantMap();
}

void Session::setStageOptions(const QString& stageId, const QVariantMap& options) {
    QJsonObject all = doc_.value("stage_options").toObject();
    all[stageId] = QJsonObject::fromVariantMap(options);
    doc_["stage_options"] = all;
}

}  // namespace pedis::core
