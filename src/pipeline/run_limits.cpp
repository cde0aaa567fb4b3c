#include "pipeline/run_limits.h"

#include "pipeline/classify_run.h"
#include "scene/input_error.h"
#include "scene/limits.h"

namespace spp::pipeline {

void checkClassifiable(const scene::Scene& scene) {
  const double total = simulation::endTime(scene.run);
  if (total <= kClassifyTimeLimit) return;
  // The larger of the two is the one to blame.
  const std::string key =
      scene.run.time.transient > scene.run.time.duration ? "time.transient" : "time.duration";
  throw scene::InputError(scene.where(key), key,
                          "transient + duration = " + scene::formatCount(total) +
                              " is beyond what a classification integrates (" +
                              scene::formatCount(kClassifyTimeLimit) + " time units in all)");
}

void checkPortrait(const scene::Scene& scene) {
  const double samples = scene.run.time.duration / 0.01;
  if (samples <= scene::kMaxStoredSamples) return;
  throw scene::InputError(
      scene.where("time.duration"), "time.duration",
      "a portrait keeps a curve sample every 0.01: " + scene::formatCount(samples) +
          " samples, more than " + scene::formatCount(scene::kMaxStoredSamples));
}

}  // namespace spp::pipeline
