#include "cli/trace_command.h"

#include <cstdio>
#include <memory>
#include <optional>

#include "cli/figure_options.h"
#include "cli/output_paths.h"
#include "output/output_paths.h"
#include "output/progress.h"
#include "pipeline/trace_figure.h"
#include "scene/limits.h"
#include "scene/scene_loader.h"
#include "util/exit_codes.h"

namespace spp::cli {
namespace {

struct TraceOptions {
  std::string scenePath;
  std::string output;
  std::optional<double> from;
  std::optional<double> to;
  FigureOptions figure;
  std::vector<std::string> sets;
};

int runTrace(const TraceOptions& o) {
  const scene::Scene scene = scene::loadScene(o.scenePath, parseOverrides(o.sets));
  const auto [from, to] = pipeline::traceWindow(scene, {.from = o.from, .to = o.to});
  checkFigurePath(o.output);
  const pipeline::FigureSizeRequest request = figureRequest(o.figure);
  const auto locks = lockOutputs({o.output});
  const pipeline::FigureSize size = pipeline::writeTraceFigure(scene, from, to, o.output, request);
  if (!output::Progress::quiet()) {
    std::printf("spp: wrote %s (%s, t from %g to %g)\n", o.output.c_str(),
                pipeline::describeSize(size).c_str(), from, to);
  }
  return util::kExitOk;
}

}  // namespace

void addTraceCommand(CLI::App& app, Action& action) {
  auto options = std::make_shared<TraceOptions>();
  CLI::App* command = app.add_subcommand(
      "trace", "Draw the real-space trace of the motion: path, snapshots, direction, force");
  command->add_option("SCENE", options->scenePath, "Scene file (TOML)")->required();
  command
      ->add_option("-o,--output", options->output,
                   "The figure: PNG, or PDF, SVG or EPS (vector) by the extension")
      ->required()
      ->type_name("FILE.png|.pdf|.svg|.eps");
  command
      ->add_option("--from", options->from,
                   "Start of the window, in simulated time (the scene's time.transient)")
      ->type_name("T");
  command
      ->add_option("--to", options->to,
                   "End of the window, in simulated time (time.transient + time.duration)")
      ->type_name("T");
  addFigureOptions(*command, options->figure,
                   "default 8.6cm, a journal's column; a side alone: the other follows the path");
  addOverrideOption(*command, options->sets);
  addQuietOption(*command);
  command->footer(helpFooter(
      "The path of the centre of mass over the window, x and y at one scale; snapshots of the "
      "particle at even time steps (its ellipse and long axis n), arrows for the direction of "
      "migration, and the external force with its strength.",
      "commands.md#trace"));
  command->callback([&action, options] { action = [options] { return runTrace(*options); }; });
}

}  // namespace spp::cli
