#include "cli/portrait_command.h"

#include <cstdio>
#include <memory>
#include <optional>
#include <tuple>

#include "cli/output_paths.h"
#include "output/output_paths.h"
#include "output/progress.h"
#include "pipeline/portrait_figure.h"
#include "pipeline/run_limits.h"
#include "scene/limits.h"
#include "scene/scene_loader.h"
#include "util/exit_codes.h"

namespace spp::cli {
namespace {

struct PortraitOptions {
  std::vector<std::string> scenePaths;
  std::string output;
  std::optional<int> width;
  std::optional<int> height;
  std::string size;
  double scale = 1;
  std::vector<std::string> sets;
};

int runPortrait(const PortraitOptions& o) {
  const std::vector<scene::Override> overrides = parseOverrides(o.sets);
  std::vector<scene::Scene> scenes;
  for (const std::string& path : o.scenePaths) {
    scenes.push_back(scene::loadScene(path, overrides));
    pipeline::checkPortrait(scenes.back());
  }
  auto side = [](const std::optional<int>& given, int fallback, const char* name) {
    if (!given) return fallback;
    scene::checkImageSideOption(name, *given);
    return *given;
  };
  checkFigurePath(o.output);
  checkFigureScale(o.scale);
  const auto locks = lockOutputs({o.output});
  int width = side(o.width, scenes.front().portrait.width, "--width");
  int height = side(o.height, scenes.front().portrait.height, "--height");
  if (!o.size.empty()) std::tie(width, height) = parseSize(o.size, "--size");
  pipeline::writePortraitFigure(scenes, o.output,
                                {.width = width, .height = height, .scale = o.scale});
  if (!output::Progress::quiet()) {
    std::printf("spp: wrote %s (%dx%d, %zu panel%s)\n", o.output.c_str(), width, height,
                scenes.size(), scenes.size() == 1 ? "" : "s");
  }
  return util::kExitOk;
}

}  // namespace

void addPortraitCommand(CLI::App& app, Action& action) {
  auto options = std::make_shared<PortraitOptions>();
  CLI::App* command = app.add_subcommand(
      "portrait", "Draw the phi-psi phase portrait of the attractor, with fixed points");
  command
      ->add_option("SCENE", options->scenePaths,
                   "Scene files (TOML); several give panels (a), (b), ...")
      ->required();
  command->add_option("-o,--output", options->output, "The figure: PNG, or PDF, SVG or EPS (vector) by the extension")
      ->required()
      ->type_name("FILE.png|.pdf|.svg|.eps");
  command
      ->add_option("--size", options->size,
                   "Figure size (portrait.width, portrait.height; 1600x1200)")
      ->type_name("WxH");
  command->add_option("--width", options->width, "Figure width alone (portrait.width)")
      ->type_name("W");
  command->add_option("--height", options->height, "Figure height alone (portrait.height)")
      ->type_name("H");
  addScaleOption(*command, options->scale);
  addOverrideOption(*command, options->sets);
  addQuietOption(*command);
  command->footer(helpFooter(
      "Fixed points of the reduced equations: filled square stable, open circle unstable, cross "
      "saddle. [portrait] keys: initial (more starting states), direction_field, nullclines, "
      "fixed_points, width, height.",
      "commands.md#portrait"));
  command->callback([&action, options] { action = [options] { return runPortrait(*options); }; });
}

}  // namespace spp::cli
