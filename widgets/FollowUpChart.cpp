#include "FollowUpChart.h"

#include <QChart>
#include <QChartView>
#include <QGraphicsSimpleTextItem>
#include <QLabel>
#include <QLegend>
#include <QLineSeries>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>

namespace pedis::widgets {

FollowUpChart::FollowUpChart(QWidget* parent)
    : QWidget(parent),
      view_(new QChartView(this)),
      line_(new QLineSeries),
      summary_(new QLabel(this)) {
    auto* chart = new QChart;
    chart->legend()->hide();
    chart->addSeries(line_);
    auto* x = new QValueAxis;
    auto* y = new QValueAxis;
    x->setTitleText(tr("days since the first visit"));
    x->setLabelFormat("%d");
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    line_->attachAxis(x);
    line_->attachAxis(y);
    line_->setPointsVisible(true);
    // The labels are ours (placePointLabels): Qt 6.4 formats @yPoint with every digit.
    line_->setPointLabelsVisible(false);
    connect(chart, &QChart::plotAreaChanged, this, &FollowUpChart::placePointLabels);
    view_->setChart(chart);
    view_->setRenderHint(QPainter::Antialiasing);
    summary_->setWordWrap(true);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(view_, 1);
    layout->addWidget(summary_);
    setSeries({});
}

std::pair<QString, double> FollowUpChart::displayUnit(const QString& unit) {
    if (unit == "mm2") return {QStringLiteral("cm²"), 0.01};
    if (unit == "mm3") return {QStringLiteral("cm³"), 0.001};
    return {unit, 1.0};
}

QChart* FollowUpChart::chart() const {
    return view_->chart();
}
QString FollowUpChart::summary() const {
    return summary_->text();
}

QStringList FollowUpChart::pointLabels() const {
    QStringList texts;
    for (const QGraphicsSimpleTextItem* l : labels_) texts << l->text();
    return texts;
}

void FollowUpChart::placePointLabels() {
    for (int i = 0; i < labels_.size() && i < line_->count(); ++i) {
        const QPointF at = chart()->mapToPosition(line_->at(i), line_);
        const QRectF box = labels_[i]->boundingRect();
        // Centred above the point, as Qt Charts places its own labels, but inside the plot area
        // (day 0's label crossed the y axis' tick labels).
        const QRectF plot = chart()->plotArea();
        const double left = std::clamp(at.x() - box.width() / 2, plot.left(),
                                       std::max(plot.left(), plot.right() - box.width()));
        labels_[i]->setPos(left, at.y() - box.height() - line_->markerSize() / 2);
    }
}

void FollowUpChart::setSeries(const records::Series& s, const QString& title, int decimals) {
    const auto [unit, factor] = displayUnit(s.unit);
    QString name = title;
    if (name.isEmpty()) {
        // "wound_area_mm2" -> "wound area": the axis gives the unit, in display units.
        QStringList words = s.metric.split('_', Qt::SkipEmptyParts);
        if (words.size() > 1 && words.last() == s.unit) words.removeLast();
        name = words.join(' ');
    }
    QList<QPointF> points;
    double lo = 0, hi = 1, last = 1;
    for (const records::SeriesPoint& p : s.points) {
        points << QPointF(p.day, p.value * factor);
        lo = points.size() == 1 ? p.value * factor : std::min(lo, p.value * factor);
        hi = points.size() == 1 ? p.value * factor : std::max(hi, p.value * factor);
        last = std::max(last, double(p.day));
    }
    line_->replace(points);
    qDeleteAll(labels_);
    labels_.clear();
    for (const QPointF& p : points) {
        auto* label = new QGraphicsSimpleTextItem(QString::number(p.y(), 'f', decimals), chart());
        label->setFont(line_->pointLabelsFont());
        label->setBrush(line_->pointLabelsColor());
        label->setZValue(10);  // above the line and its points
        labels_ << label;
    }
    auto* x = qobject_cast<QValueAxis*>(chart()->axes(Qt::Horizontal).value(0));
    auto* y = qobject_cast<QValueAxis*>(chart()->axes(Qt::Vertical).value(0));
    const double margin = std::max((hi - lo) * 0.15, std::abs(hi) * 0.05 + 1e-6);
    // Days in whole weeks (two, four... when the follow-up is long), the last visit inside.
    int weeks = 1;
    while (std::max(28.0, last) / (7.0 * weeks) > 8) weeks *= 2;
    const int stepDays = 7 * weeks;
    const int lastTick = std::max(28, (int(last) / stepDays + 1) * stepDays);
    x->setRange(0, lastTick);
    x->setTickCount(lastTick / stepDays + 1);
    x->setLabelFormat(QStringLiteral("%d"));
    y->setRange(std::max(0.0, lo - margin), hi + margin);
    y->applyNiceNumbers();  // ticks at 1, 2 or 5 times a power of ten
    const QString side = s.side.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(s.side);
    y->setTitleText(QStringLiteral("%1%2 [%3]").arg(name, side, unit));
    chart()->setTitle(name.isEmpty() ? QString() : QStringLiteral("%1%2").arg(name, side));
    placePointLabels();  // the axes' new ranges (plotAreaChanged only follows the geometry)

    QStringList lines;
    if (s.points.isEmpty()) {
        lines << tr("No values recorded for this metric yet.");
    } else {
        const records::SeriesPoint& lastPoint = s.points.last();
        lines << tr("%n visit(s); last: %1 %2 on day %3", nullptr, int(s.points.size()))
                     .arg(lastPoint.value * factor, 0, 'f', decimals)
                     .arg(unit)
                     .arg(lastPoint.day);
        if (lastPoint.changeFromBaselinePct)
            lines.last() +=
                tr(", %1 % from the first visit").arg(*lastPoint.changeFromBaselinePct, 0, 'f', 1);
    }
    if (s.areaReduction4w) {
        const records::AreaReduction4w& r = *s.areaReduction4w;
        lines << (r.available ? tr("Area reduction at 4 weeks (day %1): %2 % (%3 the %4 % "
                                   "predictor of healing)")
                                    .arg(r.day)
                                    .arg(r.reductionPct, 0, 'f', 1)
                                    .arg(r.meetsThreshold ? tr("meets") : tr("below"))
                                    .arg(records::AreaReduction4w::kHealingThresholdPct)
                              : tr("Area reduction at 4 weeks: not available (%1)").arg(r.reason));
    }
    summary_->setText(lines.join('\n'));
}

}  // namespace pedis::widgets
