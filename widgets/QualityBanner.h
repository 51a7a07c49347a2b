#pragma once
// The plausibility warnings of a foot result (issue 19 part 6) beside the measurement table: one
// row per foot (and one for the pair) listing the flags' messages, the figures in the row's
// tooltip; hidden when there is nothing to say. It shows what app/ gives it and decides nothing.
#include <QList>
#include <QString>
#include <QWidget>

class QLabel;
class QVBoxLayout;

namespace pedis::widgets {

class QualityBanner : public QWidget {
    Q_OBJECT
  public:
    /// One row: a heading (e.g. "Left foot"), its messages (one per line) and the tooltip.
    struct Row {
        QString heading;
        QStringList messages;
        QString toolTip;
    };
    explicit QualityBanner(QWidget* parent = nullptr);

    /// Replaces the rows; no row hides the banner.
    void setRows(const QList<Row>& rows);
    const QList<Row>& rows() const { return rows_; }
    /// The shown text of every row, one line per message (for tests and accessibility).
    QString text() const;

  private:
    QList<Row> rows_;
    QVBoxLayout* layout_ = nullptr;
    QList<QLabel*> labels_;
};

}  // namespace pedis::widgets
