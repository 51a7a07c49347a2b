// pedis-cli export on hand-made visits with known values: measurements CSV/JSON, wound FHIR
// Observations with their LOINC codes, the wound photo as DICOM (dciodvfy, read back with
// DCMTK, same pixels), meshes, --anonymise (no name or identifier in any output byte) and
// existing files kept.
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "TestMeshes.h"
#include "core/AtomicFile.h"
#include "io/Images.h"
#include "io/MeshIO.h"
#include "io/export/DicomExport.h"
#include "io/export/Exports.h"

using namespace pedis;

namespace {

struct Run {
    int code;
    QString out, err;
};

Run run(const QString& program, const QStringList& args) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove("DISPLAY");
    p.setProcessEnvironment(env);
    p.start(program, args);
    if (!p.waitForFinished(120000)) return {-1, {}, "timeout"};
    return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
}
Run cli(const QStringList& args) { return run(PEDIS_CLI, args); }

// Names and identifiers of the hand-made patient: none may appear in an anonymised export.
const QStringList kIdentifiers{"Testpatientin", "Annegret", "PID-4711-XY", "VIS-0042-QZ", "19500102",
                               "1950-01-02", "b0b5e55f-1d2c-4f8e-9a1b-5e55105e5510"};

void writeJson(const QString& path, const QJsonObject& o) {
    QDir().mkpath(QFileInfo(path).absolutePath());
    writeFileAtomically(path, QJsonDocument(o).toJson());
}

QJsonObject sessionJson(const QString& kind) {
    return {{"schema_version", 1},
            {"session_id", "b0b5e55f-1d2c-4f8e-9a1b-5e55105e5510"},
            {"kind", kind},
            {"patient_id", "PID-4711-XY"},
            {"visit_id", "VIS-0042-QZ"},
            {"patient", QJsonObject{{"name", "Annegret Testpatientin"}, {"birth_date", "1950-01-02"}, {"sex", "F"}}},
            {"visit", QJsonObject{{"date", "2026-12-01"}}},
            {"capture", QJsonObject{{"photos", QJsonArray{QJsonObject{{"file", "photos/photo_1.png"}},
                                                          QJsonObject{{"file", "photos/photo_2.png"}}}}}}};
}

/// A wound visit: a 96 x 64 photo (a red disc on skin), its outline mask, wound.json, a mesh.
void makeWoundSession(const QString& dir) {
    writeJson(dir + "/session.json", sessionJson("wound"));
    io::GrayImage photo{96, 64, 3, {}}, mask{96, 64, 1, {}};
    photo.pixels.resize(96 * 64 * 3);
    mask.pixels.resize(96 * 64);
    for (int v = 0; v < 64; ++v)
        for (int u = 0; u < 96; ++u) {
            const bool in = (u - 48) * (u - 48) + (v - 32) * (v - 32) < 15 * 15;
            const std::uint8_t rgb[3] = {std::uint8_t(in ? 176 : 225), std::uint8_t(in ? 60 : 180 + u % 7),
                                         std::uint8_t(in ? 54 : 160 + v % 5)};
            for (int c = 0; c < 3; ++c) photo.at(u, v, c) = rgb[c];
            mask.at(u, v) = in ? 255 : 0;
        }
    QDir().mkpath(dir + "/photos");
    QDir().mkpath(dir + "/masks");
    io::writePng(dir + "/photos/photo_1.png", photo);
    io::writePng(dir + "/photos/photo_2.png", photo);
    io::writePng(dir + "/masks/photo_1_outline.png", mask);
    writeJson(dir + "/results/wound.json",
              QJsonObject{{"scale_source", "marker"}, {"area_cm2", 7.0686}, {"perimeter_mm", 94.25},
                          {"length_mm", 30.5}, {"width_mm", 29.75}, {"max_depth_mm", 4.125},
                          {"volume_cm3", 1.6875}, {"lw_cm2", 9.07375}, {"kundin_area_cm2", 7.1265}});
    geometry::TriangleMesh m = test::sphere(15.f, {0, 0, 200});
    m.frame = "camera_1";
    io::writeMesh(m, dir + "/results/wound_mesh.ply");
}

