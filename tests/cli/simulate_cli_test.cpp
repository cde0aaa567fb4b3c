#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "support/run_program.h"

namespace spp::test {
namespace {

const std::string kScenes = std::string(SPP_SOURCE_DIR) + "/scenes";
const std::string kBad = std::string(SPP_FIXTURES_DIR) + "/bad_scenes";

std::size_t countLines(const std::string& s) {
  std::size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

std::string firstLine(const std::string& s) { return s.substr(0, s.find('\n')); }

TEST(SimulateCli, PrintsTheSpecCsv) {
  const ProgramResult r =
      runSpp("simulate " + kScenes + "/free/circular.toml --every 0.5 --set time.duration=10");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(firstLine(r.out), "t,x,y,v1,v2,S11,S12,v,phi,s,theta,psi");
  EXPECT_EQ(countLines(r.out), 1u + 21u) << "samples at 0, 0.5, ..., 10 past the transient";
  const std::string second = r.out.substr(r.out.find('\n') + 1);
  EXPECT_EQ(second.substr(0, second.find(',')), "200") << "t starts at the end of the transient";
  EXPECT_EQ(r.err, "");
}

TEST(SimulateCli, IsDeterministicAndWritesTheSameToAFile) {
  TempDir dir;
  const std::string csv = (dir.path() / "run.csv").string();
  const std::string args = "simulate " + kScenes + "/gravity/zigzag1.toml --set time.duration=20";
  const ProgramResult a = runSpp(args);
  const ProgramResult b = runSpp(args + " --csv " + csv);
  ASSERT_EQ(a.exitCode, 0) << a.err;
  ASSERT_EQ(b.exitCode, 0) << b.err;
  EXPECT_EQ(b.out, "");
  EXPECT_EQ(readFile(csv), a.out);
  EXPECT_EQ(runSpp(args).out, a.out);
  // No temporary file is left beside the result.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1);
}

TEST(SimulateCli, ReducedEquationsFillEveryColumn) {
  for (const char* eq : {"reduced", "reduced-s"}) {
    const ProgramResult r = runSpp("simulate " + kScenes + "/gravity/zigzag1.toml --set " +
                                   "model.equations='\"" + eq + "\"' --set initial.v=[0.1,-1.0] " +
                                   "--set initial.S=[0.3,0.0] --set time.duration=1");
    ASSERT_EQ(r.exitCode, 0) << eq << ": " << r.err;
    const std::string row = r.out.substr(r.out.find('\n') + 1);
    EXPECT_EQ(row.find(",,"), std::string::npos) << row;
    EXPECT_EQ(row.find("nan"), std::string::npos) << row;
    // s >= 0 (docs/outputs.md), whatever sign the slaved s of the reduced model has.
    std::vector<std::string> cells;
    for (std::size_t at = 0, next; at != std::string::npos;
         at = next == std::string::npos ? next : next + 1) {
      next = row.find_first_of(",\n", at);
      cells.push_back(row.substr(at, next == std::string::npos ? std::string::npos : next - at));
      if (cells.size() == 12) break;
    }
    ASSERT_EQ(cells.size(), 12u);
    EXPECT_GE(std::stod(cells[9]), 0.0) << row;
  }
}

struct BadCase {
  const char* file;
  const char* location;  // file:line:col that the message must name
  const char* key;
};

void PrintTo(const BadCase& b, std::ostream* os) { *os << b.file; }

class BadSceneCli : public testing::TestWithParam<BadCase> {};

TEST_P(BadSceneCli, ExitsWithCode2AndOneLineThatSaysWhere) {
  TempDir dir;
  const std::string csv = (dir.path() / "out.csv").string();
  const ProgramResult r = runSpp("simulate " + kBad + "/" + GetParam().file + " --csv " + csv);
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(countLines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find(std::string(GetParam().file) + ":" + GetParam().location), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(GetParam().key), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(csv)) << "nothing is written";
  EXPECT_EQ(r.out, "");
}

INSTANTIATE_TEST_SUITE_P(Fixtures, BadSceneCli,
                         testing::Values(BadCase{"unknown_key.toml", "7:1:", "model.kapa"},
                                         BadCase{"wrong_type.toml", "5:9:", "model.gamma"},
                                         BadCase{"kappa_negative.toml", "6:9:", "model.kappa"},
                                         BadCase{"dt_zero.toml", "9:6:", "integrator.dt"},
                                         BadCase{"negative_duration.toml",
                                                 "10:12:", "time.duration"},
                                         BadCase{"nan_value.toml", "7:5:", "model.g"},
                                         BadCase{"syntax_error.toml", "8:", "TOML syntax"}),
                         [](const testing::TestParamInfo<BadCase>& param) {
                           const std::string file = param.param.file;
                           return file.substr(0, file.find('.'));
                         });

TEST(SimulateCli, BadOverridesAndOptionsExitWithCode2) {
  const std::string scene = kScenes + "/free/circular.toml";
  for (const std::string& args :
       {"simulate " + scene + " --set model.kapa=1", "simulate " + scene + " --set model.kappa=0",
        "simulate " + scene + " --set nonsense", "simulate " + scene + " --every -1",
        "simulate " + scene + " --every 0", "simulate " + scene + " --bogus",
        std::string("simulate"), std::string("frobnicate"),
        std::string("simulate /nonexistent.toml"), std::string("simulate /tmp"),
        "simulate " + scene + " --set $'model.g=0.5\\nfoo = 1'",
        "simulate " + scene + " --set integrator.rtol=1e-300",
        "simulate " + scene + " --set time.duration=1e300"}) {
    const ProgramResult r = runSpp(args);
    EXPECT_EQ(r.exitCode, 2) << args << "\n" << r.err;
    EXPECT_EQ(countLines(r.err), 1u) << args << "\n" << r.err;
  }
}

TEST(SimulateCli, ABlowUpExitsWithCode3AndNamesTheTimeAndState) {
  TempDir dir;
  const std::string csv = (dir.path() / "out.csv").string();
  const ProgramResult r =
      runSpp("simulate " + kScenes + "/free/circular.toml --set integrator.method='\"rk4\"'" +
             " --set integrator.dt=1.5 --csv " + csv);
  EXPECT_EQ(r.exitCode, 3) << r.err;
  EXPECT_EQ(countLines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("at t = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("v1 = "), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(csv)) << "no half-written file at the final name";
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 0);
}

TEST(SimulateCli, AnUnwritableFolderExitsWithCode1) {
  const ProgramResult r =
      runSpp("simulate " + kScenes + "/free/circular.toml --csv /dev/null/no-dir/out.csv");
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(countLines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("/dev/null/no-dir/out.csv"), std::string::npos) << r.err;
}

TEST(SimulateCli, AFullDiskExitsWithCode1) {
  // /dev/full refuses every write with ENOSPC, as a full disk does.
  const ProgramResult r = runSpp("simulate " + kScenes + "/free/circular.toml --csv /dev/full");
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(countLines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("No space left"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/full"));
}

TEST(SimulateCli, HelpAndVersionExitWithCode0) {
  const ProgramResult help = runSpp("simulate --help");
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.out.find("--every"), std::string::npos);
  EXPECT_NE(help.out.find("--set"), std::string::npos);
  EXPECT_EQ(runSpp("--help").exitCode, 0);
  EXPECT_EQ(runSpp("--version").exitCode, 0);
}

}  // namespace
}  // namespace spp::test
