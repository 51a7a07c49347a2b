#pragma once
// Internal helpers of the records library: prepared queries that throw pedis::Error, and the
// one transaction every write runs in. Error texts keep only the first line of the database's
// message (PostgreSQL's DETAIL line would quote the values, i.e. patient data).
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QVariant>
#include <functional>
#include <initializer_list>

namespace pedis::records::sql {

QSqlDatabase database(const QString& connection);
bool isSqlite(const QSqlDatabase& db);

/// Prepares and runs `statement` with positional `?` values (a null QString binds as '', an
/// invalid QVariant as NULL); throws pedis::Error naming `what`.
QSqlQuery exec(const QSqlDatabase& db, const QString& what, const QString& statement,
               std::initializer_list<QVariant> values = {});
/// Runs `body` in one transaction (SQLite: BEGIN IMMEDIATE, so that concurrent writers wait for
/// each other instead of failing); commits, or rolls back and rethrows.
void transaction(const QSqlDatabase& db, const std::function<void()>& body);

}  // namespace pedis::records::sql
