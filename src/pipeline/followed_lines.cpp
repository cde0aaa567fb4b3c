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
                              " = " + number(f.x) + ", " + sweep.y->key.name + " = " +
                              number(f.y) + "; they reach " + list);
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
    case FollowedPoint::kHopf:
    case FollowedPoint::kFold:
      return std::nullopt;
  }
  return std::nullopt;
}

frame::DiagramLine followed(const scene::Sweep& sweep, const scene::FollowedLine& f,
                            std::vector<std::string>* stops) {
  const model::ParameterInfo& y = continuationParameter(sweep.y->key.name, "[diagram.follow]");
  const model::ParameterInfo& x = continuationParameter(sweep.x.key.name, "[diagram.follow]");
  const Start start = startOf(sweep, f, y);
  const model::Parameters& base = start.scene.run.parameters;
  const std::string pointName(util::nameOf(scene::kFollowedPointNames, f.point));
  auto missing = [&] {
    return scene::InputError(
        f.wherePoint, f.keyPoint,
        "the " + std::string(analysis::toString(f.of)) + " branch from " + sweep.y->key.name +
            " = " + number(f.y) + " towards " + number(f.toward) + " has no " + pointName +
            " point (it " + start.branch.stop() + ")");
  };
  // One half of the line, from the point to `end` in x.
  std::function<Ended(double)> half;
  if (const auto type = orbitType(f.point)) {
    if (!start.branch.orbits) throw missing();
    const auto& special = start.branch.orbits->special;
    const auto s = std::find_if(special.begin(), special.end(),
                                [&](const analysis::OrbitSpecialPoint& p) { return p.type == *type; });
    if (s == special.end()) throw missing();
    half = [&base, &x, &y, t = *type, at = s->at](double end) {
      return endedOf(analysis::continueOrbitSpecialLine(
          base, y, x, t, at.state, at.period, at.param, {.to = end, .maxStep = kLineStep, .maxPoints = kMaxPointsEachWay}));
    };
  } else {
    if (!start.branch.equilibria) throw missing();
    const auto want =
        f.point == FollowedPoint::kHopf ? analysis::SpecialType::kHopf : analysis::SpecialType::kFold;
    const auto& special = start.branch.equilibria->special;
    const auto s = std::find_if(special.begin(), special.end(),
                                [&](const analysis::SpecialPoint& p) { return p.type == want; });
    if (s == special.end()) throw missing();
    const model::FullModel::Core state = s->at.state.head<4>();
    half = [&base, &x, &y, want, state, value = s->at.param](double end) {
      const analysis::ContinuationSettings settings{
          .to = end, .maxStep = kLineStep, .maxPoints = kMaxPointsEachWay};
      return want == analysis::SpecialType::kHopf
                 ? endedOf(analysis::continueHopfLine(base, y, x, state, value, settings))
                 : endedOf(analysis::continueFoldLine(base, y, x, state, value, settings));
    };
  }
  const double lo = std::min(sweep.x.from, sweep.x.to), hi = std::max(sweep.x.from, sweep.x.to);
  // Two threads, one half each: a line's points are found one after another.
  std::future<Ended> down;
  Ended up, low;
  try {
    if (f.x > lo) down = std::async(std::launch::async, half, lo);
    if (f.x < hi) up = half(hi);
    if (down.valid()) low = down.get();
  } catch (const std::invalid_argument& e) {
    throw scene::InputError(f.wherePoint, f.keyPoint,
                            "the " + pointName + " point cannot be followed: " + e.what());
  }
  Half line = std::move(low.points);
  std::reverse(line.begin(), line.end());
  if (!line.empty() && !up.points.empty()) up.points.erase(up.points.begin());  // the start, twice
  line.insert(line.end(), up.points.begin(), up.points.end());
  if (stops) {
    for (const std::string* why : {&low.stop, &up.stop}) {
      if (!why->empty() && why->find("reached") != 0) {
        stops->push_back("the " + f.label + " line: " + *why);
      }
    }
  }

  frame::DiagramLine l;
  l.points = std::move(line);
  analysis::Classification motion;
  motion.motion = f.of;
  l.color = frame::colorOf(frame::symbolOf(motion, false));
  l.widthPt = 1.0;
  l.label = f.label;
  l.name = pointName;
  return l;
}

}  // namespace

std::vector<frame::DiagramLine> followedLines(const scene::Sweep& sweep,
                                             std::vector<std::string>* stops) {
  std::vector<frame::DiagramLine> lines;
  for (const scene::FollowedLine& f : sweep.follow) lines.push_back(followed(sweep, f, stops));
  return lines;
}

}  // namespace spp::pipeline
