#pragma once

#include "cli/command.h"

namespace spp::cli {

// spp continue SCENE --param model.KEY --to VALUE [--table FILE.csv] [--points FILE.json]
void addContinueCommand(CLI::App& app, Action& action);

}  // namespace spp::cli
