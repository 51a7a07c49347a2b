// pedis-cli report on a simulated foot session and a simulated wound session, each run through
// its pipeline first: every page renders (pdftoppm), the 3D snapshot's area of the rendered page
// is not blank (the dark background and a lit mesh on it), the photo, tissue map and follow-up
// plot are drawn, and pdftotext finds every measurement name and its value from
// measurements.json / wound.json; --anonymise leaves no name or identifier in the PDF.
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QRegularExpression>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "core/AtomicFile.h"
#include "measurement/MeasurementDefinitions.h"
#include "segmentation/wound/WoundTissue.h"
#include "io/Images.h"
#include "TestFiles.h"

using namespace pedis;

namespace {

struct Run {
    int code;
    QString out, err;
};

Run run(const QString& program, const QStringList& args, int timeoutMs = 280000) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove("DISPLAY");
    env.remove("WAYLAND_DISPLAY");
    p.setProcessEnvironment(env);
    p.start(program, args);
    if (!p.waitForFinished(timeoutMs)) return {-1, {}, "timeout"};
    return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
}
Run cli(const QStringList& args) { return run(PEDIS_CLI, args); }

using test::readJson;

/// Pixels of `page` (1-based) of `pdf` rendered at `dpi`.
io::RgbaImage renderPage(const QString& pdf, int page, const QString& prefix, int dpi = 60) {
    const Run r = run("pdftoppm", {"-r", QString::number(dpi), "-png", "-singlefile", "-f", QString::number(page),
                                   "-l", QString::number(page), pdf, prefix});
    if (r.code != 0) return {};
    return io::readRgbaImage(prefix + ".png");
}

struct AreaStats {
    double notWhite = 0;     ///< share of pixels darker than paper
    double notBackground = 0;  ///< share of pixels unlike the snapshot's background (41, 46, 56)
    double notGrey = 0;      ///< share of coloured pixels (channel spread > 40)
};

/// Statistics of the figure `f` (page fractions) in `img`, inset by 5 % to skip its edges.
AreaStats areaStats(const io::RgbaImage& img, const QJsonObject& f) {
    const double x = f["x"].toDouble(), y = f["y"].toDouble(), w = f["width"].toDouble(), h = f["height"].toDouble();
    const int u0 = int((x + 0.05 * w) * img.width), u1 = int((x + 0.95 * w) * img.width);
    const int v0 = int((y + 0.05 * h) * img.height), v1 = int((y + 0.95 * h) * img.height);
    AreaStats s;
    int n = 0;
    for (int v = v0; v < v1; ++v)
        for (int u = u0; u < u1; ++u) {
            const std::uint8_t* p = img.pixels.data() + (std::size_t(v) * img.width + u) * 4;
            ++n;
            if (p[0] < 235 || p[1] < 235 || p[2] < 235) s.notWhite += 1;
            if (std::abs(p[0] - 41) + std::abs(p[1] - 46) + std::abs(p[2] - 56) > 40) s.notBackground += 1;
            if (std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}) > 40) s.notGrey += 1;
        }
    if (n > 0) s.notWhite /= n, s.notBackground /= n, s.notGrey /= n;
    return s;
}

/// Share of the pixels of the figure `f` in `img` (inset as areaStats) whose every channel is
/// within `tolerance` of (r, g, b).
double shareNear(const io::RgbaImage& img, const QJsonObject& f, int r, int g, int b, int tolerance = 45) {
    const double x = f["x"].toDouble(), y = f["y"].toDouble(), w = f["width"].toDouble(), h = f["height"].toDouble();
    const int u0 = int((x + 0.05 * w) * img.width), u1 = int((x + 0.95 * w) * img.width);
    const int v0 = int((y + 0.05 * h) * img.height), v1 = int((y + 0.95 * h) * img.height);
    int n = 0, hits = 0;
    for (int v = v0; v < v1; ++v)
        for (int u = u0; u < u1; ++u) {
            const std::uint8_t* p = img.pixels.data() + (std::size_t(v) * img.width + u) * 4;
            ++n;
            hits += std::abs(p[0] - r) <= tolerance && std::abs(p[1] - g) <= tolerance && std::abs(p[2] - b) <= tolerance;
        }
    return n > 0 ? double(hits) / n : 0.0;
}

QJsonObject figure(const QJsonObject& summary, const QString& what) {
    for (const auto& f : summary["figures"].toArray())
        if (f.toObject()["what"].toString() == what) return f.toObject();
    return {};
}

/// The PDF's text with every run of white space (line ends included) as one space.
QString pdfText(const QString& pdf) { return run("pdftotext", {pdf, "-"}).out.simplified(); }

void addPatient(const QString& session) {
    QJsonObject s = readJson(session + "/session.json");
    s["patient_id"] = "PID-4711-XY";
    s["visit_id"] = "VIS-0042-QZ";
    s["patient"] = QJsonObject{{"name", "Annegret Testpatientin"}, {"birth_date", "1950-01-02"}, {"sex", "F"}};
    s["visit"] = QJsonObject{{"date", "2026-12-01"}};
    writeFileAtomically(session + "/session.json", QJsonDocument(s).toJson());
}

