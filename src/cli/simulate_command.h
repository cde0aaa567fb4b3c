#pragma once

#include "cli/command.h"

namespace spp::cli {

// spp simulate SCENE [--csv FILE] [--every DT] [--set KEY=VALUE]...
void addSimulateCommand(CLI::App& app, Action& action);

}  // namespace spp::cli
