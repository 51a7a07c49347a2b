#pragma once
// The wound's measurements panel: one row per value (name, value, unit; the definition on
// hover), a "relative only" banner when there is no scale source, the clinician's exudate
// score (0 not assessed, 1-3) and a status line. Display only: values arrive formatted.
#include <QList>
#include <QWidget>

class QComboBox;
class QLabel;
class QTableWidget;

namespace pedis::widgets {

struct WoundPanelRow {
    QString key;  ///< wound.json key, e.g. "area_cm2"
    QString name;
    QString value;  ///< formatted; "" when not available
    QString unit;
    QString toolTip;  ///< the definition
};

class WoundMeasurementsPanel : public QWidget {
    Q_OBJECT
  public:
    explicit WoundMeasurementsPanel(QWidget* parent = nullptr);
    void setRows(const QList<WoundPanelRow>& rows);
    /// Shows the banner with `why` (no mm, cm2 or cm3 are then given); false hides it.
    void setRelativeOnly(bool relative, const QString& why = {});
    bool isRelativeOnly() const;
    void setStatus(const QString& text);
    void setExudateScore(int score);  ///< no signal
    int exudateScore() const;
    /// The row's value text, "" when there is no such row.
    QString value(const QString& key) const;
    QString rowToolTip(const QString& key) const;
    QComboBox* exudateBox() const { return exudate_; }

  signals:
    void exudateScoreChanged(int score);

  private:
    QTableWidget* table_;
    QLabel* relative_;
    QLabel* status_;
    QComboBox* exudate_;
    QList<WoundPanelRow> rows_;
};

}  // namespace pedis::widgets
