#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "frame/phase_diagram.h"
#include "pipeline/sweep_run.h"

namespace spp::pipeline {

// The region boundaries of a phase diagram, found by bisection where the
// grid leaves them between two points: `spp diagram --refine K`.
struct Refinement {
  frame::DiagramLine boundaries;  // segments, one pair of points each
  std::int64_t edges = 0;         // neighbouring grid points whose motions differ
  std::int64_t runs = 0;          // the classifications the bisections made
  // A grid that places the boundaries as finely (its spacing the grid's over
  // 2^K) would classify this many: what the refinement saves.
  double equivalentGridRuns = 0;
};

// For every pair of neighbouring grid points (along x or y) whose sets of
// motions differ, `bisections` times halves the segment between them,
// classifying its midpoint from every initial state and keeping the half
// whose ends differ, so that the boundary is placed to spacing / 2^K. In each
// grid cell the points found on its sides are joined (two by a segment, more
// by segments to their centre, where regions meet). Runs in parallel on
// `threads` threads; the result does not depend on them.
Refinement refineBoundaries(const scene::Sweep& sweep, const std::vector<SweepPoint>& points,
                            int bisections, bool straightByElongation, unsigned threads,
                            const std::function<void(std::int64_t, std::int64_t)>& onRun);

}  // namespace spp::pipeline
