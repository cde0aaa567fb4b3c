#include "cli/portrait_command.h"

#include <cstdio>
#include <memory>
#include <optional>

#include "cli/figure_options.h"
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
  FigureOptions figure;
  std::vector<std::string> sets;
};

int runPortrait(const PortraitOptions& o) {
  const std::vector<scene::Override> overrides = parseOverrides(o.sets);
  std::vector<scene::Scene> scenes;
  for (const std::string& path : o.scenePaths) {
    scenes.push_back(scene::loadScene(path, overrides));
    pipeline::checkPortrait(scenes.back());
  }
  checkFigurePath(o.output);
  const pipeline::FigureSize size =
      figureSize(o.figure, pipeline::portraitShape(scenes.size()), scenes.front().portrait.width,
                 scenes.front().portrait.height);
  const auto locks = lockOutputs({o.output});
  pipeline::writePortraitFigure(scenes, o.output, size);
  if (!output::Progress::quiet()) {
    std::printf("spp: wrote %s (%s, %zu panel%s)\n", o.output.c_str(),
                pipeline::describeSize(size).c_str(), scenes.size(), scenes.size() == 1 ? "" : "s");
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
  command
      ->add_option("-o,--output", options->output,
                   "The figure: PNG, or PDF, SVG or EPS (vector) by the extension")
      ->required()
      ->type_name("FILE.png|.pdf|.svg|.eps");
  addFigureOptions(*command, options->figure,
                   "portrait.width (default 8.6cm, a journal's column; 17.8cm, its page, for "
                   "several panels)");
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
