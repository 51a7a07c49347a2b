// A process killed (SIGKILL) in the middle of saving a session and of writing records: the
// previous session version is intact (and the unsaved changes recoverable from the autosave),
// and the records stay consistent. Backend from PEDIS_TEST_BACKEND.
#include <QDir>
#include <QElapsedTimer>
#include <QProcess>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <csignal>
#include <unistd.h>

#include "RecordsTestUtil.h"
#include "core/AtomicFile.h"
#include "core/Session.h"
#include "core/SessionAutosave.h"
#include "records/RecordsDb.h"

using namespace pedis;

namespace {

constexpr int kRows = 400;  // measurements per scan written by the helper

bool waitForLine(QProcess& p, const QByteArray& line, int timeout_ms, QByteArray* seen) {
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < timeout_ms) {
        if (seen->contains(line)) return true;
        if (p.state() == QProcess::NotRunning && !p.bytesAvailable()) return seen->contains(line);
        p.waitForReadyRead(20);
        *seen += p.readAllStandardOutput();
    }
    return seen->contains(line);
}

void killHard(QProcess& p) {
    ::kill(pid_t(p.processId()), SIGKILL);
    p.waitForFinished(10000);
}

/// True while process `pid` has a file open in `dir` other than session.json: the temporary
/// file of an atomic write (named, or unnamed with O_TMPFILE: "dir/#inode (deleted)").
bool writesInto(qint64 pid, const QString& dir) {
    const QString prefix = QFileInfo(dir).canonicalFilePath() + "/";
    const QDir fds(QStringLiteral("/proc/%1/fd").arg(pid));
    // /proc's fd links resolve to the open file itself: list every entry, read the raw link.
    for (const QString& fd : fds.entryList(QDir::AllEntries | QDir::System | QDir::NoDotAndDotDot)) {
        char buf[4096];
        const ssize_t n = ::readlink(QFile::encodeName(fds.filePath(fd)).constData(), buf, sizeof buf - 1);
        if (n <= 0) continue;
        const QString target = QFile::decodeName(QByteArray(buf, int(n)));
        if (target.startsWith(prefix) && !target.endsWith("/session.json")) return true;
    }
    return false;
}

int scalar(const records::RecordsDb& db, const QString& statement) {
    QSqlQuery q(QSqlDatabase::database(db.connectionName()));
    if (!q.exec(statement) || !q.next()) qFatal("query failed: %s", qPrintable(statement));
    return q.value(0).toInt();
}

}  // namespace

