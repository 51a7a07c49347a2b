#pragma once
// Where the records live: an SQLite file (default, one per user) or a PostgreSQL database
// shared by the workstations of a clinic. QtCore only.
//
//   ConnectionSettings s = ConnectionSettings::fromSettings(QSettings());  // the preferences
//   ConnectionSettings pg = ConnectionSettings::postgres("db.clinic", 5432, "pedis", "nurse1");
#include <QString>

class QSettings;

namespace pedis::records {

struct ConnectionSettings {
    enum class Backend { SQLite, PostgreSQL };
    Backend backend = Backend::SQLite;
    /// SQLite file; empty = defaultSqlitePath().
    QString sqlitePath;
    QString host = QStringLiteral("127.0.0.1");
    int port = 5432;
    QString database = QStringLiteral("pedis");
    QString user;
    /// Name of the environment variable holding the password (never the password itself).
    /// When the variable is unset, libpq reads PGPASSWORD or ~/.pgpass.
    QString passwordEnv = QStringLiteral("PEDIS_PG_PASSWORD");
    /// A password typed in the preferences: kept in memory only (never in the settings, the
    /// logs or describe()); when set it is used instead of passwordEnv.
    QString password;
    /// How long to wait for the PostgreSQL server while connecting, s (libpq connect_timeout,
    /// 2-600; preferences key pg_connect_timeout_s).
    int connectTimeout_s = 10;

    static ConnectionSettings sqlite(const QString& path);
    static ConnectionSettings postgres(const QString& host, int port, const QString& database,
                                       const QString& user);
    /// Parses "host:port/database" (port optional, 5432). Throws pedis::Error when malformed.
    static ConnectionSettings parsePostgres(const QString& spec, const QString& user);

    /// Reads the group "records" of the preferences: backend = sqlite|postgresql, sqlite_path,
    /// pg_host, pg_port, pg_database, pg_user, pg_password_env,
    /// pg_connect_timeout_s. No password is ever read from
    /// or written to the settings.
    static ConnectionSettings fromSettings(QSettings& settings);
    void toSettings(QSettings& settings) const;

    /// <AppDataLocation>/records.sqlite (e.g. ~/.local/share/pedis/pedis/records.sqlite).
    static QString defaultSqlitePath();
    /// A description without secrets, e.g. "SQLite /home/u/.../records.sqlite" or
    /// "PostgreSQL nurse1@db.clinic:5432/pedis".
    QString describe() const;
};

}  // namespace pedis::records
