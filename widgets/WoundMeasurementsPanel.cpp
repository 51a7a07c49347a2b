#include "WoundMeasurementsPanel.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>

namespace pedis::widgets {

WoundMeasurementsPanel::WoundMeasurementsPanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    relative_ = new QLabel(this);
    relative_->setObjectName("relativeOnly");
    relative_->setWordWrap(true);
    relative_->setStyleSheet("QLabel { background: #fff3c4; color: #5a4500; padding: 4px; }");
    relative_->hide();
    layout->addWidget(relative_);
    table_ = new QTableWidget(0, 3, this);
    table_->setObjectName("woundMeasurements");
    table_->setHorizontalHeaderLabels({tr("Measurement"), tr("Value"), tr("Unit")});
    table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    table_->verticalHeader()->hide();
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    layout->addWidget(table_, 1);
    auto* form = new QFormLayout;
    exudate_ = new QComboBox(this);
    exudate_->setObjectName("exudateScore");
    exudate_->addItem(tr("Not assessed"), 0);
    exudate_->addItem(tr("1 - under control"), 1);
    exudate_->addItem(tr("2 - partially controlled"), 2);
    exudate_->addItem(tr("3 - out of control"), 3);
    exudate_->setToolTip(
        tr("Exudate score, entered by the clinician (domain.md): 1 under control, 2 partially "
           "controlled, 3 out of control."));
    form->addRow(tr("Exudate score"), exudate_);
    layout->addLayout(form);
    status_ = new QLabel(this);
    status_->setWordWrap(true);
    layout->addWidget(status_);
    connect(exudate_, &QComboBox::currentIndexChanged, this,
            [this](int i) { emit exudateScoreChanged(exudate_->itemData(i).toInt()); });
}

void WoundMeasurementsPanel::setRows(const QList<WoundPanelRow>& rows) {
    rows_ = rows;
    table_->setRowCount(int(rows.size()));
    for (int i = 0; i < rows.size(); ++i) {
        const QStringList cells{rows[i].name,
                                rows[i].value.isEmpty() ? QStringLiteral("-") : rows[i].value,
                                rows[i].unit};
        for (int c = 0; c < 3; ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            item->setToolTip(rows[i].toolTip);
            if (c == 1) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            table_->setItem(i, c, item);
        }
    }
}

void WoundMeasurementsPanel::setRelativeOnly(bool relative, const QString& why) {
    relative_->setText(tr("Relative only: no scale source (no marker of known size seen), so no "
                          "mm, cm² or cm³. %1")
                           .arg(why));
    relative_->setVisible(relative);
}

bool WoundMeasurementsPanel::isRelativeOnly() const {
    return !relative_->isHidden();
}

void WoundMeasurementsPanel::setStatus(const QString& text) {
    status_->setText(text);
}

void WoundMeasurementsPanel::setExudateScore(int score) {
    const QSignalBlocker block(exudate_);
    exudate_->setCurrentIndex(std::max(0, exudate_->findData(score)));
}

int WoundMeasurementsPanel::exudateScore() const {
    return exudate_->currentData().toInt();
}

QString WoundMeasurementsPanel::value(const QString& key) const {
    for (const auto& r : rows_)
        if (r.key == key) return r.value;
    return {};
}

QString WoundMeasurementsPanel::rowToolTip(const QString& key) const {
    for (const auto& r : rows_)
        if (r.key == key) return r.toolTip;
    return {};
}

}  // namespace pedis::widgets
