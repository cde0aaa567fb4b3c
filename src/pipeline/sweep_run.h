#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "analysis/motion_classifier.h"
#include "scene/sweep.h"

namespace spp::pipeline {

struct SweepPoint {
  int i = 0, k = 0;      // grid indices
  std::size_t init = 0;  // which initial state
  double x = 0, y = 0;
  analysis::Classification result;
  std::string failure;  // a numerical failure at this point, if any
  int branch = 0;       // scans with continuation: +1 followed upward in x, -1 downward
};

// Called after each run with (runs done, runs in all).
using SweepProgress = std::function<void(std::int64_t done, std::int64_t total)>;

// Classifies every grid point from every initial state on `threads` threads
// (0: one a core). The result is in grid order whatever the threads did.
std::vector<SweepPoint> runSweep(const scene::Sweep& sweep, unsigned threads,
                                 const SweepProgress& onPoint);

// A one-parameter scan: each initial state's branch followed up and down in x,
// each run starting from the last state of the one before (a branch is one
// thread's work); without continuation, every run from its initial state.
std::vector<SweepPoint> runScan(const scene::Sweep& sweep, unsigned threads,
                                const SweepProgress& onPoint);

// The table: x,y,init,motion,period,omega_over_omega0,v_mean,s_mean,eta (for a
// scan y is empty and a column `branch`, up or down, follows); numbers in the
// shortest form that reads back to the same double.
void writeSweepTable(const std::vector<SweepPoint>& points, const std::string& path, bool scan);

}  // namespace spp::pipeline
