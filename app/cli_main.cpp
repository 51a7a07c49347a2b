// pedis-cli: the headless face of Pedis. Exit 0 success, 1 failure, 2 usage error.
#include <QByteArray>
#include <QCoreApplication>
#include <QGuiApplication>
#include <QTextStream>
#include <memory>

#include "cli/CliCommands.h"
#include "cli/NativeArguments.h"
#include "core/Error.h"

int main(int argc, char** argv) {
    // `report` paints with QtGui (QPdfWriter, fonts): a QGuiApplication on the offscreen
    // platform, so that it runs with no display; every other command needs QtCore only.
    std::unique_ptr<QCoreApplication> gui;
    if (argc > 1 && qstrcmp(argv[1], "report") == 0) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
        gui = std::make_unique<QGuiApplication>(argc, argv);
    } else {
        gui = std::make_unique<QCoreApplication>(argc, argv);
    }
    QCoreApplication& app = *gui;
    QCoreApplication::setApplicationName("pedis");
    QCoreApplication::setOrganizationName("pedis");
    QCoreApplication::setApplicationVersion(PEDIS_VERSION);
    // File names that are not UTF-8 reach the commands as links to the files (issue 18).
    QStringList args = pedis::cli::withNativeFileNames(app.arguments(), argc, argv).mid(1);
    QTextStream err(stderr);
    using namespace pedis::cli;
    if (args.isEmpty() || args.first() == "--help" || args.first() == "-h" || args.first() == "help") {
        QTextStream(stdout) << helpText() << Qt::endl;
        return args.isEmpty() ? UsageError : Success;
    }
    if (args.first() == "--version") args.first() = "version";
    const QString name = args.takeFirst();
    for (const Command& c : commands()) {
        if (c.name != name) continue;
        if (args.contains("--help") || args.contains("-h")) {
            QTextStream(stdout) << "Usage: pedis-cli " << c.name << ' ' << c.usage << '\n'
                                << c.summary << Qt::endl;
            return Success;
        }
        try {
            return c.run(args);
        } catch (const UsageError_& e) {
            err << "pedis-cli: " << e.message << Qt::endl;
            return UsageError;
        } catch (const std::exception& e) {
            err << "pedis-cli " << name << ": " << QString::fromUtf8(e.what()) << Qt::endl;
            return Failure;
        }
    }
    QStringList names;
    for (const Command& c : commands()) names << c.name;
    err << "pedis-cli: unknown command '" << name << "'; commands are: " << names.join(", ")
        << " (see 'pedis-cli --help')" << Qt::endl;
    return UsageError;
}
