// The Records page's cosmetics (issue #6, seen on the README's records screenshot), on a SQLite
// file whose three wound visits are recorded directly (no pipeline run): the chart's point
// labels and the follow-up table read at the measurement panel's precision (area cm2 with 2
// decimals, depth mm with 1, volume cm3 with 2), every header of the follow-up table is wide
// enough for its text in English, French, Italian and Chinese, and the status bar's rig
// calibration ("No calibration saved for this rig") is not shown beside the Records page.
#include <QDockWidget>
#include <QHeaderView>
#include <QLabel>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QStyle>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QScrollArea>
#include <QtTest>

#include "FollowUpChart.h"
#include "GuiTestMain.h"
#include "MainWindow.h"
#include "Translations.h"
#include "records/RecordsDb.h"
#include "records/RecordsPage.h"

using namespace pedis;

namespace {

/// The headers of `t` whose section is narrower than their text (with the style's margins).
QStringList cutHeaders(QTableWidget* t) {
    QHeaderView* h = t->horizontalHeader();
    const int margin = h->style()->pixelMetric(QStyle::PM_HeaderMargin, nullptr, h);
    QStringList cut;
    for (int c = 0; c < t->columnCount(); ++c) {
        const QString text = t->horizontalHeaderItem(c)->text();
        const int needed = h->fontMetrics().horizontalAdvance(text) + 2 * margin;
        if (h->sectionSize(c) < needed)
            cut << QStringLiteral("'%1' (%2 px of %3)")
                       .arg(text)
                       .arg(h->sectionSize(c))
                       .arg(needed);
    }
    return cut;
}

}  // namespace