void makeFootSession(const QString& dir) {
    writeJson(dir + "/session.json", sessionJson("foot-rgbd"));
    const QJsonObject left{{"foot_length", 251.25}, {"foot_width", 98.5}, {"ball_girth", 241.0},
                           {"instep_girth", 250.75}, {"short_heel_girth", 320.5},
                           {"metatarsus_height", 34.25}, {"tarsus_height", 60.5}, {"talus_height", 75.0}};
    QJsonObject right = left;
    right["foot_length"] = 252.0;
    writeJson(dir + "/results/measurements.json", QJsonObject{{"units", "mm"}, {"left", left}, {"right", right}});
    io::writeMesh(test::box(100, 60, 250), dir + "/results/left.ply");
    io::writeMesh(test::box(100, 60, 252), dir + "/results/right.ply");
}

QString leakedIn(const QString& path) {
    const QByteArray bytes = readWholeFile(path);
    for (const QString& id : kIdentifiers)
        if (bytes.contains(id.toUtf8())) return id;
    return {};
}

}  // namespace

class TestExports : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    QString wound_, foot_;

private slots:
    void initTestCase() {
        QVERIFY(tmp_.isValid());
        wound_ = tmp_.filePath("wound-visit");
        foot_ = tmp_.filePath("foot-visit");
        makeWoundSession(wound_);
        makeFootSession(foot_);
    }

    void measurementsCsvAndJson() {
        const QString csv = tmp_.filePath("foot.csv"), json = tmp_.filePath("foot.json");
        Run r = cli({"export", "measurements", foot_, "--out", csv});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QStringList lines = QString::fromUtf8(readWholeFile(csv)).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(lines.first(), QString("patient_id,visit_id,group,key,name,value,unit"));
        QCOMPARE(lines.size(), 1 + 16);
        QVERIFY(lines.contains("PID-4711-XY,VIS-0042-QZ,left,foot_length,Foot length,251.25,mm"));
        QVERIFY(lines.contains("PID-4711-XY,VIS-0042-QZ,right,foot_length,Foot length,252,mm"));
        r = cli({"export", "measurements", foot_, "--out", json});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject j = QJsonDocument::fromJson(readWholeFile(json)).object();
        QCOMPARE(j["patient_id"].toString(), QString("PID-4711-XY"));
        const QJsonArray rows = j["measurements"].toArray();
        QCOMPARE(rows.size(), 16);
        QCOMPARE(rows[2].toObject()["key"].toString(), QString("ball_girth"));
        QCOMPARE(rows[2].toObject()["value"].toDouble(), 241.0);
        QVERIFY(rows[2].toObject()["definition"].toString().contains("metatarsal"));
    }

    void reviewedFootExportsTheClinicianValues() {
        // A foot the clinician reviewed (workflows/Results: "reported" beside the computed
        // values): the exports, the report and the records take the reported values.
        const QString dir = tmp_.filePath("reviewed-visit");
        makeFootSession(dir);
        QJsonObject m = QJsonDocument::fromJson(readWholeFile(dir + "/results/measurements.json")).object();
        QJsonObject left = m["left"].toObject();
        left["reported"] = QJsonObject{{"ball_girth", 244.5}};
        left["overrides"] = QJsonObject{{"ball_girth", 244.5}};
        m["left"] = left;
        writeJson(dir + "/results/measurements.json", m);
        const QString csv = tmp_.filePath("reviewed.csv");
        const Run r = cli({"export", "measurements", dir, "--out", csv});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QStringList lines = QString::fromUtf8(readWholeFile(csv)).split('\n', Qt::SkipEmptyParts);
        QVERIFY(lines.contains("PID-4711-XY,VIS-0042-QZ,left,ball_girth,Ball girth,244.5,mm"));
        QVERIFY(lines.contains("PID-4711-XY,VIS-0042-QZ,right,ball_girth,Ball girth,241,mm"));
    }

    void flaggedFootSaysSoInTheExport() {
        // A result written with plausibility flags (issue 19 part 6): the export's notes (and
        // the report's, which prints the same SessionRecord notes) carry each message.
        const QString dir = tmp_.filePath("flagged-visit");
        makeFootSession(dir);
        QJsonObject m = QJsonDocument::fromJson(readWholeFile(dir + "/results/measurements.json")).object();
        const QString message = "The left and right foot lengths differ by 13.0 mm (more than 8.0 mm)";
        m["quality"] = QJsonObject{{"ok", false},
                                   {"flags", QJsonArray{QJsonObject{{"code", "length_asymmetry"},
                                                                    {"severity", "warning"},
                                                                    {"foot", "both"},
                                                                    {"value", 13.0},
                                                                    {"limit", 8.0},
                                                                    {"message", message}}}}};
        writeJson(dir + "/results/measurements.json", m);
        const QString json = tmp_.filePath("flagged.json");
        const Run r = cli({"export", "measurements", dir, "--out", json});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonArray notes = QJsonDocument::fromJson(readWholeFile(json)).object()["notes"].toArray();
        QCOMPARE(notes.size(), 1);
        QCOMPARE(notes[0].toString(), "Plausibility warning: " + message);
        // A clean result has no such note.
        const Run clean = cli({"export", "measurements", foot_, "--out", tmp_.filePath("clean.json")});
        QVERIFY2(clean.code == 0, qPrintable(clean.err));
        QVERIFY(!QJsonDocument::fromJson(readWholeFile(tmp_.filePath("clean.json"))).object().contains("notes"));
    }

    void fhirCarriesLoincCodes() {
        const QString out = tmp_.filePath("wound.fhir.json");
        const Run r = cli({"export", "fhir", wound_, "--out", out});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject bundle = QJsonDocument::fromJson(readWholeFile(out)).object();
        QCOMPARE(bundle["resourceType"].toString(), QString("Bundle"));
        QMap<QString, double> byLoinc;
        for (const auto& e : bundle["entry"].toArray()) {
            const QJsonObject o = e.toObject()["resource"].toObject();
            QCOMPARE(o["resourceType"].toString(), QString("Observation"));
            QCOMPARE(o["status"].toString(), QString("final"));
            QCOMPARE(o["subject"].toObject()["identifier"].toObject()["value"].toString(), QString("PID-4711-XY"));
            QCOMPARE(o["effectiveDateTime"].toString(), QString("2026-12-01"));
            const QJsonObject coding = o["code"].toObject()["coding"].toArray()[0].toObject();
            const QJsonObject q = o["valueQuantity"].toObject();
            QCOMPARE(q["system"].toString(), QString("http://unitsofmeasure.org"));
            if (coding["system"].toString() == "http://loinc.org") byLoinc[coding["code"].toString()] = q["value"].toDouble();
            QVERIFY(e.toObject()["fullUrl"].toString().startsWith("urn:uuid:"));
        }
        QCOMPARE(byLoinc.size(), 4);
        QCOMPARE(byLoinc.value("39126-8"), 30.5);   // length, mm
        QCOMPARE(byLoinc.value("39125-0"), 29.75);  // width, mm
        QCOMPARE(byLoinc.value("39127-6"), 4.125);  // depth, mm
        QCOMPARE(byLoinc.value("89260-4"), 7.0686); // area, cm2
        // A foot session has no wound Observations: a clear refusal.
        const Run foot = cli({"export", "fhir", foot_, "--out", tmp_.filePath("foot.fhir.json")});
        QCOMPARE(foot.code, 1);
        QVERIFY2(foot.err.contains("wound sessions"), qPrintable(foot.err));
    }

    void dicomPassesDciodvfyAndReadsBack() {
        const QString out = tmp_.filePath("wound.dcm");
        const Run r = cli({"export", "dicom", wound_, "--out", out});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QString dciodvfy = QStandardPaths::findExecutable("dciodvfy");
        QVERIFY2(!dciodvfy.isEmpty(), "dciodvfy is missing: apt-get install dicom3tools (packaging/debian-packages.txt)");
        const Run v = run(dciodvfy, {out});
        const QString report = v.out + v.err;
        QVERIFY2(!report.contains("Error"), qPrintable(report));
        QVERIFY2(report.contains("VLPhotographicImage") || report.contains("VL Photographic"), qPrintable(report));
        const exports::DicomPhotoSummary s = exports::readDicomPhoto(out);
        QCOMPARE(s.sopClassUid, QString("1.2.840.10008.5.1.4.1.1.77.1.4"));
        QCOMPARE(s.modality, QString("XC"));
        QCOMPARE(s.patientName, QString("Testpatientin^Annegret"));
        QCOMPARE(s.patientId, QString("PID-4711-XY"));
        QCOMPARE(s.rows, 64);
        QCOMPARE(s.columns, 96);
        QCOMPARE(s.samplesPerPixel, 3);
        QCOMPARE(s.photometric, QString("RGB"));
        const io::RgbImage photo = io::readRgbImage(wound_ + "/photos/photo_1.png");
        QCOMPARE(s.pixels, QByteArray(reinterpret_cast<const char*>(photo.pixels.data()), qsizetype(photo.pixels.size())));
        // Deterministic: the same session gives the same bytes (UIDs from the session id).
        const QString again = tmp_.filePath("wound-again.dcm");
        QCOMPARE(cli({"export", "dicom", wound_, "--out", again}).code, 0);
        QCOMPARE(readWholeFile(again), readWholeFile(out));
    }

    void meshesInEachFormat() {
        for (const QString f : {QStringLiteral("stl"), QStringLiteral("ply"), QStringLiteral("obj")}) {
            const QString dir = tmp_.filePath("meshes-" + f);
            const Run r = cli({"export", "mesh", foot_, "--format", f, "--out", dir});
            QVERIFY2(r.code == 0, qPrintable(r.err));
            const geometry::TriangleMesh m = io::readMesh(dir + "/right." + f);
            const geometry::Bounds b = geometry::boundsOf(m.vertices_mm);
            QVERIFY2(std::abs(b.size_mm().z() - 252.f) < 1e-3f, qPrintable(QString::number(b.size_mm().z())));  // mm kept
            QVERIFY(QFileInfo::exists(dir + "/left." + f));
        }
        QCOMPARE(cli({"export", "mesh", foot_, "--format", "3ds", "--out", tmp_.filePath("x")}).code, 1);
    }

    void anonymiseLeavesNoIdentifier() {
        const QString dir = tmp_.filePath("anon");
        QDir().mkpath(dir);
        struct Case { QStringList args; QString file; };
        const QList<Case> cases{
            {{"export", "measurements", wound_, "--out", dir + "/w.csv"}, dir + "/w.csv"},
            {{"export", "measurements", foot_, "--out", dir + "/f.json"}, dir + "/f.json"},
            {{"export", "fhir", wound_, "--out", dir + "/w.fhir.json"}, dir + "/w.fhir.json"},
            {{"export", "dicom", wound_, "--out", dir + "/w.dcm"}, dir + "/w.dcm"},
            {{"export", "mesh", foot_, "--format", "obj", "--out", dir + "/m"}, dir + "/m/left.obj"},
            {{"export", "mesh", wound_, "--format", "ply", "--out", dir + "/m"}, dir + "/m/wound_mesh.ply"},
        };
        for (const Case& c : cases) {
            // Without --anonymise the identifiers are there (the check can fail) ...
            const QString plain = QFileInfo(c.file).absolutePath() + "/plain-" + QFileInfo(c.file).fileName();
            QStringList args = c.args;
            if (c.args[1] != "mesh") {
                args[args.indexOf("--out") + 1] = plain;
                QVERIFY2(cli(args).code == 0, qPrintable(args.join(' ')));
                QVERIFY2(!leakedIn(plain).isEmpty(), qPrintable(plain));
            }
            // ... and with it none is, in any byte.
            const Run r = cli(c.args + QStringList{"--anonymise"});
            QVERIFY2(r.code == 0, qPrintable(r.err));
            QVERIFY2(leakedIn(c.file).isEmpty(), qPrintable(c.file + ": " + leakedIn(c.file)));
        }
        const exports::DicomPhotoSummary s = exports::readDicomPhoto(dir + "/w.dcm");
        QCOMPARE(s.patientName, QString());
        QCOMPARE(s.patientIdentityRemoved, QString("YES"));
        const Run v = run(QStandardPaths::findExecutable("dciodvfy"), {dir + "/w.dcm"});
        QVERIFY2(!(v.out + v.err).contains("Error"), qPrintable(v.out + v.err));
    }

    void existingFilesAreKept() {
        const QString out = tmp_.filePath("kept.csv");
        writeFileAtomically(out, "mine\n");
        const Run r = cli({"export", "measurements", foot_, "--out", out});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("exists and is kept"), qPrintable(r.err));
        QCOMPARE(readWholeFile(out), QByteArray("mine\n"));
        QCOMPARE(cli({"export", "measurements", foot_, "--out", out, "--overwrite"}).code, 0);
        QVERIFY(readWholeFile(out).startsWith("patient_id"));
    }

    void badInputSaysWhatToDo() {
        Run r = cli({"export", "fhir", tmp_.filePath("nowhere"), "--out", tmp_.filePath("x.json")});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("not a session folder"), qPrintable(r.err));
        const QString empty = tmp_.filePath("no-results");
        writeJson(empty + "/session.json", sessionJson("wound"));
        r = cli({"export", "fhir", empty, "--out", tmp_.filePath("x.json")});
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("holds no results") && r.err.contains("pedis-cli run"), qPrintable(r.err));
        QCOMPARE(cli({"export", "nonsense", foot_, "--out", "x"}).code, 2);
    }
};

QTEST_GUILESS_MAIN(TestExports)
#include "test_exports.moc"
