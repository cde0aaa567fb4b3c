#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "analysis/motion_classifier.h"
#include "simulation/initial_box.h"
#include "simulation/run_spec.h"

namespace spp::pipeline {

// One attractor that initial states of a box end on, and its basin.
struct Attractor {
  analysis::Classification motion;   // of its first state
  simulation::InitialState initial;  // its first state, in drawing order
  std::int64_t count = 0;
  double fraction = 0;  // of the states drawn
};

struct Basins {
  std::vector<Attractor> attractors;  // the largest basin first
  std::int64_t samples = 0;
  std::int64_t failed = 0;  // runs that failed numerically
  // Each state's attractor, in drawing order: an index into `attractors`,
  // -1 where its run failed.
  std::vector<int> attractorOf;
};

// The same attractor: the same motion, and for a periodic one the same period
// (to 1e-3 of it: periods are measured to about 1e-5), for a straight one the
// same direction and elongation (phi and psi to 1e-3 rad), so that mirror
// images (circular clockwise and counter-clockwise, a zigzag and its mirror)
// are one attractor, as the paper counts them.
bool sameAttractor(const analysis::Classification& a, const analysis::Classification& b);

// `spp basins`: classifies every state of `starts` from the run's parameters
// and times and groups them by attractor, on `threads` threads (0: one a
// core). The result does not depend on the threads.
Basins findBasins(const simulation::RunSpec& run,
                  const std::vector<simulation::InitialState>& starts, unsigned threads,
                  const std::function<void(std::int64_t done, std::int64_t total)>& onRun);

// findBasins in two parts, for a distributed run (src/distributed) that
// classifies the states on other processes: one state's verdict (nothing
// where its run fails numerically), and the grouping of every verdict, in
// drawing order.
std::optional<analysis::Classification> classifyStart(const simulation::RunSpec& run,
                                                      const simulation::InitialState& start);
Basins groupBasins(const std::vector<simulation::InitialState>& starts,
                   const std::vector<std::optional<analysis::Classification>>& results);

}  // namespace spp::pipeline
