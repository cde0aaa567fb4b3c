#pragma once

#include "cli/command.h"

namespace spp::cli {

// spp figure FILE.toml -o OUT.pdf|.svg|.eps|.png [--width L] [--height L] [--dpi N] [--scale S]
void addFigureCommand(CLI::App& app, Action& action);

}  // namespace spp::cli
