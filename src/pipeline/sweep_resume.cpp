#include "pipeline/sweep_resume.h"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "output/csv_format.h"
#include "output/io_error.h"
#include "pipeline/diagram_figure.h"
#include "scene/input_error.h"
#include "util/worker_pool.h"

namespace spp::pipeline {
namespace {

constexpr std::string_view kHeader = "x,y,init,motion,period,omega_over_omega0,v_mean,s_mean,eta";

struct Cell {
  std::string_view text;
  int column;  // 1-based
};

std::vector<Cell> cellsOf(std::string_view line) {
  std::vector<Cell> cells;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    cells.push_back({line.substr(start, comma - start), static_cast<int>(start) + 1});
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

analysis::Motion motionNamed(std::string_view name, bool& found) {
  using analysis::Motion;
  for (const Motion m :
       {Motion::kMotionless, Motion::kStraight, Motion::kCircular, Motion::kCircularDrift,
        Motion::kZigzag1, Motion::kZigzag2, Motion::kUnclassified}) {
    if (analysis::toString(m) == name) {
      found = true;
      return m;
    }
  }
  found = false;
  return Motion::kUnclassified;
}

class RowReader {
 public:
  RowReader(const std::string& path, int line) : path_(path), line_(line) {}

  [[noreturn]] void fail(int column, const std::string& message) const {
    throw scene::InputError({.origin = path_, .line = line_, .column = column}, "", message);
  }

  double number(const Cell& c) const {
    double v = 0;
    const auto [end, ec] = std::from_chars(c.text.data(), c.text.data() + c.text.size(), v);
    if (ec != std::errc() || end != c.text.data() + c.text.size())
      fail(c.column, "'" + std::string(c.text) + "' is not a number");
    return v;
  }
  std::optional<double> optionalNumber(const Cell& c) const {
    if (c.text.empty()) return std::nullopt;
    return number(c);
  }
  std::size_t count(const Cell& c) const {
    std::size_t v = 0;
    const auto [end, ec] = std::from_chars(c.text.data(), c.text.data() + c.text.size(), v);
    if (ec != std::errc() || end != c.text.data() + c.text.size())
      fail(c.column, "'" + std::string(c.text) + "' is not an initial state's index");
    return v;
  }

 private:
  const std::string& path_;
  int line_;
};

std::string pointText(double x, double y, std::size_t init) {
  return "x=" + output::csvNumber(x) + ", y=" + output::csvNumber(y) + ", init " +
         std::to_string(init);
}

// A row back into the point it was written from (writeTableRow): what the
// figure and the summary need, and the measures as written.
SweepPoint pointOf(const std::vector<Cell>& cells, const RowReader& row, const SweepPoint& expected,
                   std::size_t index, const std::string& path) {
  if (cells.size() != 9)
    row.fail(1, "a row of 9 cells (" + std::string(kHeader) + ") was expected, not " +
                    std::to_string(cells.size()));
  SweepPoint p = expected;
  const double x = row.number(cells[0]), y = row.number(cells[1]);
  const std::size_t init = row.count(cells[2]);
  // Bitwise: the grid's own values, written in their shortest form, read back.
  if (std::memcmp(&x, &expected.x, sizeof x) != 0 || std::memcmp(&y, &expected.y, sizeof y) != 0 ||
      init != expected.init)
    row.fail(1, "this row (" + pointText(x, y, init) + ") is not point " +
                    std::to_string(index + 1) + " of this sweep in grid order (" +
                    pointText(expected.x, expected.y, expected.init) + "): " + path +
                    " is another sweep's table; run without --resume to start again");
  if (cells[3].text == "failed") {
    p.failure = "failed (read back from " + path + ")";
  } else {
    bool found = false;
    p.result.motion = motionNamed(cells[3].text, found);
    if (!found) row.fail(cells[3].column, "'" + std::string(cells[3].text) + "' is not a motion");
  }
  p.result.period = row.optionalNumber(cells[4]);
  if (const std::optional<double> ratio = row.optionalNumber(cells[5])) {
    // The table holds the ratio only; it reads back as itself.
    p.result.omega = *ratio;
    p.result.omega0 = 1.0;
  }
  p.result.vMean = row.optionalNumber(cells[6]);
  p.result.sMean = row.optionalNumber(cells[7]);
  p.result.eta = row.optionalNumber(cells[8]);
  return p;
}

std::string contentOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw output::IoError("cannot read " + path + ": " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw output::IoError("cannot read " + path + ": " + std::strerror(errno));
  return std::move(text).str();
}

}  // namespace

ResumedTable readResumedTable(const scene::Sweep& sweep, const std::string& table, unsigned threads,
                              bool exact) {
  const std::string path = table + ".partial";
  const std::string text = contentOf(path);
  const SweepGrid grid(sweep);
  ResumedTable resumed;
  std::size_t at = 0;
  int line = 0;
  while (true) {
    const std::size_t newline = text.find('\n', at);
    if (newline == std::string::npos) break;  // none, or a row cut short: not kept
    ++line;
    const std::string_view content(text.data() + at, newline - at);
    const RowReader row(path, line);
    if (line == 1) {
      if (content != kHeader)
        row.fail(1, "not a diagram's table: its header is not " + std::string(kHeader));
    } else {
      const std::size_t index = resumed.points.size();
      if (index == grid.size())
        row.fail(1, "more rows than this sweep's " + std::to_string(grid.size()) + " points: " +
                        path + " is another sweep's table; run without --resume to start again");
      resumed.points.push_back(pointOf(cellsOf(content), row, grid.at(index), index, path));
    }
    at = newline + 1;
    resumed.bytes = static_cast<long>(at);
  }
  if (line == 0)
    throw scene::InputError({.origin = path}, "",
                            "holds no header: not a diagram's table; run without --resume");
  if (straightByElongation(sweep)) {
    std::vector<std::size_t> straight;
    for (std::size_t j = 0; j < resumed.points.size(); ++j) {
      const SweepPoint& p = resumed.points[j];
      if (p.failure.empty() && p.result.motion == analysis::Motion::kStraight)
        straight.push_back(j);
    }
    util::WorkerPool pool(threads);
    util::parallelFor(pool, straight.size(), [&](std::size_t n) {
      SweepPoint& p = resumed.points[straight[n]];
      SweepPoint again = p;
      classifySweepPoint(sweep, again, exact);
      // The row stays as written; only what it lacks is taken from the run.
      p.result.elongation = again.result.elongation;
    });
  }
  return resumed;
}

}  // namespace spp::pipeline
