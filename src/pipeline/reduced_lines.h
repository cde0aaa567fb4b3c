#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "analysis/motion_classifier.h"
#include "scene/sweep.h"
#include "simulation/run_spec.h"

// Bifurcation lines computed from the reduced two-variable phi-psi equations
// (sections 6 and 7), drawn beside the closed-form lines of the paper's phase
// diagrams: the saddle-homoclinic line of Figs 1(a) and 1(b) (thin solid) and
// the circular / zigzag-1 line of Fig 6 (thin dotted).
namespace spp::pipeline {

// How a column's point was found (reducedTransitionLine).
enum class FoundBy {
  kSearch,        // the column's rows from the bottom, the first change bisected
  kSearchedLoop,  // so, then pinned to the saddle loop's zero there
  kBracket,       // a bracket about the line's course, bisected
  kLoop,          // the saddle loop of the column before, followed to its zero here
};

// A line in a sweep's (x, y) plane; NaN points break it.
struct ComputedLine {
  std::string name;  // "saddle-homoclinic", "circular-zigzag1"
  std::vector<Eigen::Vector2d> points;
  std::vector<FoundBy> foundBy;  // for each point (reducedTransitionLine's lines)
};

// The reduced-equation run behind the lines at column i and y-axis value y,
// whatever the sweep's own [time] and [integrator] (those are for the full
// model): transient 40 and window 200 (longer where that leaves the motion
// unclassified), dopri5 at rtol 1e-9 and atol 1e-12; its initial state is
// the caller's. reduced_lines.cpp gives the reasons.
simulation::RunSpec reducedRunAt(const scene::Sweep& sweep, int i, double y);

// The initial states (phi, psi) of the reduced equations every point is run
// from (reduced_lines.cpp says why these).
const std::vector<simulation::InitialState>& reducedInitialStates();

// The motion of the reduced equations at column i of the sweep's grid and
// y-axis value y. With `from` (a state on the `below` attractor at a smaller
// y: the branch followed upwards), that run decides where it ends in `below`
// or `above`. Otherwise, and where it fails or ends in a third motion, the
// runs from reducedInitialStates(): `below` as soon as one ends there (the
// line is where `below` stops existing), else `above` if any ended there,
// else what the first ended in (kUnclassified where it failed numerically).
// With belowEnd, the end state of the run that ended in `below` is stored
// there, to follow the branch further.
//
// Following the branch matters where `below` coexists with `above`: in Fig 6
// at gamma 1.1 to 3, zigzag-1 appears a little (6e-5 at gamma 1.1, 1.5e-6
// at 3) below where the circular motion ends, and from the fixed starts
// alone the line would be drawn where zigzag-1 appears.
analysis::Motion reducedMotionAt(const scene::Sweep& sweep, int i, double y, analysis::Motion below,
                                 analysis::Motion above,
                                 const simulation::InitialState* from = nullptr,
                                 simulation::InitialState* belowEnd = nullptr);

// Where, going up each x column of the sweep's grid, the reduced two-variable
// equations' motion first changes from `below` to `above`: the grid's rows
// classified in increasing y, and the first change between neighbours
// bisected on y to `ytol` (the point is within ytol / 2 of where the
// classification changes). Rows and midpoints follow the `below` branch
// upwards from the row or midpoint below them that ended in it
// (reducedMotionAt), so that where `below` coexists with `above` the line is
// where `below` stops existing. A change hidden inside a pair of rows
// X -> above or below -> X (an interval of `below` or `above` narrower than
// a row: reduced_lines.cpp, bisect) counts too. The column's rows above the
// first change are not run; nor are rows where `below` is a winding motion
// and no orbit can wind (analysis::windingPossible).
//
// Columns are taken in chains of eight along x, each chain the same
// whatever the threads (the points depend on where chains start, not on
// the threads). The first of a chain is searched as above; the next ones
// follow the line's course from the points before them: the below -> above
// change inside a bracket about their extrapolation, bisected to ytol,
// which need not be the column's first change (its rows under the bracket
// are not run), and searched as above where that bracket holds no change.
// With `loops`, where the change found is a saddle's loop round the
// cylinder (analysis/saddle_loop.h: its split changes sign within 4e-6 of
// it), the point is the loop's zero instead, to 1e-10, and the next columns
// of the chain follow that loop by its split (reduced_lines.cpp, chain,
// says why and where it is lost). One point a column, (x, NaN) where there
// is none, which breaks the line; foundBy says how each was found. Chains
// run in parallel on `threads` threads (0: one a core). Throws
// std::invalid_argument for a one-axis scan or ytol <= 0.
ComputedLine reducedTransitionLine(const scene::Sweep& sweep, analysis::Motion below,
                                   analysis::Motion above, double ytol, unsigned threads,
                                   const std::string& name, bool loops = false);

// circular-drift -> zigzag-1 (gravity, Figs 1(a), 1(b) and 10), ytol 1e-6,
// with loops: the line is the saddle's homoclinic orbit, where the
// circular-drift orbit ends (Fig 10).
ComputedLine saddleHomoclinicLine(const scene::Sweep& sweep, unsigned threads);
// circular -> zigzag-1 (electric-like force, Fig 6), ytol 1e-6, without
// loops: the circular orbit outlives the saddles' loop, which is where
// zigzag-1 appears (8.7e-6 below the line at gamma = 1.4, 1.5e-6 at 3).
ComputedLine circularZigzagLine(const scene::Sweep& sweep, unsigned threads);

}  // namespace spp::pipeline
