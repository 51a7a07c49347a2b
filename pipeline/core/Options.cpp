#include "core/Options.h"

#include <cmath>

namespace pedis::core {

QString describeRange(const OptionSpec& spec) {
    switch (spec.type) {
        case OptionType::Bool: return QStringLiteral("true or false");
        case OptionType::Text: return QStringLiteral("text");
        case OptionType::Choice:
            return QStringLiteral("one of: %1").arg(spec.choices.join(QStringLiteral(", ")));
        case OptionType::Int:
        case OptionType::Real: {
            const QString lo = spec.minimum ? QString::number(*spec.minimum) : QStringLiteral("-inf");
            const QString hi = spec.maximum ? QString::number(*spec.maximum) : QStringLiteral("inf");
            QString r = QStringLiteral("[%1, %2]").arg(lo, hi);
            if (!spec.unit.isEmpty()) r += QLatin1Char(' ') + spec.unit;
            return r;
        }
    }
    return {};
}

QVariant coerceOption(const OptionSpec& spec, const QVariant& value, QString* error) {
    const auto fail = [&](const QString& why) {
        *error = QStringLiteral("option '%1': %2 (expected %3)")
                     .arg(spec.key, why, describeRange(spec));
        return QVariant();
    };
    const QString text = value.toString().trimmed();
    switch (spec.type) {
        case OptionType::Bool: {
            if (value.typeId() == QMetaType::Bool) return value;
            const QString t = text.toLower();
            if (t == "true" || t == "1" || t == "yes" || t == "on") return true;
            if (t == "false" || t == "0" || t == "no" || t == "off") return false;
            return fail(QStringLiteral("'%1' is not a boolean").arg(text));
        }
        case OptionType::Int:
        case OptionType::Real: {
            bool ok = false;
            const double x = value.typeId() == QMetaType::QString ? text.toDouble(&ok)
                                                                  : value.toDouble(&ok);
            if (!ok || !std::isfinite(x)) return fail(QStringLiteral("'%1' is not a number").arg(text));
            if (spec.type == OptionType::Int && x != std::floor(x))
                return fail(QStringLiteral("%1 is not a whole number").arg(x));
            if ((spec.minimum && x < *spec.minimum) || (spec.maximum && x > *spec.maximum))
                return fail(QStringLiteral("%1 is out of range").arg(x));
            return spec.type == OptionType::Int ? QVariant(int(x)) : QVariant(x);
        }
        case OptionType::Text: return QVariant(value.toString());
        case OptionType::Choice:
            if (!spec.choices.contains(text))
                return fail(QStringLiteral("'%1' is not allowed").arg(text));
            return QVariant(text);
    }
    return fail(QStringLiteral("unsupported type"));
}

}  // namespace pedis::core
