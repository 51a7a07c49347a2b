#pragma once
// The foot measurement table: one row per measurement (definitions from
// measurement::footMeasurementDefinitions), left and right foot side by side, the unit, and how
// each value came about: automatic, recomputed from moved landmarks, or edited by hand (bold on
// a tinted cell). The definition is the row's tooltip. Typing a value asks for an override;
// "Reset to automatic" (context menu, or Delete) asks to drop it. The table changes nothing
// itself: the owner applies the request and calls setFeet again.
#include <QMap>
#include <QTableWidget>

#include "measurement/FootReview.h"

class QAction;

namespace pedis::widgets {

class MeasurementTable : public QTableWidget {
    Q_OBJECT
  public:
    enum Column { NameColumn, LeftColumn, RightColumn, UnitColumn };
    explicit MeasurementTable(QWidget* parent = nullptr);

    /// Shows the feet present in `feet` ("left", "right"); missing feet show "-".
    void setFeet(const QMap<QString, measurement::FootReview>& feet);
    /// "automatic", "recomputed", "edited", or "" when the foot is missing.
    QString cellSource(const QString& side, const QString& key) const;
    /// The displayed text of a value cell.
    QString cellText(const QString& side, const QString& key) const;
    int rowOf(const QString& key) const;
    QAction* resetAction() const { return resetAction_; }

  signals:
    /// The user typed `value_mm` for measurement `key` of foot `side`.
    void overrideRequested(const QString& side, const QString& key, double value_mm);
    /// The user asked to go back to the computed value.
    void resetRequested(const QString& side, const QString& key);

  private:
    void onItemChanged(QTableWidgetItem* item);
    void resetCurrent();
    QStringList keys_;
    QMap<QString, QMap<QString, QString>> sources_;  ///< side -> key -> source
    QMap<QString, measurement::FootReview> last_;
    QAction* resetAction_ = nullptr;
    bool filling_ = false;
};

}  // namespace pedis::widgets
