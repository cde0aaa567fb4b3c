#include "distributed/sweeps.h"

#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>

#include "distributed/farm.h"
#include "distributed/session.h"
#include "distributed/wire.h"
#include "output/csv_format.h"
#include "output/io_error.h"
#include "util/stop.h"

namespace spp::distributed {
namespace {

// A table that grows row by row under TABLE.partial and takes its name with
// the last row. Unlike output::AtomicFile, what is written stays where a
// job stops: the rows computed are hours of work. A device or a pipe is
// written directly.
class GrowingTable {
 public:
  GrowingTable(std::string path, bool scan) : path_(std::move(path)), partial_(path_ + ".partial") {
    struct stat s;
    if (::stat(path_.c_str(), &s) == 0 && !S_ISREG(s.st_mode)) partial_ = path_;
    file_ = std::fopen(partial_.c_str(), "w");
    if (!file_) throw output::IoError("cannot write " + partial_ + ": " + std::strerror(errno));
    pipeline::writeTableHeader(file_, scan);
    flush();
  }
  ~GrowingTable() {
    if (file_) std::fclose(file_);
  }
  GrowingTable(const GrowingTable&) = delete;
  GrowingTable& operator=(const GrowingTable&) = delete;

  void row(const pipeline::SweepPoint& p, bool scan) {
    pipeline::writeTableRow(file_, p, scan);
    ++rows_;
  }
  void flush() {
    if (std::fflush(file_) != 0)
      throw output::IoError("cannot write " + partial_ + ": " + std::strerror(errno));
  }
  void commit() {
    flush();
    const int closed = std::fclose(file_);
    file_ = nullptr;
    if (closed != 0)
      throw output::IoError("cannot write " + partial_ + ": " + std::strerror(errno));
    if (partial_ != path_ && std::rename(partial_.c_str(), path_.c_str()) != 0)
      throw output::IoError("cannot rename " + partial_ + " to " + path_ + ": " +
                            std::strerror(errno));
  }
  // Where the job stopped: what the partial table holds, or (no rows) nothing left.
  std::string keep(std::size_t total) {
    if (file_) std::fflush(file_);
    if (rows_ == 0 && partial_ != path_) {
      std::remove(partial_.c_str());
      return "";
    }
    return "; " + partial_ + " holds the rows of the first " + std::to_string(rows_) + " of " +
           std::to_string(total) + " runs, in grid order";
  }

 private:
  std::string path_, partial_;
  std::FILE* file_ = nullptr;
  std::size_t rows_ = 0;
};

std::string pointInWords(const scene::Sweep& sweep, const pipeline::SweepPoint& p) {
  std::string text = std::string(sweep.x.key.label) + " = " + output::csvNumber(p.x);
  if (sweep.y) text += ", " + std::string(sweep.y->key.label) + " = " + output::csvNumber(p.y);
  return text + ", initial state " + std::to_string(p.init);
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
  const std::string& table = settings.table;
  // The points in runSweep's order: rows of y, x along each, every initial state.
  std::vector<pipeline::SweepPoint> grid;
  for (int k = 0; k < sweep.rows(); ++k) {
    for (int i = 0; i < sweep.x.steps; ++i) {
      for (std::size_t init = 0; init < sweep.initialCount(); ++init) {
        grid.push_back({i, k, init, sweep.x.value(i), sweep.y ? sweep.y->value(k) : NAN, {}, {}});
      }
    }
  }
  const bool scan = sweep.isScan();
  Fingerprint inputs;
  inputs.add(Writer().u64(grid.size()).flag(scan).take());
  for (const pipeline::SweepPoint& p : grid) {
    Writer run;
    put(run, sweep.runAt(p.i, p.k, p.init));
    inputs.add(run.bytes());
  }

  // Results (rank 0's) apart from the inputs: a task dealt twice reads its
  // point while rank 0 stores another's.
  std::vector<pipeline::SweepPoint> points;
  if (isRoot()) points = grid;
  std::vector<bool> known(grid.size(), false);
  std::optional<GrowingTable> rows;
  if (!table.empty() && isRoot()) rows.emplace(table, scan);
  std::size_t written = 0, done = 0;

  Farm farm;
  farm.count = grid.size();
  farm.fingerprint = inputs.value();
  farm.run = [&](std::size_t j) {
    pipeline::SweepPoint p = grid[j];
    pipeline::classifySweepPoint(sweep, p, settings.exact);
    // As runSweep's points: the classifier's reason is `spp classify`'s alone.
    p.result.reason.clear();
    return encode(p.result, p.failure);
  };
  farm.accept = [&](std::size_t j, const std::string& result) {
    Reader in(result);
    points[j].result = getClassification(in);
    points[j].failure = in.str();
    known[j] = true;
    if (rows) {
      const std::size_t before = written;
      while (written < points.size() && known[written]) rows->row(points[written++], scan);
      if (written > before) rows->flush();
    }
    if (onPoint)
      onPoint(static_cast<std::int64_t>(++done), static_cast<std::int64_t>(points.size()));
  };
  farm.describe = [&](std::size_t j) { return pointInWords(sweep, grid[j]); };
  try {
    runFarm(farm, settings.threads);
    if (rows) rows->commit();
  } catch (const WorkerDone&) {
    throw;
  } catch (...) {
    rethrowWith(rows ? rows->keep(points.size()) : "");
  }
  return points;
}

// A scan followed up and down: one task an initial state, both its branches
// as runScan follows them, so that each run starts from the one before.
std::vector<pipeline::SweepPoint> classifyBranches(const scene::Sweep& sweep,
                                                   const pipeline::SweepSettings& settings,
                                                   const pipeline::SweepProgress& onPoint) {
  const std::size_t inits = sweep.initialCount();
  Writer inputs;
  inputs.u64(inits).flag(sweep.start.has_value()).f64(sweep.start.value_or(0));
  for (int i = 0; i < sweep.x.steps; ++i) {
    for (std::size_t init = 0; init < inits; ++init) put(inputs, sweep.runAt(i, 0, init));
  }
  std::vector<std::vector<pipeline::SweepPoint>> branches(inits);
  std::size_t done = 0;
  Farm farm;
  farm.count = inits;
  farm.fingerprint = fingerprint(inputs.bytes());
  farm.unit = "initial states";
  farm.run = [&](std::size_t j) {
    scene::Sweep one = sweep;
    if (!sweep.initial.empty()) one.initial = {sweep.initial[j]};
    // Two threads: one a branch, as runScan runs them.
    const std::vector<pipeline::SweepPoint> points =
        pipeline::runScan(one, {2, settings.exact, ""}, {});
    Writer out;
    out.u64(points.size());
    for (const pipeline::SweepPoint& p : points) {
      out.i64(p.i).i64(p.branch);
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
      p.branch = static_cast<int>(in.i64());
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
  // runScan's order: each initial state's branches in turn.
  std::vector<pipeline::SweepPoint> points;
  for (std::vector<pipeline::SweepPoint>& b : branches)
    points.insert(points.end(), b.begin(), b.end());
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