class TestRecordsViewGui : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    QString db_;

  private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("pedis-test");
        QCoreApplication::setApplicationName("pedis-test-records-view");
        QSettings().clear();
        app::installTranslations("en");
        QVERIFY(tmp_.isValid());
        db_ = tmp_.filePath("records.sqlite");
        // The screenshot's patient: three wound visits four weeks apart, values with every digit
        // the pipeline gives (mm2, mm, mm3 as stored).
        records::RecordsDb db(records::ConnectionSettings::sqlite(db_));
        const records::Patient p = db.addPatient({"MRN-1001", "Doe", "Jane", "1950-03-04", "F"});
        const struct {
            QDate date;
            double area_mm2, depth_mm, volume_mm3;
        } visits[] = {{QDate(2026, 1, 5), 1030.61, 4.2634, 1523.77},
                      {QDate(2026, 2, 2), 717.668, 3.04, 1003.2},
                      {QDate(2026, 3, 2), 374.344, 2.0, 498.5}};
        for (const auto& v : visits) {
            const records::Visit visit = db.addVisit(p.id, v.date);
            records::Scan scan;
            scan.kind = "wound";
            scan.site = "left shin";
            scan.sessionFolder = tmp_.filePath(v.date.toString(Qt::ISODate));
            scan.measurements = {{"", "wound_area_mm2", v.area_mm2, "mm2"},
                                 {"", "wound_depth_mm", v.depth_mm, "mm"},
                                 {"", "wound_volume_mm3", v.volume_mm3, "mm3"}};
            db.addScan(visit.id, scan);
        }
    }
    void cleanupTestCase() {
        app::installTranslations("en");
        QSettings().clear();
    }

    // Issue #6: "10.3061", "7.17668", "3.74344" above the points.
    void valuesAtThePanelsPrecision() {
        app::RecordsPage page;
        QCOMPARE(page.connectTo(records::ConnectionSettings::sqlite(db_)), QString());
        QVERIFY(page.selectPatient("MRN-1001"));
        page.resize(1000, 700);
        page.show();
        QVERIFY(QTest::qWaitForWindowExposed(&page));
        const struct {
            const char* metric;
            QStringList labels;
        } expected[] = {{"wound_area_mm2", {"10.31", "7.18", "3.74"}},
                        {"wound_depth_mm", {"4.3", "3.0", "2.0"}},
                        {"wound_volume_mm3", {"1.52", "1.00", "0.50"}}};
        for (const auto& e : expected) {
            page.setMetric(e.metric);
            QCOMPARE(page.chart()->pointLabels(), e.labels);
            QTableWidget* t = page.seriesTable();
            QCOMPARE(t->rowCount(), 3);
            for (int r = 0; r < 3; ++r) QCOMPARE(t->item(r, 3)->text(), e.labels[r]);
            // Percentages with one decimal; nothing under the chart with more than two.
            QCOMPARE(t->item(1, 4)->text().section('.', 1).size(), 1);
            QVERIFY2(!page.chart()->summary().contains(QRegularExpression("\\d\\.\\d{3}")),
                     qPrintable(page.chart()->summary()));
        }
    }

    // Issue #6: "rom previous [%" in the screenshot (1200 x 800 window, the page in its dock).
    void followUpHeadersReadable_data() {
        QTest::addColumn<QString>("language");
        for (const char* l : {"en", "fr", "it", "zh_CN"}) QTest::newRow(l) << QString(l);
    }
    void cleanup() { app::installTranslations("en"); }  // also after a failed row

    void followUpHeadersReadable() {
        QFETCH(QString, language);
        app::installTranslations(language);
        app::MainWindow w;
        w.resize(1200, 800);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        app::RecordsPage* page = w.records();
        QCOMPARE(page->connectTo(records::ConnectionSettings::sqlite(db_)), QString());
        QVERIFY(page->selectPatient("MRN-1001"));
        auto* dock = w.findChild<QDockWidget*>("recordsDock");
        dock->show();  // a tab beside the measurement tables, not shown at first start
        dock->raise();
        page->setMetric("wound_area_mm2");
        // The page scrolls inside its dock (it must fit a 1366x768 screen): scroll to the table.
        for (QWidget* p = page->seriesTable()->parentWidget(); p; p = p->parentWidget())
            if (auto* area = qobject_cast<QScrollArea*>(p)) area->ensureWidgetVisible(page->seriesTable());
        QTRY_VERIFY(!page->seriesTable()->visibleRegion().isEmpty());
        QTest::qWait(50);  // the header's layout
        const QStringList cut = cutHeaders(page->seriesTable());
        QVERIFY2(cut.isEmpty(), qPrintable(language + ": " + cut.join(", ")));
        app::installTranslations("en");
    }

    // Issue #6: the foot rig's "No calibration saved" in the status bar beside the records.
    void noRigCalibrationBesideTheRecords() {
        app::MainWindow w;
        w.resize(1200, 800);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QCOMPARE(w.records()->connectTo(records::ConnectionSettings::sqlite(db_)), QString());
        auto* label = w.findChild<QLabel*>("lastCalibration");
        QVERIFY(label);
        w.setWorkflow("foot");
        QVERIFY2(label->isVisible() && label->text().contains("No calibration saved"),
                 qPrintable(label->text()));
        // (A tabbed dock behind another stays isVisible(): its visibilityChanged tells.)
        auto* records = w.findChild<QDockWidget*>("recordsDock");
        QSignalSpy shown(records, &QDockWidget::visibilityChanged);
        records->raise();
        QTRY_VERIFY(!shown.isEmpty() && shown.last().first().toBool());
        QVERIFY2(!label->isVisible(), qPrintable(label->text()));
        // A workflow chosen meanwhile keeps it hidden while the records are on screen.
        w.setWorkflow("wound");
        QVERIFY(!label->isVisible());
        w.setWorkflow("foot");
        QVERIFY(!label->isVisible());
        // Floated, the records leave the workspace beside them: the calibration shows; docked
        // again (and on screen), it hides.
        records->setFloating(true);
        QTRY_VERIFY(label->isVisible());
        records->setFloating(false);
        records->raise();
        QTRY_VERIFY(!label->isVisible());
        // Back to the measurements: the rig's calibration again.
        w.findChild<QDockWidget*>("measurementsDock")->raise();
        QTRY_VERIFY(!shown.last().first().toBool());
        QVERIFY(label->isVisible() && label->text().contains("No calibration saved"));
    }
};

PEDIS_VTK_GUI_TEST_MAIN(TestRecordsViewGui)
#include "test_records_view_gui.moc"
