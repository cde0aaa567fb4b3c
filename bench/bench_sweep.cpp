// The Fig 1(a) sweep, timed, with how each run ended, and held against a
// reference table made with every shortcut off:
//   build/spp_bench_sweep [SWEEP] [--reference TABLE.csv] [--threads N] [--exact] [--list]
//                         [--longest-first]
// The reference (RK4 at dt = 1e-4, whole transients, one thread: 2,563 s of
// CPU here) is tests/fixtures/sweeps/fig1a_reference_rk4.csv, made by
//   build/spp diagram scenes/paper/fig1a_gravity_kappa02.toml -o ref.png --table ref.csv --exact
//      --threads 1 --set integrator.method='"rk4"'
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "pipeline/early_classify.h"
#include "scene/sweep.h"
#include "util/allocator.h"
#include "util/worker_pool.h"

namespace {

struct Row {
  std::string motion;
  double period = NAN;
};
using Table = std::map<std::string, Row>;  // "x,y,init" -> row

Table readTable(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "cannot read %s\n", path.c_str());
    std::exit(1);
  }
  Table t;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
    cells.resize(9);
    t[cells[0] + "," + cells[1] + "," + cells[2]] = {cells[3],
                                                     cells[4].empty() ? NAN : std::stod(cells[4])};
  }
  return t;
}

std::string shortest(double x) {
  char b[32];
  for (int p = 1; p <= 17; ++p) {
    std::snprintf(b, sizeof b, "%.*g", p, x);
    if (std::stod(b) == x) break;
  }
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  spp::util::tuneAllocator();  // as spp's main does
  std::string sweepPath = std::string(SPP_SOURCE_DIR) + "/scenes/paper/fig1a_gravity_kappa02.toml";
  std::string reference =
      std::string(SPP_SOURCE_DIR) + "/tests/fixtures/sweeps/fig1a_reference_rk4.csv";
  unsigned threads = 0;
  bool exact = false, list = false, longestFirst = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--reference") && i + 1 < argc) {
      reference = argv[++i];
    } else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) {
      threads = static_cast<unsigned>(std::stoul(argv[++i]));
    } else if (!std::strcmp(argv[i], "--longest-first")) {
      longestFirst = true;
    } else if (!std::strcmp(argv[i], "--list")) {
      list = true;
    } else if (!std::strcmp(argv[i], "--exact")) {
      exact = true;
    } else {
      sweepPath = argv[i];
    }
  }
  const spp::scene::Sweep sweep = spp::scene::loadSweep(sweepPath);
  struct Point {
    int i, k;
    std::size_t init;
    spp::analysis::Classification c;
    spp::pipeline::EarlyStop how;
    double seconds = 0;
  };
  std::vector<Point> points;
  for (int k = 0; k < sweep.rows(); ++k)
    for (int i = 0; i < sweep.x.steps; ++i)
      for (std::size_t init = 0; init < sweep.initialCount(); ++init)
        points.push_back({i, k, init, {}, {}, 0});
  using Clock = std::chrono::steady_clock;
  // The points in the order given, on the pool; the wall time.
  auto sweepInOrder = [&](const std::vector<std::size_t>& order) {
    const auto start = Clock::now();
    spp::util::WorkerPool pool(threads);
    spp::util::parallelFor(pool, order.size(), [&](std::size_t n) {
      Point& p = points[order[n]];
      const auto t0 = Clock::now();
      const auto run = sweep.runAt(p.i, p.k, p.init);
      p.c = exact ? spp::pipeline::classifyRun(run)
                  : spp::pipeline::classifyEarly(run, spp::pipeline::kClassifyTimeLimit, nullptr,
                                                 &p.how);
      p.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    });
    return std::chrono::duration<double>(Clock::now() - start).count();
  };
  std::vector<std::size_t> order(points.size());
  for (std::size_t j = 0; j < order.size(); ++j) order[j] = j;
  const double seconds = sweepInOrder(order);
  if (longestFirst) {
    // What longest-expected-first scheduling could win at most: the runs again,
    // ordered by the times they just took (a perfect prediction).
    double busy = 0;
    for (const Point& p : points) busy += p.seconds;
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return points[a].seconds > points[b].seconds; });
    const double sorted = sweepInOrder(order);
    const unsigned n = threads ? threads : spp::util::WorkerPool::hardwareThreads();
    std::printf(
        "scheduling: grid order %.2f s, longest first (known times) %.2f s; the runs "
        "took %.2f s of thread time, %.2f s a thread\n",
        seconds, sorted, busy, busy / n);
  }
  std::size_t early[3] = {0, 0, 0}, late = 0, rejected = 0;
  double simulated = 0, slowest = 0;
  for (const Point& p : points) {
    if (p.how.early)
      ++early[static_cast<int>(p.how.kind)];
    else
      ++late;
    rejected += static_cast<std::size_t>(p.how.rejected);
    simulated += p.how.time;
    slowest = std::max(slowest, p.seconds);
  }
  std::printf("sweep %s: %zu runs in %.2f s (%s)\n", sweepPath.c_str(), points.size(), seconds,
              exact ? "every shortcut off" : "stopped at the attractor");
  if (!exact) {
    std::printf(
        "  stopped early: %zu fixed points, %zu rotations, %zu closed orbits; %zu ran "
        "their whole transient; %zu windows did not confirm\n",
        early[0], early[1], early[2], late, rejected);
    std::printf(
        "  simulated %.0f time units a run on average (the exact path: %.0f or more); "
        "slowest run %.3f s\n",
        simulated / static_cast<double>(points.size()),
        sweep.base.run.time.transient + sweep.base.run.time.duration, slowest);
  }
  if (list) {
    // Every run that took its whole transient, and the slowest ones.
    for (const Point& p : points) {
      if (p.how.early && p.seconds < 0.02) continue;
      std::printf("  %s,%s,%zu %s%s: %.0f time units, %.3f s, %d rejected; %s\n",
                  shortest(sweep.x.value(p.i)).c_str(),
                  sweep.y ? shortest(sweep.y->value(p.k)).c_str() : "", p.init,
                  std::string(spp::analysis::toString(p.c.motion)).c_str(),
                  p.how.early ? " (early)" : "", p.how.time, p.seconds, p.how.rejected,
                  p.c.reason.c_str());
    }
  }
  std::ifstream probe(reference);
  if (!probe) return 0;
  const Table ref = readTable(reference);
  std::size_t same = 0, compared = 0;
  double worstPeriod = 0;
  for (const Point& p : points) {
    const std::string key = shortest(sweep.x.value(p.i)) + "," +
                            (sweep.y ? shortest(sweep.y->value(p.k)) : "") + "," +
                            std::to_string(p.init);
    const auto it = ref.find(key);
    if (it == ref.end()) continue;
    ++compared;
    const std::string motion(spp::analysis::toString(p.c.motion));
    if (motion == it->second.motion) {
      ++same;
      if (p.c.period && !std::isnan(it->second.period))
        worstPeriod = std::max(worstPeriod, std::abs(*p.c.period / it->second.period - 1));
    } else {
      std::printf("  differs at %s: %s here, %s in the reference (%s)\n", key.c_str(),
                  motion.c_str(), it->second.motion.c_str(), p.c.reason.c_str());
    }
  }
  std::printf("  against %s: the same class at %zu of %zu runs; periods within %.2g (relative)\n",
              reference.c_str(), same, compared, worstPeriod);
  return 0;
}
