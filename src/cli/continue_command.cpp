#include "cli/continue_command.h"

#include <cstdio>
#include <memory>

#include "cli/output_paths.h"
#include "output/output_paths.h"
#include "output/progress.h"
#include "pipeline/continuation_run.h"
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
  std::vector<std::string> sets;
};

int runContinue(const ContinueOptions& o) {
  const model::ParameterInfo& parameter = pipeline::continuationParameter(o.param, "--param");
  if (const auto problem = scene::rangeProblem(o.to, parameter.range))
    throw scene::InputError({.origin = "--to"}, "", *problem);
  const auto locks = lockOutputs({o.table, o.points});
  const scene::Scene scene = scene::loadScene(o.scenePath, parseOverrides(o.sets));
  pipeline::checkClassifiable(scene);
  const pipeline::ContinuationResult r = pipeline::continueAttractor(scene, parameter, o.to);
  if (!o.table.empty()) pipeline::writeContinuationTable(r, o.table);
  if (!o.points.empty()) pipeline::writeSpecialPoints(r, o.points);
  // The special points on stdout, one a line: what the run found.
  for (const std::string& line : r.specialLines()) std::printf("%s\n", line.c_str());
  if (!output::Progress::quiet()) {
    std::fprintf(stderr, "spp: %s followed in %s from %.6g: %zu points, %zu special, %s%s%s\n",
                 std::string(analysis::toString(r.attractor.motion)).c_str(),
                 std::string(parameter.key).c_str(), parameter.of(scene.run.parameters), r.points(),
                 r.specialLines().size(), r.stop().c_str(),
                 o.table.empty() ? "" : ("; wrote " + o.table).c_str(),
                 o.points.empty() ? "" : ("; wrote " + o.points).c_str());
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
  command->add_option("SCENE", options->scenePath, "Scene file (TOML)")->required();
  command->add_option("--param", options->param, "The parameter to follow it in: model.g, ...")
      ->type_name("KEY")
      ->required();
  command->add_option("--to", options->to, "The value to follow it to")
      ->type_name("VALUE")
      ->required();
  command->add_option("--table", options->table, "The branch, a row a point (CSV)")
      ->type_name("FILE.csv");
  command
      ->add_option("--points", options->points,
                   "The special points: Hopf, fold, branch point; fold of cycles, period "
                   "doubling, torus, homoclinic (JSON)")
      ->type_name("FILE.json");
  addOverrideOption(*command, options->sets);
  addQuietOption(*command);
  command->footer(helpFooter(
      "The full equations: equilibria by Newton's method, periodic orbits by shooting, both "
      "by pseudo-arclength continuation through folds.",
      "continuation.md"));
  command->callback([&action, options] { action = [options] { return runContinue(*options); }; });
}

}  // namespace spp::cli
