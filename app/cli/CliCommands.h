#pragma once
// pedis-cli subcommands, registered in one place (CliCommands.cpp).
#include <QString>
#include <QStringList>
#include <functional>

class QCommandLineParser;
namespace pedis::core {
class Pipeline;
}

namespace pedis::cli {

/// Exit codes of pedis-cli.
enum ExitCode { Success = 0, Failure = 1, UsageError = 2 };

/// A usage problem (exit 2); other pedis::Error exceptions exit 1.
struct UsageError_ {
    QString message;
};

struct Command {
    QString name;
    QString summary;  ///< one line for --help
    QString usage;    ///< argument synopsis
    std::function<int(const QStringList& args)> run;  ///< args exclude the subcommand itself
};

const QList<Command>& commands();

/// Commands of the colour-camera foot rig (ColourFootCommands.cpp) and of the wound review
/// (WoundCommands.cpp), listed after the general ones.
QList<Command> colourFootCommands();
QList<Command> woundCommands();
/// The visit's PDF report and standard exports (ReportCommands.cpp).
QList<Command> reportCommands();
/// Patient records and follow-up (RecordsCommands.cpp).
QList<Command> recordsCommands();

/// Shared helpers of the command files.
void printLine(const QString& text);  ///< one line on stdout
/// Parses `args` of subcommand `name` with `parser`; throws UsageError_ with the parser's message.
void parseOrThrow(QCommandLineParser& parser, const QString& name, const QStringList& args);
QString helpText();
/// Applies --set assignments "stage.key=value" of subcommand `command` to `pipeline`; throws
/// UsageError_ naming the assignment, an unknown stage (with the stages there are) or a bad value.
void applyStageAssignments(core::Pipeline& pipeline, const QStringList& assignments, const QString& command);
/// Throws pedis::Error naming the first stage that did not finish ("stage 'ID' STATUS: why").
void throwOnUnfinishedStage(const core::Pipeline& pipeline);

}  // namespace pedis::cli
