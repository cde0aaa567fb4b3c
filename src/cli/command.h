#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "scene/overrides.h"

namespace spp::cli {

// What a subcommand does once its options are parsed; returns the exit code.
using Action = std::function<int()>;

// The command line spp was started with, quoted where needed (run.json keeps it).
const std::string& commandLine();
void setCommandLine(int argc, char** argv);

// The --set KEY=VALUE option that every command takes.
inline void addOverrideOption(CLI::App& command, std::vector<std::string>& sets) {
  command
      .add_option("--set", sets,
                  "Override one scene key: KEY a dotted path, VALUE in TOML syntax "
                  "(--set model.g=0.5 --set initial.v=[0.3,0.0]); repeatable")
      ->type_name("KEY=VALUE")
      ->take_all()
      ->expected(1);
}

inline std::vector<scene::Override> parseOverrides(const std::vector<std::string>& sets) {
  std::vector<scene::Override> out;
  out.reserve(sets.size());
  for (const std::string& s : sets) out.push_back(scene::parseOverride(s));
  return out;
}

}  // namespace spp::cli
