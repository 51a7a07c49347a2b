// The Records page connects off the GUI thread (issue #7): a PostgreSQL "server" that accepts the
// TCP connection and never answers (a listening socket nobody reads) holds the connection for its
// whole connect timeout; meanwhile the event loop keeps turning (a 10 ms timer's gaps < 100 ms),
// the page says "connecting...", then the error with what to do; the same for the preferences'
// Test connection. A closed port fails fast with the same kind of message; SQLite connects in
// the background too.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>
#include <QSettings>
#include <QSignalSpy>
#include <QSqlDatabase>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include "records/PreferencesDialog.h"
#include "records/RecordsPage.h"

using namespace pedis;

namespace {

/// A TCP socket listening on 127.0.0.1 that never accepts (the kernel completes the handshake,
/// nobody answers). Returns the port, 0 on failure; `fd` is closed by the caller.
int silentServer(int* fd) {
    *fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    socklen_t len = sizeof a;
    if (*fd < 0 || ::bind(*fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
        ::listen(*fd, 8) != 0 || ::getsockname(*fd, reinterpret_cast<sockaddr*>(&a), &len) != 0)
        return 0;
    return ntohs(a.sin_port);
}

/// Runs the event loop until `done` or `ms`, ticking a 10 ms timer; returns the longest gap
/// between ticks (ms).
double maxTickGap(const std::function<bool()>& done, int ms) {
    QElapsedTimer clock, since;
    clock.start();
    since.start();
    double worst = 0;
    QTimer tick;
    tick.setInterval(10);
    QObject::connect(&tick, &QTimer::timeout, [&] {
        worst = std::max(worst, since.nsecsElapsed() / 1e6);
        since.restart();
    });
    tick.start();
    while (!done() && clock.elapsed() < ms)
        QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 5);
    worst = std::max(worst, since.nsecsElapsed() / 1e6);
    return worst;
}

}  // namespace

