// spp continue: the straight-falling scene's Hopf point against the closed
// form g* (Eq. 48), its outputs, and the inputs it refuses with one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "analysis/analytic.h"
#include "support/parameters.h"
#include "support/run_program.h"

namespace spp::test {
namespace {

namespace fs = std::filesystem;

const std::string kFalling = std::string(SPP_SOURCE_DIR) + "/scenes/gravity/straight_falling.toml";

TEST(ContinueCli, FindsTheHopfPointOfTheStraightFallingMotionAtGStar) {
  TempDir dir;
  const fs::path table = dir.path() / "branch.csv", points = dir.path() / "points.json";
  const ProgramResult r = runSpp("continue " + kFalling + " --param model.g --to 0.1 --table " +
                                 table.string() + " --points " + points.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  // stdout: "hopf model.g = 0.684653196881"
  ASSERT_EQ(r.out.rfind("hopf model.g = ", 0), 0u) << r.out;
  const double g = std::stod(r.out.substr(15));
  EXPECT_NEAR(g, analysis::hopfForceGravity(params(2.0, 0.75)), 1e-10);
  const std::string csv = readFile(table);
  EXPECT_EQ(csv.rfind("parameter,branch,stable,motion,period,v_mean,s_mean,omega_over_omega0,eta,"
                      "leading_eigenvalue,largest_multiplier\n1,0,true,straight,",
                      0),
            0u)
      << csv.substr(0, 200);
  EXPECT_NE(csv.find("\n0.1,0,false,straight,"), std::string::npos) << "ends at --to, unstable";
  const std::string json = readFile(points);
  EXPECT_NE(json.find("\"type\": \"hopf\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"param\": \"model.g\""), std::string::npos) << json;
}

// The reduced equations, selected as the scene selects them: the straight
// falling fixed point (3 pi / 2, pi / 2) at gamma = 3, kappa = 0.75 loses
// stability where the paper's tr L (3-1.17) is 0, the g* of Eq. 48.
TEST(ContinueCli, FollowsTheReducedEquationsStraightFallingFixedPoint) {
  TempDir dir;
  const fs::path points = dir.path() / "points.json";
  const std::string reduced =
      std::string(SPP_SOURCE_DIR) + "/scenes/paper/fig10c_reduced_g0245132.toml";
  const ProgramResult r = runSpp("continue " + reduced +
                                 " --set model.g=3.2 --set initial.phi=4.6 --set initial.psi=1.6"
                                 " --param model.g --to 2 --points " +
                                 points.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  ASSERT_EQ(r.out.rfind("hopf model.g = ", 0), 0u) << r.out;
  EXPECT_NEAR(std::stod(r.out.substr(15)), analysis::hopfForceGravity(params(3.0, 0.75)), 1e-8);
  // The point's state is (phi, psi).
  const std::string json = readFile(points);
  EXPECT_NE(json.find("\"state\": [4.71238898"), std::string::npos) << json;
}

// The branch as a figure: a vector one, so that its dashes are read back as
// the path's dash pattern; a period asked of equilibria refused before
// anything is written.
TEST(ContinueCli, DrawsTheBranchWithItsUnstablePartDashed) {
  TempDir dir;
  const fs::path svg = dir.path() / "falling.svg", table = dir.path() / "t.csv";
  ProgramResult r = runSpp("continue " + kFalling + " --param model.g --to 0.3 -o " + svg.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string text = readFile(svg);
  EXPECT_NE(text.find("stroke-dasharray"), std::string::npos) << "the unstable part dashed";
  EXPECT_NE(r.err.find("wrote " + svg.string()), std::string::npos) << r.err;
  r = runSpp("continue " + kFalling + " --param model.g --to 0.3 --measure period -o " +
             (dir.path() / "p.png").string() + " --table " + table.string());
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("--measure: error: period is an orbit's"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(table)) << "nothing half-written";
  r = runSpp("continue " + kFalling + " --param model.g --to 0.3 --measure speed -o " +
             (dir.path() / "p.png").string());
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("--measure: error: expected v_mean, s_mean, period or omega_over_omega0"),
            std::string::npos)
      << r.err;
}

// From the Hopf point of the straight fall, the orbit born there: its first
// orbit within 1e-5 of g* (the normal form puts it a^2 ~ 1e-6 away) with
// the Hopf point's period 2 pi / omega to 1e-3 (its excess is O(a^2) too),
// and the zigzag-1 orbit, stable, further down.
TEST(ContinueCli, StartsTheOrbitBornAtAHopfPoint) {
  TempDir dir;
  const fs::path points = dir.path() / "points.json", table = dir.path() / "zz.csv";
  ProgramResult r =
      runSpp("continue " + kFalling + " --param model.g --to 0.5 --points " + points.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string json = readFile(points);
  const std::size_t at = json.find("\"period\": ");
  ASSERT_NE(at, std::string::npos) << json;
  const double periodH = std::stod(json.substr(at + 10));
  r = runSpp("continue " + kFalling + " --param model.g --to 0.6 --start " + points.string() +
             "#1 --table " + table.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string csv = readFile(table);
  const std::size_t row = csv.find('\n') + 1;
  // parameter,branch,stable,motion,period,...
  const double g = std::stod(csv.substr(row));
  std::size_t periodAt = row;  // after the fourth comma
  for (int i = 0; i < 4; ++i) periodAt = csv.find(',', periodAt) + 1;
  const double gStar = analysis::hopfForceGravity(params(2.0, 0.75));
  EXPECT_LT(g, gStar);
  EXPECT_NEAR(g, gStar, 1e-5);
  EXPECT_NEAR(std::stod(csv.substr(periodAt)), periodH, 1e-3);
  EXPECT_NE(csv.find("\n0.6,0,true,zigzag-1,"), std::string::npos) << csv.substr(csv.size() - 300);
  struct Case {
    std::string start, says;
  } cases[] = {
      {points.string(), "--start: error: expected POINTS.json#ID"},
      {points.string() + "#7", "has no point of id 7"},
      {(dir.path() / "none.json").string() + "#1", "cannot read"},
  };
  for (const Case& c : cases) {
    r = runSpp("continue " + kFalling + " --param model.g --to 0.6 --start " + c.start);
    EXPECT_EQ(r.exitCode, 2) << c.start << "\n" << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.start << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  r = runSpp("continue " + kFalling + " --param model.gamma --to 1 --start " + points.string() +
             "#1");
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("is of model.g, not of --param model.gamma"), std::string::npos) << r.err;
}

// The motionless state's pitchfork under the electric-like force (gamma =
// -0.5, kappa = 0.5: h_p = 0.5), then the straight motions from it: the
// last row at h = 1 with the speed v_pf (Eq. 71), stable.
TEST(ContinueCli, StartsTheOtherBranchAtABranchPoint) {
  TempDir dir;
  const fs::path points = dir.path() / "points.json", table = dir.path() / "straight.csv";
  const std::string scene = std::string(SPP_SOURCE_DIR) +
                            "/scenes/electric/straight.toml --set model.gamma=-0.5 --set "
                            "model.h=0.1 --set initial.v=[0.01,0.0]";
  ProgramResult r =
      runSpp("continue " + scene + " --param model.h --to 1 --points " + points.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  ASSERT_EQ(r.out.rfind("branch-point model.h = ", 0), 0u) << r.out;
  EXPECT_NEAR(std::stod(r.out.substr(23)), analysis::pitchforkForce(params(-0.5, 0.5, 0.0, 0.1)),
              1e-8);
  r = runSpp("continue " + scene + " --param model.h --to 1 --start " + points.string() +
             "#1 --table " + table.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string csv = readFile(table);
  const std::size_t last = csv.rfind("\n1,0,true,straight,,");
  ASSERT_NE(last, std::string::npos) << csv.substr(csv.size() - 300);
  EXPECT_NEAR(std::stod(csv.substr(last + 21)),
              analysis::pitchforkSpeed(params(-0.5, 0.5, 0.0, 1.0)), 1e-9);
}

// The electric zigzag-2 (gamma = 3, kappa = 0.5) followed down to its
// branch point of cycles (h = 0.3575995), and the other branch started
// there: the pair of orbits that break its mirror symmetry, stable at first
// (the pitchfork is supercritical), then through their own fold of cycles
// at h = 0.3562298 (OrbitLines checks it by simulation).
TEST(ContinueCli, StartsTheAsymmetricBranchAtABranchPointOfCycles) {
  TempDir dir;
  const fs::path points = dir.path() / "points.json", table = dir.path() / "other.csv";
  const std::string scene = std::string(SPP_SOURCE_DIR) +
                            "/scenes/electric/zigzag1.toml --set model.gamma=3.0 --set "
                            "model.h=0.362 --set model.kappa=0.5 --set initial.v=[0.5,0.1] --set "
                            "initial.S=[0.4,0.0]";
  ProgramResult r =
      runSpp("continue " + scene + " --param model.h --to 0.354 --points " + points.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  ASSERT_EQ(r.out.rfind("branch-point model.h = 0.35759", 0), 0u) << r.out;
  r = runSpp("continue " + scene + " --param model.h --to 0.35 --start " + points.string() +
             "#1 --table " + table.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  ASSERT_EQ(r.out.rfind("fold-of-cycles model.h = ", 0), 0u) << r.out;
  EXPECT_NEAR(std::stod(r.out.substr(25)), 0.3562298, 1e-6) << r.out;
  // Stable below the branch point, a little away from it (next to it the
  // critical multiplier is 1 to 1e-6 and trades places with the trivial one).
  std::istringstream rows(readFile(table));
  std::string row;
  std::getline(rows, row);
  std::getline(rows, row);
  EXPECT_NEAR(std::stod(row), 0.3575995, 1e-5) << row;  // the first: at the point
  int stableBelow = 0;
  while (std::getline(rows, row)) {
    const double h = std::stod(row);
    if (h > 0.3563 && h < 0.3574 && row.find(",true,zigzag-2,") != std::string::npos) {
      ++stableBelow;
    }
  }
  EXPECT_GT(stableBelow, 0);
}

// The rows of a CSV file past its header, split at commas.
std::vector<std::vector<std::string>> csvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream cellsIn(line);
    for (std::string c; std::getline(cellsIn, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

// At gamma = 4 the asymmetric orbits born at zigzag-2's branch point of
// cycles (h = 0.5087685) period-double at h = 0.5084153 (OrbitLines checks
// it by simulation); the orbit of twice the period started there from the
// points file doubles again at h = 0.5083402, the cascade's second.
TEST(ContinueCli, StartsTheDoubledOrbitAtAPeriodDoubling) {
  TempDir dir;
  const fs::path symmetric = dir.path() / "symmetric.json",
                 asymmetric = dir.path() / "asymmetric.json", table = dir.path() / "doubled.csv";
  const std::string scene = std::string(SPP_SOURCE_DIR) +
                            "/scenes/electric/zigzag2.toml --set model.gamma=4.0 --set "
                            "model.h=0.55 --param model.h";
  ProgramResult r = runSpp("continue " + scene + " --to 0.50 --points " + symmetric.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  ASSERT_EQ(r.out.rfind("branch-point model.h = 0.50876", 0), 0u) << r.out;
  r = runSpp("continue " + scene + " --to 0.5082 --start " + symmetric.string() + "#1 --points " +
             asymmetric.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  ASSERT_EQ(r.out.rfind("period-doubling model.h = 0.50841", 0), 0u) << r.out;
  r = runSpp("continue " + scene + " --to 0.5082 --start " + asymmetric.string() + "#1 --table " +
             table.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  ASSERT_EQ(r.out.rfind("period-doubling model.h = ", 0), 0u) << r.out;
  EXPECT_NEAR(std::stod(r.out.substr(26)), 0.5083402, 1e-6) << r.out;
  // The first orbit: just below the first doubling, stable, of twice the
  // period there (23.0490512).
  const auto rows = csvRows(readFile(table));
  ASSERT_FALSE(rows.empty());
  const std::vector<std::string>& cells = rows.front();  // parameter,branch,stable,motion,period
  ASSERT_GE(cells.size(), 5u);
  EXPECT_NEAR(std::stod(cells[0]), 0.5084153, 1e-6);
  EXPECT_EQ(cells[2], "true");
  EXPECT_NEAR(std::stod(cells[4]), 2.0 * 23.0490512, 1e-4);
}

// The Hopf point found in g followed in gamma: the line g*(gamma) of Eq. 48
// as name,x,y rows, x = gamma, y = g, to 1e-6 (the line is solved to 1e-11).
TEST(ContinueCli, FollowsTheHopfPointInASecondParameter) {
  TempDir dir;
  const fs::path lines = dir.path() / "hopf.csv";
  ProgramResult r =
      runSpp("continue " + kFalling +
             " --param model.g --to 0.5 --param2 model.gamma --to2 3 --lines " + lines.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::istringstream in(readFile(lines));
  std::string row;
  std::getline(in, row);
  EXPECT_EQ(row, "name,x,y");
  int rows = 0;
  double lastGamma = 0;
  while (std::getline(in, row)) {
    ASSERT_EQ(row.rfind("hopf,", 0), 0u) << row;
    const std::size_t comma = row.find(',', 5);
    const double gamma = std::stod(row.substr(5, comma - 5)), g = std::stod(row.substr(comma + 1));
    EXPECT_NEAR(g, analysis::hopfForceGravity(params(gamma, 0.75)), 1e-6) << row;
    lastGamma = gamma;
    ++rows;
  }
  EXPECT_GE(rows, 3);
  EXPECT_DOUBLE_EQ(lastGamma, 3.0);
  // --max-step2: the same line in steps of at most 0.01, so more rows, each
  // still on g*; a step out of range is one line at the option.
  const fs::path fine = dir.path() / "fine.csv";
  r = runSpp("continue " + kFalling +
             " --param model.g --to 0.5 --param2 model.gamma --to2 3 --max-step2 0.01 --lines " +
             fine.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::istringstream fineRows(readFile(fine));
  std::getline(fineRows, row);
  int fineCount = 0;
  double previous = NAN;
  while (std::getline(fineRows, row)) {
    const std::size_t comma = row.find(',', 5);
    const double gamma = std::stod(row.substr(5, comma - 5)), g = std::stod(row.substr(comma + 1));
    EXPECT_NEAR(g, analysis::hopfForceGravity(params(gamma, 0.75)), 1e-6) << row;
    // The arclength step bounds the step in gamma.
    if (std::isfinite(previous)) {
      EXPECT_LE(std::abs(gamma - previous), 0.0101) << row;
    }
    previous = gamma;
    ++fineCount;
  }
  EXPECT_GT(fineCount, 2 * rows);
  r = runSpp("continue " + kFalling +
             " --param model.g --to 0.5 --param2 model.gamma --to2 3 --max-step2 5 --lines " +
             fine.string());
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("--max-step2: error: must be at most 1"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  r = runSpp("continue " + kFalling + " --param model.g --to 0.5 --param2 model.gamma --to2 3");
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find("--lines"), std::string::npos) << r.err;
}

// Electric zigzag-2 (gamma = 4, kappa = 0.5) followed down in h to its
// branch point of cycles, and that point followed in gamma to 3.9: a
// branch-point line in --lines from h = 0.50876 at gamma = 4. At gamma =
// 3.9 the branch point one-parameter continuation finds there (from
// zigzag-2 at h = 0.6) lies on it to 2e-6 (that location's own spread, from
// three starts, is 1e-6), and its own line, started there, begins where the
// first ends, to 1e-9: one line, from either end.
TEST(ContinueCli, FollowsAMirrorSymmetricOrbitsBranchPointInASecondParameter) {
  TempDir dir;
  const std::string zigzag2 = std::string(SPP_SOURCE_DIR) +
                              "/scenes/electric/zigzag1.toml --set model.kappa=0.5 --set "
                              "initial.v=[0.5,0.5] --set initial.S=[0.1,0.0]";
  // The rows of a --lines file, each branch-point,gamma,h.
  auto rowsOf = [](const fs::path& file) {
    std::istringstream in(readFile(file));
    std::string row;
    std::getline(in, row);
    EXPECT_EQ(row, "name,x,y");
    std::vector<std::pair<double, double>> rows;
    while (std::getline(in, row)) {
      EXPECT_EQ(row.rfind("branch-point,", 0), 0u) << row;
      const std::size_t comma = row.find(',', 13);
      rows.emplace_back(std::stod(row.substr(13, comma - 13)), std::stod(row.substr(comma + 1)));
    }
    return rows;
  };
  const fs::path down = dir.path() / "down.csv", up = dir.path() / "up.csv";
  ProgramResult r = runSpp("continue " + zigzag2 +
                           " --set model.gamma=4.0 --set model.h=0.53 --param model.h --to 0.5 "
                           "--param2 model.gamma --to2 3.9 --lines " +
                           down.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("the branch-point line from model.h = 0.508769: reached gamma = 3.9"),
            std::string::npos)
      << r.err;
  const auto first = rowsOf(down);
  ASSERT_GE(first.size(), 3u);
  EXPECT_EQ(first.front().first, 4.0);
  EXPECT_NEAR(first.front().second, 0.5087685, 1e-6);
  EXPECT_EQ(first.back().first, 3.9);
  r = runSpp("continue " + zigzag2 +
             " --set model.gamma=3.9 --set model.h=0.6 --param model.h --to 0.48 --param2 "
             "model.gamma --to2 3.95 --lines " +
             up.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  ASSERT_EQ(r.out.rfind("branch-point model.h = ", 0), 0u) << r.out;
  EXPECT_NEAR(std::stod(r.out.substr(23)), first.back().second, 1e-9) << r.out;
  const auto second = rowsOf(up);
  ASSERT_FALSE(second.empty());
  EXPECT_EQ(second.front().first, 3.9);
  EXPECT_NEAR(second.front().second, first.back().second, 1e-9);
}

// A scan of Fig 4's plane (gamma = 3, kappa = 0.2) near g = 1, where
// circular-drift, zigzag-1 and zigzag-2 coexist: four initial states, the
// fourth on zigzag-1 again.
std::string fig4Scan(const fs::path& dir) {
  const fs::path file = dir / "scan.toml";
  std::ofstream(file) << "base = \"" << SPP_SOURCE_DIR << "/scenes/gravity/coexistence.toml\"\n"
                      << "[sweep]\nx = { key = \"model.g\", from = 0.95, to = 1.05, steps = 5 }\n"
                         "measure = \"omega_over_omega0\"\nstart = 1.0\ninitial = [\n"
                         "  { v = [-0.5, 0.1], S = [0.1, 0.0] },\n"
                         "  { v = [0.6, -0.6], S = [0.1, 0.0] },\n"
                         "  { v = [0.1, -1.0], S = [0.1, 0.0] },\n"
                         "  { v = [0.62, -0.6], S = [0.1, 0.0] },\n]\n"
                         "[time]\ntransient = 1000.0\nduration = 300.0\n";
  return file.string();
}

TEST(ContinueCli, FollowsEveryBranchOfAScanBothWaysOnce) {
  TempDir dir;
  const std::string scan = fig4Scan(dir.path());
  const fs::path table = dir.path() / "branches.csv", figure = dir.path() / "branches.png";
  const ProgramResult r =
      runSpp("continue " + scan + " --table " + table.string() + " -o " + figure.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(fs::exists(figure));
  // One branch an attractor: the fourth state's zigzag-1 is the second's.
  for (const char* line : {"branch 0, circular-drift from g = 1: down", "branch 1, zigzag-1 from",
                           "branch 2, zigzag-2 from", "3 branch(es)"}) {
    EXPECT_NE(r.err.find(line), std::string::npos) << line << "\n" << r.err;
  }
  // Each branch covers the axis, in increasing g, and is the one-parameter
  // run's from the same state (its rows there, up from g = 1).
  const auto rows = csvRows(readFile(table));
  for (int b = 0; b < 3; ++b) {
    std::vector<double> g;
    for (const auto& row : rows) {
      if (std::stoi(row[1]) == b) g.push_back(std::stod(row[0]));
    }
    ASSERT_GE(g.size(), 3u) << b;
    EXPECT_EQ(g.front(), 0.95) << b;
    EXPECT_EQ(g.back(), 1.05) << b;
    EXPECT_TRUE(std::is_sorted(g.begin(), g.end())) << b;
  }
  const fs::path one = dir.path() / "zigzag1.csv";
  ASSERT_EQ(runSpp("continue " + std::string(SPP_SOURCE_DIR) +
                   "/scenes/gravity/coexistence.toml --set model.g=1.0 "
                   "--set initial.v=[0.6,-0.6] --param model.g --to 1.05 --table " +
                   one.string())
                .exitCode,
            0);
  // The same orbit at the axis's end, whatever steps led there.
  const auto alone = csvRows(readFile(one));
  std::vector<std::string> end;
  for (const auto& row : rows) {
    if (row[1] == "1" && row[0] == "1.05") end = row;
  }
  ASSERT_FALSE(end.empty());
  EXPECT_EQ(alone.back()[0], "1.05");
  EXPECT_NEAR(std::stod(end[4]), std::stod(alone.back()[4]), 1e-9) << "the period";
  // Against simulation: the scan's own runs (spp diagram) at g = 1 give each
  // motion's frequency; the orbits continuation converged agree to 1e-6.
  const fs::path simulated = dir.path() / "simulated.csv";
  ASSERT_EQ(runSpp("diagram " + scan + " -o " + (dir.path() / "scan.png").string() + " --table " +
                   simulated.string())
                .exitCode,
            0);
  int compared = 0;
  for (const auto& sim : csvRows(readFile(simulated))) {
    if (sim[0] != "1") continue;
    for (const auto& row : rows) {
      if (row[0] == "1" && row[3] == sim[3]) {
        EXPECT_NEAR(std::stod(row[7]), std::stod(sim[5]), 1e-6) << sim[3];
        ++compared;
      }
    }
  }
  EXPECT_GE(compared, 3);
}

TEST(ContinueCli, AScanTakesNoParameterOfItsOwn) {
  TempDir dir;
  const std::string scan = fig4Scan(dir.path());
  const fs::path table = dir.path() / "t.csv";
  const ProgramResult r =
      runSpp("continue " + scan + " --param model.g --to 2 --table " + table.string());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("its own axis"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(table));
  const ProgramResult scene = runSpp("continue " + kFalling + " --table " + table.string());
  EXPECT_EQ(scene.exitCode, 2);
  EXPECT_NE(scene.err.find("--param"), std::string::npos) << scene.err;
}

TEST(ContinueCli, RefusesWhatItCannotFollowWithOneLine) {
  TempDir dir;
  const std::string reduced =
      std::string(SPP_SOURCE_DIR) + "/scenes/paper/fig10c_reduced_g0245132.toml";
  // A period doubling of (phi, psi): none can exist in the plane.
  const fs::path doubling = dir.path() / "doubling.json";
  std::ofstream(doubling) << R"([{"id": 1, "type": "period-doubling", "param": "model.g", )"
                          << R"("value": 0.24, "period": 30, "state": [0.1, 0.2]}])";
  // A branch point of cycles (it has a period) whose state is no orbit.
  const fs::path cycles = dir.path() / "cycles.json";
  std::ofstream(cycles) << R"([{"id": 1, "type": "branch-point", "param": "model.g", )"
                        << R"("value": 0.6, "period": 27, "state": [0.1, 0.2, 0.0, 0.0]}])";
  struct Case {
    std::string args, says;
  } cases[] = {
      {"continue " + reduced + " --param model.g --to 0.3 --set model.equations='\"reduced-s\"'",
       "continuation follows \"full\" and \"reduced\""},
      {"continue " + reduced + " --param model.g --to 0.3 --param2 model.gamma --to2 3 --lines " +
           (dir.path() / "lines.csv").string(),
       "--param2: error: follows special points of the full equations in two parameters"},
      {"continue " + reduced + " --param model.g --to 0.3 --start " + doubling.string() + "#1",
       "whose orbits do not double"},
      {"continue " + kFalling + " --param model.g --to 0.8 --start " + cycles.string() + "#1",
       "--start: error: no orbit from point 1: shooting finds no orbit at the point"},
      {"continue " + reduced + " --param model.g --to 0.3 --start " + cycles.string() + "#1",
       "is a branch point of cycles; the other branch there is started in the full equations"},
      {"continue " + kFalling + " --param model.gg --to 1", "--param: error: expected one of"},
      {"continue " + kFalling + " --param model.kappa --to -1", "--to: error: must be > 0"},
      {"continue " + kFalling + " --param model.g", "--to: error: is required for a scene"},
  };
  for (const Case& c : cases) {
    const ProgramResult r = runSpp(c.args);
    EXPECT_EQ(r.exitCode, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

// Ctrl-C stops continuation within a shooting: the reduced circular-drift
// followed from g = 0.2 to its homoclinic end is over a minute of orbits of
// growing period; stopped after 1.5 s it ends at once with the signal's
// exit code and writes neither its table nor its points.
TEST(ContinueCli, SigintStopsALongContinuationAndWritesNothing) {
  TempDir dir;
  const fs::path table = dir.path() / "branch.csv", points = dir.path() / "points.json";
  RunningSpp spp("continue " + std::string(SPP_SOURCE_DIR) +
                 "/scenes/paper/fig10c_reduced_g0245132.toml --set model.g=0.2 "
                 "--param model.g --to 0.25 --table " +
                 table.string() + " --points " + points.string());
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const auto asked = std::chrono::steady_clock::now();
  spp.signal(SIGINT);
  const int code = spp.wait();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - asked).count();
  EXPECT_EQ(code, 130) << spp.err();
  EXPECT_NE(spp.err().find("stopped by SIGINT"), std::string::npos) << spp.err();
  EXPECT_LT(seconds, 5.0) << "the branch ran on after the signal";
  EXPECT_FALSE(fs::exists(table));
  EXPECT_FALSE(fs::exists(points));
}

}  // namespace
}  // namespace spp::test
