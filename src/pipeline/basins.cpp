#include "pipeline/basins.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <optional>

#include "model/angles.h"
#include "pipeline/classify_run.h"
#include "simulation/run.h"
#include "util/worker_pool.h"

namespace spp::pipeline {

bool sameAttractor(const analysis::Classification& a, const analysis::Classification& b) {
  if (a.motion != b.motion || a.periodic != b.periodic) return false;
  if (a.period && b.period && std::abs(*a.period - *b.period) > 1e-3 * *a.period) return false;
  if (a.motion == analysis::Motion::kStraight) {
    auto near = [](const std::optional<double>& x, const std::optional<double>& y, double period) {
      if (!x || !y) return x.has_value() == y.has_value();
      return std::abs(std::remainder(*x - *y, period)) < 1e-3;
    };
    if (!near(a.phi, b.phi, model::kTwoPi) || !near(a.psi, b.psi, model::kPi)) return false;
  }
  return true;
}

Basins findBasins(const simulation::RunSpec& run,
                  const std::vector<simulation::InitialState>& starts, unsigned threads,
                  const std::function<void(std::int64_t, std::int64_t)>& onRun) {
  const auto total = static_cast<std::int64_t>(starts.size());
  std::vector<std::optional<analysis::Classification>> results(starts.size());
  std::atomic<std::int64_t> done{0};
  std::mutex reporting;
  util::WorkerPool pool(threads);
  util::parallelFor(pool, starts.size(), [&](std::size_t i) {
    results[i] = classifyStart(run, starts[i]);
    const std::int64_t finished = ++done;
    if (onRun) {
      std::lock_guard lock(reporting);
      onRun(finished, total);
    }
  });
  return groupBasins(starts, results);
}

std::optional<analysis::Classification> classifyStart(const simulation::RunSpec& run,
                                                      const simulation::InitialState& start) {
  simulation::RunSpec one = run;
  one.initial = start;
  try {
    return classifyRun(one);
  } catch (const simulation::SimulationFailure&) {
    // Counted apart: a diverging state has no attractor.
    return std::nullopt;
  }
}

Basins groupBasins(const std::vector<simulation::InitialState>& starts,
                   const std::vector<std::optional<analysis::Classification>>& results) {
  const auto total = static_cast<std::int64_t>(starts.size());
  // Grouped in drawing order, so that a basin's representative and the
  // order of equal basins do not depend on the threads.
  Basins b;
  b.samples = total;
  std::vector<int> found(starts.size(), -1);  // in order of first appearance
  for (std::size_t i = 0; i < starts.size(); ++i) {
    if (!results[i]) {
      ++b.failed;
      continue;
    }
    auto group = std::find_if(b.attractors.begin(), b.attractors.end(), [&](const Attractor& a) {
      return sameAttractor(a.motion, *results[i]);
    });
    if (group == b.attractors.end()) {
      b.attractors.push_back({.motion = *results[i], .initial = starts[i]});
      group = b.attractors.end() - 1;
    }
    ++group->count;
    found[i] = static_cast<int>(group - b.attractors.begin());
  }
  for (Attractor& a : b.attractors)
    a.fraction = static_cast<double>(a.count) / static_cast<double>(total);
  std::vector<int> order(b.attractors.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
    return b.attractors[static_cast<std::size_t>(x)].count >
           b.attractors[static_cast<std::size_t>(y)].count;
  });
  std::vector<Attractor> sorted;
  std::vector<int> rank(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    sorted.push_back(b.attractors[static_cast<std::size_t>(order[k])]);
    rank[static_cast<std::size_t>(order[k])] = static_cast<int>(k);
  }
  b.attractors = std::move(sorted);
  b.attractorOf.reserve(found.size());
  for (const int g : found) b.attractorOf.push_back(g < 0 ? -1 : rank[static_cast<std::size_t>(g)]);
  return b;
}

}  // namespace spp::pipeline