/// Simulates `kind`, runs its pipeline into SESSION/results; returns the session folder.
QString simulatedVisit(const QTemporaryDir& tmp, const QString& kind) {
    const QString session = tmp.filePath(kind);
    QElapsedTimer t;
    t.start();
    // The wound photos at 1600 x 1200 (as tests/wound does): the pipeline runs in seconds.
    QStringList args{"simulate", kind, "--out", session, "--seed", kind == "wound" ? "31" : "1"};
    if (kind == "wound")
        args << "--set" << "image_width_px=1600" << "--set" << "image_height_px=1200" << "--set" << "focal_px=2000";
    else
        args << "--frames" << "20";
    Run r = cli(args);
    if (r.code != 0) qWarning() << r.err;
    const qint64 simulated = t.elapsed();
    r = cli({"run", session, "--out", session + "/results"});
    if (r.code != 0) qWarning() << r.err;
    qInfo().noquote() << kind << ": simulate" << simulated << "ms, run" << t.elapsed() - simulated << "ms";
    addPatient(session);
    return session;
}

}  // namespace

class TestReport : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;

    void checkPages(const QString& pdf, const QJsonObject& summary) {
        const int pages = summary["pages"].toInt();
        QVERIFY(pages >= 1);
        const Run info = run("pdfinfo", {pdf});
        QVERIFY2(info.out.contains(QRegularExpression(QStringLiteral("Pages:\\s+%1\\n").arg(pages))), qPrintable(info.out));
        for (int page = 1; page <= pages; ++page) {
            const io::RgbaImage img = renderPage(pdf, page, pdf + QStringLiteral("-check"));
            QVERIFY2(!img.empty() && img.width > 400, qPrintable(QStringLiteral("page %1 does not render").arg(page)));
        }
    }
    void checkSnapshot(const QString& pdf, const QJsonObject& summary) {
        const QJsonObject f = figure(summary, "snapshot");
        QVERIFY2(!f.isEmpty(), "no 3D snapshot placed");
        const io::RgbaImage img = renderPage(pdf, f["page"].toInt(), pdf + "-snapshot", 100);
        const AreaStats s = areaStats(img, f);
        qInfo("snapshot area: %.2f not white, %.2f unlike the background", s.notWhite, s.notBackground);
        QVERIFY2(s.notWhite > 0.95, "the snapshot's area is blank");
        QVERIFY2(s.notBackground > 0.05 && s.notBackground < 0.95, "no mesh on the snapshot");
    }

