// The Records page, the preferences and the autosave recovery under Xvfb, on SQLite in a
// temporary folder: a patient with two simulated wound sessions (run through the wound
// pipeline) attached to visits 28 days apart: the chart's points are the sessions' wound.json
// areas, the 4-week reduction and the side-by-side difference follow from them; the report of
// the attached session (File > Report as PDF and File > Print report to a PDF printer) carries
// the follow-up plot; the preferences round-trip without storing or logging the password; an
// autosave survives a simulated crash and is recovered (or discarded) through the injected
// prompt, the saved session.json untouched.
#include <QComboBox>
#include <QDialog>
#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QLineSeries>
#include <QListWidget>
#include <QMenuBar>
#include <QPrinter>
#include <QProcess>
#include <QPushButton>
#include <QRadioButton>
#include <QSettings>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QtTest>
#include <tuple>

#include "FollowUpChart.h"
#include "MainWindow.h"
#include "TestMeshes.h"
#include "VtkView.h"
#include "core/AtomicFile.h"
#include "core/Pipeline.h"
#include "core/SessionAutosave.h"
#include "io/MeshIO.h"
#include "measurement/FootMeasurement.h"
#include "records/PreferencesDialog.h"
#include "records/RecordsPage.h"
#include "io/Images.h"
#include "TestFiles.h"
#include "GuiTestMain.h"

using namespace pedis;

namespace {

QStringList gMessages;
QtMessageHandler gPrevious = nullptr;
void capture(QtMsgType t, const QMessageLogContext& c, const QString& m) {
    gMessages << m;
    if (gPrevious) gPrevious(t, c, m);
}

struct Run {
    int code = -1;
    QString out, err;
};
Run run(const QString& program, const QStringList& args, int timeoutMs = 300000) {
    QProcess p;
    p.start(program, args);
    Run r;
    if (!p.waitForFinished(timeoutMs)) return r;
    r.code = p.exitCode();
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

using test::readJson;

/// Simulates a wound (photos at 1600 x 1200, as tests/report does) and runs the wound pipeline
/// into SESSION/results.
QString simulatedWound(const QTemporaryDir& tmp, const QString& name, int seed,
                       const QStringList& set) {
    const QString session = tmp.filePath(name);
    QStringList args{"simulate", "wound",
                     "--out",    session,
                     "--seed",   QString::number(seed),
                     "--set",    "image_width_px=1600",
                     "--set",    "image_height_px=1200",
                     "--set",    "focal_px=2000"};
    for (const QString& s : set) args << "--set" << s;
    Run r = run(PEDIS_CLI, args);
    if (r.code != 0) qWarning().noquote() << r.err;
    r = run(PEDIS_CLI, {"run", session, "--out", session + "/results"});
    if (r.code != 0) qWarning().noquote() << r.err;
    return session;
}

QString pdfText(const QString& pdf) {
    return run("pdftotext", {pdf, "-"}).out.simplified();
}

/// Every page of `pdf` renders (pdftoppm) to a non-blank image; returns the page count.
int renderedPages(const QString& pdf, const QString& prefix) {
    const Run info = run("pdfinfo", {pdf});
    const QRegularExpressionMatch m = QRegularExpression("Pages:\\s+(\\d+)").match(info.out);
    const int pages = m.hasMatch() ? m.captured(1).toInt() : 0;
    for (int page = 1; page <= pages; ++page) {
        const QString png = QStringLiteral("%1-%2").arg(prefix).arg(page);
        run("pdftoppm", {"-r", "40", "-png", "-singlefile", "-f", QString::number(page), "-l",
                         QString::number(page), pdf, png});
        const io::RgbaImage img = io::readRgbaImage(png + ".png");
        int notWhite = 0;
        for (std::size_t i = 0; i < img.pixels.size(); i += 4) notWhite += img.pixels[i] < 240;
        if (img.width < 200 || notWhite < 100) return -page;  // a page that does not render
    }
    return pages;
}

QAction* fileAction(QMainWindow& w, const QString& text) {
    for (QAction* a : w.menuBar()->findChild<QMenu*>("fileMenu")->actions())
        if (a->text().remove('&') == text) return a;
    return nullptr;
}

}  // namespace

class TestRecordsGui : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    QString wound1_, wound2_;
    double area1_ = 0, area2_ = 0;  // cm2, from the sessions' wound.json

