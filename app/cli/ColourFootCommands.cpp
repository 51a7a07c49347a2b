// pedis-cli commands of the colour-camera foot rig (line-grid document).
#include "CliCommands.h"

namespace pedis::cli {

QList<Command> colourFootCommands() { return {}; }

}  // namespace pedis::cli
