#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scene/overrides.h"
#include "scene/scene.h"

namespace spp::scene {

// One axis of a sweep: `steps` values of a scene key from `from` to `to`.
struct SweepAxis {
  std::string key;
  double from = 0;
  double to = 0;
  int steps = 1;
  double value(int i) const { return steps == 1 ? from : from + (to - from) * i / (steps - 1); }
};

// A sweep file (SPEC.md): a base scene, two axes, the initial states to run
// from at every point; its [time] and [integrator] override the base scene's.
struct Sweep {
  std::string path;
  std::string basePath;
  toml::table base;  // the base scene's document with the sweep's overrides
  SweepAxis x, y;    // y.key empty: a one-parameter scan
  // Scans: the quantity drawn against x ("omega_over_omega0", "eta",
  // "v_mean", "s_mean" or "period"), and whether each branch is followed by
  // starting every run from the last state of the one before (up and down).
  std::string measure = "omega_over_omega0";
  bool continuation = true;
  std::optional<double> start;  // where the branches start (default: each end)
  bool isScan() const { return y.key.empty(); }
  std::vector<toml::table> initial;  // each an [initial] table; empty: the base's
  std::string title;

  // The scene at grid point (i, k) from initial state `init`; validated.
  Scene sceneAt(int i, int k, std::size_t init) const;
  std::size_t initialCount() const { return initial.empty() ? 1 : initial.size(); }
};

// Reads and validates a sweep file; errors name file:line:col and the key (exit 2).
Sweep loadSweep(const std::string& path, const std::vector<Override>& overrides = {});

}  // namespace spp::scene
