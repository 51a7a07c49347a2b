#pragma once
// A follow-up series over visits as a line chart (Qt Charts): x = days since the first visit,
// y = the metric (wound area and volume shown in cm2 / cm3, everything else in its stored
// unit), each point labelled with its value at the measurement panels' precision (the caller's
// `decimals`: the metric's definition), and the last change and the area reduction at 4 weeks
// under the chart. Shows records::Series as computed by the pipeline; no arithmetic
// beyond the display unit.
#include <QList>
#include <QWidget>
#include <utility>

#include "records/FollowUp.h"

class QGraphicsSimpleTextItem;
class QLabel;
class QChart;
class QChartView;
class QLineSeries;

namespace pedis::widgets {

class FollowUpChart : public QWidget {
    Q_OBJECT
  public:
    explicit FollowUpChart(QWidget* parent = nullptr);

    /// `title`: the metric's name as the user reads it ("Wound area"); without one, the stored
    /// key without its unit suffix ("wound area"). The axis shows it with the display unit.
    /// `decimals`: of the values in display units, in the point labels and under the chart (the
    /// metric's MeasurementDefinition::decimals, e.g. 2 for cm2, 1 for mm).
    void setSeries(const records::Series& series, const QString& title = {}, int decimals = 2);
    /// Display unit and factor from the stored unit (mm2 -> cm2: 0.01, mm3 -> cm3: 0.001).
    static std::pair<QString, double> displayUnit(const QString& storedUnit);

    QChart* chart() const;
    QLineSeries* line() const { return line_; }
    /// The points' labels as drawn above them, e.g. "10.31" (Qt Charts' own labels print every
    /// digit of the value; these are the series' values with `decimals`).
    QStringList pointLabels() const;
    /// The text under the chart (4-week reduction, or why there is nothing to show).
    QString summary() const;

  private:
    void placePointLabels();
    QChartView* view_;
    QLineSeries* line_;
    QLabel* summary_;
    QList<QGraphicsSimpleTextItem*> labels_;  ///< one per point, children of the chart
};

}  // namespace pedis::widgets
