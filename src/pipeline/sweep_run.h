#pragma once

#include <cstdint>
#include <functional>
#include <optional>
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

// The quantity a scan draws, from a classification; nullopt where it does not apply.
std::optional<double> measureOf(const analysis::Classification& c, const std::string& measure);

// Classifies every grid point from every initial state on `threads` threads
// (0: one a core). The result is in grid order whatever the threads did.
std::vector<SweepPoint> runSweep(
    const scene::Sweep& sweep, unsigned threads,
    const std::function<void(std::int64_t done, std::int64_t total)>& onPoint);

// A one-parameter scan: each initial state's branch followed up and down in x,
// each run starting from the last state of the one before (a branch is one
// thread's work); without continuation, every run from its initial state.
std::vector<SweepPoint> runScan(
    const scene::Sweep& sweep, unsigned threads,
    const std::function<void(std::int64_t done, std::int64_t total)>& onPoint);

// The table of SPEC.md: x,y,init,motion,period,omega_over_omega0,v_mean,s_mean,eta
// (for a scan y is empty and a column `branch`, up or down, follows).
void writeSweepTable(const std::vector<SweepPoint>& points, const std::string& path, bool scan);

}  // namespace spp::pipeline
