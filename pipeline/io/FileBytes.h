#pragma once
// The bytes of a file for the io/formats parsers: memory-mapped (no copy), or read.
#include <QByteArray>
#include <QFile>

#include "core/Error.h"

namespace pedis::io {

class FileBytes {
public:
    /// Throws pedis::Error naming the file when it cannot be opened.
    explicit FileBytes(const QString& path) : file_(path) {
        if (!file_.open(QIODevice::ReadOnly))
            throw Error(QStringLiteral("cannot read '%1': %2").arg(path, file_.errorString()));
        if (file_.size() > 0) mapped_ = file_.map(0, file_.size());
        if (!mapped_) copy_ = file_.readAll();
    }
    const char* data() const { return mapped_ ? reinterpret_cast<const char*>(mapped_) : copy_.constData(); }
    std::size_t size() const { return mapped_ ? std::size_t(file_.size()) : std::size_t(copy_.size()); }

private:
    QFile file_;
    uchar* mapped_ = nullptr;
    QByteArray copy_;
};

}  // namespace pedis::io
