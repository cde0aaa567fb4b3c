#include "pipeline/early_classify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "output/csv_format.h"
#include "scene/sweep.h"

namespace spp::pipeline {
namespace {

using analysis::Classification;

// The shortcut (each run stopped at its attractor) against the runs without
// it, on a sub-grid of the paper's Fig 1(a) sweep: every fifth gamma and g
// and, around the Hopf line g* and the onset of circling gamma_c, every point
// where the watch leaves the run to its whole transient, or where a window
// did not confirm what the watch saw.
const std::string kSweep = std::string(SPP_SOURCE_DIR) + "/scenes/paper/fig1a_gravity_kappa02.toml";
// The whole grid with every shortcut off: RK4 at dt = 1e-4, whole transients,
// one thread (spp diagram --exact --threads 1 --set integrator.method='"rk4"').
const std::string kReference = std::string(SPP_FIXTURES_DIR) + "/sweeps/fig1a_reference_rk4.csv";

// Periods agree to this, relative: the reference places its section
// crossings between samples 0.01 apart by linear interpolation, to about
// 1e-5 in time over some 30 periods.
constexpr double kSamePeriod = 1e-6;

struct Row {
  std::string motion;
  double period = NAN;
};

std::map<std::string, Row> readReference() {
  std::ifstream in(kReference);
  std::map<std::string, Row> rows;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
    cells.resize(9);
    rows[cells[0] + "," + cells[1] + "," + cells[2]] = {
        cells[3], cells[4].empty() ? NAN : std::stod(cells[4])};
  }
  return rows;
}

struct GridPoint {
  int i, k;
  std::size_t init;
};

std::vector<GridPoint> subGrid(const scene::Sweep& sweep) {
  std::vector<GridPoint> points;
  for (int k = 0; k < sweep.rows(); k += 5)
    for (int i = 0; i < sweep.x.steps; i += 5)
      for (std::size_t init = 0; init < 2; ++init) points.push_back({i, k, init});
  // (gamma, g) near the lines: gamma = -0.5 + 0.1 i, g = 0.1 k.
  const int nearLines[][2] = {{5, 0},  {6, 0},  {7, 0},  {6, 4},  {6, 5},  {6, 6},  {5, 15},
                              {5, 16}, {5, 17}, {4, 29}, {4, 30}, {16, 3}, {18, 4}, {9, 2}};
  for (const auto& p : nearLines)
    for (std::size_t init = 0; init < 2; ++init) points.push_back({p[0], p[1], init});
  return points;
}

std::string keyOf(const scene::Sweep& sweep, const GridPoint& p) {
  return output::csvNumber(sweep.x.value(p.i)) + "," + output::csvNumber(sweep.y->value(p.k)) +
         "," + std::to_string(p.init);
}

void expectSame(const Classification& fast, const std::string& motion, double period,
                const std::string& where) {
  EXPECT_EQ(std::string(analysis::toString(fast.motion)), motion) << where << ": " << fast.reason;
  if (std::isnan(period)) {
    EXPECT_FALSE(fast.period.has_value()) << where;
  } else {
    ASSERT_TRUE(fast.period.has_value()) << where;
    EXPECT_NEAR(*fast.period / period, 1.0, kSamePeriod) << where;
  }
}

TEST(EarlyClassify, TheSameClassesAndPeriodsAsTheRunsWithoutShortcuts) {
  const scene::Sweep sweep = scene::loadSweep(kSweep);
  const std::map<std::string, Row> reference = readReference();
  ASSERT_EQ(reference.size(), 2852u) << kReference;
  int early = 0;
  for (const GridPoint& p : subGrid(sweep)) {
    const std::string key = keyOf(sweep, p);
    const simulation::RunSpec run = sweep.runAt(p.i, p.k, p.init);
    EarlyStop how;
    const Classification fast = classifyEarly(run, kClassifyTimeLimit, nullptr, &how);
    early += how.early;
    // The same run over its whole transient and window (dopri5) ...
    const Classification whole = classifyRun(run);
    expectSame(fast, std::string(analysis::toString(whole.motion)), whole.period.value_or(NAN),
               key + " (dopri5, whole transient)");
    if (!how.early) {
      // Not stopped early: the same steps and samples, so the same numbers.
      EXPECT_EQ(fast.vMean, whole.vMean) << key;
      EXPECT_EQ(fast.sMean, whole.sMean) << key;
      EXPECT_EQ(fast.period, whole.period) << key;
    }
    // ... and the reference's RK4 at dt = 1e-4.
    const auto ref = reference.find(key);
    ASSERT_NE(ref, reference.end()) << key;
    expectSame(fast, ref->second.motion, ref->second.period, key + " (the RK4 reference)");
  }
  EXPECT_GT(early, 100) << "most runs stop at their attractor";
}

// The reference table is what this code gives with every shortcut off: two
// of its points run again, RK4 at dt = 1e-4 over the whole transient.
TEST(EarlyClassify, TheReferenceTableIsThisCodesRk4) {
  const scene::Sweep sweep = scene::loadSweep(kSweep);
  const std::map<std::string, Row> reference = readReference();
  for (const GridPoint& p : {GridPoint{35, 12, 0}, GridPoint{3, 25, 1}}) {
    simulation::RunSpec run = sweep.runAt(p.i, p.k, p.init);
    run.integrator.method = simulation::Method::kRk4;
    const Classification c = classifyRun(run);
    const Row& row = reference.at(keyOf(sweep, p));
    EXPECT_EQ(std::string(analysis::toString(c.motion)), row.motion) << keyOf(sweep, p);
    if (!std::isnan(row.period)) {
      EXPECT_EQ(c.period.value_or(NAN), row.period) << keyOf(sweep, p);
    }
  }
}

// Where the watch stops: soon on a settled zigzag and a straight fall, never
// at the Hopf line (gamma = 0.1, g = 0.5: an oscillation that decays over
// thousands of time units), where the whole transient decides.
TEST(EarlyClassify, StopsEarlyWhereTheAttractorIsPlainAndNotNearTheHopfLine) {
  const scene::Sweep sweep = scene::loadSweep(kSweep);
  auto how = [&](int i, int k) {
    EarlyStop stop;
    classifyEarly(sweep.runAt(i, k, 0), kClassifyTimeLimit, nullptr, &stop);
    return stop;
  };
  const EarlyStop zigzag = how(35, 12), falling = how(3, 25), hopf = how(6, 5);
  EXPECT_TRUE(zigzag.early);
  EXPECT_EQ(zigzag.kind, analysis::Attractor::kClosedOrbit);
  EXPECT_LT(zigzag.time, 1500.0);
  EXPECT_TRUE(falling.early);
  EXPECT_EQ(falling.kind, analysis::Attractor::kFixedPoint);
  EXPECT_FALSE(hopf.early);
  EXPECT_GE(hopf.time, 2000.0);
}

}  // namespace
}  // namespace spp::pipeline
