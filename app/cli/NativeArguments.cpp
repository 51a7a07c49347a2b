#include "cli/NativeArguments.h"

#include <sys/stat.h>
#include <unistd.h>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <memory>

namespace pedis::cli {
namespace {

bool isUtf8(const QByteArray& raw) { return QString::fromUtf8(raw).toUtf8() == raw; }

/// An alias of the existing raw path `raw` in `aliases`, or an empty string.
QString aliasOf(const QByteArray& raw, int n) {
    struct stat st {};
    if (raw.isEmpty() || ::stat(raw.constData(), &st) != 0) return {};
    static std::unique_ptr<QTemporaryDir> made;  // removed at exit
    if (!made) made = std::make_unique<QTemporaryDir>(QDir::tempPath() + QStringLiteral("/pedis-cli-names-XXXXXX"));
    QTemporaryDir& aliases = *made;
    if (!aliases.isValid()) return {};
    QByteArray absolute = raw;
    if (!raw.startsWith('/')) {
        char cwd[4096];
        if (!::getcwd(cwd, sizeof cwd)) return {};
        absolute = QByteArray(cwd) + '/' + raw;
    }
    while (absolute.size() > 1 && absolute.endsWith('/')) absolute.chop(1);
    QString name = QString::fromUtf8(absolute.mid(absolute.lastIndexOf('/') + 1));
    name.replace(QChar::ReplacementCharacter, QLatin1Char('_'));
    // A folder per argument: two arguments may decode to the same name.
    const QString dir = aliases.filePath(QString::number(n));
    if (!QDir().mkpath(dir)) return {};
    const QString link = QDir(dir).filePath(name.isEmpty() ? QStringLiteral("file") : name);
    if (::symlink(absolute.constData(), QFile::encodeName(link).constData()) != 0) return {};
    return link;
}

}  // namespace

QStringList withNativeFileNames(const QStringList& args, int argc, char** argv) {
    if (argc != args.size()) return args;
    QStringList out = args;
    for (int i = 1; i < argc; ++i) {
        const QByteArray raw(argv[i]);
        if (isUtf8(raw)) continue;
        if (const QString link = aliasOf(raw, i); !link.isEmpty()) {
            out[i] = link;
            continue;
        }
        const qsizetype eq = raw.indexOf('=');
        if (raw.startsWith("--") && eq > 2 && isUtf8(raw.left(eq)))
            if (const QString link = aliasOf(raw.mid(eq + 1), i); !link.isEmpty())
                out[i] = QString::fromUtf8(raw.left(eq + 1)) + link;
    }
    return out;
}

}  // namespace pedis::cli
