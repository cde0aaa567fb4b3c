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

}  // namespace
}  // namespace spp::test
