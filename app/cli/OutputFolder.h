#pragma once
// The output of a pedis-cli command (issue 18 part 1): checked before the work starts, written
// to a staging folder and moved into place at the end, so that a failed run never mixes its
// files with an earlier run's and the earlier results stay byte-identical.
//
// Choice on success: every file the new run wrote replaces the file of the same name (rename(2),
// atomic per file); files of an earlier run that the new run did not write are kept (the folder
// may also hold the user's own files, or be a session folder: nothing is deleted).
#include <QString>

namespace pedis::cli {

/// Throws pedis::Error at once, naming the option and the path, when `dir` cannot be a folder
/// of results: it is a file, it lies under a file, it or its nearest existing ancestor cannot be
/// written (under /proc, no rights). Creates nothing that stays.
void checkOutputFolder(const QString& dir, const QString& option = QStringLiteral("--out"));

/// Throws pedis::Error at once when the file `path` cannot be written: it is a folder, its
/// folder lies under a file or cannot be created or written. Creates nothing that stays.
void checkOutputFile(const QString& path, const QString& option = QStringLiteral("--out"));

/// A results folder written through a staging folder: `<target>.partial-<pid>` beside the target
/// (same file system; inside the target as `.partial-<pid>` when the target is a mount point).
class OutputFolder {
public:
    /// Checks `target` (checkOutputFolder) and creates the empty staging folder. Throws pedis::Error.
    explicit OutputFolder(const QString& target, const QString& option = QStringLiteral("--out"));
    /// Removes the staging folder and what is in it unless committed: a failed run leaves nothing.
    ~OutputFolder();
    OutputFolder(const OutputFolder&) = delete;
    OutputFolder& operator=(const OutputFolder&) = delete;

    /// Where the command writes its results (the staging folder).
    QString path() const { return staging_; }
    /// The folder the results end in.
    QString target() const { return target_; }
    /// Moves the staged files into the target (creating it and its sub-folders), each replacing
    /// the file of the same name, then removes the staging folder. Throws pedis::Error.
    void commit();

private:
    QString target_, staging_;
    bool committed_ = false;
};

}  // namespace pedis::cli