class TestCrashSafety : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;

  private slots:
    void initTestCase() { PEDIS_REQUIRE_BACKEND(); }

    void killedWhileSavingASession() {
        if (test::usePostgres()) QSKIP("the session part runs once, in the SQLite run");
        int caught = 0;
        for (int attempt = 0; attempt < 6 && caught < 2; ++attempt) {
            const QString dir = tmp_.filePath(QStringLiteral("session-%1").arg(attempt));
            QProcess helper;
            helper.start(PEDIS_CRASH_HELPER, {"session", dir, "48"});
            QByteArray out;
            QVERIFY2(waitForLine(helper, "saved 1", 30000, &out), out.constData());
            const QByteArray version1 = readWholeFile(dir + "/session.json");
            QVERIFY2(waitForLine(helper, "autosaved 2", 60000, &out), out.constData());
            // Kill as soon as the helper holds the second save's temporary file open: mid-save.
            bool midSave = false;
            QElapsedTimer t;
            t.start();
            while (t.elapsed() < 10000 && helper.state() == QProcess::Running) {
                if (writesInto(helper.processId(), dir)) {
                    killHard(helper);
                    midSave = true;
                    break;
                }
            }
            out += helper.readAllStandardOutput();
            if (!midSave || out.contains("\nsaved 2")) {
                killHard(helper);
                continue;  // the save finished before the kill: try again
            }
            ++caught;
            // The previous version is intact, byte for byte, and loads.
            QCOMPARE(readWholeFile(dir + "/session.json"), version1);
            const core::Session s = core::Session::load(dir);
            QCOMPARE(s.stageOptions("probe").value("version").toInt(), 1);
            // The changes that were being saved are offered from the autosave.
            const auto r = core::SessionAutosave::pending(dir);
            QVERIFY(r);
            QCOMPARE(r->session.stageOptions("probe").value("version").toInt(), 2);
            QCOMPARE(int(r->session.stageOptions("probe").value("payload").toString().size()), 48 << 20);
        }
        QVERIFY2(caught >= 1, "the helper was never killed in the middle of a save");
        qInfo() << "killed mid-save" << caught << "time(s)";
    }

    void killedWhileWritingRecords() {
        const records::ConnectionSettings s = test::freshDatabase("pedis_crash", tmp_);
        QStringList args{"records"};
        if (test::usePostgres())
            args << "postgres" << s.host << QString::number(s.port) << s.database << s.user;
        else
            args << "sqlite" << s.sqlitePath;
        int committed = 0;
        for (const int delay_ms : {0, 150, 400, 1100}) {
            QProcess helper;
            helper.start(PEDIS_CRASH_HELPER, args);
            QByteArray out;
            QVERIFY2(waitForLine(helper, "committed 1\n", 60000, &out),
                     qPrintable(QString::fromUtf8(out + helper.readAllStandardError())));
            QTest::qWait(delay_ms);
            helper.waitForReadyRead(0);
            out += helper.readAllStandardOutput();
            killHard(helper);
            out += helper.readAllStandardOutput();
            const QList<QByteArray> lines = out.trimmed().split('\n');
            committed += lines.last().split(' ').last().toInt();  // the helper's last "committed N"

            records::RecordsDb db(s);  // recovers the journal / sees the server's rollback
            const records::Patient p = db.patient("CRASH-1");
            const QList<records::Visit> visits = db.visits(p.id);
            QCOMPARE(int(visits.size()), p.visitCount);
            QList<int> numbers;
            for (const records::Visit& v : visits) numbers << v.number;
            std::sort(numbers.begin(), numbers.end());
            for (int i = 0; i < numbers.size(); ++i) QCOMPARE(numbers[i], i + 1);  // 1..N, no gaps
            // Every scan is complete; no measurement without its scan.
            QCOMPARE(
                scalar(db, QStringLiteral("SELECT COUNT(*) FROM scans WHERE (SELECT COUNT(*) FROM "
                                          "measurements m WHERE m.scan_id = scans.id) <> %1")
                               .arg(kRows)),
                0);
            QCOMPARE(scalar(db,
                            "SELECT COUNT(*) FROM measurements m WHERE NOT EXISTS (SELECT 1 FROM "
                            "scans s WHERE s.id = m.scan_id)"),
                     0);
            // Every committed scan survived; at most the last visit lacks its scan.
            const int scans = scalar(db, "SELECT COUNT(*) FROM scans");
            QVERIFY2(
                scans >= committed,
                qPrintable(QStringLiteral("%1 scans, %2 committed").arg(scans).arg(committed)));
            QVERIFY(scans <= committed + 1);  // the kill may land after a commit, before its line
            QVERIFY(visits.size() - scans <= 4);  // one per killed run at most
            QCOMPARE(scalar(db,
                            "SELECT COUNT(*) FROM visits v WHERE (SELECT COUNT(*) FROM scans s "
                            "WHERE s.visit_id = v.id) > 1"),
                     0);
            if (!test::usePostgres()) {
                QSqlQuery q(QSqlDatabase::database(db.connectionName()));
                QVERIFY(q.exec("PRAGMA integrity_check") && q.next());
                QCOMPARE(q.value(0).toString(), QString("ok"));
            }
            committed = scans;
        }
        qInfo() << "records consistent after 4 kills," << committed << "scans of" << kRows
                << "measurements";
    }
};

QTEST_GUILESS_MAIN(TestCrashSafety)
#include "test_crash_safety.moc"
