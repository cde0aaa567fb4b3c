#pragma once

#include "cli/command.h"

namespace spp::cli {

// spp compare A B [--diff DIR] [--report FILE.html] [--max-diff N] [--fraction F] [--rms R]
void addCompareCommand(CLI::App& app, Action& action);

}  // namespace spp::cli
