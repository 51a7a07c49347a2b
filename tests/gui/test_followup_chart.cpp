// FollowUpChart under Xvfb: the series' points in display units, the axes covering them, the
// 4-week reduction under the chart, and an empty series.
#include <QChart>
#include <QGraphicsSimpleTextItem>
#include <QLineSeries>
#include <QRegularExpression>
#include <QValueAxis>
#include <QtTest>
#include <cmath>

#include "FollowUpChart.h"

using namespace pedis;

namespace {
/// A wound-area series (stored in mm2) of visits (day after 2026-01-05, value).
records::Series areaSeries(const QList<std::pair<int, double>>& plan) {
    records::Series s;
    s.metric = "wound_area_mm2";
    s.unit = "mm2";
    int n = 0;
    for (const auto& [day, v] : plan) {
        records::SeriesPoint p;
        p.visitNumber = ++n;
        p.visitId = QString::number(n);
        p.date = QDate(2026, 1, 5).addDays(day);
        p.value = v;
        s.points << p;
    }
    return records::makeSeries(s);
}
}  // namespace

class TestFollowUpChart : public QObject {
    Q_OBJECT
  private slots:
    void showsASeries() {
        const records::Series s = areaSeries({{0, 2000}, {14, 1600}, {27, 1100}, {56, 300}});
        widgets::FollowUpChart chart;
        chart.resize(640, 420);
        chart.setSeries(s);
        chart.show();
        QVERIFY(QTest::qWaitForWindowExposed(&chart));
        QCOMPARE(chart.line()->count(), 4);
        QCOMPARE(chart.line()->at(2), QPointF(27, 11.0));  // cm2
        auto* y = qobject_cast<QValueAxis*>(chart.chart()->axes(Qt::Vertical).first());
        auto* x = qobject_cast<QValueAxis*>(chart.chart()->axes(Qt::Horizontal).first());
        QVERIFY(y->min() <= 3.0 && y->max() >= 20.0);
        QVERIFY(x->min() <= 0 && x->max() >= 56);
        // Whole weeks on the x axis; y ticks at 1, 2 or 5 times a power of ten.
        const double xStep = (x->max() - x->min()) / (x->tickCount() - 1);
        QVERIFY2(x->min() == 0 && std::fmod(xStep, 7.0) == 0 && x->max() > 56,
                 qPrintable(
                     QString("x %1-%2, %3 ticks").arg(x->min()).arg(x->max()).arg(x->tickCount())));
        const double yStep = (y->max() - y->min()) / (y->tickCount() - 1);
        const double mantissa = yStep / std::pow(10.0, std::floor(std::log10(yStep)));
        QVERIFY2(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
                     std::abs(mantissa - 5) < 1e-9 || std::abs(mantissa - 10) < 1e-9,
                 qPrintable(
                     QString("y %1-%2, %3 ticks").arg(y->min()).arg(y->max()).arg(y->tickCount())));
        QVERIFY(std::abs(std::round(y->min() / yStep) * yStep - y->min()) < 1e-9 * yStep);
        // The name as read, with the display unit: never the stored key's mm2 beside cm2 values.
        QCOMPARE(y->titleText(), QStringLiteral("wound area [cm²]"));
        QCOMPARE(chart.chart()->title(), QStringLiteral("wound area"));
        chart.setSeries(s, "Wound area");
        QCOMPARE(y->titleText(), QStringLiteral("Wound area [cm²]"));
        QVERIFY2(chart.summary().contains("45.0 %") && chart.summary().contains("day 27"),
                 qPrintable(chart.summary()));
        QVERIFY2(chart.summary().contains("-85.0 %"), qPrintable(chart.summary()));  // 20 -> 3 cm2
        // Something was drawn: the grabbed image is not one flat colour.
        const QImage img = chart.grab().toImage();
        QSet<QRgb> colours;
        for (int yy = 0; yy < img.height(); yy += 7)
            for (int xx = 0; xx < img.width(); xx += 7) colours.insert(img.pixel(xx, yy));
        QVERIFY(colours.size() > 3);
    }

    // The points' labels read as the measurement panel's values (issue #6: "10.3061"): area in
    // cm2 with 2 decimals, depth in mm with 1; drawn above their points, Qt's own labels off.
    void pointLabelsAtDisplayPrecision() {
        records::Series s = areaSeries({{0, 1030.61}, {28, 717.668}, {56, 374.344}});
        widgets::FollowUpChart chart;
        chart.resize(640, 420);
        chart.setSeries(s, "Wound area", 2);
        chart.show();
        QVERIFY(QTest::qWaitForWindowExposed(&chart));
        QVERIFY(!chart.line()->pointLabelsVisible());
        QCOMPARE(chart.pointLabels(), QStringList({"10.31", "7.18", "3.74"}));
        QVERIFY2(chart.summary().contains("last: 3.74 cm²"), qPrintable(chart.summary()));
        const QRegularExpression moreThanTwo(QStringLiteral("\\.\\d{3}"));
        QVERIFY(!chart.summary().contains(moreThanTwo));
        // Each label sits just above its point, inside the chart.
        const auto labels = chart.chart()->childItems();
        int placed = 0;
        for (QGraphicsItem* item : labels) {
            auto* text = dynamic_cast<QGraphicsSimpleTextItem*>(item);
            if (!text) continue;
            const int i = int(chart.pointLabels().indexOf(text->text()));
            QVERIFY(i >= 0);
            const QPointF at = chart.chart()->mapToPosition(chart.line()->at(i), chart.line());
            const QRectF box = text->mapRectToParent(text->boundingRect());
            // Above the point and over it, inside the plot area: day 0's label stays clear of the
            // y axis' tick labels.
            const QRectF plot = chart.chart()->plotArea();
            QVERIFY2(box.bottom() <= at.y() && box.bottom() > at.y() - 20 && box.left() <= at.x() &&
                         box.right() >= at.x() && box.left() >= plot.left() - 0.5 &&
                         box.right() <= plot.right() + 0.5,
                     qPrintable(QStringLiteral("label %1 at %2,%3; point at %4,%5")
                                    .arg(text->text())
                                    .arg(box.center().x())
                                    .arg(box.bottom())
                                    .arg(at.x())
                                    .arg(at.y())));
            QVERIFY(chart.chart()->rect().contains(box));
            ++placed;
        }
        QCOMPARE(placed, 3);
        // Depth in mm: one decimal; a new series replaces the labels.
        s.metric = "wound_depth_mm";
        s.unit = "mm";
        s.points[0].value = 4.2634;
        s.points[1].value = 3.04;
        s.points[2].value = 2.0;
        chart.setSeries(s, "Wound depth", 1);
        QCOMPARE(chart.pointLabels(), QStringList({"4.3", "3.0", "2.0"}));
        chart.setSeries({});
        QVERIFY(chart.pointLabels().isEmpty());
    }

    void emptySeries() {
        widgets::FollowUpChart chart;
        records::Series s;
        s.metric = "foot_length_mm";
        s.unit = "mm";
        chart.setSeries(s);
        QCOMPARE(chart.line()->count(), 0);
        auto* y = qobject_cast<QValueAxis*>(chart.chart()->axes(Qt::Vertical).first());
        QCOMPARE(y->titleText(), QStringLiteral("foot length [mm]"));
        QVERIFY(chart.summary().contains("No values"));
        QCOMPARE(widgets::FollowUpChart::displayUnit("mm3").second, 0.001);
    }
};

QTEST_MAIN(TestFollowUpChart)
#include "test_followup_chart.moc"
