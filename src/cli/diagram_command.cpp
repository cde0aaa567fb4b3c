#include "cli/diagram_command.h"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "cli/figure_options.h"
#include "cli/output_paths.h"
#include "output/output_paths.h"
#include "output/progress.h"
#include "pipeline/boundary_refinement.h"
#include "pipeline/computed_lines.h"
#include "pipeline/diagram_figure.h"
#include "pipeline/followed_lines.h"
#include "pipeline/run_limits.h"
#include "pipeline/sweep_resume.h"
#include "pipeline/sweep_run.h"
#include "scene/limits.h"
#include "scene/sweep.h"
#include "util/elapsed.h"
#include "util/exit_codes.h"
#include "util/warn.h"
#ifdef SPP_HAVE_MPI
#include "distributed/session.h"
#include "distributed/sweeps.h"
#endif

namespace spp::cli {
namespace {

struct DiagramOptions {
  std::string sweepPath;
  std::string output;
  std::string table;
  std::string lines;
  int refine = 0;
  unsigned threads = 0;
  bool exact = false;
  bool resume = false;
  FigureOptions figure;
  std::vector<std::string> sets;
};

int runDiagram(const DiagramOptions& o) {
  checkFigurePath(o.output);
  const pipeline::FigureSize size = figureSize(o.figure, pipeline::diagramShape());
  if (o.threads > scene::kMaxThreads) {
    throw scene::InputError({.origin = "--threads"}, "",
                            "must be at most " + std::to_string(scene::kMaxThreads) + ", got " +
                                std::to_string(o.threads));
  }
  if (o.refine < 0 || o.refine > 12) {
    throw scene::InputError({.origin = "--refine"}, "",
                            "must be from 0 to 12 bisections, got " + std::to_string(o.refine));
  }
  const scene::Sweep sweep = scene::loadSweep(o.sweepPath, parseOverrides(o.sets));
  pipeline::checkClassifiable(sweep.base);
  if (o.refine > 0 && sweep.isScan()) {
    throw scene::InputError(
        {.origin = "--refine"}, "",
        "refines the region boundaries of a two-parameter diagram; " + sweep.path + " is a scan");
  }
  if (o.resume && o.table.empty())
    throw scene::InputError({.origin = "--resume"}, "",
                            "goes on from the rows of a stopped sweep's --table FILE.csv "
                            "(FILE.csv.partial); give --table");
  if (o.resume && sweep.isScan())
    throw scene::InputError({.origin = "--resume"}, "",
                            sweep.path +
                                " is a scan, whose table is written once every run is "
                                "done: nothing to go on from");
#ifdef SPP_HAVE_MPI
  if (o.resume && distributed::active())
    throw scene::InputError({.origin = "--resume"}, "", "runs in one process, not under mpirun");
#endif
  // Where the results go is checked before the runs, not after them.
  const auto locks = lockOutputs({o.output, o.table, o.lines});
  std::optional<pipeline::ResumedTable> resumed;
  if (o.resume) {
    const std::string partial = o.table + ".partial";
    if (!std::filesystem::exists(partial))
      throw scene::InputError({.origin = "--resume"}, "",
                              "there is no " + partial +
                                  " to go on from (a stopped sweep with "
                                  "--table " +
                                  o.table + " leaves one); run without --resume");
    resumed = pipeline::readResumedTable(sweep, o.table, o.threads, o.exact);
    if (!output::Progress::quiet())
      std::fprintf(stderr, "spp diagram: going on from %s: %zu runs done\n", partial.c_str(),
                   resumed->points.size());
  }
  // Lines followed by continuation first: they do not depend on the grid,
  // and a start the sweep's states do not reach, or a branch without the
  // point, is an input error that should not wait for the sweep. Under
  // mpirun rank 0 alone follows them (the others go on to serve the runs).
  std::vector<frame::DiagramLine> followed;
  std::vector<std::string> ends;
  bool follows = !sweep.isScan();
#ifdef SPP_HAVE_MPI
  follows = follows && (!distributed::active() || distributed::isRoot());
#endif
  if (follows) followed = pipeline::followedLines(sweep, &ends);
  const auto start = util::SteadyClock::now();
  output::Progress progress("diagram", 0.0, "runs");
  auto classify = sweep.isScan() ? pipeline::runScan : pipeline::runSweep;
#ifdef SPP_HAVE_MPI
  // Under mpirun: the runs shared by the ranks, the table written by rank 0.
  if (distributed::active()) classify = distributed::classifySweep;
#endif
  const std::vector<pipeline::SweepPoint> points = classify(
      sweep, {.threads = o.threads, .exact = o.exact, .table = o.table, .resumed = resumed},
      [&](std::int64_t done, std::int64_t total) {
        progress.setTotal(static_cast<double>(total));
        progress.update(static_cast<double>(done));
      });
  progress.finish();
  const double seconds = util::secondsSince(start);
  std::vector<frame::DiagramLine> lines;
  std::string refinement;
  if (sweep.isScan()) {
    lines = pipeline::writeScanFigure(sweep, points, o.output, size);
  } else {
    lines = pipeline::analyticLines(sweep);
    for (frame::DiagramLine& l : pipeline::computedLines(sweep, o.threads)) lines.push_back(l);
    for (frame::DiagramLine& l : followed) lines.push_back(std::move(l));
    for (const std::string& end : ends) util::warn(end);
    lines = pipeline::linesInPlot(std::move(lines), sweep);
    const frame::PhaseDiagram grid = pipeline::describeDiagram(sweep, points, lines);
    if (o.refine > 0) {
      output::Progress refining("refine", 0.0, "runs");
      const pipeline::Refinement r =
          pipeline::refineBoundaries(sweep, points, o.refine, grid.straightByElongation, o.threads,
                                     [&](std::int64_t done, std::int64_t total) {
                                       refining.setTotal(static_cast<double>(total));
                                       refining.update(static_cast<double>(done));
                                     });
      refining.finish();
      lines.push_back(r.boundaries);
      char text[200];
      std::snprintf(text, sizeof text,
                    "; %d bisections at %lld boundary edges: %lld runs more (a grid placing the "
                    "boundaries as finely: %.3g runs)",
                    o.refine, static_cast<long long>(r.edges), static_cast<long long>(r.runs),
                    r.equivalentGridRuns);
      refinement = text;
    }
    pipeline::writeDiagramFigure(pipeline::describeDiagram(sweep, points, lines), o.output, size);
  }
  if (!o.lines.empty()) pipeline::writeLinesTable(lines, o.lines);
  std::size_t failed = 0;
  for (const auto& p : points) failed += !p.failure.empty();
  if (!output::Progress::quiet())
    std::printf(
        "spp: %zu runs (%d x %d points x %zu initial states%s) in %.1f s%s; wrote %s%s%s%s%s\n",
        points.size(), sweep.x.steps, sweep.rows(), sweep.initialCount(),
        sweep.isScan() && sweep.continuation ? ", followed up and down" : "", seconds,
        refinement.c_str(), o.output.c_str(), o.table.empty() ? "" : ", ", o.table.c_str(),
        o.lines.empty() ? "" : ", ", o.lines.c_str());
  if (failed > 0)
    std::fprintf(stderr, "spp diagram: %zu runs failed numerically (\"failed\" in the table)\n",
                 failed);
  return util::kExitOk;
}

}  // namespace

void addDiagramCommand(CLI::App& app, Action& action) {
  auto options = std::make_shared<DiagramOptions>();
  CLI::App* command = app.add_subcommand(
      "diagram", "Classify a grid of scenes and draw the dynamical phase diagram");
  command->add_option("SWEEP", options->sweepPath, "Sweep file (TOML; docs/sweep-format.md)")
      ->required();
  command
      ->add_option("-o,--output", options->output,
                   "The figure: PNG, or PDF, SVG or EPS (vector) by the extension")
      ->required()
      ->type_name("FILE.png|.pdf|.svg|.eps");
  command
      ->add_option("--table", options->table,
                   "Also write x,y,init,motion,period,omega_over_omega0,v_mean,s_mean,eta")
      ->type_name("FILE.csv");
  command
      ->add_option("--lines", options->lines,
                   "Also write every line drawn (analytic, computed, refined), name,x,y")
      ->type_name("FILE.csv");
  command
      ->add_option("--refine", options->refine,
                   "Bisect K times between neighbouring points whose motions differ and draw the "
                   "region boundaries found (0: none)")
      ->type_name("K");
  command->add_option("--threads", options->threads, "Worker threads (0, the default: one a core)");
  command->add_flag("--exact", options->exact,
                    "Run every point over its whole transient and window, not stopped once its "
                    "attractor is identified (the same classes, about 10 times slower)");
  command->add_flag("--resume", options->resume,
                    "Go on from the rows a stopped sweep left in the --table's FILE.csv.partial: "
                    "run only the points after them; the table and figure come out as an "
                    "uninterrupted run's");
  addFigureOptions(*command, options->figure, "default 8.6cm, a journal's column");
  addOverrideOption(*command, options->sets);
  addQuietOption(*command);
  command->footer(
      helpFooter("A sweep file without y is a one-parameter scan. The table's columns: "
                 "x,y,init,motion,period,omega_over_omega0,v_mean,s_mean,eta (a scan adds branch).",
                 "sweep-format.md"));
  command->callback([&action, options] { action = [options] { return runDiagram(*options); }; });
}

}  // namespace spp::cli
