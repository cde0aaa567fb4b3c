#include "cli/diagram_command.h"

#include <chrono>
#include <cstdio>
#include <memory>

#include "output/output_paths.h"
#include "output/progress.h"
#include "pipeline/diagram_figure.h"
#include "pipeline/run_limits.h"
#include "pipeline/sweep_run.h"
#include "scene/limits.h"
#include "scene/sweep.h"

namespace spp::cli {
namespace {

struct DiagramOptions {
  std::string sweepPath;
  std::string output;
  std::string table;
  unsigned threads = 0;
  int width = 1400;
  int height = 1000;
  std::vector<std::string> sets;
};

int runDiagram(const DiagramOptions& o) {
  scene::checkImageSideOption("--width", o.width);
  scene::checkImageSideOption("--height", o.height);
  if (o.threads > scene::kMaxThreads) {
    throw scene::InputError({"--threads", 0, 0}, "",
                            "must be at most " + std::to_string(scene::kMaxThreads) + ", got " +
                                std::to_string(o.threads));
  }
  const scene::Sweep sweep = scene::loadSweep(o.sweepPath, parseOverrides(o.sets));
  pipeline::checkClassifiable(sweep.base);
  // Where the results go is checked before the runs, not after them.
  output::checkOutputFile(o.output);
  if (!o.table.empty()) output::checkOutputFile(o.table);
  const auto start = std::chrono::steady_clock::now();
  output::Progress progress("diagram", 0.0, "runs");
  const std::vector<pipeline::SweepPoint> points =
      (sweep.isScan() ? pipeline::runScan : pipeline::runSweep)(
          sweep, o.threads, [&](std::int64_t done, std::int64_t total) {
            progress.setTotal(static_cast<double>(total));
            progress.update(static_cast<double>(done));
          });
  progress.finish();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!o.table.empty()) pipeline::writeSweepTable(points, o.table, sweep.isScan());
  (sweep.isScan() ? pipeline::writeScanFigure : pipeline::writeDiagramFigure)(
      sweep, points, o.output, o.width, o.height);
  std::size_t failed = 0;
  for (const auto& p : points) failed += !p.failure.empty();
  std::printf("spp: %zu runs (%d x %d points x %zu initial states%s) in %.1f s; wrote %s%s%s\n",
              points.size(), sweep.x.steps, sweep.rows(), sweep.initialCount(),
              sweep.isScan() && sweep.continuation ? ", followed up and down" : "", seconds,
              o.output.c_str(), o.table.empty() ? "" : " and ", o.table.c_str());
  if (failed > 0)
    std::fprintf(stderr, "spp diagram: %zu runs failed numerically (\"failed\" in the table)\n",
                 failed);
  return 0;
}

}  // namespace

void addDiagramCommand(CLI::App& app, Action& action) {
  auto options = std::make_shared<DiagramOptions>();
  CLI::App* command = app.add_subcommand(
      "diagram", "Classify a grid of scenes and draw the dynamical phase diagram");
  command->add_option("SWEEP", options->sweepPath, "Sweep file (TOML, see SPEC.md)")->required();
  command->add_option("-o,--output", options->output, "The figure (PNG)")
      ->required()
      ->type_name("FILE.png");
  command
      ->add_option("--table", options->table,
                   "Also write x,y,init,motion,period,omega_over_omega0,v_mean,s_mean,eta")
      ->type_name("FILE.csv");
  command->add_option("--threads", options->threads, "Worker threads (default: one a core)");
  command->add_option("--width", options->width, "Figure width in pixels")->default_val(1400);
  command->add_option("--height", options->height, "Figure height in pixels")->default_val(1000);
  addOverrideOption(*command, options->sets);
  command->callback([&action, options] { action = [options] { return runDiagram(*options); }; });
}

}  // namespace spp::cli
