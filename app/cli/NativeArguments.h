#pragma once
// pedis-cli's arguments as QStrings that name the files they name (issue 18). Qt decodes argv
// as UTF-8, replacing bytes that are not UTF-8 with U+FFFD: an existing file whose name is not
// UTF-8 (a Latin-1 name from an old camera or a USB stick) would be reported as missing.
#include <QStringList>

namespace pedis::cli {

/// `args` (QCoreApplication::arguments(), argv[0] included) with every argument that is not
/// valid UTF-8 but names an existing file or folder (as a whole, or as the value of
/// `--option=value`) replaced by a symbolic link to it in a temporary folder (made only then,
/// removed at exit), named as Qt decoded it (U+FFFD as '_'). Arguments that name nothing stay
/// as Qt decoded them. `argv` must be the array QCoreApplication left (argc elements, as many
/// as `args`); else `args` is returned.
QStringList withNativeFileNames(const QStringList& args, int argc, char** argv);

}  // namespace pedis::cli
