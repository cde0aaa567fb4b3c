#pragma once

#include "cli/command.h"

namespace spp::cli {

// spp portrait SCENE... -o FILE.png [--width W] [--height H] [--set KEY=VALUE]...
void addPortraitCommand(CLI::App& app, Action& action);

}  // namespace spp::cli
