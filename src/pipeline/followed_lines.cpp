#include "pipeline/followed_lines.h"

#include <algorithm>
#include <functional>
#include <future>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/hopf_curve.h"
#include "analysis/orbit_continuation.h"
#include "frame/phase_diagram.h"
#include "pipeline/continuation_run.h"
#include "scene/input_error.h"
#include "util/number_text.h"

namespace spp::pipeline {
namespace {

using scene::FollowedPoint;

// A bound on each half's work: the paper's lines take tens of points.
constexpr int kMaxPointsEachWay = 400;
// Twice continuation's largest step: a line drawn over grid cells of 0.1
// needs no point closer than that, each point is converged all the same.
constexpr double kLineStep = 0.1;

struct Start {
  scene::Scene scene;
  ContinuationResult branch;
};

// 2.5, 0.628329: a number as the sweep file would write it.
std::string number(double x) { return util::numberText(x); }

// The first initial state whose run ends on `f.of` at `at`, its branch
// followed in y towards `toward` until its first point of the kind asked.
Start startOf(const scene::Sweep& sweep, const scene::FollowedLine& f,
              const model::ParameterInfo& y) {
  std::vector<std::string> reached;
  for (std::size_t k = 0; k < sweep.initialCount(); ++k) {
    scene::Scene scene = sweep.base;
    scene.run = sweep.runAtValues(f.x, f.y, k);
    const FoundAttractor found = findAttractor(scene);
    if (found.classification.motion == f.of) {
      return {scene, continueAttractor(scene, found, y, f.toward,
                                       util::nameOf(scene::kFollowedPointNames, f.point))};
    }
    const std::string name(analysis::toString(found.classification.motion));
    if (std::find(reached.begin(), reached.end(), name) == reached.end()) reached.push_back(name);
  }
  std::string list;
  for (const std::string& name : reached) list += (list.empty() ? "" : ", ") + name;
  throw scene::InputError(f.whereOf, f.keyOf,
                          "no initial state of the sweep reaches " +
                              std::string(analysis::toString(f.of)) + " at " + sweep.x.key.name +
                              " = " + number(f.x) + ", " + sweep.y->key.name + " = " + number(f.y) +
                              "; they reach " + list);
}

// Each special point's line between its value and `to` in x, as (x, y),
// and why it ended.
using Half = std::vector<frame::Vec2>;
struct Ended {
  Half points;
  std::string stop;
};

template <class Line>
Ended endedOf(const Line& line) {
  Ended e{.points = {}, .stop = line.stop};
  for (const auto& p : line.points) e.points.emplace_back(p.param2, p.param);
  return e;
}

std::optional<analysis::OrbitSpecialType> orbitType(FollowedPoint p) {
  switch (p) {
    case FollowedPoint::kFoldOfCycles:
      return analysis::OrbitSpecialType::kFoldOfCycles;
    case FollowedPoint::kPeriodDoubling:
      return analysis::OrbitSpecialType::kPeriodDoubling;
    case FollowedPoint::kTorus:
      return analysis::OrbitSpecialType::kTorus;
    case FollowedPoint::kBranchPoint:
      return analysis::OrbitSpecialType::kBranchPoint;
    case FollowedPoint::kHopf:
    case FollowedPoint::kFold:
      return std::nullopt;
  }
  return std::nullopt;
}

// An entry's line, ready to follow: `half` follows the special point from
// its value to `end` in x.
struct Prepared {
  const scene::FollowedLine* entry;
  std::string pointName;
  std::function<Ended(double)> half;
};

// Finds the entry's special point (its errors, at the entry's keys, come
// here, before any line is followed).
Prepared prepare(const scene::Sweep& sweep, const scene::FollowedLine& f) {
  const model::ParameterInfo& y = continuationParameter(sweep.y->key.name, "[diagram.follow]");
  const model::ParameterInfo& x = continuationParameter(sweep.x.key.name, "[diagram.follow]");
  const Start start = startOf(sweep, f, y);
  const model::Parameters base = start.scene.run.parameters;
  Prepared prepared{.entry = &f,
                    .pointName = std::string(util::nameOf(scene::kFollowedPointNames, f.point)),
                    .half = {}};
  auto missing = [&] {
    return scene::InputError(f.wherePoint, f.keyPoint,
                             "the " + std::string(analysis::toString(f.of)) + " branch from " +
                                 sweep.y->key.name + " = " + number(f.y) + " towards " +
                                 number(f.toward) + " has no " + pointWords(prepared.pointName) +
                                 " (it " + start.branch.stop() + ")");
  };
  if (const auto type = orbitType(f.point)) {
    if (!start.branch.orbits && f.point == FollowedPoint::kBranchPoint) {
      throw scene::InputError(f.wherePoint, f.keyPoint,
                              "a branch point is followed on a branch of periodic orbits; " +
                                  std::string(analysis::toString(f.of)) +
                                  " is a branch of equilibria");
    }
    if (!start.branch.orbits) throw missing();
    const auto& special = start.branch.orbits->special;
    const auto s =
        std::find_if(special.begin(), special.end(),
                     [&](const analysis::OrbitSpecialPoint& p) { return p.type == *type; });
    if (s == special.end()) throw missing();
    prepared.half = [base, &x, &y, t = *type, at = s->at](double end) {
      return endedOf(analysis::continueOrbitSpecialLine(
          base, y, x, t, at.state, at.period, at.param,
          {.to = end, .maxStep = kLineStep, .maxPoints = kMaxPointsEachWay}));
    };
  } else {
    if (!start.branch.equilibria) throw missing();
    const auto want = f.point == FollowedPoint::kHopf ? analysis::SpecialType::kHopf
                                                      : analysis::SpecialType::kFold;
    const auto& special = start.branch.equilibria->special;
    const auto s = std::find_if(special.begin(), special.end(),
                                [&](const analysis::SpecialPoint& p) { return p.type == want; });
    if (s == special.end()) throw missing();
    const model::FullModel::Core state = s->at.state.head<4>();
    prepared.half = [base, &x, &y, want, state, value = s->at.param](double end) {
      const analysis::ContinuationSettings settings{
          .to = end, .maxStep = kLineStep, .maxPoints = kMaxPointsEachWay};
      return want == analysis::SpecialType::kHopf
                 ? endedOf(analysis::continueHopfLine(base, y, x, state, value, settings))
                 : endedOf(analysis::continueFoldLine(base, y, x, state, value, settings));
    };
  }
  return prepared;
}

// The line from its two halves (followed down and up in x from the point).
frame::DiagramLine lineOf(const Prepared& p, Ended low, Ended up, std::vector<std::string>* stops) {
  const scene::FollowedLine& f = *p.entry;
  Half line = std::move(low.points);
  std::reverse(line.begin(), line.end());
  if (!line.empty() && !up.points.empty()) up.points.erase(up.points.begin());  // the start, twice
  line.insert(line.end(), up.points.begin(), up.points.end());
  if (stops) {
    // The entry's at and toward: two entries of one label (a torus's two
    // lines) tell apart.
    const std::string entry = " line (at = [" + number(f.x) + ", " + number(f.y) +
                              "], toward = " + number(f.toward) + "): ";
    for (const std::string* why : {&low.stop, &up.stop}) {
      if (!why->empty() && why->find("reached") != 0) {
        stops->push_back("the " + f.label + entry + *why);
      }
    }
  }

  frame::DiagramLine l;
  l.points = std::move(line);
  analysis::Classification motion;
  motion.motion = f.of;
  l.color = frame::colorOf(frame::symbolOf(motion, false));
  l.widthPt = 1.0;
  // Dotted: a motion's branch point line beside its fold or torus line, in
  // the same colour, (Fig 6's zigzag-2 is bounded by both) is told apart.
  l.dotted = f.point == FollowedPoint::kBranchPoint;
  l.label = f.label;
  l.name = p.pointName;
  return l;
}

}  // namespace

std::vector<frame::DiagramLine> followedLines(const scene::Sweep& sweep,
                                              std::vector<std::string>* stops) {
  std::vector<Prepared> prepared;
  for (const scene::FollowedLine& f : sweep.follow) prepared.push_back(prepare(sweep, f));
  // Every half of every line on a thread of its own: a line's points are
  // found one after another, and an entry at the grid's edge has one half
  // (Fig 6's zigzag-2 lines from gamma = 4 run side by side, not in turn).
  const double lo = std::min(sweep.x.from, sweep.x.to), hi = std::max(sweep.x.from, sweep.x.to);
  struct Running {
    std::future<Ended> down, up;
  };
  std::vector<Running> running(prepared.size());
  for (std::size_t k = 0; k < prepared.size(); ++k) {
    const Prepared& p = prepared[k];
    if (p.entry->x > lo) running[k].down = std::async(std::launch::async, p.half, lo);
    if (p.entry->x < hi) running[k].up = std::async(std::launch::async, p.half, hi);
  }
  std::vector<frame::DiagramLine> lines;
  for (std::size_t k = 0; k < prepared.size(); ++k) {
    Ended low, up;
    try {
      if (running[k].down.valid()) low = running[k].down.get();
      if (running[k].up.valid()) up = running[k].up.get();
    } catch (const std::invalid_argument& e) {
      const scene::FollowedLine& f = *prepared[k].entry;
      throw scene::InputError(
          f.wherePoint, f.keyPoint,
          "the " + pointWords(prepared[k].pointName) + " cannot be followed: " + e.what());
    }
    lines.push_back(lineOf(prepared[k], std::move(low), std::move(up), stops));
  }
  return lines;
}

}  // namespace spp::pipeline