class TestRecordsConnectGui : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("pedis-test");
        QCoreApplication::setApplicationName("pedis-test-records-connect");
    }

    void unansweringServerDoesNotFreezeTheGui() {
        if (!QSqlDatabase::isDriverAvailable("QPSQL"))
            QSKIP("the Qt PostgreSQL driver is missing (Debian libqt6sql6-psql)");
        int fd = -1;
        const int port = silentServer(&fd);
        QVERIFY2(port > 0, "no listening socket");
        records::ConnectionSettings pg =
            records::ConnectionSettings::postgres("127.0.0.1", port, "pedis", "nurse");
        pg.connectTimeout_s = 3;
        app::RecordsPage page;
        page.show();
        QVERIFY(QTest::qWaitForWindowExposed(&page));
        QSignalSpy failed(&page, &app::RecordsPage::connectionFailed);
        QSignalSpy connected(&page, &app::RecordsPage::connected);
        QElapsedTimer t;
        t.start();
        page.connectInBackground(pg);
        QVERIFY(t.elapsed() < 100);  // returned at once
        QVERIFY(page.isConnecting());
        QVERIFY2(page.statusText().contains("connecting"), qPrintable(page.statusText()));
        const double gap = maxTickGap([&] { return !failed.isEmpty(); }, 30000);
        const double seconds = t.elapsed() / 1000.0;
        ::close(fd);
        qInfo("unanswering server: failed after %.2f s, longest event-loop gap %.1f ms", seconds,
              gap);
        QCOMPARE(failed.count(), 1);
        QCOMPARE(connected.count(), 0);
        QVERIFY2(seconds > 2.5, "the attempt did not wait for the server: nothing was tested");
        QVERIFY2(gap < 100, qPrintable(QString("the event loop stalled %1 ms").arg(gap)));
        const QString why = failed.first().first().toString();
        QVERIFY2(
            why.contains(QString("127.0.0.1:%1").arg(port)) && why.contains("check the server"),
            qPrintable(why));
        QVERIFY2(page.statusText().contains("cannot connect"), qPrintable(page.statusText()));
        QVERIFY(!page.isConnecting());
        QVERIFY(!page.db());
    }

    void preferencesTestConnectionKeepsPainting() {
        if (!QSqlDatabase::isDriverAvailable("QPSQL"))
            QSKIP("the Qt PostgreSQL driver is missing (Debian libqt6sql6-psql)");
        int fd = -1;
        const int port = silentServer(&fd);
        QVERIFY(port > 0);
        QSettings settings;
        records::ConnectionSettings pg =
            records::ConnectionSettings::postgres("127.0.0.1", port, "pedis", "nurse");
        pg.connectTimeout_s = 3;
        pg.toSettings(settings);
        app::PreferencesDialog d;
        d.load(settings);
        d.show();
        QVERIFY(QTest::qWaitForWindowExposed(&d));
        // A 10 ms timer keeps ticking while the test connection waits for the server.
        QElapsedTimer t, since;
        double worst = 0;
        QTimer tick;
        tick.setInterval(10);
        connect(&tick, &QTimer::timeout, [&] {
            worst = std::max(worst, since.nsecsElapsed() / 1e6);
            since.restart();
        });
        t.start();
        since.start();
        tick.start();
        const QString why = d.testConnection();
        tick.stop();
        ::close(fd);
        settings.clear();
        qInfo("test connection: failed after %.2f s, longest timer gap %.1f ms",
              t.elapsed() / 1000.0, worst);
        QVERIFY2(t.elapsed() > 2500, "the test did not wait for the server");
        QVERIFY2(worst < 100, qPrintable(QString("the dialog stalled %1 ms").arg(worst)));
        QVERIFY2(why.contains("check the server address"), qPrintable(why));
        QVERIFY2(d.testResult().contains("Cannot connect"), qPrintable(d.testResult()));
    }

    void closedPortFailsWithWhatToDo() {
        if (!QSqlDatabase::isDriverAvailable("QPSQL"))
            QSKIP("the Qt PostgreSQL driver is missing (Debian libqt6sql6-psql)");
        int fd = -1;
        const int port = silentServer(&fd);
        ::close(fd);  // nothing listens there now
        app::RecordsPage page;
        QSignalSpy failed(&page, &app::RecordsPage::connectionFailed);
        page.connectInBackground(
            records::ConnectionSettings::postgres("127.0.0.1", port, "pedis", "nurse"));
        QVERIFY(failed.wait(15000));
        QVERIFY2(failed.first().first().toString().contains("check the server address"),
                 qPrintable(failed.first().first().toString()));
        QVERIFY(!page.db());
    }

    void sqliteConnectsInTheBackground() {
        QTemporaryDir dir;
        app::RecordsPage page;
        QSignalSpy connected(&page, &app::RecordsPage::connected);
        page.connectInBackground(records::ConnectionSettings::sqlite(dir.filePath("r.sqlite")));
        QVERIFY(page.isConnecting());
        QVERIFY(connected.wait(15000));
        QVERIFY(page.db());
        QCOMPARE(page.db()->schemaVersion(), records::RecordsDb::kSchemaVersion);
        QVERIFY2(page.statusText().contains("SQLite"), qPrintable(page.statusText()));
        // A newer attempt supersedes one still running: only the newest one's result counts.
        QSignalSpy failed(&page, &app::RecordsPage::connectionFailed);
        page.connectInBackground(records::ConnectionSettings::sqlite(dir.filePath("a.sqlite")));
        page.connectInBackground(records::ConnectionSettings::sqlite(dir.filePath("b.sqlite")));
        QVERIFY(connected.wait(15000));
        QTest::qWait(200);
        QCOMPARE(connected.count(), 2);
        QCOMPARE(failed.count(), 0);
        QCOMPARE(QFileInfo(page.db()->settings().sqlitePath).fileName(), QString("b.sqlite"));
    }
};

QTEST_MAIN(TestRecordsConnectGui)
#include "test_records_connect_gui.moc"
