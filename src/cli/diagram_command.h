#pragma once

#include "cli/command.h"

namespace spp::cli {

// spp diagram SWEEP -o FILE.png [--table FILE.csv] [--threads N] [--set KEY=VALUE]...
void addDiagramCommand(CLI::App& app, Action& action);

}  // namespace spp::cli
