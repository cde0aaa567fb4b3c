#pragma once

#include "cli/command.h"

namespace spp::cli {

// spp render SCENE [-o DIR] [--png-level N] [--set KEY=VALUE]...
void addRenderCommand(CLI::App& app, Action& action);

}  // namespace spp::cli
