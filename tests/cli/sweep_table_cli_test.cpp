#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/run_program.h"

namespace spp::test {
namespace {

namespace fs = std::filesystem;

// Long enough to be stopped half way: the Fig 1(a) sweep with every shortcut off.
const std::string kSweep =
    std::string(SPP_SOURCE_DIR) + "/scenes/paper/fig1a_gravity_kappa02.toml --exact";

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The rows a stopped or killed sweep leaves: whole, and the first rows of
// the grid in its order (x fastest within a row of y, then the initial state).
void expectGridPrefix(const std::string& table) {
  ASSERT_FALSE(table.empty());
  EXPECT_EQ(table.back(), '\n') << "whole rows only";
  const std::vector<std::string> lines = linesOf(table);
  EXPECT_EQ(lines.front(), "x,y,init,motion,period,omega_over_omega0,v_mean,s_mean,eta");
  for (std::size_t j = 1; j < lines.size(); ++j) {
    const std::size_t run = j - 1;
    const int i = static_cast<int>(run / 2 % 46), k = static_cast<int>(run / 92);
    // gamma from -0.5 by 0.1, g from 0 by 0.1, two initial states.
    char key[64];
    std::snprintf(key, sizeof key, "%.15g,%.15g,%zu,", -0.5 + 0.1 * i, 0.1 * k, run % 2);
    EXPECT_EQ(lines[j].rfind(key, 0), 0u) << "row " << j << ": " << lines[j];
    EXPECT_EQ(std::count(lines[j].begin(), lines[j].end(), ','), 8) << lines[j];
  }
}

class StoppedSweep : public testing::TestWithParam<int> {};

TEST_P(StoppedSweep, KeepsTheRowsOfThePointsFinishedInGridOrder) {
  TempDir dir;
  const fs::path table = dir.path() / "t.csv", partial = dir.path() / "t.csv.partial";
  RunningSpp spp("diagram " + kSweep + " -o " + (dir.path() / "d.png").string() + " --table " +
                 table.string());
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  spp.signal(GetParam());
  const int code = spp.wait();
  ASSERT_NE(code, 0) << "the sweep took under 1.5 s";
  EXPECT_EQ(code, 128 + GetParam()) << spp.err();
  EXPECT_FALSE(fs::exists(table)) << "nothing unfinished at the final name";
  EXPECT_FALSE(fs::exists(dir.path() / "d.png"));
  ASSERT_TRUE(fs::exists(partial));
  if (GetParam() != SIGKILL) {
    EXPECT_NE(spp.err().find(partial.string() + " holds their rows"), std::string::npos)
        << spp.err();
  }
  expectGridPrefix(readFile(partial));
}

INSTANTIATE_TEST_SUITE_P(Signals, StoppedSweep, testing::Values(SIGINT, SIGKILL),
                         [](const testing::TestParamInfo<int>& p) {
                           return p.param == SIGINT ? std::string("SIGINT")
                                                    : std::string("SIGKILL");
                         });

// `--resume` goes on from a stopped sweep's rows. The partial table is made
// here from a whole one (the first rows and half of the next, as a kill can
// leave them), so that the uninterrupted run is the reference byte for byte.
// The small sweep is of an electric field: its straight motions are drawn by
// elongation, which the rows do not hold.
class ResumedSweep : public testing::Test {
 protected:
  const std::string small = std::string(SPP_FIXTURES_DIR) + "/sweeps/small.toml";
  TempDir dir;
  std::string whole;  // the uninterrupted run's table

  void SetUp() override {
    const ProgramResult r = runSpp("diagram " + small + " -o " + (dir.path() / "a.png").string() +
                                   " --table " + (dir.path() / "a.csv").string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    whole = readFile(dir.path() / "a.csv");
  }
  // The header and the first `rows` rows, then `extra` bytes of the next.
  std::string firstRows(std::size_t rows, std::size_t extra = 0) const {
    std::size_t end = 0;
    for (std::size_t n = 0; n <= rows; ++n) end = whole.find('\n', end) + 1;
    return whole.substr(0, end + extra);
  }
  static void write(const fs::path& path, const std::string& text) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    std::fwrite(text.data(), 1, text.size(), f);
    std::fclose(f);
  }
  ProgramResult resume(const std::string& stem) const {
    return runSpp("diagram " + small + " -o " + (dir.path() / (stem + ".png")).string() +
                  " --table " + (dir.path() / (stem + ".csv")).string() + " --resume");
  }
};

TEST_F(ResumedSweep, GivesTheTableAndFigureOfAnUninterruptedRun) {
  ASSERT_EQ(linesOf(whole).size(), 13u);
  for (const std::size_t rows : {0u, 5u, 12u}) {
    const std::string stem = "r" + std::to_string(rows);
    write(dir.path() / (stem + ".csv.partial"), firstRows(rows, rows < 12 ? 9 : 0));
    const ProgramResult r = resume(stem);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find(stem + ".csv.partial: " + std::to_string(rows) + " runs done"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(readFile(dir.path() / (stem + ".csv")), whole) << rows << " rows resumed";
    EXPECT_EQ(readFile(dir.path() / (stem + ".png")), readFile(dir.path() / "a.png"))
        << rows << " rows resumed";
    EXPECT_FALSE(fs::exists(dir.path() / (stem + ".csv.partial")));
  }
}

TEST_F(ResumedSweep, RefusesTheRowsOfAnotherSweep) {
  // Row 3 (line 4) of another grid: gamma 2.5 where this one has 3.
  std::string other = firstRows(4);
  const std::size_t line4 = firstRows(2).size();
  ASSERT_EQ(other.compare(line4, 2, "3,"), 0) << other;
  other.replace(line4, 1, "2.5");
  const fs::path partial = dir.path() / "b.csv.partial";
  write(partial, other);
  const ProgramResult r = resume("b");
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_NE(r.err.find(partial.string() + ":4:1: error: this row (x=2.5, y=0.3, init 0) is not "
                                          "point 3 of this sweep in grid order (x=3, y=0.3, "
                                          "init 0)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(readFile(partial), other) << "left as it was";
  EXPECT_FALSE(fs::exists(dir.path() / "b.csv"));
  EXPECT_FALSE(fs::exists(dir.path() / "b.png"));
}

TEST_F(ResumedSweep, NeedsATableAndItsPartialFile) {
  const ProgramResult noTable =
      runSpp("diagram " + small + " -o " + (dir.path() / "c.png").string() + " --resume");
  EXPECT_EQ(noTable.exitCode, 2);
  EXPECT_NE(noTable.err.find("--resume: error: "), std::string::npos) << noTable.err;
  const ProgramResult noPartial = resume("c");
  EXPECT_EQ(noPartial.exitCode, 2);
  EXPECT_NE(noPartial.err.find("there is no " + (dir.path() / "c.csv.partial").string()),
            std::string::npos)
      << noPartial.err;
  EXPECT_FALSE(fs::exists(dir.path() / "c.png"));
}

}  // namespace
}  // namespace spp::test
