#include "cli/classify_command.h"

#include <cstdio>
#include <memory>

#include "output/classification_json.h"
#include "output/progress.h"
#include "pipeline/classify_run.h"
#include "pipeline/run_limits.h"
#include "scene/scene_loader.h"
#include "util/exit_codes.h"

namespace spp::cli {
namespace {

// The progress line counts time integrated towards the longest a run may take.
constexpr double kClassifyTimeLimitForProgress = pipeline::kClassifyTimeLimit;

struct ClassifyOptions {
  std::string scenePath;
  bool json = false;
  std::vector<std::string> sets;
};

int runClassify(const ClassifyOptions& o) {
  const scene::Scene scene = scene::loadScene(o.scenePath, parseOverrides(o.sets));
  pipeline::checkClassifiable(scene);
  output::Progress progress("classify", kClassifyTimeLimitForProgress, "t");
  const analysis::Classification c = pipeline::classifyRun(
      scene.run, pipeline::kClassifyTimeLimit, nullptr, [&](double t) { progress.update(t); });
  progress.finish();
  std::printf("%s\n", output::classificationJson(c).c_str());
  if (!c.reason.empty() && (c.motion == analysis::Motion::kUnclassified || !c.settled)) {
    std::fprintf(stderr, "spp classify: %s%s: %s\n",
                 std::string(analysis::toString(c.motion)).c_str(),
                 c.settled ? "" : ", not settled", c.reason.c_str());
  }
  return util::kExitOk;
}

}  // namespace

void addClassifyCommand(CLI::App& app, Action& action) {
  auto options = std::make_shared<ClassifyOptions>();
  CLI::App* command = app.add_subcommand(
      "classify", "Run past the transient and name the motion (one JSON object on stdout)");
  command->add_option("SCENE", options->scenePath, "Scene file (TOML)")->required();
  command->add_flag("--json", options->json,
                    "JSON output, the default and only format (the flag is accepted for scripts)");
  addOverrideOption(*command, options->sets);
  addQuietOption(*command);
  command->footer(
      helpFooter("motion: motionless, straight, circular, circular-drift, zigzag-1, zigzag-2 or "
                 "unclassified; every field present, null where it does not apply.",
                 "outputs.md#classify"));
  command->callback([&action, options] { action = [options] { return runClassify(*options); }; });
}

}  // namespace spp::cli
