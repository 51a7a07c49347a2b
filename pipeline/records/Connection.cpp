#include "records/Connection.h"

#include <QDir>
#include <QRegularExpression>
#include <QSettings>
#include <QStandardPaths>
#include <algorithm>

#include "core/Error.h"

namespace pedis::records {

ConnectionSettings ConnectionSettings::sqlite(const QString& path) {
    ConnectionSettings s;
    s.sqlitePath = path;
    return s;
}

ConnectionSettings ConnectionSettings::postgres(const QString& host, int port,
                                                const QString& database, const QString& user) {
    ConnectionSettings s;
    s.backend = Backend::PostgreSQL;
    s.host = host;
    s.port = port;
    s.database = database;
    s.user = user;
    return s;
}

ConnectionSettings ConnectionSettings::parsePostgres(const QString& spec, const QString& user) {
    static const QRegularExpression re(QStringLiteral("^([^:/]+)(?::(\\d{1,5}))?/([^/]+)$"));
    const auto m = re.match(spec);
    if (!m.hasMatch())
        throw Error(QStringLiteral("'%1' is not a PostgreSQL address; write host:port/database, "
                                   "e.g. 127.0.0.1:5432/pedis")
                        .arg(spec));
    const int port = m.captured(2).isEmpty() ? 5432 : m.captured(2).toInt();
    if (port < 1 || port > 65535)
        throw Error(QStringLiteral("PostgreSQL port %1 is out of range 1-65535").arg(port));
    return postgres(m.captured(1), port, m.captured(3), user);
}

ConnectionSettings ConnectionSettings::fromSettings(QSettings& settings) {
    ConnectionSettings s;
    settings.beginGroup(QStringLiteral("records"));
    const QString backend = settings.value("backend", "sqlite").toString().toLower();
    settings.endGroup();
    if (backend != "sqlite" && backend != "postgresql") {
        throw Error(QStringLiteral("the preference records/backend is '%1'; it must be sqlite or "
                                   "postgresql (Settings > Records)")
                        .arg(backend));
    }
    settings.beginGroup(QStringLiteral("records"));
    s.backend = backend == "postgresql" ? Backend::PostgreSQL : Backend::SQLite;
    s.sqlitePath = settings.value("sqlite_path").toString();
    s.host = settings.value("pg_host", s.host).toString();
    s.port = settings.value("pg_port", s.port).toInt();
    s.database = settings.value("pg_database", s.database).toString();
    s.user = settings.value("pg_user").toString();
    s.passwordEnv = settings.value("pg_password_env", s.passwordEnv).toString();
    s.connectTimeout_s =
        std::clamp(settings.value("pg_connect_timeout_s", s.connectTimeout_s).toInt(), 2, 600);
    settings.endGroup();
    return s;
}

void ConnectionSettings::toSettings(QSettings& settings) const {
    settings.beginGroup(QStringLiteral("records"));
    settings.setValue("backend", backend == Backend::PostgreSQL ? "postgresql" : "sqlite");
    settings.setValue("sqlite_path", sqlitePath);
    settings.setValue("pg_host", host);
    settings.setValue("pg_port", port);
    settings.setValue("pg_database", database);
    settings.setValue("pg_user", user);
    settings.setValue("pg_password_env", passwordEnv);
    settings.setValue("pg_connect_timeout_s", connectTimeout_s);
    settings.endGroup();
}

QString ConnectionSettings::defaultSqlitePath() {
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
        .filePath(QStringLiteral("records.sqlite"));
}

QString ConnectionSettings::describe() const {
    if (backend == Backend::SQLite)
        return QStringLiteral("SQLite %1")
            .arg(sqlitePath.isEmpty() ? defaultSqlitePath() : sqlitePath);
    return QStringLiteral("PostgreSQL %1@%2:%3/%4").arg(user, host).arg(port).arg(database);
}

}  // namespace pedis::records
