#pragma once

#include "cli/command.h"

namespace spp::cli {

// spp classify SCENE [--json] [--set KEY=VALUE]...
void addClassifyCommand(CLI::App& app, Action& action);

}  // namespace spp::cli
