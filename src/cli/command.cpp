#include "cli/command.h"

#include <cctype>
#include <cstdlib>
#include <filesystem>

#include "output/progress.h"
#include "scene/input_error.h"
#include "scene/limits.h"

namespace spp::cli {

void addQuietOption(CLI::App& command) {
  command.add_flag_callback(
      "-q,--quiet", [] { output::Progress::setQuiet(true); },
      "No progress line and no summary line (errors still show)");
}

std::string helpFooter(const std::string& notes, const std::string& doc) {
  return (notes.empty() ? "" : notes + "\n\n") +
         "Exit codes: 0 success; 2 invalid input (scene, sweep, option, override), nothing "
         "written; 3 numerical failure; 1 other failure (I/O, GL); 130 and 143 stopped by "
         "SIGINT and SIGTERM, whole files only.\nDocumentation: docs/" +
         doc + " (docs/commands.md for every command).";
}

void checkFigurePath(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension != ".png" && extension != ".pdf" && extension != ".svg" && extension != ".eps") {
    throw scene::InputError({.origin = "-o"}, "",
                            "figures are written as PNG, PDF, SVG or EPS (FILE.png, FILE.pdf, "
                            "FILE.svg, FILE.eps), got " + path);
  }
}

void addScaleOption(CLI::App& command, double& scale) {
  command
      .add_option("--scale", scale,
                  "Text, lines and markers this many times their size (1); with a size this many "
                  "times larger, the same figure sharper")
      ->type_name("S");
}

void checkFigureScale(double scale) {
  if (const auto problem = scene::rangeProblem(scale, scene::kFigureScale)) {
    throw scene::InputError({.origin = "--scale"}, "", *problem);
  }
}

std::pair<int, int> parseSize(const std::string& text, const char* option) {
  const std::size_t x = text.find('x');
  const auto bad = [&](const std::string& why) {
    throw scene::InputError({.origin = option}, "", why + ", got \"" + text + "\"");
  };
  if (x == std::string::npos || x == 0 || x + 1 >= text.size() ||
      text.find_first_not_of("0123456789x") != std::string::npos ||
      text.find('x', x + 1) != std::string::npos) {
    bad("expected WIDTHxHEIGHT in pixels, for instance 640x360");
  }
  const std::string w = text.substr(0, x), h = text.substr(x + 1);
  if (w.size() > 6 || h.size() > 6) bad("must be from 16 to 16384 on each side");
  const int width = std::atoi(w.c_str()), height = std::atoi(h.c_str());
  scene::checkImageSideOption(option, width);
  scene::checkImageSideOption(option, height);
  return {width, height};
}

}  // namespace spp::cli
