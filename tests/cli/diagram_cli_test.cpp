#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/png_io.h"
#include "support/run_program.h"

namespace spp::test {
namespace {

const std::string kSweeps = std::string(SPP_FIXTURES_DIR) + "/sweeps";

TEST(DiagramCli, WritesTheFigureAndTheSpecTable) {
  TempDir dir;
  const auto png = dir.path() / "d.png", csv = dir.path() / "d.csv";
  const ProgramResult r = runSpp("diagram " + kSweeps + "/small.toml -o " + png.string() +
                                 " --table " + csv.string() + " --width 700 --height 500");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  Image image;
  ASSERT_TRUE(readPng(png.string(), image));
  EXPECT_EQ(image.width, 700);
  const std::string table = readFile(csv);
  EXPECT_EQ(table.substr(0, table.find('\n')),
            "x,y,init,motion,period,omega_over_omega0,v_mean,s_mean,eta");
  std::size_t rows = 0;
  for (char c : table) rows += c == '\n';
  EXPECT_EQ(rows, 1u + 2 * 3 * 2) << "every point from every initial state";
  // gamma = 3, kappa = 0.5: h = 2.1 straight (above h_H = 1.125), h = 0.3 circular.
  EXPECT_NE(table.find("3,2.1,0,straight,"), std::string::npos) << table;
  EXPECT_NE(table.find("3,0.3,0,circular,"), std::string::npos) << table;
  // The same classes with one thread as with two.
  const auto csv1 = dir.path() / "one.csv";
  ASSERT_EQ(runSpp("diagram " + kSweeps + "/small.toml -o " + (dir.path() / "e.png").string() +
                   " --table " + csv1.string() + " --threads 1")
                .exitCode,
            0);
  EXPECT_EQ(readFile(csv1), table);
}

TEST(DiagramCli, AScanFollowsEachBranchUpAndDownFromItsStart) {
  TempDir dir;
  const auto csv = dir.path() / "s.csv";
  const ProgramResult r = runSpp("diagram " + kSweeps + "/scan.toml -o " +
                                 (dir.path() / "s.png").string() + " --table " + csv.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string table = readFile(csv);
  EXPECT_EQ(table.substr(0, table.find('\n')),
            "x,y,init,motion,period,omega_over_omega0,v_mean,s_mean,eta,branch,direction");
  // h = 0.3, 0.6, 0.9, 1.2, 1.5; start 0.6: up 0.6 .. 1.5 (4 runs), down 0.6 .. 0.3 (2).
  // The branches found on them (down from 0.9, straight landed on at 1.2; up
  // from 0.6, circular landed on at 0.3) join a branch at their first run:
  // no rows.
  std::size_t up = 0, down = 0;
  for (std::size_t at = table.find(",up\n"); at != std::string::npos;
       at = table.find(",up\n", at + 1))
    ++up;
  for (std::size_t at = table.find(",down\n"); at != std::string::npos;
       at = table.find(",down\n", at + 1))
    ++down;
  EXPECT_EQ(up, 4u) << table;
  EXPECT_EQ(down, 2u) << table;
  EXPECT_NE(table.find("1.5,,0,straight,"), std::string::npos) << table;
  EXPECT_NE(table.find("0.6,,0,zigzag-1,"), std::string::npos) << table;
  EXPECT_NE(table.find(",0,up\n"), std::string::npos) << table;
  EXPECT_NE(table.find(",1,down\n"), std::string::npos) << table;
}

// The rows of one branch of a scan's table: "x,motion" in increasing x.
std::vector<std::string> branchRows(const std::string& table, const std::string& branch) {
  std::vector<std::string> rows;
  std::istringstream lines(table);
  std::string line;
  std::getline(lines, line);  // the header
  while (std::getline(lines, line)) {
    std::vector<std::string> cells;
    std::istringstream cell(line);
    for (std::string c; std::getline(cell, c, ',');) cells.push_back(c);
    if (cells.size() == 11 && cells[9] == branch) rows.push_back(cells[0] + "," + cells[3]);
  }
  return rows;
}

// Fig 9(b), coarse: the branch from zigzag-2 at h = 0.6 goes up onto
// zigzag-1 at 0.85, and that attractor is followed back down from there, as
// far as it holds (to 0.65), with the zigzag-2 it coexists with. The old
// scan followed zigzag-1 upwards only, and its table held no zigzag-1 below
// 0.85.
TEST(DiagramCli, AScanFollowsAnAttractorFoundGoingUpBackDown) {
  TempDir dir;
  const auto csv = dir.path() / "f.csv", csv1 = dir.path() / "f1.csv";
  const std::string scan = "diagram " + kSweeps + "/scan_found_branch.toml -o " +
                           (dir.path() / "f.png").string() + " -q --table ";
  ASSERT_EQ(runSpp(scan + csv.string() + " --threads 2").exitCode, 0);
  const std::string table = readFile(csv);
  using Rows = std::vector<std::string>;
  EXPECT_EQ(branchRows(table, "0"),
            (Rows{"0.6,zigzag-2", "0.65,zigzag-2", "0.7,zigzag-2", "0.75,zigzag-2", "0.8,zigzag-2",
                  "0.85,zigzag-1", "0.9,zigzag-1"}))
      << table;
  EXPECT_EQ(branchRows(table, "1"), (Rows{"0.6,zigzag-2"})) << table;
  // Down from 0.8, carrying the state of the run at 0.85; it ends at 0.6,
  // where it falls onto the zigzag-2 of branch 0, a row already there.
  EXPECT_EQ(branchRows(table, "2"),
            (Rows{"0.65,zigzag-1", "0.7,zigzag-1", "0.75,zigzag-1", "0.8,zigzag-1"}))
      << table;
  EXPECT_NE(table.find("0.8,,0,zigzag-1,"), std::string::npos) << table;
  EXPECT_NE(table.find(",2,down\n"), std::string::npos) << table;
  EXPECT_EQ(table.find(",3,"), std::string::npos) << "no other branch:\n" << table;
  // The branches found, and their order, whatever the thread count.
  ASSERT_EQ(runSpp(scan + csv1.string() + " --threads 1").exitCode, 0);
  EXPECT_EQ(readFile(csv1), table);
}

// `start` as several values: an up and a down branch from each, numbered in
// the order of the values, before the branches found on them.
TEST(DiagramCli, AScanStartsItsBranchesAtEachStartValue) {
  TempDir dir;
  const auto csv = dir.path() / "s.csv";
  ASSERT_EQ(runSpp("diagram " + kSweeps + "/scan.toml --set 'sweep.start=[0.6, 1.2]' -q -o " +
                   (dir.path() / "s.png").string() + " --table " + csv.string())
                .exitCode,
            0);
  const std::string table = readFile(csv);
  using Rows = std::vector<std::string>;
  EXPECT_EQ(branchRows(table, "0"),
            (Rows{"0.6,zigzag-1", "0.9,zigzag-1", "1.2,straight", "1.5,straight"}))
      << table;
  EXPECT_EQ(branchRows(table, "1"), (Rows{"0.3,circular", "0.6,zigzag-1"})) << table;
  EXPECT_EQ(branchRows(table, "2"), (Rows{"1.2,straight", "1.5,straight"})) << table;
  EXPECT_EQ(branchRows(table, "3"),
            (Rows{"0.3,circular", "0.6,zigzag-1", "0.9,zigzag-1", "1.2,straight"}))
      << table;
  EXPECT_TRUE(branchRows(table, "4").empty()) << "those found join at once:\n" << table;
}

TEST(DiagramCli, BadSweepsExitWithCode2AndWriteNothing) {
  TempDir dir;
  for (const char* file : {"bad_key.toml", "bad_steps.toml"}) {
    const auto png = dir.path() / "d.png";
    const ProgramResult r = runSpp("diagram " + kSweeps + "/" + file + " -o " + png.string());
    EXPECT_EQ(r.exitCode, 2) << file << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(png));
  }
  EXPECT_NE(runSpp("diagram " + kSweeps + "/bad_steps.toml -o x.png").err.find("bad_steps.toml:4:"),
            std::string::npos);
}

// spp diagram --lines on the shipped Fig 1(b) sweep (its column gamma = 3,
// one initial state, to keep it short): the analytic Hopf line and the
// saddle-homoclinic line of the reduced equations, at Fig 10's threshold.
TEST(DiagramCli, LinesTableHoldsAnalyticAndComputedLines) {
  TempDir dir;
  const auto csv = dir.path() / "lines.csv";
  const ProgramResult r = runSpp(
      "diagram " + std::string(SPP_SOURCE_DIR) + "/scenes/paper/fig1b_gravity_kappa075.toml" +
      " --set 'sweep.x={ key = \"model.gamma\", from = 3.0, to = 3.0, steps = 1 }'" +
      " --set 'sweep.initial=[{ v = [0.5, 0.1], S = [0.1, 0.0] }]' --quiet -o " +
      (dir.path() / "d.png").string() + " --lines " + csv.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string table = readFile(csv);
  EXPECT_EQ(table.substr(0, table.find('\n')), "name,x,y");
  EXPECT_NE(table.find("\ng*,3,"), std::string::npos) << table;
  const std::string row = "\nsaddle-homoclinic,3,";
  const std::size_t at = table.find(row);
  ASSERT_NE(at, std::string::npos) << table;
  const double g = std::stod(table.substr(at + row.size()));
  EXPECT_NEAR(g, 0.24513, 1e-4);
  EXPECT_GT(g, 0.245132);
  EXPECT_LT(g, 0.245133);
}

// [[diagram.follow]] from the command line: a motion no initial state
// reaches is one line at the entry's `of` (file:line:column, the key), exit
// 2, no figure and no --lines table; the line found writes its rows under
// the point's name.
TEST(DiagramCli, AFollowedLineIsWrittenOrItsStartRefusedWhereItIs) {
  TempDir dir;
  const auto sweep = dir.path() / "follow.toml";
  const std::string head =
      "base = \"" + std::string(SPP_SOURCE_DIR) + "/scenes/gravity/circular_drift_kappa075.toml\"\n"
      "[sweep]\n"
      "x = { key = \"model.gamma\", from = 2.0, to = 3.2, steps = 4 }\n"
      "y = { key = \"model.g\", from = 0.0, to = 3.0, steps = 4 }\n"
      "initial = [ { v = [0.1, 0.5], S = [-0.05, 0.0] } ]\n"
      "[[diagram.follow]]\n";
  std::ofstream(sweep) << head
                       << "point = \"torus\"\nof = \"zigzag-2\"\nat = [2.5, 2.5]\ntoward = 1.0\n";
  const auto png = dir.path() / "d.png", csv = dir.path() / "lines.csv";
  ProgramResult r =
      runSpp("diagram " + sweep.string() + " -o " + png.string() + " --lines " + csv.string());
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(r.err.find(sweep.string() + ":8:6: error: diagram.follow[0].of: no initial state"), 0u)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(png));
  EXPECT_FALSE(std::filesystem::exists(csv));
  std::ofstream(sweep) << head
                       << "point = \"hopf\"\nof = \"straight\"\nat = [2.5, 2.5]\ntoward = 1.0\n";
  r = runSpp("diagram " + sweep.string() + " -q -o " + png.string() + " --lines " + csv.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(readFile(csv).find("\nhopf,2,"), std::string::npos) << readFile(csv);
  EXPECT_NE(readFile(csv).find("\nhopf,3.2,"), std::string::npos) << readFile(csv);
}

}  // namespace
}  // namespace spp::test
