#pragma once
// A session is a folder: session.json (versioned, human-readable) plus frames, calibration
// captures and results. See ../shared/docs/architecture.md "Sessions".
//
//   Session s = Session::create("mesh");
//   s.setStageOptions("load", {{"path", "/data/foot.stl"}});
//   s.save("/home/me/scans/visit-1");          // refuses to replace another session's file
//   Session again = Session::load("/home/me/scans/visit-1");
#include <QJsonObject>
#include <QString>
#include <QVariantMap>

namespace pedis::core {

class Session {
public:
    /// Version of the session.json schema this build writes. Older files are migrated on load.
    static constexpr int kSchemaVersion = 1;
    static constexpr const char* kFileName = "session.json";

    /// A new, unsaved session of `kind` ("foot-rgbd", "foot-color", "wound", "mesh").
    static Session create(const QString& kind);
    /// A session whose file depends only on its content: a fixed id and no time stamps, so that
    /// simulated captures with the same seed are byte-identical.
    static Session createReproducible(const QString& kind, const QString& id);
    /// Reads and migrates `folder`/session.json. Throws pedis::Error with a message for the user
    /// (missing folder, not a session, corrupt JSON with its offset, written by a newer Pedis).
    static Session load(const QString& folder);

    /// A session from a document (migrated) that belongs to `folder` but is not saved there yet:
    /// an autosaved copy being recovered (SessionAutosave). Throws pedis::Error like load().
    static Session fromDocument(QJsonObject doc, const QString& folder);

    enum class Overwrite { Refuse, Allow };
    /// Writes session.json atomically into `folder` (created if needed). Saving over the same
    /// session is an ordinary save; a folder that holds a different session is refused unless
    /// `overwrite` is Allow (the user confirmed). After the write, the session's autosave
    /// (SessionAutosave) is removed. Throws pedis::Error.
    void save(const QString& folder, Overwrite overwrite = Overwrite::Refuse);

    QString folder() const { return folder_; }   ///< empty until loaded or saved
    QString id() const;                          ///< unique, stable across saves
    QString kind() const;
    QJsonObject& json() { return doc_; }
    const QJsonObject& json() const { return doc_; }

    QVariantMap stageOptions(const QString& stageId) const;
    void setStageOptions(const QString& stageId, const QVariantMap& options);

    /// Upgrades a session document in place from its schema version to kSchemaVersion.
    /// Throws pedis::Error for a version newer than this build understands.
    static void migrate(QJsonObject& doc);

private:
    QJsonObject doc_;
    QString folder_;
    bool stampTimes_ = true;
};

}  // namespace pedis::core
