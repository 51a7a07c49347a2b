#include "QualityBanner.h"

#include <QLabel>
#include <QVBoxLayout>

namespace pedis::widgets {

QualityBanner::QualityBanner(QWidget* parent) : QWidget(parent) {
    layout_ = new QVBoxLayout(this);
    layout_->setContentsMargins(4, 4, 4, 4);
    layout_->setSpacing(2);
    setAttribute(Qt::WA_StyledBackground, true);
    // A warning's colours (amber), readable in light and dark themes alike.
    setStyleSheet(QStringLiteral(
        "pedis--widgets--QualityBanner { background: #fff3cd; border: 1px solid #e0a800; }"
        "QLabel { color: #5c4400; }"));
    setVisible(false);
}

void QualityBanner::setRows(const QList<Row>& rows) {
    rows_ = rows;
    for (QLabel* l : labels_) l->deleteLater();
    labels_.clear();
    for (const Row& r : rows) {
        auto* label = new QLabel(this);
        label->setWordWrap(true);
        label->setTextFormat(Qt::PlainText);
        label->setText(QStringLiteral("\u26A0 %1: %2").arg(r.heading, r.messages.join(QStringLiteral("\n"))));
        label->setToolTip(r.toolTip);
        layout_->addWidget(label);
        labels_ << label;
    }
    setVisible(!rows.isEmpty());
}

QString QualityBanner::text() const {
    QStringList lines;
    for (const QLabel* l : labels_) lines << l->text();
    return lines.join(QLatin1Char('\n'));
}

}  // namespace pedis::widgets
