#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/measure.h"
#include "analysis/motion_classifier.h"
#include "scene/overrides.h"
#include "scene/scene.h"
#include "util/enum_names.h"

namespace spp::scene {

// A model parameter a sweep can vary: its scene key, where it is among the
// parameters, and its symbol on the figure's axis.
struct SweepKey {
  std::string name;  // "model.gamma"
  double model::Parameters::*member;
  std::string_view label;  // "γ"
};
// gamma, kappa, a, b, then the strength of every force.
const std::vector<SweepKey>& sweepKeys();

// One axis of a sweep: `steps` values of a parameter from `from` to `to`.
struct SweepAxis {
  SweepKey key;
  double from = 0;
  double to = 0;
  int steps = 1;
  // The value at step i: from and to exactly at the ends, and between them
  // the nearest 15-digit decimal, so that a grid of decimal steps has decimal
  // points (0.05, not 0.049999999999999996) that --set reproduces exactly.
  double value(int i) const;
  // The grid's spacing (1 for a single step), for symbol sizes and padding.
  double spacing() const { return steps > 1 ? (to - from) / (steps - 1) : 1.0; }
};

// A line of the reduced two-variable equations that a diagram draws where its
// sweep asks for it ([diagram] lines): computed, not closed-form.
enum class ReducedLine {
  kSaddleHomoclinic,  // where circular-drift ends (gravity-like force, Figs 1(a), 1(b))
  kCircularZigzag1,   // where circular ends (electric-like force, Fig 6)
};
inline constexpr util::NameTable<ReducedLine, 2> kReducedLineNames{{
    {"saddle-homoclinic", ReducedLine::kSaddleHomoclinic},
    {"circular-zigzag1", ReducedLine::kCircularZigzag1},
}};

// A line of special points that continuation computes across a two-axis
// diagram ([[diagram.follow]]): the attractor `of` is found at (x, y) =
// `at` (from the sweep's initial states), followed in y towards `toward`
// until its first special point of kind `point`, and that point followed in
// x to both ends of the grid.
// "branch-point" is a branch point of cycles (of a mirror-symmetric orbit).
enum class FollowedPoint { kHopf, kFold, kFoldOfCycles, kPeriodDoubling, kTorus, kBranchPoint };
inline constexpr util::NameTable<FollowedPoint, 6> kFollowedPointNames{{
    {"hopf", FollowedPoint::kHopf},
    {"fold", FollowedPoint::kFold},
    {"fold-of-cycles", FollowedPoint::kFoldOfCycles},
    {"period-doubling", FollowedPoint::kPeriodDoubling},
    {"torus", FollowedPoint::kTorus},
    {"branch-point", FollowedPoint::kBranchPoint},
}};
inline constexpr util::NameTable<analysis::Motion, 6> kFollowedMotionNames{{
    {"motionless", analysis::Motion::kMotionless},
    {"straight", analysis::Motion::kStraight},
    {"circular", analysis::Motion::kCircular},
    {"circular-drift", analysis::Motion::kCircularDrift},
    {"zigzag-1", analysis::Motion::kZigzag1},
    {"zigzag-2", analysis::Motion::kZigzag2},
}};
struct FollowedLine {
  FollowedPoint point = FollowedPoint::kHopf;
  analysis::Motion of = analysis::Motion::kZigzag1;
  double x = 0.0, y = 0.0;  // `at`
  double toward = 0.0;
  std::string label;  // in the legend: "zigzag-1 torus (continuation)" unless given
  // Where a line that cannot be found is reported: `of` (no initial state
  // reaches it) and `point` (its branch has no such point).
  SourceLocation whereOf, wherePoint;
  std::string keyOf, keyPoint;
};

// A sweep file: a base scene, one or two axes, the initial states to run from
// at every point; its [time] and [integrator] override the base scene's.
struct Sweep {
  std::string path;
  std::string basePath;
  std::string title;
  Scene base;  // with the sweep's [time] and [integrator]
  SweepAxis x;
  std::optional<SweepAxis> y;  // absent: a one-parameter scan
  // Scans: the quantity drawn against x, and whether each branch is followed
  // by starting every run from the last state of the one before (up and down).
  analysis::Measure measure = analysis::Measure::kOmegaRatio;
  bool continuation = true;
  // Where the branches start, each value an up and a down branch from every
  // initial state; empty: the upward ones at `from`, the downward at `to`.
  std::vector<double> start;
  std::vector<simulation::InitialState> initial;  // empty: the base's
  std::vector<ReducedLine> lines;                 // [diagram] lines, in the file's order
  std::vector<FollowedLine> follow;               // [[diagram.follow]], in the file's order

  bool isScan() const { return !y.has_value(); }
  int rows() const { return y ? y->steps : 1; }
  std::size_t initialCount() const { return initial.empty() ? 1 : initial.size(); }
  // The run at grid point (i, k) from initial state `init`: runAtValues at
  // the axes' values there.
  simulation::RunSpec runAt(int i, int k, std::size_t init) const;
  // The run anywhere in the plane (between grid points, for refinement), its
  // parameters checked as the grid's were when the file was read; `y` is
  // ignored in a scan. Throws std::invalid_argument out of range.
  simulation::RunSpec runAtValues(double x, double y, std::size_t init) const;
  const std::string& displayTitle() const { return title.empty() ? path : title; }
};

// Whether the file at `path` is a sweep file (it has [sweep]); false for
// one that cannot be read or parsed, which the scene loader then explains.
bool isSweepFile(const std::string& path);

// Reads and validates a sweep file, every grid point included; errors name
// file:line:col and the key (exit 2).
Sweep loadSweep(const std::string& path, const std::vector<Override>& overrides = {});

// The same from text in memory; `path` names it and is where `base` is
// looked up from.
Sweep parseSweep(std::string_view text, const std::string& path,
                 const std::vector<Override>& overrides = {});

}  // namespace spp::scene