  private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("pedis-test");
        QCoreApplication::setApplicationName("pedis-test");
        QSettings().clear();
        QElapsedTimer t;
        t.start();
        wound1_ = simulatedWound(tmp_, "wound-1", 33, {});
        // Four weeks later the ulcer is smaller (32 x 22 mm instead of 44 x 30 mm).
        wound2_ = simulatedWound(tmp_, "wound-2", 31, {"wound_length_mm=32", "wound_width_mm=22"});
        qInfo() << "two simulated wound sessions run in" << t.elapsed() << "ms";
        QVERIFY(QFileInfo::exists(wound1_ + "/results/wound.json"));
        QVERIFY(QFileInfo::exists(wound2_ + "/results/wound.json"));
        area1_ = readJson(wound1_ + "/results/wound.json")["area_cm2"].toDouble();
        area2_ = readJson(wound2_ + "/results/wound.json")["area_cm2"].toDouble();
        QVERIFY2(area1_ > 5 && area2_ > 2 && area2_ < area1_ * 0.8,
                 qPrintable(QStringLiteral("%1 %2").arg(area1_).arg(area2_)));
    }

    void patientVisitsChartAndComparison() {
        app::MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        app::RecordsPage* page = w.records();
        const QString dbFile = tmp_.filePath("records.sqlite");
        QCOMPARE(page->connectTo(records::ConnectionSettings::sqlite(dbFile)), QString());

        // Refused without what is needed, with what to do.
        QVERIFY(page->addVisit(QDate(2026, 1, 5)).contains("select a patient"));
        QVERIFY(page->addPatient({"", "Doe", "", "", ""}).contains("identifier"));
        QCOMPARE(page->addPatient({"MRN-1001", "Doe", "Jane", "1950-03-04", "F"}), QString());
        QCOMPARE(page->addPatient({"MRN-2002", "Roe", "Rick", "", ""}), QString());
        QCOMPARE(page->patientList()->count(), 2);
        // Search: "roe" hides Doe; clearing shows both.
        page->setSearch("roe");
        QVERIFY(page->patientList()->item(0)->isHidden() !=
                page->patientList()->item(1)->isHidden());
        page->setSearch("");
        QVERIFY(page->selectPatient("MRN-1001"));
        QVERIFY(page->patientList()->currentItem()->text().contains("Doe"));
        QVERIFY(page->attachOpenSession().contains("open or save a session"));

        // Visit 1 with the first wound session open in the window.
        QCOMPARE(page->addVisit(QDate(2026, 1, 5)), QString());
        QVERIFY(w.openSession(wound1_));
        QTRY_VERIFY_WITH_TIMEOUT(!w.pipeline()->isRunning(), 240000);
        QCOMPARE(page->attachOpenSession("left shin"), QString());
        // Visit 2, 28 days later, with the second.
        QCOMPARE(page->addVisit(QDate(2026, 2, 2)), QString());
        const QString visit2 = page->currentVisitId();
        QVERIFY(w.openSession(wound2_));
        QTRY_VERIFY_WITH_TIMEOUT(!w.pipeline()->isRunning(), 240000);
        QCOMPARE(page->attachOpenSession("left shin"), QString());
        QCOMPARE(page->addNote("dressing changed"), QString());

        // Timeline: two visits, each with its wound scan; the note under visit 2.
        QTreeWidget* tree = page->timelineTree();
        QCOMPARE(tree->topLevelItemCount(), 2);
        QVERIFY(tree->topLevelItem(0)->child(0)->text(0).contains("left shin"));
        QCOMPARE(QDir(tree->topLevelItem(1)->child(0)->text(1)), QDir(wound2_));
        QCOMPARE(tree->topLevelItem(1)->child(1)->text(1), QString("dressing changed"));

        // The chart: one point per visit at days 0 and 28, in cm2, equal to the wound.json areas.
        page->setMetric("wound_area_mm2");
        QLineSeries* line = page->chart()->line();
        QCOMPARE(line->count(), 2);
        QCOMPARE(line->at(0).x(), 0.0);
        QCOMPARE(line->at(1).x(), 28.0);
        QVERIFY(qAbs(line->at(0).y() - area1_) < 1e-6 * area1_);
        QVERIFY(qAbs(line->at(1).y() - area2_) < 1e-6 * area2_);
        const double par4 = 100.0 * (area1_ - area2_) / area1_;
        qInfo("areas %.3f and %.3f cm2: 4-week area reduction %.1f %%", area1_, area2_, par4);
        const QString summary = page->chart()->summary();
        QVERIFY2(summary.contains(QStringLiteral("(day 28): %1 %").arg(par4, 0, 'f', 1)),
                 qPrintable(summary));
        QVERIFY2(summary.contains(par4 >= 40 ? "meets" : "below"), qPrintable(summary));
        QCOMPARE(page->seriesTable()->rowCount(), 2);
        QCOMPARE(page->seriesTable()->item(1, 5)->text(), QString::number(-par4, 'f', 1));
        // Depth (mm) and volume (cm3) too: the points are the wound.json values.
        for (const auto& [metric, key] : {std::pair{"wound_depth_mm", "max_depth_mm"},
                                          std::pair{"wound_volume_mm3", "volume_cm3"}}) {
            page->setMetric(metric);
            line = page->chart()->line();
            QCOMPARE(line->count(), 2);
            const double v1 = readJson(wound1_ + "/results/wound.json")[key].toDouble(),
                         v2 = readJson(wound2_ + "/results/wound.json")[key].toDouble();
            QVERIFY2(v1 > 0 && qAbs(line->at(0).y() - v1) < 1e-6 * v1 &&
                         qAbs(line->at(1).y() - v2) < 1e-6 * v2,
                     qPrintable(QStringLiteral("%1: %2 %3 plotted, %4 %5 recorded")
                                    .arg(metric)
                                    .arg(line->at(0).y())
                                    .arg(line->at(1).y())
                                    .arg(v1)
                                    .arg(v2)));
            QVERIFY2(page->chart()->summary().contains(QStringLiteral("%1 % from the first visit")
                                                           .arg(100.0 * (v2 - v1) / v1, 0, 'f', 1)),
                     qPrintable(page->chart()->summary()));
        }
        page->setMetric("wound_area_mm2");

        // Side by side: the area row's difference is B - A in mm2.
        const QString visit1 = tree->topLevelItem(0)->data(0, Qt::UserRole).toString();
        page->compare(visit1, visit2);
        QTableWidget* cmp = page->comparisonTable();
        int areaRow = -1;
        for (int r = 0; r < cmp->rowCount(); ++r)
            if (cmp->item(r, 1)->text().startsWith("wound_area_mm2")) areaRow = r;
        QVERIFY(areaRow >= 0);
        QCOMPARE(cmp->item(areaRow, 3)->text(), QString::number(area1_ * 100, 'f', 2));
        QCOMPARE(cmp->item(areaRow, 4)->text(), QString::number(area2_ * 100, 'f', 2));
        QCOMPARE(cmp->item(areaRow, 5)->text(),
                 QString::number(area2_ * 100 - area1_ * 100, 'f', 2));
        QCOMPARE(page->footTable()->rowCount(), 0);  // no foot scans

        // Foot measurements over visits: the other patient, two hand-made foot sessions.
        QVERIFY(page->selectPatient("MRN-2002"));
        const QList<std::pair<QDate, std::pair<double, double>>> feet = {
            {QDate(2026, 1, 10), {250.0, 252.0}}, {QDate(2026, 7, 10), {251.0, 252.5}}};
        for (int i = 0; i < feet.size(); ++i) {
            const QString folder = tmp_.filePath(QStringLiteral("foot-%1").arg(i));
            core::Session::create("foot-rgbd").save(folder);
            QJsonObject j{{"units", "mm"}};
            for (const auto& [side, length] :
                 {std::pair{QString("left"), feet[i].second.first},
                  std::pair{QString("right"), feet[i].second.second}}) {
                measurement::FootMeasurements m;
                m.footLength_mm = length;
                m.footWidth_mm = 95 + i;
                j[side] = measurement::toJson(m);
            }
            writeFileAtomically(folder + "/measurements.json", QJsonDocument(j).toJson());
            QCOMPARE(page->addVisit(feet[i].first), QString());
            page->setOpenSession(folder);  // as the window does when a session is opened
            QCOMPARE(page->attachOpenSession(), QString());
        }
        QTableWidget* foot = page->footTable();
        int leftLength = -1;
        for (int r = 0; r < foot->rowCount(); ++r)
            if (foot->item(r, 0)->text() == "foot_length_mm" && foot->item(r, 1)->text() == "left")
                leftLength = r;
        QVERIFY(leftLength >= 0);
        QCOMPARE(foot->columnCount(), 5);  // measurement, side, two visits, change
        QCOMPARE(foot->item(leftLength, 2)->text(), QString("250.0"));
        QCOMPARE(foot->item(leftLength, 3)->text(), QString("251.0"));
        QCOMPARE(foot->item(leftLength, 4)->text(), QString("0.4"));
        QVERIFY(foot->horizontalHeaderItem(3)->text().contains("2026-07-10"));
        QCOMPARE(page->chart()->line()->count(), 0);  // no wound scans for this patient
        QVERIFY(page->chart()->summary().contains("No values"));
        // The chart of one foot measurement per side: days 0 and 181, the recorded lengths.
        for (const auto& [side, first, second] :
             {std::tuple{"left", 250.0, 251.0}, std::tuple{"right", 252.0, 252.5}}) {
            page->setMetric("foot_length_mm", side);
            line = page->chart()->line();
            QCOMPARE(line->count(), 2);
            QCOMPARE(line->at(1).x(), 181.0);
            QCOMPARE(line->at(0).y(), first);
            QCOMPARE(line->at(1).y(), second);
            QVERIFY2(page->chart()->summary().contains(
                         QStringLiteral("%1 % from the first visit")
                             .arg(100.0 * (second - first) / first, 0, 'f', 1)),
                     qPrintable(page->chart()->summary()));
        }
        page->setMetric("wound_area_mm2");
        QVERIFY(page->selectPatient("MRN-1001"));
        w.records()->setOpenSession(wound2_);

        // The report of the open (attached) session carries the follow-up plot.
        const QString pdf = tmp_.filePath("gui-report.pdf");
        const QString error = w.writeReport(pdf);
        QVERIFY2(error.isEmpty(), qPrintable(error));
        QString text = pdfText(pdf);
        QVERIFY2(text.contains("Follow-up: Wound area") &&
                     text.contains(
                         QStringLiteral("area reduction at 4 weeks %1 %").arg(par4, 0, 'f', 1)),
                 qPrintable(text));
        QVERIFY(text.contains("2026-01-05") && text.contains("2026-02-02"));
        QVERIFY2(
            text.contains("Follow-up: Wound depth") && text.contains("Follow-up: Wound volume"),
            qPrintable(text));
        QVERIFY(renderedPages(pdf, tmp_.filePath("gui-report")) >= 1);

        // File > Print report, on a PDF printer instead of the dialog.
        const QString printed = tmp_.filePath("printed.pdf");
        int setups = 0;
        w.setPrintSetup([&](QPrinter& printer) {
            ++setups;
            printer.setOutputFormat(QPrinter::PdfFormat);
            printer.setOutputFileName(printed);
            return true;
        });
        QAction* print = fileAction(w, "Print report...");
        QVERIFY(print);
        print->trigger();
        QCOMPARE(setups, 1);
        QVERIFY(QFileInfo(printed).size() > 1000);
        const int pages = renderedPages(printed, tmp_.filePath("printed"));
        qInfo() << "printed report:" << pages << "page(s)";
        QVERIFY2(pages >= 1, "a printed page does not render");
        text = pdfText(printed);
        QVERIFY2(text.contains("Follow-up: Wound area") && text.contains("Wound area"),
                 qPrintable(text));

        // A scan's session opens from the timeline.
        QVERIFY(w.openSession(wound2_));
        QTRY_VERIFY_WITH_TIMEOUT(!w.pipeline()->isRunning(), 240000);
        QSignalSpy open(page, &app::RecordsPage::openSessionRequested);
        tree = page->timelineTree();
        tree->setCurrentItem(tree->topLevelItem(0)->child(0));
        emit tree->itemDoubleClicked(tree->currentItem(), 0);
        QCOMPARE(open.count(), 1);
        QCOMPARE(QDir(open.first().first().toString()), QDir(wound1_));
        QTRY_VERIFY_WITH_TIMEOUT(!w.pipeline()->isRunning(), 240000);
    }

    void preferencesRoundTrip() {
        gMessages.clear();
        gPrevious = qInstallMessageHandler(capture);
        const QString password = QStringLiteral("Pw-7c1e-secret");
        {
            app::PreferencesDialog d;
            d.findChild<QRadioButton*>("backendPostgres")->setChecked(true);
            d.findChild<QLineEdit*>("pgHost")->setText("127.0.0.1");
            d.findChild<QSpinBox*>("pgPort")->setValue(1);  // nothing listens there
            d.findChild<QLineEdit*>("pgDatabase")->setText("clinic");
            d.findChild<QLineEdit*>("pgUser")->setText("nurse1");
            d.findChild<QLineEdit*>("pgPassword")->setText(password);
            auto* lang = d.findChild<QComboBox*>("language");
            lang->setCurrentIndex(lang->findData("it"));
            d.findChild<QSpinBox*>("autosaveInterval")->setValue(45);
            QElapsedTimer t;
            t.start();
            const QString error = d.testConnection();
            qInfo() << "test connection to a closed port:" << t.elapsed() << "ms";
            QVERIFY2(error.contains("cannot connect") && error.contains("127.0.0.1:1/clinic"),
                     qPrintable(error));
            QVERIFY(d.testResult().startsWith("Cannot connect"));
            QVERIFY(!d.testResult().contains(password));
            QSettings settings;
            d.save(settings);
            settings.sync();
            QVERIFY(!readWholeFile(settings.fileName()).contains(password.toUtf8()));
        }
        {
            app::PreferencesDialog d;
            QSettings settings;
            d.load(settings);
            const records::ConnectionSettings c = d.connection();
            QCOMPARE(c.backend, records::ConnectionSettings::Backend::PostgreSQL);
            QCOMPARE(c.host, QString("127.0.0.1"));
            QCOMPARE(c.port, 1);
            QCOMPARE(c.database, QString("clinic"));
            QCOMPARE(c.user, QString("nurse1"));
            QVERIFY(c.password.isEmpty());  // never stored
            QCOMPARE(d.language(), QString("it"));
            QCOMPARE(d.autosaveSeconds(), 45);
        }
        qInstallMessageHandler(gPrevious);
        for (const QString& m : gMessages) QVERIFY2(!m.contains(password), qPrintable(m));

        // Through Settings > Preferences...: SQLite in another file, autosave every 5 s.
        QSettings().setValue("language", "it");  // unchanged: no restart notice
        app::MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const QString file = tmp_.filePath("prefs.sqlite");
        bool seen = false;
        QTimer::singleShot(0, &w, [&] {
            auto* d = qobject_cast<app::PreferencesDialog*>(QApplication::activeModalWidget());
            if (!d) return;
            seen = true;
            d->findChild<QRadioButton*>("backendSqlite")->setChecked(true);
            d->findChild<QLineEdit*>("sqlitePath")->setText(file);
            d->findChild<QSpinBox*>("autosaveInterval")->setValue(5);
            QCOMPARE(d->testConnection(), QString());
            QVERIFY(d->testResult().contains("Connected to SQLite"));
            d->accept();
        });
        w.findChild<QAction*>("preferencesAction")->trigger();
        QVERIFY(seen);
        QTRY_VERIFY_WITH_TIMEOUT(w.records()->db() && w.records()->db()->settings().sqlitePath ==
                                                          QFileInfo(file).absoluteFilePath(),
                                 10000);  // connected on a worker first
        QCOMPARE(QSettings().value("autosave/interval_s").toInt(), 5);
        QCOMPARE(QSettings().value("records/backend").toString(), QString("sqlite"));
        QSettings().clear();
    }

    void autosaveCrashAndRecovery() {
        QSettings().setValue("autosave/interval_s", 1);
        const QString session = tmp_.filePath("edited");
        QDir().mkpath(session);
        writeFileAtomically(session + "/session.json",
                            QJsonDocument(QJsonObject{{"schema_version", 1},
                                                      {"session_id", "autosave-test"},
                                                      {"kind", "mesh"}})
                                .toJson());
        const QString mesh = tmp_.filePath("box.ply");
        io::writeMesh(test::box(100, 60, 250), mesh);
        const QByteArray saved = readWholeFile(session + "/session.json");
        const QString autosave = session + "/" + core::SessionAutosave::kFileName;

        for (const auto choice :
             {app::MainWindow::RecoveryChoice::Recover, app::MainWindow::RecoveryChoice::Discard}) {
            {
                auto* w = new app::MainWindow;
                w->show();
                QVERIFY(w->openSession(session));
                QVERIFY(w->pipeline()->stage("load").options().value("path").toString().isEmpty());
                w->changeStageOptions("load", {{"path", mesh}});  // the user's edit
                QTRY_VERIFY_WITH_TIMEOUT(QFileInfo::exists(autosave), 5000);
                QTRY_VERIFY_WITH_TIMEOUT(!w->pipeline()->isRunning(), 120000);
                QCOMPARE(readWholeFile(session + "/session.json"),
                         saved);  // the saved file untouched
                delete w;         // the crash: nothing saved, no close
            }
            app::MainWindow w;
            QStringList asked;
            bool timeValid = false;
            w.setRecoveryPrompt([&](const QString& folder, const QString& utc) {
                asked << folder;
                timeValid = QDateTime::fromString(utc, Qt::ISODateWithMs).isValid();
                return choice;
            });
            w.show();
            const bool recovered = w.offerRecovery();
            QCOMPARE(asked, QStringList{QFileInfo(session).absoluteFilePath()});
            QVERIFY(timeValid);
            QCOMPARE(readWholeFile(session + "/session.json"), saved);
            if (choice == app::MainWindow::RecoveryChoice::Recover) {
                QVERIFY(recovered);
                QCOMPARE(w.pipeline()->stage("load").options().value("path").toString(), mesh);
                QVERIFY(QFileInfo::exists(autosave));  // kept until the user saves
                QTRY_VERIFY_WITH_TIMEOUT(!w.pipeline()->isRunning(), 120000);
                QVERIFY(w.saveSessionTo(session));
                QVERIFY(!QFileInfo::exists(autosave));
                QCOMPARE(core::Session::load(session).stageOptions("load").value("path").toString(),
                         mesh);
                // Back to the saved state of the start for the Discard round.
                writeFileAtomically(session + "/session.json", saved);
            } else {
                QVERIFY(!recovered);
                QVERIFY(!QFileInfo::exists(autosave));
                QVERIFY(!w.offerRecovery());  // nothing left to offer
            }
        }
        QSettings().clear();
    }
};

PEDIS_VTK_GUI_TEST_MAIN(TestRecordsGui)
#include "test_records_gui.moc"
