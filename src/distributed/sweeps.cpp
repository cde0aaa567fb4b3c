#include "distributed/sweeps.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "distributed/farm.h"
#include "distributed/session.h"
#include "distributed/wire.h"
#include "output/csv_format.h"
#include "output/io_error.h"
#include "scene/resolved_scene.h"
#include "util/stop.h"

namespace spp::distributed {
namespace {

std::string pointInWords(const scene::Sweep& sweep, const pipeline::SweepPoint& p) {
  std::string text = std::string(sweep.x.key.label) + " = " + output::csvNumber(p.x);
  if (sweep.y) text += ", " + std::string(sweep.y->key.label) + " = " + output::csvNumber(p.y);
  return text + ", initial state " + std::to_string(p.init);
}

// What every run of the sweep is made of (runAt takes nothing else): the
// base scene resolved (with the sweep's [time] and [integrator]), the axes
// and the initial states. Hashing each run instead would take a rank 6 s at
// 10^6 runs.
std::uint64_t sweepFingerprint(const scene::Sweep& sweep, bool exact) {
  Writer w;
  w.str(scene::resolvedSceneJson(sweep.base)).flag(exact).flag(sweep.continuation);
  w.u64(sweep.start.size());
  for (const double at : sweep.start) w.f64(at);
  w.u64(static_cast<std::uint64_t>(sweep.measure));
  for (const scene::SweepAxis* a : {&sweep.x, sweep.y ? &*sweep.y : nullptr}) {
    if (!a) continue;
    w.str(a->key.name).f64(a->from).f64(a->to).u64(static_cast<std::uint64_t>(a->steps));
  }
  w.u64(sweep.initial.size());
  for (const simulation::InitialState& s : sweep.initial) put(w, s);
  // And a run, in case the base scene's text leaves something out.
  put(w, sweep.runAt(sweep.x.steps - 1, sweep.rows() - 1, sweep.initialCount() - 1));
  return fingerprint(w.bytes());
}

std::string encode(const analysis::Classification& c, const std::string& failure) {
  Writer out;
  put(out, c);
  out.str(failure);
  return out.take();
}

// Rethrows a stop or an I/O failure with `detail` added.
[[noreturn]] void rethrowWith(const std::string& detail) {
  try {
    throw;
  } catch (const util::Stopped& e) {
    // Stopped's text is "stopped by SIGNAL" and the detail it was given.
    const std::string what = e.what(), head = "stopped by " + util::signalName(e.signal()) + " ";
    throw util::Stopped(e.signal(),
                        (what.size() > head.size() ? what.substr(head.size()) : "") + detail);
  } catch (const output::IoError& e) {
    throw output::IoError(e.what() + detail);
  }
}

std::vector<pipeline::SweepPoint> classifyGrid(const scene::Sweep& sweep,
                                               const pipeline::SweepSettings& settings,
                                               const pipeline::SweepProgress& onPoint) {
  // A worker makes only the points it is dealt.
  const pipeline::SweepGrid grid(sweep);
  // Results (rank 0's) apart from the inputs: a task dealt twice reads its
  // point while rank 0 stores another's.
  std::vector<pipeline::SweepPoint> points;
  if (isRoot()) {
    points.reserve(grid.size());
    for (std::size_t j = 0; j < grid.size(); ++j) points.push_back(grid.at(j));
  }
  pipeline::GridTable table(isRoot() ? settings.table : "", sweep.isScan(), points);
  std::size_t done = 0;

  Farm farm;
  farm.count = grid.size();
  farm.fingerprint = sweepFingerprint(sweep, settings.exact);
  farm.run = [&](std::size_t j) {
    pipeline::SweepPoint p = grid.at(j);
    pipeline::classifySweepPoint(sweep, p, settings.exact);
    // Only `spp classify` shows the reason: it need not travel.
    p.result.reason.clear();
    return encode(p.result, p.failure);
  };
  farm.accept = [&](std::size_t j, const std::string& result) {
    Reader in(result);
    points[j].result = getClassification(in);
    points[j].failure = in.str();
    table.finished(j);
    if (onPoint)
      onPoint(static_cast<std::int64_t>(++done), static_cast<std::int64_t>(points.size()));
  };
  farm.describe = [&](std::size_t j) { return pointInWords(sweep, grid.at(j)); };
  try {
    runFarm(farm, settings.threads);
    table.commit();
  } catch (...) {
    const std::size_t kept = table.keep();
    rethrowWith(table.keepsRows() ? "; " + table.partialPath() + " holds the rows of the first " +
                                        std::to_string(kept) + " of " +
                                        std::to_string(points.size()) + " runs, in grid order"
                                  : "");
  }
  return points;
}

// A scan followed up and down: one task an initial state, all its branches
// (those from each start and those found on them) as runScan follows them,
// so that each run starts from the one before.
std::vector<pipeline::SweepPoint> classifyBranches(const scene::Sweep& sweep,
                                                   const pipeline::SweepSettings& settings,
                                                   const pipeline::SweepProgress& onPoint) {
  const std::size_t inits = sweep.initialCount();
  std::vector<std::vector<pipeline::SweepPoint>> branches(inits);
  std::size_t done = 0;
  Farm farm;
  farm.count = inits;
  farm.fingerprint = sweepFingerprint(sweep, settings.exact);
  farm.unit = "initial states";
  farm.run = [&](std::size_t j) {
    scene::Sweep one = sweep;
    if (!sweep.initial.empty()) one.initial = {sweep.initial[j]};
    // Two threads: a branch each, as runScan runs them.
    const std::vector<pipeline::SweepPoint> points =
        pipeline::runScan(one, {.threads = 2, .exact = settings.exact, .table = {}}, {});
    Writer out;
    out.u64(points.size());
    for (const pipeline::SweepPoint& p : points) {
      out.i64(p.i).i64(p.direction).i64(p.branch);
      put(out, p.result);
      out.str(p.failure);
    }
    return out.take();
  };
  farm.accept = [&](std::size_t j, const std::string& result) {
    Reader in(result);
    const std::size_t n = in.u64();
    for (std::size_t m = 0; m < n; ++m) {
      pipeline::SweepPoint p;
      p.i = static_cast<int>(in.i64());
      p.direction = static_cast<int>(in.i64());
      p.branch = static_cast<int>(in.i64());  // among this initial state's; renumbered below
      p.init = j;
      p.x = sweep.x.value(p.i);
      p.y = NAN;
      p.result = getClassification(in);
      p.failure = in.str();
      branches[j].push_back(std::move(p));
    }
    if (onPoint) onPoint(static_cast<std::int64_t>(++done), static_cast<std::int64_t>(inits));
  };
  farm.describe = [](std::size_t j) { return "initial state " + std::to_string(j); };
  runFarm(farm, settings.threads);
  // runScan's order: each initial state's branches in turn, numbered after
  // those of the states before it.
  std::vector<pipeline::SweepPoint> points;
  int before = 0;
  for (std::vector<pipeline::SweepPoint>& b : branches) {
    int count = 0;
    for (pipeline::SweepPoint& p : b) {
      count = std::max(count, p.branch + 1);
      p.branch += before;
    }
    before += count;
    points.insert(points.end(), b.begin(), b.end());
  }
  if (!settings.table.empty()) pipeline::writeSweepTable(points, settings.table, true);
  return points;
}

}  // namespace

std::vector<pipeline::SweepPoint> classifySweep(const scene::Sweep& sweep,
                                                const pipeline::SweepSettings& settings,
                                                const pipeline::SweepProgress& onPoint) {
  if (sweep.isScan() && sweep.continuation) return classifyBranches(sweep, settings, onPoint);
  return classifyGrid(sweep, settings, onPoint);
}

pipeline::Basins findBasins(const simulation::RunSpec& run,
                            const std::vector<simulation::InitialState>& starts, unsigned threads,
                            const pipeline::SweepProgress& onRun) {
  Writer inputs;
  put(inputs, run);
  for (const simulation::InitialState& s : starts) put(inputs, s);
  std::vector<std::optional<analysis::Classification>> results(starts.size());
  std::size_t done = 0;
  Farm farm;
  farm.count = starts.size();
  farm.fingerprint = fingerprint(inputs.bytes());
  farm.unit = "initial states";
  farm.run = [&](std::size_t i) {
    const std::optional<analysis::Classification> c = pipeline::classifyStart(run, starts[i]);
    Writer out;
    out.flag(c.has_value());
    if (c) put(out, *c);
    return out.take();
  };
  farm.accept = [&](std::size_t i, const std::string& result) {
    Reader in(result);
    if (in.flag()) results[i] = getClassification(in);
    if (onRun) onRun(static_cast<std::int64_t>(++done), static_cast<std::int64_t>(starts.size()));
  };
  farm.describe = [](std::size_t i) { return "initial state " + std::to_string(i); };
  runFarm(farm, threads);
  return pipeline::groupBasins(starts, results);
}

}  // namespace spp::distributed
