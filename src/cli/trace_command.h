#pragma once

#include "cli/command.h"

namespace spp::cli {

// spp trace SCENE -o FILE.png [--from T] [--to T] [--width W] [--height H] [--scale S]
//           [--set KEY=VALUE]...
void addTraceCommand(CLI::App& app, Action& action);

}  // namespace spp::cli
