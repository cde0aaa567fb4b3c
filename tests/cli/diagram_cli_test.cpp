#include <gtest/gtest.h>

#include <filesystem>
#include <string>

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
            "x,y,init,motion,period,omega_over_omega0,v_mean,s_mean,eta,branch");
  // h = 0.3, 0.6, 0.9, 1.2, 1.5; start 0.6: up 0.6 .. 1.5 (4 runs), down 0.6 .. 0.3 (2).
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

}  // namespace
}  // namespace spp::test
