// Autosave of an open session: written atomically beside the session, offered for recovery
// when it holds unsaved changes, removed by a clean save; unsaved sessions in the data folder.
#include <QJsonObject>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "core/AtomicFile.h"
#include "core/Error.h"
#include "core/Session.h"
#include "core/SessionAutosave.h"

using namespace pedis;
using namespace pedis::core;

class TestAutosave : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);  // ~/.qttest, not the user's data folder
        QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).removeRecursively();
    }

    void recoveryAfterACrash() {
        QTemporaryDir dir;
        Session s = Session::create("wound");
        s.setStageOptions("measure", {{"k", 1}});
        s.save(dir.path());
        const QByteArray saved = readWholeFile(dir.filePath("session.json"));
        s.setStageOptions("measure", {{"k", 2}});  // changed, not saved ...
        const QString path = SessionAutosave::write(s);
        QCOMPARE(path, dir.filePath(SessionAutosave::kFileName));
        QCOMPARE(readWholeFile(dir.filePath("session.json")),
                 saved);  // ... the saved file is untouched
        // "crash": the next open finds the autosave.
        const auto r = SessionAutosave::pending(dir.path());
        QVERIFY(r);
        QCOMPARE(r->session.id(), s.id());
        QCOMPARE(r->session.stageOptions("measure").value("k").toInt(), 2);
        QVERIFY(!r->autosavedUtc.isEmpty());
        QCOMPARE(r->session.folder(), QFileInfo(dir.path()).absoluteFilePath());
        Session recovered = r->session;
        recovered.save(recovered.folder());  // the user keeps the recovered version
        QCOMPARE(Session::load(dir.path()).stageOptions("measure").value("k").toInt(), 2);
        QVERIFY(!QFileInfo::exists(path));  // removed after the clean save
        QVERIFY(!SessionAutosave::pending(dir.path()));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList({"session.json"}));
    }

    void editsBesideTheSessionAreKept() {
        QTemporaryDir dir;
        Session s = Session::create("foot-rgbd");
        s.save(dir.path());
        const QByteArray saved = readWholeFile(dir.filePath("session.json"));
        // Only an edit beside session.json (a landmark): the session's content is unchanged.
        const QJsonObject edits{{"foot", QJsonObject{{"landmarks", QJsonObject{{"x", 1}}}}}};
        SessionAutosave::write(s, edits);
        QCOMPARE(readWholeFile(dir.filePath("session.json")), saved);
        const auto r = SessionAutosave::pending(dir.path());
        QVERIFY(r);
        QCOMPARE(r->edits, edits);
        // The timer stores what the provider gives at each autosave.
        SessionAutosave autosave(20);
        QSignalSpy spy(&autosave, &SessionAutosave::autosaved);
        autosave.setSession(&s);
        int calls = 0;
        autosave.setEdits([&] { return QJsonObject{{"n", ++calls}}; });
        autosave.markChanged();
        QVERIFY(spy.wait(2000));
        QCOMPARE(SessionAutosave::pending(dir.path())->edits, QJsonObject({{"n", 1}}));
        // Saved: nothing left to recover.
        s.save(dir.path());
        QVERIFY(!SessionAutosave::pending(dir.path()));
        QVERIFY(!QFileInfo::exists(dir.filePath(SessionAutosave::kFileName)));
        autosave.setSession(nullptr);
    }

    void declinedRecoveryIsDiscarded() {
        QTemporaryDir dir;
        Session s = Session::create("foot-rgbd");
        s.save(dir.path());
        s.setStageOptions("a", {{"x", 5}});
        SessionAutosave::write(s);
        const auto r = SessionAutosave::pending(dir.path());
        QVERIFY(r);
        SessionAutosave::discard(r->path);
        QVERIFY(!SessionAutosave::pending(dir.path()));
        QVERIFY(Session::load(dir.path()).stageOptions("a").isEmpty());
    }

    void autosaveEqualToTheSavedSessionIsNotOffered() {
        QTemporaryDir dir;
        Session s = Session::create("wound");
        s.save(dir.path());
        SessionAutosave::write(s);  // e.g. a crash between the save and the autosave's removal
        QVERIFY(!SessionAutosave::pending(dir.path()));
        QVERIFY(!QFileInfo::exists(dir.filePath(SessionAutosave::kFileName)));
    }

    void autosaveOfAnotherSessionIsIgnored() {
        QTemporaryDir dir;
        Session a = Session::create("wound");
        a.save(dir.path());
        a.setStageOptions("x", {{"v", 1}});
        SessionAutosave::write(a);
        Session b = Session::create("wound");
        b.save(dir.path(), Session::Overwrite::Allow);  // the folder now holds another session
        QVERIFY(!SessionAutosave::pending(dir.path()));
        // A damaged autosave (not one of ours) is not offered either.
        writeFileAtomically(dir.filePath(SessionAutosave::kFileName), "{not json");
        QVERIFY(!SessionAutosave::pending(dir.path()));
    }

    void unsavedSessionGoesToTheDataFolder() {
        Session s = Session::create("mesh");
        s.setStageOptions("load", {{"path", "/x.stl"}});
        const QString path = SessionAutosave::write(s);
        QVERIFY(path.startsWith(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)));
        const auto list = SessionAutosave::pendingUnsaved();
        QCOMPARE(list.size(), 1);
        QCOMPARE(list.first().session.id(), s.id());
        QVERIFY(list.first().session.folder().isEmpty());
        QTemporaryDir dir;
        s.save(dir.path());  // the first save removes the unsaved autosave
        QVERIFY(!QFileInfo::exists(path));
        QVERIFY(SessionAutosave::pendingUnsaved().isEmpty());
    }

    void timerAutosavesOnlyWhenChanged() {
        QTemporaryDir dir;
        Session s = Session::create("wound");
        s.save(dir.path());
        SessionAutosave autosave(50);
        QSignalSpy spy(&autosave, &SessionAutosave::autosaved);
        autosave.setSession(&s);
        QTest::qWait(150);
        QCOMPARE(spy.count(), 0);  // nothing changed
        s.setStageOptions("m", {{"v", 3}});
        autosave.markChanged();
        QVERIFY(spy.wait(2000));
        QCOMPARE(spy.count(), 1);
        QCOMPARE(SessionAutosave::pending(dir.path())->session.stageOptions("m").value("v").toInt(),
                 3);
        QCOMPARE(autosave.autosaveNow(), QString());  // not changed since: no write
        QCOMPARE(spy.count(), 1);
        autosave.setSession(nullptr);
    }
};

QTEST_GUILESS_MAIN(TestAutosave)
#include "test_autosave.moc"
