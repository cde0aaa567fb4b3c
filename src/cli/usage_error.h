#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace spp::cli {

// CLI11's own words for a command line it could not parse ("Could not
// convert: --fps = abc", its extras in reverse order) rewritten as spp says
// everything else: one line naming the option, what was given and what is
// accepted, pointing to the subcommand's --help. `command` is the
// subcommand given ("" when none was).
std::string usageMessage(const CLI::ParseError& error, const CLI::App& app,
                         const std::string& command);

}  // namespace spp::cli
