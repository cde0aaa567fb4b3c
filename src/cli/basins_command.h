#pragma once

#include "cli/command.h"

namespace spp::cli {

// spp basins SCENE [--samples N] [--seed S] [--threads N] [--set KEY=VALUE]...
void addBasinsCommand(CLI::App& app, Action& action);

}  // namespace spp::cli
