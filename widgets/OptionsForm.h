#pragma once
// A form generated from a stage's option descriptions (core::OptionSpec): a spin box with the
// unit and range for numbers, a check box for flags, a list for choices, a line for text; the
// spec's doc line and range as tooltip. "Apply and re-run" emits only the values that changed.
#include <QList>
#include <QMap>
#include <QVariantMap>
#include <QWidget>

#include "core/Options.h"

class QFormLayout;
class QLabel;
class QPushButton;

namespace pedis::widgets {

class OptionsForm : public QWidget {
    Q_OBJECT
  public:
    explicit OptionsForm(QWidget* parent = nullptr);

    /// Builds the editors for `specs` showing `values` (missing keys show the default).
    void setOptions(const QString& stageId, const QString& title,
                    const QList<core::OptionSpec>& specs, const QVariantMap& values);
    QString stageId() const { return stageId_; }
    /// The values shown in the editors, by key.
    QVariantMap values() const;
    /// Keys whose editor differs from the values given to setOptions.
    QVariantMap changedValues() const;
    /// The editor of `key` (QDoubleSpinBox, QSpinBox, QCheckBox, QComboBox or QLineEdit).
    QWidget* editor(const QString& key) const { return editors_.value(key); }
    QPushButton* applyButton() const { return apply_; }

  signals:
    /// "Apply and re-run": the changed options of stage `stageId`.
    void applyRequested(const QString& stageId, const QVariantMap& changed);

  private:
    QWidget* makeEditor(const core::OptionSpec& spec, const QVariant& value);
    QVariant editorValue(const core::OptionSpec& spec) const;
    void setEditorValue(const core::OptionSpec& spec, const QVariant& value);

    QString stageId_;
    QList<core::OptionSpec> specs_;
    QVariantMap initial_;
    QMap<QString, QWidget*> editors_;
    QLabel* title_ = nullptr;
    QWidget* body_ = nullptr;
    QFormLayout* form_ = nullptr;
    QPushButton* apply_ = nullptr;
    QPushButton* defaults_ = nullptr;
};

}  // namespace pedis::widgets