private slots:
    void initTestCase() {
        QVERIFY(tmp_.isValid());
        for (const char* tool : {"pdftoppm", "pdftotext", "pdfinfo"})
            QVERIFY2(!QStandardPaths::findExecutable(tool).isEmpty(),
                     "poppler-utils is missing: apt-get install poppler-utils (packaging/debian-packages.txt)");
    }

    void footReport() {
        const QString session = simulatedVisit(tmp_, "foot-rgbd");
        const QString pdf = tmp_.filePath("foot.pdf");
        QElapsedTimer t;
        t.start();
        const Run r = cli({"report", session, "--out", pdf, "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        qInfo() << "foot report:" << t.elapsed() << "ms";
        const QJsonObject summary = QJsonDocument::fromJson(r.out.toUtf8()).object();
        checkPages(pdf, summary);
        checkSnapshot(pdf, summary);
        const QString text = pdfText(pdf);
        const QJsonObject m = readJson(session + "/results/measurements.json");
        QVERIFY(m["left"].isObject() && m["right"].isObject());
        for (const auto& d : measurement::footMeasurementDefinitions()) {
            QVERIFY2(text.contains(d.name), qPrintable(d.name));
            QVERIFY2(text.contains(d.definition.left(40)), qPrintable(d.definition));
            for (const char* foot : {"left", "right"}) {
                const QString v = measurement::formatMeasurementValue(m[foot].toObject()[d.key].toDouble(), d);
                QVERIFY2(text.contains(v), qPrintable(d.key + " " + foot + " " + v));
            }
        }
        QVERIFY(text.contains("Annegret Testpatientin") && text.contains("PID-4711-XY"));

        // Anonymised: the header says so, and no name or identifier is in the text or the bytes.
        const QString anon = tmp_.filePath("foot-anon.pdf");
        QCOMPARE(cli({"report", session, "--out", anon, "--anonymise"}).code, 0);
        const QString anonText = pdfText(anon);
        QVERIFY(anonText.contains("Patient: anonymous"));
        const QByteArray bytes = readWholeFile(anon);
        for (const QString id : {QStringLiteral("Testpatientin"), QStringLiteral("PID-4711-XY"),
                                 QStringLiteral("VIS-0042-QZ"), QStringLiteral("1950-01-02"),
                                 readJson(session + "/session.json")["session_id"].toString()}) {
            QVERIFY2(!anonText.contains(id), qPrintable(id));
            QVERIFY2(!bytes.contains(id.toUtf8()), qPrintable(id));
        }
        // An existing file is kept.
        const Run again = cli({"report", session, "--out", pdf});
        QCOMPARE(again.code, 1);
        QVERIFY2(again.err.contains("exists and is kept"), qPrintable(again.err));
    }

    void woundReportWithFollowUp() {
        const QString session = simulatedVisit(tmp_, "wound");
        const QString series = tmp_.filePath("area.json");
        writeFileAtomically(series, QJsonDocument(QJsonObject{
            {"label", "Wound area"}, {"unit", "cm2"},
            {"points", QJsonArray{QJsonObject{{"date", "2026-11-03"}, {"value", 9.5}},
                                  QJsonObject{{"date", "2026-11-17"}, {"value", 7.25}},
                                  QJsonObject{{"date", "2026-12-01"}, {"value", 5.7}}}}}).toJson());
        const QString pdf = tmp_.filePath("wound.pdf");
        QElapsedTimer t;
        t.start();
        const Run r = cli({"report", session, "--out", pdf, "--follow-up", series, "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        qInfo() << "wound report:" << t.elapsed() << "ms";
        const QJsonObject summary = QJsonDocument::fromJson(r.out.toUtf8()).object();
        checkPages(pdf, summary);
        checkSnapshot(pdf, summary);
        for (const char* what : {"photo", "tissue", "follow-up"}) {
            const QJsonObject f = figure(summary, what);
            QVERIFY2(!f.isEmpty(), what);
            const AreaStats s = areaStats(renderPage(pdf, f["page"].toInt(), pdf + "-" + what, 100), f);
            qInfo("%s area: %.3f not white, %.3f coloured", what, s.notWhite, s.notGrey);
            QVERIFY2(s.notWhite > (QByteArray(what) == "follow-up" ? 0.005 : 0.9), what);
            QVERIFY2(s.notGrey > 0.002, what);  // outline, tissue colours, the blue curve
        }
        // The tissue map is drawn in the tissue-class table's colours: granulation, most of the
        // simulated wound bed, shows in its red (the map's background is the photo in grey).
        {
            const QJsonObject f = figure(summary, "tissue");
            const segmentation::TissueClassInfo* red =
                segmentation::tissueClassInfo(segmentation::TissueClass::Granulation);
            QVERIFY(red);
            const double share = shareNear(renderPage(pdf, f["page"].toInt(), pdf + "-tissue-colour", 100), f,
                                           red->r, red->g, red->b);
            qInfo("tissue map: %.3f of its area in the granulation colour", share);
            QVERIFY2(share > 0.01, qPrintable(QString::number(share)));
        }
        const QString text = pdfText(pdf);
        const QJsonObject w = readJson(session + "/results/wound.json");
        QCOMPARE(w["scale_source"].toString(), QString("marker"));
        for (const auto& d : measurement::woundMeasurementDefinitions()) {
            QVERIFY2(text.contains(d.name), qPrintable(d.name));
            const QString v = measurement::formatMeasurementValue(w[d.key].toDouble(), d);
            QVERIFY2(text.contains(v), qPrintable(d.key + " " + v));
        }
        QVERIFY(text.contains("LOINC 89260-4"));
        QVERIFY(text.contains("Follow-up: Wound area (cm2)") && text.contains("2026-11-17") && text.contains("-40.0 %"));
        QVERIFY(text.contains("Wound Bed Preparation tissue score"));

        // The same visit's standard exports: FHIR with the LOINC codes and the values of
        // wound.json, and the full-size photo as DICOM accepted by dciodvfy.
        const QString fhir = tmp_.filePath("wound.fhir.json"), dcm = tmp_.filePath("wound.dcm");
        Run e = cli({"export", "fhir", session, "--out", fhir});
        QVERIFY2(e.code == 0, qPrintable(e.err));
        QMap<QString, double> byLoinc;
        for (const auto& entry : readJson(fhir)["entry"].toArray()) {
            const QJsonObject o = entry.toObject()["resource"].toObject();
            const QJsonObject coding = o["code"].toObject()["coding"].toArray()[0].toObject();
            if (coding["system"].toString() == "http://loinc.org")
                byLoinc[coding["code"].toString()] = o["valueQuantity"].toObject()["value"].toDouble();
        }
        QCOMPARE(byLoinc.value("89260-4"), w["area_cm2"].toDouble());
        QCOMPARE(byLoinc.value("39126-8"), w["length_mm"].toDouble());
        QCOMPARE(byLoinc.value("39125-0"), w["width_mm"].toDouble());
        QCOMPARE(byLoinc.value("39127-6"), w["max_depth_mm"].toDouble());
        t.restart();
        e = cli({"export", "dicom", session, "--out", dcm});
        QVERIFY2(e.code == 0, qPrintable(e.err));
        qInfo() << "DICOM export of the 1600 x 1200 photo:" << t.elapsed() << "ms," << QFileInfo(dcm).size() << "bytes";
        const Run v = run(QStandardPaths::findExecutable("dciodvfy"), {dcm});
        QVERIFY2(!(v.out + v.err).contains("Error"), qPrintable(v.out + v.err));
    }
};

QTEST_GUILESS_MAIN(TestReport)
#include "test_report.moc"
