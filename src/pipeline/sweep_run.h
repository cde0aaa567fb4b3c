#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "analysis/motion_classifier.h"
#include "output/growing_file.h"
#include "scene/sweep.h"

namespace spp::pipeline {

struct SweepPoint {
  int i = 0, k = 0;      // grid indices
  std::size_t init = 0;  // which initial state
  double x = 0, y = 0;
  analysis::Classification result = {};
  std::string failure = {};  // a numerical failure at this point, if any
  // Scans with continuation: +1 followed upward in x, -1 downward; and the
  // branch's number, its place among the table's branches (0, 1, ...).
  int direction = 0;
  int branch = -1;
};

// Called after each run with (runs done, runs in all).
using SweepProgress = std::function<void(std::int64_t done, std::int64_t total)>;

// The rows a stopped sweep left in TABLE.partial, read back (sweep_resume.h):
// the grid's first points, already classified.
struct ResumedTable {
  std::vector<SweepPoint> points;
  long bytes = 0;  // of the header and those rows: the rest of the file is cut off
};

struct SweepSettings {
  unsigned threads = 0;  // 0: one a core
  // Every run over its whole transient and window (classifyRun), not stopped
  // at its attractor (classifyEarly): the reference the shortcut is held to.
  bool exact = false;
  // The table (writeSweepTable's), written as the points finish; empty: none.
  std::string table;
  // runSweep goes on from these rows of `table`.partial: their points are not
  // run again, and the rows of the others follow them.
  std::optional<ResumedTable> resumed = std::nullopt;
};

// One grid point's run, as runSweep classifies it (`exact`: SweepSettings's):
// a numerical failure is the point's `failure`, not an exception. The unit
// that a distributed sweep (src/distributed) deals to other processes, so
// that they give the same rows.
void classifySweepPoint(const scene::Sweep& sweep, SweepPoint& p, bool exact);

// The points of a grid sweep (and of a scan run without continuation) in
// runSweep's order: rows of y, x along each row, every initial state at each
// (x, y). A point is made when asked for, so that a rank of a distributed
// sweep needs no list of them: at 10^6 points that is a quarter of a
// gigabyte.
class SweepGrid {
 public:
  explicit SweepGrid(const scene::Sweep& sweep);
  std::size_t size() const { return xs_.size() * ys_.size() * inits_; }
  // Point j, its result still to come.
  SweepPoint at(std::size_t j) const;

 private:
  // Each axis value once: SweepAxis::value rounds to a decimal, slowly.
  std::vector<double> xs_, ys_;
  std::size_t inits_;
};

// A grid's table, written as its points finish in whatever order: whole rows
// in grid order, each point's as soon as every point before it is done, under
// TABLE.partial until commit() (output::GrowingFile). With no path it writes
// nothing and only keeps count. One caller at a time.
class GridTable {
 public:
  // `points`: the grid's, in its order; each row is written from there.
  // `resumed`: the first of them are finished already, their rows in the
  // partial table (which must be `path`.partial).
  GridTable(const std::string& path, bool scan, std::vector<SweepPoint>& points,
            const ResumedTable* resumed = nullptr);
  // Point j has its result: the rows now whole in grid order go out, and the
  // points passed drop the classifier's reason (held by none but `spp
  // classify`).
  void finished(std::size_t j);
  // The points before the first unfinished one.
  std::size_t inOrder() const { return inOrder_; }
  // Whether a stopped sweep leaves its rows behind: a table, at a path that
  // is not a device.
  bool keepsRows() const;
  const std::string& partialPath() const;
  // On the way out of a stop or failure: every row written goes to the file.
  // Returns how many rows the file holds.
  std::size_t keep();
  void commit();

 private:
  void flush();

  std::string path_;
  std::optional<output::GrowingFile> file_;
  bool scan_;
  std::vector<SweepPoint>& points_;
  std::vector<bool> finished_;
  std::size_t inOrder_ = 0;
  std::size_t flushedRows_ = 0;
  std::chrono::steady_clock::time_point flushedAt_;
};

// Classifies every grid point from every initial state. The result is in
// grid order whatever the threads did. The table grows in grid order as
// points finish, under TABLE.partial until the last row (output::GrowingFile):
// a sweep stopped or killed keeps there the rows of every point before the
// first one unfinished. Points are handed to the threads no further than
// kReorderWindow ahead of the first unfinished one, so the rows waiting for
// an earlier point to be written stay bounded. The points come back without
// the classifier's reason (held by none but `spp classify`).
std::vector<SweepPoint> runSweep(const scene::Sweep& sweep, const SweepSettings& settings,
                                 const SweepProgress& onPoint);
inline constexpr std::size_t kReorderWindow = 256;

// A one-parameter scan: from each initial state and each `start`, a branch
// followed up and one down in x, each run starting from the last state of the
// one before (a branch is one thread's work); where a branch lands on a
// motion that no branch of its initial state holds on the side it came from,
// that attractor is followed back from there too (docs/sweep-format.md#scans).
// Without continuation, every run from its initial state. Its table (a
// branch's rows in increasing x) is written when all are done.
std::vector<SweepPoint> runScan(const scene::Sweep& sweep, const SweepSettings& settings,
                                const SweepProgress& onPoint);

// The table: x,y,init,motion,period,omega_over_omega0,v_mean,s_mean,eta (for a
// scan y is empty and columns `branch`, its number, and `direction`, up or
// down, follow); numbers in the shortest form that reads back to the same
// double.
void writeSweepTable(const std::vector<SweepPoint>& points, const std::string& path, bool scan);
// Its header and one row, for a table written as the rows come in.
void writeTableHeader(std::FILE* out, bool scan);
void writeTableRow(std::FILE* out, const SweepPoint& p, bool scan);

}  // namespace spp::pipeline
