#include "cli/continue_command.h"

#include <algorithm>
#include <cstdio>
#include <memory>

#include "cli/figure_options.h"
#include "cli/output_paths.h"
#include "output/output_paths.h"
#include "output/progress.h"
#include "pipeline/bifurcation_figure.h"
#include "pipeline/continuation_run.h"
#include "pipeline/scan_continuation.h"
#include "scene/sweep.h"
#include "pipeline/run_limits.h"
#include "scene/input_error.h"
#include "scene/limits.h"
#include "scene/scene_loader.h"
#include "util/exit_codes.h"

namespace spp::cli {
namespace {

struct ContinueOptions {
  std::string scenePath;
  std::string param;
  double to = 0.0;
  std::string table, points;
  std::string figure;
  std::string start;
  std::string param2, lines;
  double to2 = 0.0;
  double maxStep2 = analysis::ContinuationSettings{}.maxStep;
  std::string measure = "v_mean";
  FigureOptions figureOptions;
  std::vector<std::string> sets;
};

// A sweep file without y (docs/sweep-format.md): its branches, each
// attractor its initial states fall into at its start followed to both ends
// of its axis (pipeline/scan_continuation.h).
int runContinueScan(const ContinueOptions& o, bool measureGiven) {
  for (const auto& [given, name] : {std::pair{!o.param.empty(), "--param"},
                                    std::pair{!o.start.empty(), "--start"},
                                    std::pair{!o.param2.empty(), "--param2"}}) {
    if (given) {
      throw scene::InputError({.origin = name}, "",
                              "a scan is followed along its own axis (sweep.x) from its starts; "
                              "leave --param, --to, --start and --param2 out");
    }
  }
  const scene::Sweep scan = scene::loadSweep(o.scenePath, parseOverrides(o.sets));
  // The scan's own measure where none is asked for, and it is one a branch has.
  std::string measureName = o.measure;
  if (!measureGiven && scan.measure != analysis::Measure::kEta)
    measureName = std::string(util::nameOf(analysis::kMeasureNames, scan.measure));
  const std::optional<pipeline::BranchMeasure> measure = pipeline::parseBranchMeasure(measureName);
  if (!measure) {
    throw scene::InputError({.origin = "--measure"}, "",
                            "expected v_mean, s_mean, period or omega_over_omega0, got \"" +
                                measureName + "\"");
  }
  std::optional<pipeline::FigureSize> size;
  if (!o.figure.empty()) {
    checkFigurePath(o.figure);
    size = figureSize(o.figureOptions, pipeline::kBifurcationShape);
  }
  const auto locks = lockOutputs({o.table, o.points, o.figure});
  const std::vector<pipeline::ScanBranch> branches = pipeline::continueScan(scan);
  for (const pipeline::ScanBranch& b : branches) {
    for (const pipeline::ContinuationResult* r : {&b.down, &b.up}) {
      if (const std::string why = pipeline::measureProblem(*r, *measure); !why.empty() && size)
        throw scene::InputError({.origin = "--measure"}, "", b.name + ": " + why);
    }
  }
  if (size) {
    pipeline::writeBifurcationFigure(
        pipeline::scanBifurcationDiagram(branches, *measure, scan.displayTitle()), o.figure,
        *size);
  }
  if (!o.table.empty()) pipeline::writeScanTable(branches, o.table);
  if (!o.points.empty()) pipeline::writeScanSpecialPoints(branches, o.points);
  for (std::size_t k = 0; k < branches.size(); ++k) {
    for (const pipeline::ContinuationResult* r : {&branches[k].down, &branches[k].up}) {
      for (const std::string& line : r->specialLines())
        std::printf("branch %zu %s\n", k, line.c_str());
    }
  }
  if (!output::Progress::quiet()) {
    for (std::size_t k = 0; k < branches.size(); ++k) {
      const pipeline::ScanBranch& b = branches[k];
      std::fprintf(stderr, "spp: branch %zu, %s from %s = %.6g: down %zu points, %s; up %zu points, %s\n",
                   k, b.name.c_str(), std::string(b.up.parameter->key).c_str(), b.startValue,
                   b.down.points(), b.down.stop().c_str(), b.up.points(), b.up.stop().c_str());
    }
    std::string wrote;
    for (const std::string& f : {o.table, o.points, o.figure})
      if (!f.empty()) wrote += (wrote.empty() ? "; wrote " : ", ") + f;
    std::fprintf(stderr, "spp: %zu branch(es) of %s%s\n", branches.size(), o.scenePath.c_str(),
                 wrote.c_str());
  }
  return util::kExitOk;
}

int runContinue(const ContinueOptions& o) {
  const model::ParameterInfo& parameter = pipeline::continuationParameter(o.param, "--param");
  if (const auto problem = scene::rangeProblem(o.to, parameter.range))
    throw scene::InputError({.origin = "--to"}, "", *problem);
  const std::optional<pipeline::BranchMeasure> measure = pipeline::parseBranchMeasure(o.measure);
  if (!measure) {
    throw scene::InputError({.origin = "--measure"}, "",
                            "expected v_mean, s_mean, period or omega_over_omega0, got \"" + o.measure + "\"");
  }
  const model::ParameterInfo* param2 = nullptr;
  if (!o.param2.empty()) {
    param2 = &pipeline::continuationParameter(o.param2, "--param2");
    if (param2 == &parameter)
      throw scene::InputError({.origin = "--param2"}, "", "must differ from --param");
    if (const auto problem = scene::rangeProblem(o.to2, param2->range))
      throw scene::InputError({.origin = "--to2"}, "", *problem);
  }
  if (const auto problem = scene::rangeProblem(o.maxStep2, scene::kLineMaxStep))
    throw scene::InputError({.origin = "--max-step2"}, "", *problem);
  std::optional<pipeline::FigureSize> size;
  if (!o.figure.empty()) {
    checkFigurePath(o.figure);
    size = figureSize(o.figureOptions, pipeline::kBifurcationShape);
  }
  const auto locks = lockOutputs({o.table, o.points, o.figure, o.lines});
  std::optional<pipeline::StoredSpecialPoint> start;
  if (!o.start.empty()) start = pipeline::readSpecialPoint(o.start, "--start");
  const scene::Scene scene = scene::loadScene(o.scenePath, parseOverrides(o.sets));
  if (!start) pipeline::checkClassifiable(scene);
  if (param2) pipeline::refuseReducedLines(scene);
  const pipeline::ContinuationResult r =
      start ? pipeline::continueFromPoint(scene, parameter, o.to, *start)
            : pipeline::continueAttractor(scene, parameter, o.to);
  // Checked before anything is written: no table without the figure asked for.
  if (const std::string why = pipeline::measureProblem(r, *measure); !why.empty() && size)
    throw scene::InputError({.origin = "--measure"}, "", why);
  std::vector<analysis::HopfLine> lines;
  std::vector<analysis::SpecialLine> others;
  if (param2) {
    const analysis::ContinuationSettings along{
        .to = o.to2,
        .step = std::min(analysis::ContinuationSettings{}.step, o.maxStep2),
        .maxStep = o.maxStep2};
    lines = pipeline::hopfLines(scene, r, *param2, along);
    others = pipeline::specialPointLines(scene, r, *param2, along);
  }
  if (size) {
    pipeline::writeBifurcationFigure(
        pipeline::bifurcationDiagram(r, *measure, scene.displayTitle()), o.figure, *size);
  }
  if (!o.table.empty()) pipeline::writeContinuationTable(r, o.table);
  if (!o.points.empty()) pipeline::writeSpecialPoints(r, o.points);
  if (param2) pipeline::writeHopfLines(lines, o.lines, others);
  // The special points on stdout, one a line: what the run found.
  for (const std::string& line : r.specialLines()) std::printf("%s\n", line.c_str());
  if (!output::Progress::quiet()) {
    std::fprintf(stderr, "spp: %s followed in %s from %.6g: %zu points, %zu special, %s%s%s%s%s\n",
                 std::string(analysis::toString(r.attractor.motion)).c_str(),
                 std::string(parameter.key).c_str(),
                 start ? start->value : parameter.of(scene.run.parameters),
                 r.points(), r.specialLines().size(), r.stop().c_str(),
                 o.table.empty() ? "" : ("; wrote " + o.table).c_str(),
                 o.points.empty() ? "" : ("; wrote " + o.points).c_str(),
                 o.figure.empty() ? "" : ("; wrote " + o.figure).c_str(),
                 o.lines.empty() ? ""
                                 : ("; " + std::to_string(lines.size() + others.size()) +
                                    " line(s), wrote " + o.lines)
                                       .c_str());
    for (const analysis::HopfLine& l : lines) {
      std::fprintf(stderr, "spp: the Hopf line from %s = %.6g: %s\n", o.param.c_str(),
                   l.points.front().param, l.stop.c_str());
    }
    for (const analysis::SpecialLine& l : others) {
      std::fprintf(stderr, "spp: the %s line from %s = %.6g: %s\n", l.name.c_str(),
                   o.param.c_str(), l.points.front().param, l.stop.c_str());
    }
  }
  return util::kExitOk;
}

}  // namespace

void addContinueCommand(CLI::App& app, Action& action) {
  auto options = std::make_shared<ContinueOptions>();
  CLI::App* command = app.add_subcommand(
      "continue",
      "Follow the scene's attractor (a straight motion, the motionless state or a periodic "
      "orbit) in one parameter, with its stability and special points");
  command->add_option("SCENE", options->scenePath, "Scene file (TOML), or a scan: a sweep file without y, every branch of it followed")->required();
  command
      ->add_option("--param", options->param,
                   "The parameter to follow it in: model.g, ... (a scene; required)")
      ->type_name("KEY");
  CLI::Option* to =
      command->add_option("--to", options->to, "The value to follow it to (a scene; required)")
          ->type_name("VALUE");
  command->add_option("--table", options->table, "The branch, a row a point (CSV)")
      ->type_name("FILE.csv");
  command
      ->add_option("--points", options->points,
                   "The special points: Hopf, fold, branch point; fold of cycles, period "
                   "doubling, torus, branch point, homoclinic (JSON)")
      ->type_name("FILE.json");
  command
      ->add_option("--start", options->start,
                   "Start at a special point of an earlier run's --points file instead of the "
                   "scene's attractor: from a Hopf point, the periodic orbit born there; from a "
                   "branch point, the other branch of equilibria (of orbits, at one of a "
                   "mirror-symmetric orbit: those that break its symmetry); from a period "
                   "doubling, the orbit of twice the period")
      ->type_name("POINTS.json#ID");
  command
      ->add_option("-o,--output", options->figure,
                   "The bifurcation diagram: stable parts solid, unstable dashed, special points "
                   "marked; PNG, or PDF, SVG or EPS (vector) by the extension")
      ->type_name("FILE.png|.pdf|.svg|.eps");
  command
      ->add_option("--measure", options->measure,
                   "The diagram's y axis: v_mean (|v|; an orbit's mean), s_mean (the "
                   "deformation s; likewise), period or omega_over_omega0 (orbits only); a scan: "
                   "its own measure")
      ->type_name("v_mean|s_mean|period|omega_over_omega0")
      ->default_str("v_mean");
  CLI::Option* param2 =
      command
          ->add_option("--param2", options->param2,
                       "Also follow each Hopf, fold, fold of cycles, period doubling, torus and "
                       "branch point (of a mirror-symmetric orbit) found in a second parameter: "
                       "its line in (KEY2, KEY), written to --lines")
          ->type_name("KEY2");
  CLI::Option* to2 =
      command->add_option("--to2", options->to2, "The value of --param2 to follow the line to")
          ->type_name("VALUE2");
  CLI::Option* maxStep2 =
      command
          ->add_option("--max-step2", options->maxStep2,
                       "The largest arclength step of the --param2 lines (over the orbit or "
                       "state and both parameters): smaller draws them more finely")
          ->type_name("S")
          ->capture_default_str();
  CLI::Option* lines =
      command->add_option("--lines", options->lines, "The lines, name,x,y (x: KEY2, y: KEY; name hopf, fold, fold-of-cycles, period-doubling, torus or branch-point)")
          ->type_name("FILE.csv");
  param2->needs(to2)->needs(lines);
  maxStep2->needs(param2);
  to2->needs(param2);
  lines->needs(param2);
  addFigureOptions(*command, options->figureOptions, "8.6cm wide, a journal's column");
  addOverrideOption(*command, options->sets);
  addQuietOption(*command);
  command->footer(helpFooter(
      "The full equations, or the reduced phi-psi ones where the scene says model.equations = "
      "\"reduced\": equilibria by Newton's method, periodic orbits by shooting (winding angles "
      "close modulo 2 pi and pi), both by pseudo-arclength continuation through folds.",
      "continuation.md"));
  CLI::Option* measure = command->get_option("--measure");
  command->callback([&action, options, to, measure] {
    const bool toGiven = to->count() > 0, measureGiven = measure->count() > 0;
    action = [options, toGiven, measureGiven] {
      if (scene::isSweepFile(options->scenePath)) {
        if (toGiven) {
          throw scene::InputError({.origin = "--to"}, "",
                                  "a scan is followed to both ends of its own axis (sweep.x); "
                                  "leave --to out");
        }
        return runContinueScan(*options, measureGiven);
      }
      if (options->param.empty()) {
        throw scene::InputError({.origin = "--param"}, "",
                                "is required for a scene (a scan file follows its own axis)");
      }
      if (!toGiven) throw scene::InputError({.origin = "--to"}, "", "is required for a scene");
      return runContinue(*options);
    };
  });
}

}  // namespace spp::cli
