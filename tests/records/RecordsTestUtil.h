#pragma once
// The records suites run once per backend: PEDIS_TEST_BACKEND=sqlite (a file in a temporary
// folder) or postgres (a fresh database on the server that the CTest fixture
// postgres_fixture.sh started; PEDIS_TEST_PG_DIR/connection.env). Without the server the
// PostgreSQL run fails in CI (CI set) and skips elsewhere, with the reason.
#include <QFile>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QtTest>
#include <memory>

#include "records/Connection.h"

namespace pedis::test {

inline bool usePostgres() {
    return qEnvironmentVariable("PEDIS_TEST_BACKEND") == "postgres";
}

/// Why the PostgreSQL server is not usable, or "" when it is.
inline QString postgresUnavailable() {
    const QString dir = qEnvironmentVariable("PEDIS_TEST_PG_DIR");
    if (dir.isEmpty()) return QStringLiteral("PEDIS_TEST_PG_DIR is not set (run through ctest)");
    QFile why(dir + "/unavailable.txt");
    if (why.open(QIODevice::ReadOnly)) return QString::fromUtf8(why.readAll()).trimmed();
    if (!QFile::exists(dir + "/connection.env"))
        return QStringLiteral("the PostgreSQL fixture did not run (no %1/connection.env)").arg(dir);
    return {};
}

inline QMap<QString, QString> postgresConnection() {
    QMap<QString, QString> kv;
    QFile f(qEnvironmentVariable("PEDIS_TEST_PG_DIR") + "/connection.env");
    if (f.open(QIODevice::ReadOnly))
        for (const QByteArray& line : f.readAll().split('\n'))
            if (const int eq = int(line.indexOf('=')); eq > 0)
                kv.insert(QString::fromUtf8(line.left(eq)),
                          QString::fromUtf8(line.mid(eq + 1)).trimmed());
    return kv;
}

/// A fresh, empty database named `name` on the current backend. SQLite: a file in `tmp`.
/// PostgreSQL: dropped and created again through the maintenance database; the password goes
/// through the environment variable PEDIS_TEST_PG_PASSWORD, as a user's would.
inline records::ConnectionSettings freshDatabase(const QString& name, const QTemporaryDir& tmp) {
    if (!usePostgres()) return records::ConnectionSettings::sqlite(tmp.filePath(name + ".sqlite"));
    const auto kv = postgresConnection();
    qputenv("PEDIS_TEST_PG_PASSWORD", kv.value("password").toUtf8());
    {
        QSqlDatabase admin = QSqlDatabase::addDatabase("QPSQL", "pedis-test-admin");
        admin.setHostName(kv.value("host"));
        admin.setPort(kv.value("port").toInt());
        admin.setUserName(kv.value("user"));
        admin.setPassword(kv.value("password"));
        admin.setDatabaseName("postgres");
        if (!admin.open())
            qFatal("cannot reach the test PostgreSQL server: %s",
                   qPrintable(admin.lastError().text()));
        QSqlQuery q(admin);
        if (!q.exec(QStringLiteral("DROP DATABASE IF EXISTS %1 WITH (FORCE)").arg(name)) ||
            !q.exec(QStringLiteral("CREATE DATABASE %1").arg(name)))
            qFatal("cannot create the test database: %s", qPrintable(q.lastError().text()));
        admin.close();
    }
    QSqlDatabase::removeDatabase("pedis-test-admin");
    auto s = records::ConnectionSettings::postgres(kv.value("host"), kv.value("port").toInt(), name,
                                                   kv.value("user"));
    s.passwordEnv = QStringLiteral("PEDIS_TEST_PG_PASSWORD");
    return s;
}

}  // namespace pedis::test

/// In initTestCase(): skips (outside CI) or fails (CI) when PostgreSQL is wanted but absent.
#define PEDIS_REQUIRE_BACKEND()                                                     \
    do {                                                                            \
        if (pedis::test::usePostgres()) {                                           \
            const QString why = pedis::test::postgresUnavailable();                 \
            if (!why.isEmpty()) {                                                   \
                if (qEnvironmentVariableIsSet("CI"))                                \
                    QFAIL(qPrintable("PostgreSQL is required in CI: " + why));      \
                QSKIP(qPrintable("PostgreSQL tests skipped (outside CI): " + why)); \
            }                                                                       \
        }                                                                           \
    } while (0)
