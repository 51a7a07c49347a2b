// pedis-cli report --db: the follow-up plot fed from the records. A patient's first visit has a
// hand-made wound session (20 cm2), the visit 28 days later a simulated wound session run through
// the wound pipeline; the report of the second carries the plot (placed figure, pages render,
// dates and the 4-week area reduction in the text) whether the patient is named or found
// through the attached session; wrong arguments get exit 2 or 1 with what to do.
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include "core/AtomicFile.h"
#include "core/Session.h"
#include "measurement/FootMeasurement.h"
#include "io/Images.h"
#include "wound/WoundData.h"

using namespace pedis;

namespace {

struct Run {
    int code = -1;
    QString out, err;
};
Run run(const QString& program, const QStringList& args) {
    QProcess p;
    p.start(program, args);
    Run r;
    if (!p.waitForFinished(300000)) return r;
    r.code = p.exitCode();
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}
Run cli(const QStringList& args) {
    return run(PEDIS_CLI, args);
}

QJsonObject json(const QString& text) {
    return QJsonDocument::fromJson(text.toUtf8()).object();
}

}  // namespace

class TestReportRecords : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    QString db_, session_;
    double area2_ = 0;

  private slots:
    void initTestCase() {
        QElapsedTimer t;
        t.start();
        session_ = tmp_.filePath("wound-2");
        Run r =
            cli({"simulate", "wound", "--out", session_, "--seed", "31", "--set",
                 "image_width_px=1600", "--set", "image_height_px=1200", "--set", "focal_px=2000"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        r = cli({"run", session_, "--out", session_ + "/results"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        qInfo() << "simulated wound session run in" << t.elapsed() << "ms";
        area2_ = QJsonDocument::fromJson(readWholeFile(session_ + "/results/wound.json"))
                     .object()["area_cm2"]
                     .toDouble();
        QVERIFY(area2_ > 1 && area2_ < 20);

        // Visit 1: a hand-made wound session of 20 cm2.
        const QString first = tmp_.filePath("wound-1");
        core::Session::create("wound").save(first);
        wound::WoundMeasurements m;
        m.metric = true;
        m.area_cm2 = 20;
        m.maxDepth_mm = 6;
        m.volume_cm3 = 4;
        m.length_mm = 55;
        m.width_mm = 45;
        m.perimeter_mm = 170;
        writeFileAtomically(first + "/wound.json", QJsonDocument(m.toJson()).toJson());

        db_ = tmp_.filePath("records.sqlite");
        const QStringList db{"records", "--db", db_};
        QVERIFY(cli(db + QStringList{"patient", "add", "--identifier", "MRN-77", "--family", "Doe"})
                    .code == 0);
        const QString v1 =
            json(cli(db + QStringList{"visit", "add", "MRN-77", "--date", "2026-03-02", "--json"})
                     .out)["visit_id"]
                .toString();
        const QString v2 =
            json(cli(db + QStringList{"visit", "add", "MRN-77", "--date", "2026-03-30", "--json"})
                     .out)["visit_id"]
                .toString();
        QVERIFY(!v1.isEmpty() && !v2.isEmpty());
        r = cli(db + QStringList{"scan", "add", "--visit", v1, "--session", first});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        r = cli(db + QStringList{"scan", "add", "--visit", v2, "--session", session_, "--results",
                                 session_ + "/results"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
    }

    void reportWithTheRecordsPlot() {
        const double par4 = 100.0 * (20 - area2_) / 20;
        for (const bool namePatient : {true, false}) {
            const QString pdf = tmp_.filePath(namePatient ? "named.pdf" : "linked.pdf");
            QStringList args{"report", session_, "--out", pdf, "--db", db_, "--json"};
            if (namePatient)
                args << "--patient"
                     << "MRN-77"
                     << "--metric"
                     << "area";
            QElapsedTimer t;
            t.start();
            const Run r = cli(args);
            QVERIFY2(r.code == 0, qPrintable(r.err));
            qInfo() << "report with the records' follow-up:" << t.elapsed() << "ms";
            const QJsonObject summary = json(r.out);
            QJsonObject plot;
            int plots = 0;
            for (const auto& f : summary["figures"].toArray())
                if (f.toObject()["what"] == "follow-up") {
                    if (plot.isEmpty()) plot = f.toObject();
                    ++plots;
                }
            QVERIFY2(!plot.isEmpty(), qPrintable(r.out));
            // --metric area: that plot; by default the wound's area, depth and volume.
            QCOMPARE(plots, namePatient ? 1 : 3);
            // Every page renders; the plot's area on its page is not blank.
            const int pages = summary["pages"].toInt();
            QVERIFY(pages >= 1);
            for (int page = 1; page <= pages; ++page) {
                const QString png = QStringLiteral("%1-p%2").arg(pdf).arg(page);
                QCOMPARE(
                    run("pdftoppm", {"-r", "60", "-png", "-singlefile", "-f", QString::number(page),
                                     "-l", QString::number(page), pdf, png})
                        .code,
                    0);
                const io::RgbaImage img = io::readRgbaImage(png + ".png");
                QVERIFY(img.width > 300);
                if (page != plot["page"].toInt()) continue;
                int blue = 0;
                const int x0 = int(plot["x"].toDouble() * img.width),
                          x1 = int((plot["x"].toDouble() + plot["width"].toDouble()) * img.width);
                const int y0 = int(plot["y"].toDouble() * img.height),
                          y1 = int((plot["y"].toDouble() + plot["height"].toDouble()) * img.height);
                for (int y = y0; y < y1; ++y)
                    for (int x = x0; x < x1; ++x) {
                        const unsigned char* p = &img.pixels[(std::size_t(y) * img.width + x) * 4];
                        blue += p[2] > 150 && p[0] < 100;  // the curve's blue
                    }
                QVERIFY2(blue > 20,
                         qPrintable(QStringLiteral("%1 blue pixels in the plot").arg(blue)));
            }
            const QString text = run("pdftotext", {pdf, "-"}).out.simplified();
            QVERIFY2(text.contains("Follow-up: Wound area") && text.contains("2026-03-02") &&
                         text.contains("2026-03-30") &&
                         text.contains(
                             QStringLiteral("area reduction at 4 weeks %1 %").arg(par4, 0, 'f', 1)),
                     qPrintable(text));
            QVERIFY2(text.contains("20") && text.contains(QString::number(area2_, 'g', 4)),
                     qPrintable(text));
            if (!namePatient) {  // the depth (mm) and volume (cm3) of both visits, as recorded
                const QJsonObject w =
                    QJsonDocument::fromJson(readWholeFile(session_ + "/results/wound.json"))
                        .object();
                QVERIFY2(text.contains("Follow-up: Wound depth") &&
                             text.contains("Follow-up: Wound volume") &&
                             text.contains(QString::number(w["max_depth_mm"].toDouble(), 'g', 4)) &&
                             text.contains(QString::number(w["volume_cm3"].toDouble(), 'g', 4)),
                         qPrintable(text));
            }
        }
    }

    void footReportHasTheMeasurementsTable() {
        // Two hand-made foot sessions of a patient, 181 days apart.
        const QStringList db{"records", "--db", db_};
        QVERIFY(cli(db + QStringList{"patient", "add", "--identifier", "MRN-88", "--family", "Roe"})
                    .code == 0);
        const QList<std::pair<QString, double>> visits = {{"2026-01-10", 250.0},
                                                          {"2026-07-10", 251.0}};
        QString last;
        for (int i = 0; i < visits.size(); ++i) {
            last = tmp_.filePath(QStringLiteral("foot-%1").arg(i));
            core::Session::create("foot-rgbd").save(last);
            QJsonObject j{{"units", "mm"}};
            for (const QString side : {QStringLiteral("left"), QStringLiteral("right")}) {
                measurement::FootMeasurements m;
                m.footLength_mm = visits[i].second + (side == "right" ? 2 : 0);
                m.footWidth_mm = 95 + i;
                j[side] = measurement::toJson(m);
            }
            writeFileAtomically(last + "/measurements.json", QJsonDocument(j).toJson());
            const QString v = json(cli(db + QStringList{"visit", "add", "MRN-88", "--date",
                                                        visits[i].first, "--json"})
                                       .out)["visit_id"]
                                  .toString();
            const Run r = cli(db + QStringList{"scan", "add", "--visit", v, "--session", last});
            QVERIFY2(r.code == 0, qPrintable(r.err));
        }
        const QString pdf = tmp_.filePath("foot.pdf");
        const Run r = cli({"report", last, "--out", pdf, "--db", db_, "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QJsonObject table;
        for (const auto& f : json(r.out)["figures"].toArray())
            if (f.toObject()["what"] == "follow-up table") table = f.toObject();
        QVERIFY2(!table.isEmpty(), qPrintable(r.out));
        QVERIFY(table["height"].toDouble() > 0.02);
        const QString text = run("pdftotext", {"-layout", pdf, "-"}).out;
        // Rows: each measurement and side with its value at both visits and the change in %.
        const QRegularExpression leftLength(R"(Foot length, left \(mm\)\s+250\.0\s+251\.0\s+0\.4)");
        const QRegularExpression rightLength(
            R"(Foot length, right \(mm\)\s+252\.0\s+253\.0\s+0\.4)");
        const QRegularExpression leftWidth(R"(Foot width, left \(mm\)\s+95\.0\s+96\.0\s+1\.1)");
        QVERIFY2(text.contains("Follow-up over visits") && text.contains("2026-01-10") &&
                     text.contains("2026-07-10") && leftLength.match(text).hasMatch() &&
                     rightLength.match(text).hasMatch() && leftWidth.match(text).hasMatch(),
                 qPrintable(text));
        QCOMPARE(run("pdftoppm", {"-r", "40", "-png", "-singlefile", pdf, pdf + "-p1"}).code, 0);
    }

    void wrongArguments() {
        const QString pdf = tmp_.filePath("bad.pdf");
        Run r = cli({"report", session_, "--out", pdf, "--patient", "MRN-77"});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("--patient goes with --db"), qPrintable(r.err));
        r = cli({"report", session_, "--out", pdf, "--db", db_, "--metric", "girth"});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("not a metric") && r.err.contains("area, depth, volume"),
                 qPrintable(r.err));
        r = cli({"report", session_, "--out", pdf, "--db",
                 "postgresql://nurse:Secr3t@127.0.0.1:5432/pedis"});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("PEDIS_PG_PASSWORD") && !r.err.contains("Secr3t"),
                 qPrintable(r.err));
        r = cli({"report", session_, "--out", pdf, "--db", db_, "--patient", "MRN-NOBODY"});
        QCOMPARE(r.code, 1);
        QVERIFY2(!r.err.contains("MRN-NOBODY"), qPrintable(r.err));
        // A session never attached, without --patient: say to name the patient.
        r = cli({"report", session_, "--out", pdf, "--db", tmp_.filePath("empty.sqlite")});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("give --patient"), qPrintable(r.err));
        QVERIFY(!QFileInfo::exists(pdf));
    }
};

QTEST_GUILESS_MAIN(TestReportRecords)
#include "test_report_records.moc"
