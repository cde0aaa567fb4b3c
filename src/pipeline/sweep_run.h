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
};

// Classifies every grid point from every initial state on `threads` threads
// (0: one a core). The result is in grid order whatever the threads did.
std::vector<SweepPoint> runSweep(
    const scene::Sweep& sweep, unsigned threads,
    const std::function<void(std::int64_t done, std::int64_t total)>& onPoint);

// The table of SPEC.md: x,y,init,motion,period,omega_over_omega0,v_mean,s_mean,eta.
void writeSweepTable(const std::vector<SweepPoint>& points, const std::string& path);

}  // namespace spp::pipeline
