#include "pipeline/boundary_refinement.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>

#include "frame/palette.h"
#include "pipeline/classify_run.h"
#include "pipeline/diagram_figure.h"
#include "simulation/run.h"
#include "util/worker_pool.h"

namespace spp::pipeline {
namespace {

using Symbols = std::vector<frame::DiagramSymbol>;

// One side of a grid cell whose ends differ, and where the boundary crosses it.
struct Edge {
  int i, k;     // its lower end
  bool alongX;  // to (i + 1, k), else to (i, k + 1)
  frame::Vec2 crossing{NAN, NAN};
};

// The motions found at (x, y) from every initial state, as the diagram shows them.
Symbols symbolsAt(const scene::Sweep& sweep, double x, double y, bool straightByElongation) {
  Symbols s;
  for (std::size_t init = 0; init < sweep.initialCount(); ++init) {
    frame::DiagramSymbol symbol = frame::DiagramSymbol::kUnclassified;
    try {
      symbol = frame::symbolOf(classifyRun(sweep.runAtValues(x, y, init)), straightByElongation);
    } catch (const simulation::SimulationFailure&) {
      // A diverging run marks its point as the grid does: unclassified.
    }
    if (std::find(s.begin(), s.end(), symbol) == s.end()) s.push_back(symbol);
  }
  std::sort(s.begin(), s.end());
  return s;
}

}  // namespace

Refinement refineBoundaries(const scene::Sweep& sweep, const std::vector<SweepPoint>& points,
                            int bisections, bool straightByElongation, unsigned threads,
                            const std::function<void(std::int64_t, std::int64_t)>& onRun) {
  Refinement r;
  r.boundaries.name = "boundary";
  r.boundaries.segments = true;
  r.boundaries.color = frame::Color::rgb(0x444444, 0.85f);
  r.boundaries.widthPt = 0.7;
  r.boundaries.label = "region boundaries (bisected)";
  if (!sweep.y) return r;
  const scene::SweepAxis& xa = sweep.x;
  const scene::SweepAxis& ya = *sweep.y;
  const auto grid = symbolsAtPoints(points, straightByElongation);
  auto at = [&](int i, int k) -> const Symbols& { return grid.at({i, k}); };

  std::vector<Edge> edges;
  for (int k = 0; k < ya.steps; ++k) {
    for (int i = 0; i < xa.steps; ++i) {
      if (i + 1 < xa.steps && at(i, k) != at(i + 1, k)) edges.push_back({i, k, true});
      if (k + 1 < ya.steps && at(i, k) != at(i, k + 1)) edges.push_back({i, k, false});
    }
  }
  r.edges = static_cast<std::int64_t>(edges.size());
  const std::int64_t total = r.edges * bisections * static_cast<std::int64_t>(sweep.initialCount());
  std::atomic<std::int64_t> done{0};
  std::mutex reporting;
  util::WorkerPool pool(threads);
  util::parallelFor(pool, edges.size(), [&](std::size_t e) {
    Edge& edge = edges[e];
    const Symbols& lowEnd = at(edge.i, edge.k);
    // The segment's ends as fractions of the way from the lower end.
    double lo = 0.0, hi = 1.0;
    auto pointAt = [&](double f) {
      const double x = edge.alongX ? xa.value(edge.i) + f * xa.spacing() : xa.value(edge.i);
      const double y = edge.alongX ? ya.value(edge.k) : ya.value(edge.k) + f * ya.spacing();
      return frame::Vec2(x, y);
    };
    for (int b = 0; b < bisections; ++b) {
      const double mid = 0.5 * (lo + hi);
      const frame::Vec2 p = pointAt(mid);
      // The low end's motions on both sides of mid: the boundary lies beyond it.
      (symbolsAt(sweep, p.x(), p.y(), straightByElongation) == lowEnd ? lo : hi) = mid;
      const std::int64_t finished = done += static_cast<std::int64_t>(sweep.initialCount());
      if (onRun) {
        std::lock_guard lock(reporting);
        onRun(finished, total);
      }
    }
    edge.crossing = pointAt(0.5 * (lo + hi));
  });
  r.runs = total;
  r.equivalentGridRuns = (static_cast<double>(xa.steps - 1) * std::ldexp(1.0, bisections) + 1) *
                         (static_cast<double>(ya.steps - 1) * std::ldexp(1.0, bisections) + 1) *
                         static_cast<double>(sweep.initialCount());

  // Each cell's crossings, joined.
  std::map<std::pair<int, int>, std::vector<frame::Vec2>> cells;
  for (const Edge& edge : edges) {
    // A side belongs to the cells on both of its sides.
    cells[{edge.i, edge.k}].push_back(edge.crossing);
    if (edge.alongX && edge.k > 0) cells[{edge.i, edge.k - 1}].push_back(edge.crossing);
    if (!edge.alongX && edge.i > 0) cells[{edge.i - 1, edge.k}].push_back(edge.crossing);
  }
  for (const auto& [cell, crossings] : cells) {
    if (cell.first + 1 >= xa.steps || cell.second + 1 >= ya.steps) continue;
    if (crossings.size() == 2) {
      r.boundaries.points.push_back(crossings[0]);
      r.boundaries.points.push_back(crossings[1]);
    } else if (crossings.size() > 2) {
      frame::Vec2 centre = frame::Vec2::Zero();
      for (const frame::Vec2& c : crossings) centre += c;
      centre /= static_cast<double>(crossings.size());
      for (const frame::Vec2& c : crossings) {
        r.boundaries.points.push_back(c);
        r.boundaries.points.push_back(centre);
      }
    }
  }
  return r;
}

}  // namespace spp::pipeline
