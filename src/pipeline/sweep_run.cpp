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
#include "output/io_error.h"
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

SweepGrid::SweepGrid(const scene::Sweep& sweep) : inits_(sweep.initialCount()) {
  for (int i = 0; i < sweep.x.steps; ++i) xs_.push_back(sweep.x.value(i));
  for (int k = 0; k < sweep.rows(); ++k) ys_.push_back(sweep.y ? sweep.y->value(k) : NAN);
}

SweepPoint SweepGrid::at(std::size_t j) const {
  const std::size_t i = j / inits_ % xs_.size(), k = j / inits_ / xs_.size();
  return {.i = static_cast<int>(i),
          .k = static_cast<int>(k),
          .init = j % inits_,
          .x = xs_[i],
          .y = ys_[k],
          .result = {},
          .failure = {}};
}

GridTable::GridTable(const std::string& path, bool scan, std::vector<SweepPoint>& points,
                     const ResumedTable* resumed)
    : path_(path), scan_(scan), points_(points), finished_(points.size(), false) {
  if (resumed) {
    const std::size_t done = resumed->points.size();
    std::fill_n(finished_.begin(), done, true);
    inOrder_ = flushedRows_ = done;
    flushedAt_ = std::chrono::steady_clock::now();
    file_.emplace(path, resumed->bytes);
    return;
  }
  if (path.empty()) return;
  file_.emplace(path);
  writeTableHeader(file_->handle(), scan);
  flush();
}

void GridTable::finished(std::size_t j) {
  finished_[j] = true;
  while (inOrder_ < points_.size() && finished_[inOrder_]) {
    if (file_) writeTableRow(file_->handle(), points_[inOrder_], scan_);
    std::string().swap(points_[inOrder_].result.reason);
    ++inOrder_;
  }
  // The one flush policy of both sweeps, one process or many: at most twice
  // a second, since at rank 0's 200,000 rows a second (docs/mpi.md) a write
  // call a row would take most of its time; and before 2,048 rows wait, so
  // that they stay within GrowingFile's 1 MiB buffer (rows are under 256
  // bytes) and stdio never hands the file half a row itself. A stop or a
  // failure flushes the rest (keep()); a SIGKILL loses the rows written since
  // the last flush.
  constexpr auto kFlushEvery = std::chrono::milliseconds(500);
  constexpr std::size_t kRowsBuffered = 2048;
  if (file_ && inOrder_ > flushedRows_ &&
      (inOrder_ - flushedRows_ >= kRowsBuffered ||
       std::chrono::steady_clock::now() - flushedAt_ >= kFlushEvery))
    flush();
}

void GridTable::flush() {
  file_->flush();
  flushedRows_ = inOrder_;
  flushedAt_ = std::chrono::steady_clock::now();
}

bool GridTable::keepsRows() const { return file_ && file_->partialPath() != path_; }

const std::string& GridTable::partialPath() const { return file_->partialPath(); }

std::size_t GridTable::keep() {
  if (!file_) return 0;
  try {
    flush();
  } catch (const output::IoError&) {
    // The table's own failure is the one reported; the file holds what the
    // last flush gave it.
  }
  return flushedRows_;
}

void GridTable::commit() {
  if (file_) file_->commit();
}

std::vector<SweepPoint> runSweep(const scene::Sweep& sweep, const SweepSettings& settings,
                                 const SweepProgress& onPoint) {
  const SweepGrid grid(sweep);
  std::vector<SweepPoint> points;
  points.reserve(grid.size());
  for (std::size_t j = 0; j < grid.size(); ++j) points.push_back(grid.at(j));
  const ResumedTable* resumed = settings.resumed ? &*settings.resumed : nullptr;
  const std::size_t first = resumed ? resumed->points.size() : 0;
  if (resumed) std::copy(resumed->points.begin(), resumed->points.end(), points.begin());
  GridTable table(settings.table, false, points, resumed);
  ProgressCounter progress(onPoint, static_cast<std::int64_t>(points.size() - first));
  std::mutex mutex;
  std::condition_variable written;
  bool aborted = false;  // a task failed: stop handing out points
  try {
    util::WorkerPool pool(settings.threads);
    for (std::size_t j = first; j < points.size(); ++j) {
      {
        std::unique_lock lock(mutex);
        written.wait(lock, [&] { return aborted || j < table.inOrder() + kReorderWindow; });
        if (aborted) break;
      }
      pool.submit([&, j] {
        try {
          classifySweepPoint(sweep, points[j], settings.exact);
          {
            std::lock_guard lock(mutex);
            table.finished(j);
          }
          written.notify_all();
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
    const std::size_t kept = table.keep();
    if (!table.keepsRows()) throw;
    throw util::Stopped(e.signal(), "after " + std::to_string(kept) + " of " +
                                        std::to_string(points.size()) + " runs; " +
                                        table.partialPath() + " holds their rows, in grid order");
  } catch (...) {
    table.keep();
    throw;
  }
  table.commit();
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
