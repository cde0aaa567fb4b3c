#include "cli/basins_command.h"

#include <cstdio>
#include <memory>
#include <optional>

#include "cli/figure_options.h"
#include "cli/output_paths.h"
#include "output/progress.h"
#include "pipeline/basins.h"
#include "pipeline/basins_figure.h"
#include "pipeline/basins_json.h"
#include "pipeline/run_limits.h"
#include "scene/input_error.h"
#include "scene/limits.h"
#include "scene/scene_loader.h"
#include "util/exit_codes.h"
#ifdef SPP_HAVE_MPI
#include "distributed/session.h"
#include "distributed/sweeps.h"
#endif

namespace spp::cli {
namespace {

struct BasinsOptions {
  std::string scenePath;
  std::optional<std::int64_t> samples;
  std::optional<std::int64_t> seed;
  unsigned threads = 0;
  std::string output;
  FigureOptions figure;
  std::vector<std::string> sets;
};

int runBasins(const BasinsOptions& o) {
  std::vector<scene::Override> overrides = parseOverrides(o.sets);
  if (o.samples) {
    // Checked here, so that the error names the option the user gave.
    if (*o.samples < 1 || static_cast<double>(*o.samples) > scene::kMaxBasinSamples) {
      throw scene::InputError({.origin = "--samples"}, "",
                              "must be from 1 to " + scene::formatCount(scene::kMaxBasinSamples) +
                                  ", got " + std::to_string(*o.samples));
    }
    overrides.push_back({"basins.samples", std::to_string(*o.samples)});
  }
  if (o.seed) overrides.push_back({"basins.seed", std::to_string(*o.seed)});
  if (o.threads > scene::kMaxThreads) {
    throw scene::InputError({.origin = "--threads"}, "",
                            "must be at most " + std::to_string(scene::kMaxThreads));
  }
  const scene::Scene scene = scene::loadScene(o.scenePath, overrides);
  pipeline::checkClassifiable(scene);
  std::optional<pipeline::FigureSize> size;
  if (!o.output.empty()) {
    checkFigurePath(o.output);
    size = figureSize(o.figure, pipeline::basinsShape());
  }
  // Where the figure goes is checked before the runs, not after them.
  const auto locks = lockOutputs({o.output});
  const scene::BasinSettings& b = scene.basins;
  const std::vector<simulation::InitialState> starts = simulation::drawInitialStates(
      b.box, scene.run.equations, b.samples, static_cast<std::uint64_t>(b.seed));
  output::Progress progress("basins", static_cast<double>(b.samples), "runs");
  const auto onRun = [&](std::int64_t done, std::int64_t) {
    progress.update(static_cast<double>(done));
  };
#ifdef SPP_HAVE_MPI
  // Under mpirun: the states shared by the ranks; rank 0 groups and prints.
  const pipeline::Basins basins = distributed::active()
                                      ? distributed::findBasins(scene.run, starts, o.threads, onRun)
                                      : pipeline::findBasins(scene.run, starts, o.threads, onRun);
#else
  const pipeline::Basins basins = pipeline::findBasins(scene.run, starts, o.threads, onRun);
#endif
  progress.finish();
  bool writes = size.has_value();
#ifdef SPP_HAVE_MPI
  // Rank 0 alone holds every verdict, and the figure's lock.
  writes = writes && (!distributed::active() || distributed::isRoot());
#endif
  if (writes)
    pipeline::writeBasinsFigure(pipeline::describeBasins(scene, starts, basins), o.output, *size);
  std::fputs(pipeline::basinsJson(basins, scene.run.equations).c_str(), stdout);
  if (!output::Progress::quiet())
    std::fprintf(stderr, "spp basins: %lld states (seed %lld), %zu attractor%s%s%s%s\n",
                 static_cast<long long>(basins.samples), static_cast<long long>(b.seed),
                 basins.attractors.size(), basins.attractors.size() == 1 ? "" : "s",
                 basins.failed > 0
                     ? (", " + std::to_string(basins.failed) + " failed numerically").c_str()
                     : "",
                 o.output.empty() ? "" : "; wrote ", o.output.c_str());
  return util::kExitOk;
}

}  // namespace

void addBasinsCommand(CLI::App& app, Action& action) {
  auto options = std::make_shared<BasinsOptions>();
  CLI::App* command = app.add_subcommand(
      "basins", "Classify initial states drawn from a box and group them by attractor (JSON)");
  command->add_option("SCENE", options->scenePath, "Scene file (TOML)")->required();
  command
      ->add_option("--samples", options->samples,
                   "Initial states to draw (basins.samples, default 64)")
      ->type_name("N");
  command->add_option("--seed", options->seed, "Seed of the draw (basins.seed, default 1)")
      ->type_name("S");
  command->add_option("--threads", options->threads, "Worker threads (0, the default: one a core)");
  command
      ->add_option("-o,--output", options->output,
                   "Also a figure of the states in the initial phi-psi plane, coloured by the "
                   "attractor each reaches: PNG, or PDF, SVG or EPS (vector) by the extension")
      ->type_name("FILE.png|.pdf|.svg|.eps");
  addFigureOptions(*command, options->figure, "default 8.6cm, a journal's column");
  addOverrideOption(*command, options->sets);
  addQuietOption(*command);
  command->footer(helpFooter(
      "The box: [basins] v and S (full model; default [-1.2, 1.2] and [-0.8, 0.8] for each "
      "component), phi, psi, s (reduced equations). Prints a JSON array, one entry per "
      "attractor: motion, period, fraction, count, omega_over_omega0, v_mean, eta, "
      "elongation, settled and initial (its first state).",
      "outputs.md#basins"));
  command->callback([&action, options] { action = [options] { return runBasins(*options); }; });
}

}  // namespace spp::cli
