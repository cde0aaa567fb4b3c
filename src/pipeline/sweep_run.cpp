#include "pipeline/sweep_run.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <optional>

#include "output/atomic_file.h"
#include "output/csv_format.h"
#include "output/growing_file.h"
#include "pipeline/classify_run.h"
#include "pipeline/early_classify.h"
#include "simulation/run.h"
#include "util/stop.h"
#include "util/worker_pool.h"

namespace spp::pipeline {
namespace {

// Progress from several threads, one report at a time.
class ProgressCounter {
 public:
  ProgressCounter(const SweepProgress& report, std::int64_t total)
      : report_(report), total_(total) {}
  void done() {
    const std::int64_t finished = ++done_;
    if (!report_) return;
    std::lock_guard lock(mutex_);
    report_(finished, total_);
  }

 private:
  const SweepProgress& report_;
  std::int64_t total_;
  std::atomic<std::int64_t> done_{0};
  std::mutex mutex_;
};

}  // namespace

void writeTableHeader(std::FILE* out, bool scan) {
  std::fputs(scan ? "x,y,init,motion,period,omega_over_omega0,v_mean,s_mean,eta,branch\n"
                  : "x,y,init,motion,period,omega_over_omega0,v_mean,s_mean,eta\n",
             out);
}

void writeTableRow(std::FILE* out, const SweepPoint& p, bool scan) {
  auto cell = [&](const std::optional<double>& v) {
    std::fputc(',', out);
    if (v) std::fputs(output::csvNumber(*v).c_str(), out);
  };
  const analysis::Classification& c = p.result;
  std::fputs(output::csvNumber(p.x).c_str(), out);
  cell(scan ? std::nullopt : std::optional(p.y));
  std::fprintf(out, ",%zu,%s", p.init,
               p.failure.empty() ? std::string(analysis::toString(c.motion)).c_str() : "failed");
  cell(c.period);
  cell(c.omegaRatio());
  cell(c.vMean);
  cell(c.sMean);
  cell(c.eta);
  if (scan) std::fputs(p.branch > 0 ? ",up" : p.branch < 0 ? ",down" : ",", out);
  std::fputs("\n", out);
}

void classifySweepPoint(const scene::Sweep& sweep, SweepPoint& p, bool exact) {
  try {
    const simulation::RunSpec run = sweep.runAt(p.i, p.k, p.init);
    p.result = exact ? classifyRun(run) : classifyEarly(run);
  } catch (const simulation::SimulationFailure& e) {
    // One diverging point does not sink the diagram; it is reported.
    p.failure = e.what();
  }
}

std::vector<SweepPoint> runSweep(const scene::Sweep& sweep, const SweepSettings& settings,
                                 const SweepProgress& onPoint) {
  std::vector<SweepPoint> points;
  for (int k = 0; k < sweep.rows(); ++k) {
    for (int i = 0; i < sweep.x.steps; ++i) {
      for (std::size_t init = 0; init < sweep.initialCount(); ++init) {
        points.push_back({.i = i,
                          .k = k,
                          .init = init,
                          .x = sweep.x.value(i),
                          .y = sweep.y ? sweep.y->value(k) : NAN});
      }
    }
  }
  std::optional<output::GrowingFile> table;
  if (!settings.table.empty()) {
    table.emplace(settings.table);
    writeTableHeader(table->handle(), false);
    table->flush();
  }
  ProgressCounter progress(onPoint, static_cast<std::int64_t>(points.size()));
  // Rows go out in grid order: each finished point waits for the ones before it.
  std::mutex mutex;
  std::condition_variable written;
  std::vector<bool> finished(points.size(), false);
  std::size_t rows = 0;  // points written (or passed on, without a table)
  bool aborted = false;  // a task failed: stop handing out points
  auto finish = [&](std::size_t j) {
    std::lock_guard lock(mutex);
    finished[j] = true;
    const std::size_t before = rows;
    while (rows < points.size() && finished[rows]) {
      if (table) writeTableRow(table->handle(), points[rows], false);
      // The reason is the classifier's explanation, for `spp classify`; the
      // figure needs none of it.
      std::string().swap(points[rows].result.reason);
      ++rows;
    }
    if (table && rows > before) table->flush();
    written.notify_all();
  };
  try {
    util::WorkerPool pool(settings.threads);
    for (std::size_t j = 0; j < points.size(); ++j) {
      {
        std::unique_lock lock(mutex);
        written.wait(lock, [&] { return aborted || j < rows + kReorderWindow; });
        if (aborted) break;
      }
      pool.submit([&, j] {
        try {
          classifySweepPoint(sweep, points[j], settings.exact);
          finish(j);
          progress.done();
        } catch (...) {
          // A stop request or a table that cannot be written: no more points.
          std::lock_guard lock(mutex);
          aborted = true;
          written.notify_all();
          throw;
        }
      });
    }
    pool.wait();
  } catch (const util::Stopped& e) {
    if (!table || table->partialPath() == settings.table) throw;
    throw util::Stopped(e.signal(), "after " + std::to_string(rows) + " of " +
                                        std::to_string(points.size()) + " runs; " +
                                        table->partialPath() + " holds their rows, in grid order");
  }
  if (table) table->commit();
  return points;
}

std::vector<SweepPoint> runScan(const scene::Sweep& sweep, const SweepSettings& settings,
                                const SweepProgress& onPoint) {
  if (!sweep.continuation) {
    SweepSettings whole = settings;
    whole.table.clear();
    std::vector<SweepPoint> points = runSweep(sweep, whole, onPoint);
    if (!settings.table.empty()) writeSweepTable(points, settings.table, true);
    return points;
  }
  const int n = sweep.x.steps;
  struct Branch {
    std::size_t init;
    int direction;
  };
  std::vector<Branch> branches;
  for (std::size_t init = 0; init < sweep.initialCount(); ++init) {
    branches.push_back({init, +1});
    branches.push_back({init, -1});
  }
  // From `start` (or the branch's own end) to the far end of the axis.
  auto firstOf = [&](const Branch& branch) {
    int first = branch.direction > 0 ? 0 : n - 1;
    if (sweep.start && n > 1) {
      const double at = (*sweep.start - sweep.x.from) / (sweep.x.to - sweep.x.from) * (n - 1);
      first = std::clamp(static_cast<int>(std::lround(at)), 0, n - 1);
    }
    return first;
  };
  auto countOf = [&](const Branch& b) { return b.direction > 0 ? n - firstOf(b) : firstOf(b) + 1; };
  std::vector<std::vector<SweepPoint>> results(branches.size());
  std::int64_t total = 0;
  for (const Branch& b : branches) total += countOf(b);
  ProgressCounter progress(onPoint, total);
  util::WorkerPool pool(settings.threads);
  util::parallelFor(pool, branches.size(), [&](std::size_t b) {
    const Branch& branch = branches[b];
    std::optional<simulation::InitialState> carried;
    const int first = firstOf(branch), count = countOf(branch);
    for (int step = 0; step < count; ++step) {
      const int i = first + branch.direction * step;
      SweepPoint p{.i = i,
                   .k = 0,
                   .init = branch.init,
                   .x = sweep.x.value(i),
                   .y = NAN,
                   .branch = branch.direction};
      simulation::RunSpec run = sweep.runAt(i, 0, branch.init);
      if (carried) run.initial = *carried;
      simulation::InitialState end;
      try {
        // Always the whole run: the state a branch carries to its next point
        // is where this run ends, and a run stopped early at its attractor
        // ends elsewhere on it, from where the next point of a multistable
        // stretch can fall onto another attractor (Fig 9(b) at h = 0.8:
        // zigzag-2 instead of zigzag-1). A scan's few dozen runs cost little.
        p.result = classifyRun(run, kClassifyTimeLimit, &end);
        carried = end;
      } catch (const simulation::SimulationFailure& e) {
        p.failure = e.what();
        carried.reset();  // start the branch again from its initial state
      }
      results[b].push_back(std::move(p));
      progress.done();
    }
  });
  std::vector<SweepPoint> points;
  for (auto& r : results) {
    // Each branch in increasing x, for the table.
    std::sort(r.begin(), r.end(),
              [](const SweepPoint& a, const SweepPoint& b) { return a.x < b.x; });
    points.insert(points.end(), r.begin(), r.end());
  }
  if (!settings.table.empty()) writeSweepTable(points, settings.table, true);
  return points;
}

void writeSweepTable(const std::vector<SweepPoint>& points, const std::string& path, bool scan) {
  output::AtomicFile file(path);
  writeTableHeader(file.handle(), scan);
  for (const SweepPoint& p : points) writeTableRow(file.handle(), p, scan);
  file.commit();
}

}  // namespace spp::pipeline
