#include "MeasurementTable.h"

#include <QAction>
#include <QHeaderView>
#include <QLocale>
#include <QTimer>
#include <cmath>

namespace pedis::widgets {

namespace {
const QColor kEditedTint(255, 236, 179);
QString sideOfColumn(int column) {
    return column == MeasurementTable::LeftColumn    ? QStringLiteral("left")
           : column == MeasurementTable::RightColumn ? QStringLiteral("right")
                                                     : QString();
}
}  // namespace

MeasurementTable::MeasurementTable(QWidget* parent) : QTableWidget(parent) {
    setColumnCount(4);
    setHorizontalHeaderLabels({tr("Measurement"), tr("Left"), tr("Right"), tr("Unit")});
    verticalHeader()->hide();
    horizontalHeader()->setSectionResizeMode(NameColumn, QHeaderView::Stretch);
    setSelectionMode(QAbstractItemView::SingleSelection);
    setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                    QAbstractItemView::AnyKeyPressed);
    setToolTip(
        tr("Double-click a value to type it by hand; Delete resets it to the computed "
           "value. Bold on a tinted cell: edited by hand; italic: recomputed from moved "
           "landmarks."));
    resetAction_ = new QAction(tr("Reset to automatic"), this);
    resetAction_->setShortcut(QKeySequence::Delete);
    resetAction_->setShortcutContext(Qt::WidgetShortcut);
    connect(resetAction_, &QAction::triggered, this, &MeasurementTable::resetCurrent);
    addAction(resetAction_);
    setContextMenuPolicy(Qt::ActionsContextMenu);
    connect(this, &QTableWidget::itemChanged, this, &MeasurementTable::onItemChanged);
    setFeet({});
}

void MeasurementTable::setFeet(const QMap<QString, measurement::FootReview>& feet) {
    filling_ = true;
    last_ = feet;
    const auto defs = measurement::footMeasurementDefinitions();
    keys_.clear();
    sources_.clear();
    setRowCount(int(defs.size()));
    // Items are updated in place: this may run from inside their own itemChanged signal.
    auto cellAt = [this](int row, int column) {
        QTableWidgetItem* cell = item(row, column);
        if (!cell) {
            cell = new QTableWidgetItem;
            setItem(row, column, cell);
        }
        return cell;
    };
    for (int row = 0; row < defs.size(); ++row) {
        const auto& d = defs[row];
        keys_ << d.key;
        QTableWidgetItem* name = cellAt(row, NameColumn);
        name->setText(QStringLiteral("%1  %2").arg(d.symbol, d.name));
        name->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
        name->setToolTip(d.definition);
        QTableWidgetItem* unit = cellAt(row, UnitColumn);
        unit->setText(d.unit);
        unit->setFlags(Qt::ItemIsEnabled);
        for (const int column : {int(LeftColumn), int(RightColumn)}) {
            const QString side = sideOfColumn(column);
            QTableWidgetItem* cell = cellAt(row, column);
            cell->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            const auto it = feet.find(side);
            QFont f = font();
            if (it == feet.end()) {
                cell->setText(QStringLiteral("-"));
                cell->setFlags(Qt::ItemIsEnabled);
                cell->setFont(f);
                cell->setBackground(QBrush());
                cell->setToolTip(d.definition);
                continue;
            }
            const measurement::FootReview& r = *it;
            const bool edited = r.isOverridden(d.key);
            const bool recomputed = !edited && r.isRecomputed(d.key);
            const QString source = edited       ? QStringLiteral("edited")
                                   : recomputed ? QStringLiteral("recomputed")
                                                : QStringLiteral("automatic");
            sources_[side][d.key] = source;
            cell->setText(QLocale().toString(r.value(d.key), 'f', 1));
            cell->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable);
            f.setBold(edited);
            f.setItalic(recomputed);
            cell->setFont(f);
            cell->setBackground(edited ? QBrush(kEditedTint) : QBrush());
            const QString how =
                edited ? tr("Edited by hand (computed: %1 %2)")
                             .arg(QLocale().toString(
                                      measurement::measurementValue(r.measurements, d.key), 'f', 1),
                                  d.unit)
                : recomputed ? tr("Recomputed from moved landmarks")
                             : tr("Automatic");
            cell->setToolTip(QStringLiteral("%1\n%2").arg(d.definition, how));
        }
    }
    filling_ = false;
}

QString MeasurementTable::cellSource(const QString& side, const QString& key) const {
    return sources_.value(side).value(key);
}

QString MeasurementTable::cellText(const QString& side, const QString& key) const {
    const int row = rowOf(key);
    const QTableWidgetItem* cell =
        row < 0 ? nullptr : item(row, side == QLatin1String("left") ? LeftColumn : RightColumn);
    return cell ? cell->text() : QString();
}

int MeasurementTable::rowOf(const QString& key) const {
    return int(keys_.indexOf(key));
}

void MeasurementTable::onItemChanged(QTableWidgetItem* cell) {
    if (filling_ || !cell) return;
    const QString side = sideOfColumn(cell->column());
    if (side.isEmpty() || cell->row() < 0 || cell->row() >= keys_.size()) return;
    const QString key = keys_[cell->row()];
    bool ok = false;
    QString text = cell->text().trimmed();
    double v = QLocale().toDouble(text, &ok);
    if (!ok) v = text.toDouble(&ok);  // '.' decimals in any locale
    if (ok && v > 0 && std::isfinite(v)) {
        emit overrideRequested(side, key, v);
    } else {
        // Not a length: keep what was shown and say why.
        setToolTip(tr("'%1' is not a positive number of millimetres; type e.g. 231.5.").arg(text));
        QTimer::singleShot(0, this, [this] { setFeet(QMap(last_)); });  // show the value again
    }
}

void MeasurementTable::resetCurrent() {
    const QTableWidgetItem* cell = currentItem();
    if (!cell) return;
    const QString side = sideOfColumn(cell->column());
    if (side.isEmpty() || cell->row() < 0 || cell->row() >= keys_.size()) return;
    emit resetRequested(side, keys_[cell->row()]);
}

}  // namespace pedis::widgets
