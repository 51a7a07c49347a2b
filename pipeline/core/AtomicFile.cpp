#include "core/AtomicFile.h"

#include <QFile>
#include <QSaveFile>

#include "core/Error.h"

namespace pedis {

void writeFileAtomically(const QString& path, const QByteArray& bytes) {
    QSaveFile file(path);  // writes "<path>.XXXXXX", fsyncs and renames on commit()
    if (!file.open(QIODevice::WriteOnly))
        throw Error(QStringLiteral("cannot write '%1': %2; check that the folder exists and is "
                                   "writable")
                        .arg(path, file.errorString()));
    if (file.write(bytes) != bytes.size() || !file.commit())
        throw Error(QStringLiteral("writing '%1' failed: %2; the previous version is unchanged "
                                   "(is the disk full?)")
                        .arg(path, file.errorString()));
}

QByteArray readWholeFile(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        throw Error(QStringLiteral("cannot read '%1': %2").arg(path, file.errorString()));
    return file.readAll();
}

}  // namespace pedis
