#include "OptionsForm.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QVBoxLayout>
#include <cmath>
#include <limits>

namespace pedis::widgets {

namespace {
/// Decimals enough to show the range's smallest step and the default exactly (at most 6).
int decimalsFor(const core::OptionSpec& spec) {
    int decimals = 2;
    for (const double v : {spec.minimum.value_or(1), spec.defaultValue.toDouble()}) {
        for (int d = decimals; d <= 6; ++d) {
            const double scaled = v * std::pow(10.0, d);
            if (std::abs(scaled - std::round(scaled)) < 1e-6) break;
            decimals = std::max(decimals, d + 1);
        }
    }
    return std::min(decimals, 6);
}
}  // namespace

OptionsForm::OptionsForm(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    title_ = new QLabel(tr("Select a stage in the stage list to change its options."), this);
    title_->setWordWrap(true);
    layout->addWidget(title_);
    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    body_ = new QWidget(scroll);
    form_ = new QFormLayout(body_);
    scroll->setWidget(body_);
    layout->addWidget(scroll, 1);
    auto* buttons = new QHBoxLayout;
    defaults_ = new QPushButton(tr("Defaults"), this);
    defaults_->setToolTip(
        tr("Put every option of this stage back to its default (not applied "
           "until Apply and re-run)."));
    apply_ = new QPushButton(tr("Apply and re-run"), this);
    apply_->setToolTip(tr("Use these options and re-run this stage and the stages after it."));
    buttons->addWidget(defaults_);
    buttons->addStretch(1);
    buttons->addWidget(apply_);
    layout->addLayout(buttons);
    apply_->setEnabled(false);
    defaults_->setEnabled(false);
    connect(apply_, &QPushButton::clicked, this, [this] {
        const QVariantMap changed = changedValues();
        if (!changed.isEmpty()) emit applyRequested(stageId_, changed);
    });
    connect(defaults_, &QPushButton::clicked, this, [this] {
        for (const auto& spec : specs_) setEditorValue(spec, spec.defaultValue);
    });
}

void OptionsForm::setOptions(const QString& stageId, const QString& title,
                             const QList<core::OptionSpec>& specs, const QVariantMap& values) {
    stageId_ = stageId;
    specs_ = specs;
    initial_.clear();
    while (form_->rowCount() > 0) form_->removeRow(0);
    editors_.clear();
    for (const auto& spec : specs) {
        const QVariant v = values.contains(spec.key) ? values.value(spec.key) : spec.defaultValue;
        initial_.insert(spec.key, v);
        QWidget* editor = makeEditor(spec, v);
        editor->setObjectName(spec.key);
        editor->setToolTip(
            QStringLiteral("%1\n%2: %3").arg(spec.doc, tr("Range"), core::describeRange(spec)));
        editors_.insert(spec.key, editor);
        auto* label = new QLabel(spec.key, body_);
        label->setToolTip(editor->toolTip());
        form_->addRow(label, editor);
    }
    title_->setText(specs.isEmpty() ? tr("%1: this stage has no options.").arg(title)
                                    : tr("Options of %1").arg(title));
    apply_->setEnabled(!specs.isEmpty());
    defaults_->setEnabled(!specs.isEmpty());
}

QWidget* OptionsForm::makeEditor(const core::OptionSpec& spec, const QVariant& value) {
    const QString suffix = spec.unit.isEmpty() ? QString() : QStringLiteral(" ") + spec.unit;
    switch (spec.type) {
        case core::OptionType::Bool: {
            auto* box = new QCheckBox(body_);
            box->setChecked(value.toBool());
            return box;
        }
        case core::OptionType::Int: {
            auto* box = new QSpinBox(body_);
            box->setRange(int(spec.minimum.value_or(std::numeric_limits<int>::min())),
                          int(spec.maximum.value_or(std::numeric_limits<int>::max())));
            box->setSuffix(suffix);
            box->setValue(value.toInt());
            return box;
        }
        case core::OptionType::Real: {
            auto* box = new QDoubleSpinBox(body_);
            box->setDecimals(decimalsFor(spec));
            box->setRange(spec.minimum.value_or(-1e12), spec.maximum.value_or(1e12));
            box->setSuffix(suffix);
            box->setValue(value.toDouble());
            return box;
        }
        case core::OptionType::Choice: {
            auto* box = new QComboBox(body_);
            box->addItems(spec.choices);
            box->setCurrentText(value.toString());
            return box;
        }
        case core::OptionType::Text:
        default: {
            auto* line = new QLineEdit(value.toString(), body_);
            return line;
        }
    }
}

QVariant OptionsForm::editorValue(const core::OptionSpec& spec) const {
    QWidget* w = editors_.value(spec.key);
    if (auto* b = qobject_cast<QCheckBox*>(w)) return b->isChecked();
    if (auto* b = qobject_cast<QSpinBox*>(w)) return b->value();
    if (auto* b = qobject_cast<QDoubleSpinBox*>(w)) return b->value();
    if (auto* b = qobject_cast<QComboBox*>(w)) return b->currentText();
    if (auto* b = qobject_cast<QLineEdit*>(w)) return b->text();
    return {};
}

void OptionsForm::setEditorValue(const core::OptionSpec& spec, const QVariant& value) {
    QWidget* w = editors_.value(spec.key);
    if (auto* b = qobject_cast<QCheckBox*>(w)) b->setChecked(value.toBool());
    if (auto* b = qobject_cast<QSpinBox*>(w)) b->setValue(value.toInt());
    if (auto* b = qobject_cast<QDoubleSpinBox*>(w)) b->setValue(value.toDouble());
    if (auto* b = qobject_cast<QComboBox*>(w)) b->setCurrentText(value.toString());
    if (auto* b = qobject_cast<QLineEdit*>(w)) b->setText(value.toString());
}

QVariantMap OptionsForm::values() const {
    QVariantMap map;
    for (const auto& spec : specs_) map.insert(spec.key, editorValue(spec));
    return map;
}

QVariantMap OptionsForm::changedValues() const {
    QVariantMap map;
    for (const auto& spec : specs_) {
        const QVariant now = editorValue(spec), was = initial_.value(spec.key);
        const bool same = spec.type == core::OptionType::Real
                              ? std::abs(now.toDouble() - was.toDouble()) <=
                                    0.5 * std::pow(10.0, -decimalsFor(spec))
                              : now.toString() == was.toString();
        if (!same) map.insert(spec.key, now);
    }
    return map;
}

}  // namespace pedis::widgets
