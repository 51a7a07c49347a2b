#include "cli/OutputFolder.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

#include "core/Error.h"

namespace pedis::cli {
namespace {

namespace fs = std::filesystem;

QString absolute(const QString& path) { return QDir::cleanPath(QFileInfo(path).absoluteFilePath()); }

// Paths to the system as QFile does (QFile::encodeName, not toStdString: a non-UTF-8 name).
QByteArray native(const QString& path) { return QFile::encodeName(path); }
fs::path fsPath(const QString& path) { return fs::path(native(path).toStdString()); }

QString lastError() { return QString::fromLocal8Bit(std::strerror(errno)); }

bool statOf(const QString& path, struct stat& st) { return ::stat(native(path).constData(), &st) == 0; }

QString probeName() { return QStringLiteral(".pedis-write-check-%1").arg(::getpid()); }

/// The nearest existing ancestor of the absolute, missing `path` (the root at worst).
QString existingAncestor(const QString& path) {
    QString a = path;
    struct stat st {};
    while (!statOf(a, st)) {
        const QString up = QFileInfo(a).path();
        if (up == a) break;
        a = up;
    }
    return a;
}

/// Throws unless a folder can be created in the existing folder `dir` (a probe made and removed).
void probeFolder(const QString& dir, const QString& option, const QString& given) {
    const QString probe = QDir(dir).filePath(probeName());
    if (::mkdir(native(probe).constData(), 0700) != 0)
        throw Error(QStringLiteral("%1 '%2': cannot write in '%3' (%4); give a folder you may write to")
                        .arg(option, given, dir, lastError()));
    ::rmdir(native(probe).constData());
}

/// Throws unless the folder `dir` (existing or not) can hold new files.
void checkFolderPath(const QString& abs, const QString& option, const QString& given) {
    struct stat st {};
    if (statOf(abs, st)) {
        if (!S_ISDIR(st.st_mode))
            throw Error(QStringLiteral("%1 '%2' is a file, not a folder; give a folder for the results").arg(option, given));
        probeFolder(abs, option, given);
        return;
    }
    const QString ancestor = existingAncestor(abs);
    if (!statOf(ancestor, st) || !S_ISDIR(st.st_mode))
        throw Error(QStringLiteral("%1 '%2' cannot be created: '%3' is a file, not a folder; give another path")
                        .arg(option, given, ancestor));
    probeFolder(ancestor, option, given);
}

}  // namespace

void checkOutputFolder(const QString& dir, const QString& option) {
    if (dir.trimmed().isEmpty()) throw Error(QStringLiteral("%1: give a folder for the results").arg(option));
    checkFolderPath(absolute(dir), option, dir);
}

void checkOutputFile(const QString& path, const QString& option) {
    if (path.trimmed().isEmpty()) throw Error(QStringLiteral("%1: give a file to write").arg(option));
    const QString abs = absolute(path);
    struct stat st {};
    if (statOf(abs, st) && S_ISDIR(st.st_mode))
        throw Error(QStringLiteral("%1 '%2' is a folder; give a file name").arg(option, path));
    checkFolderPath(QFileInfo(abs).path(), option, path);
}

OutputFolder::OutputFolder(const QString& target, const QString& option) {
    checkOutputFolder(target, option);
    target_ = absolute(target);
    struct stat st {}, parentSt {};
    const bool exists = statOf(target_, st);
    const QString parent = QFileInfo(target_).path();
    // Beside the target, on its file system; for a missing target beside its first missing
    // ancestor (so that no parent folder is created before the commit).
    QString base = target_;
    if (!exists) {
        const QString ancestor = existingAncestor(target_);
        base = target_;
        while (QFileInfo(base).path() != ancestor) base = QFileInfo(base).path();
    }
    if (exists && statOf(parent, parentSt) && parentSt.st_dev != st.st_dev)
        staging_ = QDir(target_).filePath(QStringLiteral(".partial-%1").arg(::getpid()));  // a mount point
    else
        staging_ = base + QStringLiteral(".partial-%1").arg(::getpid());
    std::error_code ec;
    fs::remove_all(fsPath(staging_), ec);  // a crashed run of the same pid
    bool made = ::mkdir(native(staging_).constData(), 0777) == 0;
    if (!made && exists) {
        // The target's parent is not writable (--out . in a read-only parent): inside the target.
        staging_ = QDir(target_).filePath(QStringLiteral(".partial-%1").arg(::getpid()));
        fs::remove_all(fsPath(staging_), ec);
        made = ::mkdir(native(staging_).constData(), 0777) == 0;
    }
    if (!made)
        throw Error(QStringLiteral("%1 '%2': cannot create the staging folder '%3' (%4); give a folder you may write to")
                        .arg(option, target, staging_, lastError()));
}

OutputFolder::~OutputFolder() {
    if (staging_.isEmpty()) return;
    std::error_code ec;
    fs::remove_all(fsPath(staging_), ec);
}

void OutputFolder::commit() {
    if (committed_) return;
    std::error_code ec;
    const fs::path from = fsPath(staging_), to = fsPath(target_);
    // On failure the staged files are kept (not removed by the destructor) and named.
    const auto fail = [&](const QString& what) {
        const QString kept = staging_;
        staging_.clear();
        throw Error(QStringLiteral("cannot move the results into '%1': %2 (%3); the results not moved are in '%4'")
                        .arg(target_, what, QString::fromLocal8Bit(ec.message().c_str()), kept));
    };
    if (!fs::exists(to, ec)) {
        // A new folder: its parents, then one rename.
        fs::create_directories(to.parent_path(), ec);
        if (ec) fail(QStringLiteral("creating its parent folder"));
        fs::rename(from, to, ec);
        if (ec) fail(QStringLiteral("renaming the staging folder"));
        staging_.clear();
        committed_ = true;
        return;
    }
    // An existing folder: the staged tree file by file (listed first), each rename replacing
    // its namesake; the folders are made first, parents before children.
    std::vector<fs::path> folders, files;
    for (auto it = fs::recursive_directory_iterator(from, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec))
        (it->is_directory() ? folders : files).push_back(it->path().lexically_relative(from));
    if (ec) fail(QStringLiteral("listing the staging folder"));
    for (const fs::path& rel : folders) {
        if (!fs::is_directory(to / rel)) fs::create_directory(to / rel, ec);
        if (ec) fail(QStringLiteral("creating '%1'").arg(QFile::decodeName(rel.c_str())));
    }
    for (const fs::path& rel : files) {
        fs::rename(from / rel, to / rel, ec);
        if (ec) fail(QStringLiteral("moving '%1'").arg(QFile::decodeName(rel.c_str())));
    }
    fs::remove_all(from, ec);
    staging_.clear();
    committed_ = true;
}

}  // namespace pedis::cli
