#include "cli/simulate_command.h"

#include <cmath>
#include <cstdio>
#include <memory>

#include "cli/output_paths.h"
#include "output/atomic_file.h"
#include "output/csv_writer.h"
#include "output/progress.h"
#include "scene/input_error.h"
#include "scene/limits.h"
#include "scene/scene_loader.h"
#include "simulation/run.h"
#include "util/exit_codes.h"

namespace spp::cli {
namespace {

struct SimulateOptions {
  std::string scenePath;
  std::string csvPath = "-";
  double every = 0.01;
  std::vector<std::string> sets;
};

int runSimulate(const SimulateOptions& o) {
  if (!(o.every > 0.0) || !std::isfinite(o.every)) {
    throw scene::InputError({.origin = "--every"}, "", "must be a finite number > 0");
  }
  // Everything is validated before anything is opened for writing.
  const scene::Scene scene = scene::loadScene(o.scenePath, parseOverrides(o.sets));
  const simulation::TimeSettings& time = scene.run.time;
  if (!(time.duration / o.every <= scene::kMaxCsvRows)) {
    char message[160];
    std::snprintf(message, sizeof message,
                  "--every %g with time.duration = %g gives %.3g rows, more than 1e9", o.every,
                  time.duration, time.duration / o.every);
    throw scene::InputError(scene.where("time.duration"), "time.duration", message);
  }

  const auto locks = lockOutputs({o.csvPath});
  std::unique_ptr<output::AtomicFile> file;
  std::FILE* out = stdout;
  if (o.csvPath != "-") {
    file = std::make_unique<output::AtomicFile>(o.csvPath);
    out = file->handle();
  }
  output::CsvWriter writer(out);
  writer.header();
  output::Progress progress("simulate", simulation::endTime(scene.run), "t");
  simulation::RunCallbacks callbacks;
  callbacks.onSample = [&](const simulation::Sample& s) { writer.row(s); };
  callbacks.onProgress = [&](double t) { progress.update(t); };
  simulation::run(scene.run, o.every, callbacks);
  progress.finish();
  writer.finish(file ? o.csvPath.c_str() : "standard output");
  if (file) file->commit();
  return util::kExitOk;
}

}  // namespace

void addSimulateCommand(CLI::App& app, Action& action) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* command =
      app.add_subcommand("simulate", "Integrate a scene and print its sampled trajectory as CSV");
  command->add_option("SCENE", options->scenePath, "Scene file (TOML)")->required();
  command
      ->add_option("--csv", options->csvPath, "Write the CSV here (default '-': standard output)")
      ->type_name("FILE");
  command
      ->add_option("--every", options->every,
                   "Sampling interval in time units, from the end of the transient")
      ->type_name("DT")
      ->default_val(0.01);
  addOverrideOption(*command, options->sets);
  addQuietOption(*command);
  command->footer(helpFooter(
      "Columns: t,x,y,v1,v2,S11,S12,v,phi,s,theta,psi; numbers in the shortest form that reads "
      "back to the same double. A reader that stops reading (| head) ends spp quietly.",
      "outputs.md#simulate"));
  command->callback([&action, options] { action = [options] { return runSimulate(*options); }; });
}

}  // namespace spp::cli
