#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "scene/overrides.h"

namespace spp::cli {

// What a subcommand does once its options are parsed; returns the exit code.
using Action = std::function<int()>;

// The command line spp was started with, quoted where needed (run.json keeps it).
const std::string& commandLine();
void setCommandLine(int argc, char** argv);
// The same arguments one by one, quoted, without the program's name: for the
// command a stopped run prints to continue it.
const std::vector<std::string>& commandArguments();

// The --set KEY=VALUE option that every command reading a scene takes.
inline void addOverrideOption(CLI::App& command, std::vector<std::string>& sets) {
  command
      .add_option("--set", sets,
                  "Override one key of the scene (or sweep) file: KEY a dotted path, VALUE in "
                  "TOML syntax "
                  "(--set model.g=0.5 --set initial.v=[0.3,0.0]); repeatable")
      ->type_name("KEY=VALUE")
      ->take_all()
      ->expected(1);
}

// --quiet, which every command takes: no progress line, no summary line.
void addQuietOption(CLI::App& command);

// The end of every command's --help: its own notes, the exit codes, and
// where the documentation is.
std::string helpFooter(const std::string& notes, const std::string& doc);

// "WxH" (--size): the two sides, each from 16 to 16384; InputError naming
// the option otherwise.
std::pair<int, int> parseSize(const std::string& text, const char* option);

// A figure's -o: a PNG, or a PDF, SVG or EPS (vector figures); InputError
// naming -o for any other extension.
void checkFigurePath(const std::string& path);

// --scale S, a figure's typographic scale (text, lines and markers; 1 by
// default), and its check (from 0.25 to 8; InputError naming --scale).
void addScaleOption(CLI::App& command, double& scale);
void checkFigureScale(double scale);

inline std::vector<scene::Override> parseOverrides(const std::vector<std::string>& sets) {
  std::vector<scene::Override> out;
  out.reserve(sets.size());
  for (const std::string& s : sets) out.push_back(scene::parseOverride(s));
  return out;
}

}  // namespace spp::cli
