#include "pipeline/sweep_run.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <numeric>
#include <optional>
#include <set>
#include <tuple>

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
  // A scan's branches found on the way: more runs than it began with.
  void add(std::int64_t runs) { total_ += runs; }

 private:
  const SweepProgress& report_;
  std::atomic<std::int64_t> total_;
  std::atomic<std::int64_t> done_{0};
  std::mutex mutex_;
};

}  // namespace

void writeTableHeader(std::FILE* out, bool scan) {
  std::fputs(scan ? "x,y,init,motion,period,omega_over_omega0,v_mean,s_mean,eta,branch,direction\n"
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
  if (scan) {
    std::fputc(',', out);
    if (p.branch >= 0) std::fputs(std::to_string(p.branch).c_str(), out);
    std::fputs(p.direction > 0 ? ",up" : p.direction < 0 ? ",down" : ",", out);
  }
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
  // The one flush policy of both sweeps, one process or many: at most twice
  // a second, since at rank 0's 200,000 rows a second (docs/mpi.md) a write
  // call a row would take most of its time; and before 2,048 rows wait, so
  // that they stay within GrowingFile's 1 MiB buffer (rows are under 256
  // bytes) and stdio never hands the file half a row itself. Rows held back
  // behind a slow point come out together, so that count is kept row by row.
  // A stop or a failure flushes the rest (keep()); a SIGKILL loses the rows
  // written since the last flush.
  constexpr auto kFlushEvery = std::chrono::milliseconds(500);
  constexpr std::size_t kRowsBuffered = 2048;
  finished_[j] = true;
  while (inOrder_ < points_.size() && finished_[inOrder_]) {
    if (file_) writeTableRow(file_->handle(), points_[inOrder_], scan_);
    std::string().swap(points_[inOrder_].result.reason);
    ++inOrder_;
    if (file_ && inOrder_ - flushedRows_ >= kRowsBuffered) flush();
  }
  if (file_ && inOrder_ > flushedRows_ &&
      std::chrono::steady_clock::now() - flushedAt_ >= kFlushEvery)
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
    std::size_t origin;  // which start it comes from, itself or the branch it was found on
    int first;           // grid index of its first run
    int direction;
    std::optional<simulation::InitialState> from;  // its first run's state; none: the init's
  };
  // The grid step nearest `at`, or the nearest end.
  auto stepOf = [&](double at) {
    if (n == 1) return 0;
    const double step = (at - sweep.x.from) / (sweep.x.to - sweep.x.from) * (n - 1);
    return std::clamp(static_cast<int>(std::lround(step)), 0, n - 1);
  };
  std::vector<Branch> branches;
  for (std::size_t init = 0; init < sweep.initialCount(); ++init) {
    if (sweep.start.empty()) {
      branches.push_back({init, 0, 0, +1, {}});
      branches.push_back({init, 0, n - 1, -1, {}});
    }
    for (std::size_t s = 0; s < sweep.start.size(); ++s) {
      const int first = stepOf(sweep.start[s]);
      branches.push_back({init, s, first, +1, {}});
      branches.push_back({init, s, first, -1, {}});
    }
  }
  auto countOf = [&](const Branch& b) { return b.direction > 0 ? n - b.first : b.first + 1; };
  // Each branch's points in the order run, and the state each run ended in.
  std::vector<std::vector<SweepPoint>> results;
  std::vector<std::vector<simulation::InitialState>> ends;
  std::int64_t total = 0;
  for (const Branch& b : branches) total += countOf(b);
  ProgressCounter progress(onPoint, total);
  util::WorkerPool pool(settings.threads);
  // Branch c's point at grid step i, if c ran it and it did not fail.
  auto pointAt = [&](std::size_t c, int i) -> const SweepPoint* {
    const Branch& branch = branches[c];
    const int step = (i - branch.first) * branch.direction;
    if (step < 0 || step >= static_cast<int>(results[c].size())) return nullptr;
    const SweepPoint& p = results[c][step];
    return p.failure.empty() ? &p : nullptr;
  };
  // Two runs on one attractor: one motion, and the measure (where it has
  // one) within 1e-3, so that a branch that lands where another already is
  // is not followed twice.
  auto sameAttractor = [&](const SweepPoint& a, const SweepPoint& b) {
    if (a.result.motion != b.result.motion) return false;
    const std::optional<double> ma = analysis::measureOf(a.result, sweep.measure),
                                mb = analysis::measureOf(b.result, sweep.measure);
    if (!ma || !mb) return ma.has_value() == mb.has_value();
    return std::abs(*ma - *mb) <= 1e-3 * std::max(1.0, std::abs(*ma));
  };
  // Whether branch b's last point is on the attractor of one of the first
  // `before` branches (of its initial state) at that x.
  auto joins = [&](std::size_t b, std::size_t before) {
    const SweepPoint& p = results[b].back();
    if (!p.failure.empty()) return false;
    for (std::size_t c = 0; c < before; ++c) {
      if (branches[c].init != branches[b].init) continue;
      if (const SweepPoint* q = pointAt(c, p.i); q && sameAttractor(*q, p)) return true;
    }
    return false;
  };
  // Branches before this one are finished: those of the rounds before.
  std::size_t settled = 0;
  auto follow = [&](std::size_t b) {
    const Branch& branch = branches[b];
    std::optional<simulation::InitialState> carried;
    if (branch.from) carried.emplace(*branch.from);
    const int count = countOf(branch);
    for (int step = 0; step < count; ++step) {
      const int i = branch.first + branch.direction * step;
      SweepPoint p{.i = i,
                   .k = 0,
                   .init = branch.init,
                   .x = sweep.x.value(i),
                   .y = NAN,
                   .direction = branch.direction};
      simulation::RunSpec run = sweep.runAt(i, 0, branch.init);
      if (carried) run.initial = *carried;
      simulation::InitialState end = run.initial;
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
      ends[b].push_back(end);
      progress.done();
      // A branch found on another ends where it joins an attractor that a
      // branch already followed holds at this x, since from here on it would
      // repeat that one (and that run's row too: the table and the figure
      // hold it already); or where a run fails, since starting again from
      // the initial state would follow no attractor of its own.
      if (branch.from && (!results[b].back().failure.empty() || joins(b, settled))) {
        if (results[b].back().failure.empty()) {
          results[b].pop_back();
          ends[b].pop_back();
        }
        progress.add(step + 1 - count);
        break;
      }
    }
  };
  // Rounds: the branches found in one are followed in the next, all of a
  // round in parallel, and the search for new ones reads only finished
  // branches in a fixed order, so that the table is the same whatever the
  // thread count. Each (origin, motion, direction) is followed at most once,
  // which bounds the rounds by the motions there are.
  std::set<std::tuple<std::size_t, std::size_t, analysis::Motion, int>> followed;
  for (std::size_t done = 0; done < branches.size();) {
    const std::size_t end = branches.size();
    results.resize(end);
    ends.resize(end);
    settled = done;
    util::parallelFor(pool, end - done, [&](std::size_t j) { follow(done + j); });
    for (std::size_t b = done; b < end; ++b) {
      const Branch branch = branches[b];
      for (std::size_t step = 1; step < results[b].size(); ++step) {
        const SweepPoint &p = results[b][step], &before = results[b][step - 1];
        // A landing: the branch went on from its last state onto another
        // motion, whose attractor may reach back past this x.
        if (!p.failure.empty() || !before.failure.empty() ||
            p.result.motion == before.result.motion)
          continue;
        const int back = p.i - branch.direction;
        // Already followed there: some branch of this initial state holds
        // the attractor here and the same motion one step back.
        bool held = false;
        for (std::size_t c = 0; c < end && !held; ++c) {
          if (c == b || branches[c].init != branch.init) continue;
          const SweepPoint *here = pointAt(c, p.i), *there = pointAt(c, back);
          held =
              here && there && sameAttractor(*here, p) && there->result.motion == p.result.motion;
        }
        if (held ||
            !followed.insert({branch.init, branch.origin, p.result.motion, -branch.direction})
                 .second)
          continue;
        branches.push_back({branch.init, branch.origin, back, -branch.direction, ends[b][step]});
        progress.add(countOf(branches.back()));
      }
    }
    done = end;
  }
  // An initial state's branches together, in the order they were found, as
  // a distributed scan (one task an initial state) puts them.
  std::vector<std::size_t> order(branches.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return branches[a].init < branches[b].init;
  });
  std::vector<SweepPoint> points;
  int number = 0;
  for (const std::size_t b : order) {
    std::vector<SweepPoint>& r = results[b];
    if (r.empty()) continue;  // found, but joined a branch at its first run
    // Each branch in increasing x, for the table.
    std::sort(r.begin(), r.end(),
              [](const SweepPoint& p, const SweepPoint& q) { return p.x < q.x; });
    for (SweepPoint& p : r) p.branch = number;
    ++number;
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
