#include "cli/figure_command.h"

#include <cstdio>
#include <memory>

#include "cli/figure_options.h"
#include "cli/output_paths.h"
#include "output/output_paths.h"
#include "output/progress.h"
#include "pipeline/panel_figure.h"
#include "scene/figure_file.h"
#include "util/exit_codes.h"

namespace spp::cli {
namespace {

struct FigureCommandOptions {
  std::string path;
  std::string output;
  FigureOptions figure;
};

int runFigure(const FigureCommandOptions& o) {
  const scene::FigureFile file = scene::loadFigureFile(o.path);
  checkFigurePath(o.output);
  const pipeline::FigureSizeRequest request = figureRequest(o.figure);
  const auto locks = lockOutputs({o.output});
  output::Progress progress("figure", static_cast<double>(file.panels.size()), "panels");
  const pipeline::FigureSize size = pipeline::writePanelFigure(
      file, request, o.output, [&](int done, int) { progress.update(done); });
  progress.finish();
  if (!output::Progress::quiet()) {
    std::printf("spp: wrote %s (%s, %zu panel%s)\n", o.output.c_str(),
                pipeline::describeSize(size).c_str(), file.panels.size(),
                file.panels.size() == 1 ? "" : "s");
  }
  return util::kExitOk;
}

}  // namespace

void addFigureCommand(CLI::App& app, Action& action) {
  auto options = std::make_shared<FigureCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "figure",
      "Draw a figure of several panels (traces, portraits, diagrams, scans, frames) "
      "from a figure file");
  command->add_option("FILE", options->path, "Figure file (TOML; docs/figure-format.md)")
      ->required();
  command
      ->add_option("-o,--output", options->output,
                   "The figure: PNG, or PDF, SVG or EPS (vector) by the extension")
      ->required()
      ->type_name("FILE.pdf|.svg|.eps|.png");
  addFigureOptions(*command, options->figure,
                   "the file's width (default 8.6cm for one column of panels, 17.8cm for more)");
  addQuietOption(*command);
  command->footer(helpFooter(
      "Panels in a grid of the file's columns, lettered (a), (b), ... in reading order; the "
      "paper's figures are in scenes/figures/.",
      "figure-format.md"));
  command->callback([&action, options] { action = [options] { return runFigure(*options); }; });
}

}  // namespace spp::cli
