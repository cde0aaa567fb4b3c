#pragma once

#include <string>
#include <vector>

#include "pipeline/sweep_run.h"

namespace spp::pipeline {

// The dynamical phase diagram of a sweep (the paper's Figs 1 and 6): a symbol
// for every motion found at every grid point and, over the gamma-g or
// gamma-h plane, the analytic lines (g* of eq N1.5; h_H, h*, h_p).
void writeDiagramFigure(const scene::Sweep& sweep, const std::vector<SweepPoint>& points,
                        const std::string& path, int width, int height);

// A one-parameter scan (the paper's Figs 4, 5, 9, 11): the sweep's measure
// against x, a symbol for the motion at each run; over h, v_pf (eq 3-2.20)
// where the measure is the speed.
void writeScanFigure(const scene::Sweep& sweep, const std::vector<SweepPoint>& points,
                     const std::string& path, int width, int height);

}  // namespace spp::pipeline
