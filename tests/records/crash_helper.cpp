// Helper of test_crash_safety: writes until the test kills it with SIGKILL.
//   pedis_crash_helper session DIR PAYLOAD_MB
//       saves version 1, prints "saved 1"; autosaves version 2, prints "autosaved 2"; then saves
//       version 2 with a PAYLOAD_MB stage option (a long write), prints "saved 2".
//   pedis_crash_helper records sqlite PATH | records postgres HOST PORT DB USER
//       (password in $PEDIS_TEST_PG_PASSWORD) adds visits and scans of kRows measurements to the
//       patient CRASH-1 forever, printing "committed N" after each scan's transaction.
#include <QCoreApplication>
#include <QTextStream>
#include <cstdio>

#include "core/Error.h"
#include "core/Session.h"
#include "core/SessionAutosave.h"
#include "records/RecordsDb.h"

using namespace pedis;

constexpr int kRows = 400;

static void say(const QString& line) {
    std::fputs(qPrintable(line + "\n"), stdout);
    std::fflush(stdout);
}

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    const QStringList a = app.arguments();
    try {
        if (a.size() == 4 && a[1] == "session") {
            core::Session s = core::Session::create("wound");
            s.setStageOptions("probe", {{"version", 1}});
            s.save(a[2]);
            say("saved 1");
            s.setStageOptions(
                "probe", {{"version", 2}, {"payload", QString(a[3].toInt() << 20, QChar('x'))}});
            core::SessionAutosave::write(s);
            say("autosaved 2");
            s.save(a[2]);
            say("saved 2");
            return 0;
        }
        if (a.size() >= 4 && a[1] == "records") {
            records::ConnectionSettings c =
                a[2] == "postgres" && a.size() == 7
                    ? records::ConnectionSettings::postgres(a[3], a[4].toInt(), a[5], a[6])
                    : records::ConnectionSettings::sqlite(a[3]);
            c.passwordEnv = "PEDIS_TEST_PG_PASSWORD";
            records::RecordsDb db(c);
            auto p = db.findPatient("CRASH-1");
            const QString patient = p ? p->id : db.addPatient({"CRASH-1", "Crash", "", "", ""}).id;
            records::Scan scan;
            scan.kind = "foot";
            scan.sessionFolder = "/nowhere";
            scan.sessionId = "crash";
            scan.resultsFile = "/nowhere/measurements.json";
            for (int i = 0; i < kRows; ++i)
                scan.measurements << records::Measurement{
                    "", QStringLiteral("probe_%1").arg(i, 3, 10, QChar('0')), double(i), "mm"};
            for (int n = 1;; ++n) {
                const records::Visit v = db.addVisit(patient, QDate(2026, 1, 1).addDays(n % 365));
                db.addScan(v.id, scan);
                say(QStringLiteral("committed %1").arg(n));
            }
        }
    } catch (const std::exception& e) {
        QTextStream(stderr) << "crash helper: " << e.what() << Qt::endl;
        return 1;
    }
    QTextStream(stderr) << "usage: pedis_crash_helper session DIR MB | records sqlite PATH | "
                           "records postgres HOST PORT DB USER"
                        << Qt::endl;
    return 2;
}
