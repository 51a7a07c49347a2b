// pedis-cli commands of the wound review (ulcer document).
#include "CliCommands.h"

namespace pedis::cli {

QList<Command> woundCommands() { return {}; }

}  // namespace pedis::cli
