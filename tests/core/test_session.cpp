// Sessions: round trip, atomic writes, refusal to overwrite another session, clear errors;
// the JSON-file reader (core/JsonFile.h).
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QtTest>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/JsonFile.h"
#include "core/Session.h"

using namespace pedis;
using namespace pedis::core;

class TestSession : public QObject {
    Q_OBJECT
private slots:
    void roundTrip() {
        QTemporaryDir dir;
        Session s = Session::create("foot-rgbd");
        s.setStageOptions("load", {{"path", "/x/foot.stl"}, {"scale_to_mm", 1000.0}});
        s.save(dir.path());
        const Session back = Session::load(dir.path());
        QCOMPARE(back.id(), s.id());
        QCOMPARE(back.kind(), QString("foot-rgbd"));
        QCOMPARE(back.stageOptions("load").value("path").toString(), QString("/x/foot.stl"));
        QCOMPARE(back.stageOptions("load").value("scale_to_mm").toDouble(), 1000.0);
        QCOMPARE(back.json().value("schema_version").toInt(), Session::kSchemaVersion);
        // No temporary file is left beside session.json.
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList({"session.json"}));
    }

    void savingTheSameSessionAgainIsAllowed() {
        QTemporaryDir dir;
        Session s = Session::create("wound");
        s.save(dir.path());
        s.setStageOptions("a", {{"k", 1}});
        s.save(dir.path());
        QCOMPARE(Session::load(dir.path()).stageOptions("a").value("k").toInt(), 1);
    }

    void anotherSessionIsNotOverwrittenWithoutConsent() {
        QTemporaryDir dir;
        Session first = Session::create("foot-rgbd");
        first.save(dir.path());
        const QByteArray before = readWholeFile(dir.filePath("session.json"));
        Session second = Session::create("wound");
        try {
            second.save(dir.path());
            QFAIL("saving over another session must be refused");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains("already holds another session"), qPrintable(e.message()));
        }
        QCOMPARE(readWholeFile(dir.filePath("session.json")), before);
        second.save(dir.path(), Session::Overwrite::Allow);
        QCOMPARE(Session::load(dir.path()).id(), second.id());
    }

    void clearErrors_data() {
        QTest::addColumn<QByteArray>("content");
        QTest::addColumn<QString>("expected");
        QTest::newRow("corrupt") << QByteArray("{\"schema_version\": 1,") << QString("damaged");
        QTest::newRow("not a session") << QByteArray("{\"hello\": 1}") << QString("not a Pedis session");
        QTest::newRow("newer") << QByteArray("{\"schema_version\": 999, \"session_id\": \"x\"}")
                               << QString("newer Pedis");
    }
    void clearErrors() {
        QFETCH(QByteArray, content);
        QFETCH(QString, expected);
        QTemporaryDir dir;
        writeFileAtomically(dir.filePath("session.json"), content);
        try {
            Session::load(dir.path());
            QFAIL("load must fail");
        } catch (const Error& e) {
            QVERIFY2(e.message().contains(expected), qPrintable(e.message()));
        }
    }

    void missingFolderOrFile() {
        QTemporaryDir dir;
        QVERIFY_THROWS_EXCEPTION(Error, Session::load(dir.filePath("nope")));
        try {
            Session::load(dir.path());
        } catch (const Error& e) {
            QVERIFY(e.message().contains("has no session.json"));
        }
    }

    void jsonFilesNameThePathTheProblemAndWhatToDo() {
        QTemporaryDir dir;
        const QString path = dir.filePath("x.json");
        QVERIFY(!readJsonObjectFile(path, "do this").has_value());  // missing: nothing
        try {
            readRequiredJsonObjectFile(path, "do this");
            QFAIL("read a missing file");
        } catch (const Error& e) {
            QCOMPARE(e.message(), QStringLiteral("'%1' does not exist; do this").arg(path));
        }
        writeFileAtomically(path, "{\"a\": 1,");
        try {
            readRequiredJsonObjectFile(path, "do this");
            QFAIL("read a broken file");
        } catch (const Error& e) {
            QVERIFY2(e.message().startsWith("'" + path + "' is not a JSON object (") &&
                         e.message().contains(" at offset ") && e.message().endsWith("; do this"),
                     qPrintable(e.message()));
        }
        writeFileAtomically(path, "[1, 2]");
        QVERIFY_THROWS_EXCEPTION(Error, readJsonObjectFile(path, "do this"));
        writeFileAtomically(path, "{\"a\": 1}");
        QCOMPARE(readRequiredJsonObjectFile(path, "do this").value("a").toInt(), 1);
        QCOMPARE(readJsonObjectFile(path, "do this")->value("a").toInt(), 1);
    }

    void atomicWriteReplacesWholeFile() {
        QTemporaryDir dir;
        const QString path = dir.filePath("f.txt");
        writeFileAtomically(path, QByteArray(100000, 'a'));
        writeFileAtomically(path, "short");
        QCOMPARE(readWholeFile(path), QByteArray("short"));
        QVERIFY_THROWS_EXCEPTION(Error, writeFileAtomically(dir.filePath("no/such/dir/f"), "x"));
    }
};

QTEST_GUILESS_MAIN(TestSession)
#include "test_session.moc"
