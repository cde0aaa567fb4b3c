#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/run_program.h"

// spp under mpirun -n 2 against the same spp as one process: the tables,
// figures, frames and videos must be the same bytes, also when a worker
// rank is killed or hangs and its work is dealt again (docs/mpi.md).
namespace spp::test {
namespace {

namespace fs = std::filesystem;

const std::string kSource = SPP_SOURCE_DIR;
const std::string kSmall = kSource + "/tests/fixtures/sweeps/small.toml";
const std::string kScan = kSource + "/tests/fixtures/sweeps/scan.toml";

// `mpirun -n RANKS spp ARGS` with `env` (NAME=VALUE ...) passed to the ranks.
ProgramResult runMpi(const std::string& args, const std::string& env = "",
                     const std::string& mpirunOptions = "", int ranks = 2) {
  // mpirun refuses root unless told twice; CI containers run as root.
  std::string prefix = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " + env +
                       " timeout 120 '" + SPP_MPIEXEC + "' -n " + std::to_string(ranks) +
                       " --oversubscribe " + mpirunOptions;
  std::string exported;
  for (std::size_t at = 0; at < env.size();) {
    const std::size_t end = std::min(env.find(' ', at), env.size());
    const std::string pair = env.substr(at, end - at);
    if (!pair.empty()) exported += " -x " + pair.substr(0, pair.find('='));
    at = end + 1;
  }
  return runSpp(args, prefix + exported);
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(MpiCli, DiagramTableAndFigureAreTheOneProcessOnes) {
  TempDir dir;
  const fs::path& d = dir.path();
  const std::string common = " --size 560x400";
  ASSERT_EQ(runSpp("diagram " + kSmall + " -o " + (d / "one.png").string() + " --table " +
                   (d / "one.csv").string() + common)
                .exitCode,
            0);
  const ProgramResult r = runMpi("diagram " + kSmall + " -o " + (d / "two.png").string() +
                                 " --table " + (d / "two.csv").string() + common);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(readFile(d / "two.csv"), readFile(d / "one.csv"));
  EXPECT_EQ(readFile(d / "two.png"), readFile(d / "one.png"));
  EXPECT_NE(r.err.find("12 runs shared by 2 ranks"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "two.csv.partial"));
  EXPECT_EQ(count(r.out, "spp: 12 runs"), 1u) << "one summary line, rank 0's:\n" << r.out;
}

TEST(MpiCli, AScanFollowedUpAndDownIsTheOneProcessScan) {
  TempDir dir;
  const fs::path& d = dir.path();
  // Two initial states: one task each, both branches of it on one rank.
  const std::string common =
      " --set 'sweep.initial=[{v=[0.5,0.1],S=[0.1,0.0]},{v=[-0.2,0.6],S=[-0.3,0.2]}]' -q";
  ASSERT_EQ(runSpp("diagram " + kScan + " -o " + (d / "one.png").string() + " --table " +
                   (d / "one.csv").string() + common)
                .exitCode,
            0);
  const ProgramResult r = runMpi("diagram " + kScan + " -o " + (d / "two.png").string() +
                                 " --table " + (d / "two.csv").string() + common);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(readFile(d / "two.csv"), readFile(d / "one.csv"));
  EXPECT_EQ(count(readFile(d / "one.csv"), "\n"), 13u) << "2 x (4 up + 2 down) and a header";
}

// The branches a scan finds on its branches, numbered after those of the
// initial states before theirs, as in one process: the Fig 9(b) fixture
// from two initial states, one task each.
TEST(MpiCli, AScansFoundBranchesAreTheOneProcessScans) {
  TempDir dir;
  const fs::path& d = dir.path();
  const std::string scan = kSource + "/tests/fixtures/sweeps/scan_found_branch.toml";
  const std::string common =
      " --set 'sweep.initial=[{v=[0.5,-0.1],S=[0.1,0.0]},{v=[0.5,0.1],S=[0.4,0.0]}]' -q";
  ASSERT_EQ(runSpp("diagram " + scan + " -o " + (d / "one.png").string() + " --table " +
                   (d / "one.csv").string() + common)
                .exitCode,
            0);
  const ProgramResult r = runMpi("diagram " + scan + " -o " + (d / "two.png").string() +
                                 " --table " + (d / "two.csv").string() + common);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string table = readFile(d / "one.csv");
  EXPECT_EQ(readFile(d / "two.csv"), table);
  EXPECT_NE(table.find(",1,zigzag-1,"), std::string::npos) << table;
  EXPECT_NE(table.find(",5,down\n"), std::string::npos) << "a branch found from state 1\n" << table;
}

TEST(MpiCli, BasinsAreTheOneProcessBasins) {
  const std::string args = "basins " + kSource + "/scenes/gravity/coexistence.toml --samples 12 -q";
  const ProgramResult one = runSpp(args);
  ASSERT_EQ(one.exitCode, 0) << one.err;
  const ProgramResult two = runMpi(args);
  ASSERT_EQ(two.exitCode, 0) << two.err;
  EXPECT_EQ(two.out, one.out);
  EXPECT_EQ(count(two.out, "\"motion\""), count(one.out, "\"motion\""));
}

TEST(MpiCli, RenderFramesAndVideoAreTheOneProcessBytes) {
  TempDir dir;
  const fs::path& d = dir.path();
  const std::string scene = kSource + "/scenes/gravity/zigzag1.toml";
  const std::string common = " --set time.duration=2.0 --size 320x180 -q";
  ASSERT_EQ(runSpp("render " + scene + " -o " + (d / "one").string() + " --video " +
                   (d / "one.mp4").string() + common)
                .exitCode,
            0);
  const ProgramResult r = runMpi("render " + scene + " -o " + (d / "two").string() + " --video " +
                                 (d / "two.mp4").string() + common);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::size_t frames = 0;
  for (const auto& entry : fs::directory_iterator(d / "one")) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with("frame_")) continue;
    ++frames;
    EXPECT_EQ(readFile(d / "two" / name), readFile(entry.path())) << name;
  }
  EXPECT_EQ(frames, 16u);
  EXPECT_TRUE(fs::exists(d / "two" / "run.json"));
  EXPECT_EQ(readFile(d / "two.mp4"), readFile(d / "one.mp4"));
  // Only the video: the frames go through a folder beside it, removed after.
  const ProgramResult gif =
      runMpi("render " + scene + " --no-frames --video " + (d / "two.gif").string() + common);
  ASSERT_EQ(gif.exitCode, 0) << gif.err;
  ASSERT_EQ(runSpp("render " + scene + " --no-frames --video " + (d / "one.gif").string() + common)
                .exitCode,
            0);
  EXPECT_EQ(readFile(d / "two.gif"), readFile(d / "one.gif"));
  EXPECT_FALSE(fs::exists(d / "two.gif.spp-frames"));
}

// Every frame_*.png of `one` is in `two` with the same bytes; their count.
std::size_t expectSameFrames(const fs::path& one, const fs::path& two) {
  std::size_t frames = 0;
  for (const auto& entry : fs::directory_iterator(one)) {
    const std::string name = entry.path().filename().string();
    if (!name.starts_with("frame_")) continue;
    ++frames;
    EXPECT_EQ(readFile(two / name), readFile(entry.path())) << name;
  }
  return frames;
}

// Rank 0's one pass takes a checkpoint for each range, and each rank draws
// from its own: here with the fit camera and the portrait (the pass is the
// prepass, whose bounds and path go to the ranks), RK4 (its step index), and
// a resumed folder (rank 0 too starts late, at the last frame kept).
TEST(MpiCli, ARenderResumedOnThreeRanksFromCheckpointsIsTheOneProcessBytes) {
  TempDir dir;
  const fs::path& d = dir.path();
  const std::string scene = kSource + "/scenes/gravity/zigzag1.toml";
  const std::string common =
      " --set time.duration=3.0 --set time.transient=50 --set render.trail=2.0 --size 256x144 "
      "--set "
      "'render.camera=\"fit\"' --set 'render.layout=\"both\"' --set "
      "'integrator.method=\"rk4\"' -q";
  ASSERT_EQ(runSpp("render " + scene + " -o " + (d / "one").string() + common).exitCode, 0);
  // An interrupted run of the same scene: frames 0-4 on disk, and the mark.
  fs::create_directory(d / "two");
  for (int k = 0; k < 5; ++k) {
    const std::string name = "frame_0000" + std::to_string(k) + ".png";
    fs::copy_file(d / "one" / name, d / "two" / name);
  }
  const std::string sceneToml = readFile(d / "one" / "scene.toml");
  std::string resolved = sceneToml.substr(sceneToml.find('\n') + 1);
  resolved = resolved.substr(resolved.find('\n') + 1);  // without the two lines of header
  {
    std::ofstream mark(d / "two" / ".spp-incomplete.toml");
    mark << "# An incomplete spp render of this scene: continue with spp render --resume.\n"
         << resolved;
  }
  const ProgramResult r =
      runMpi("render " + scene + " -o " + (d / "two").string() + common + " --resume", "", "", 3);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(expectSameFrames(d / "one", d / "two"), 23u);
  EXPECT_TRUE(fs::exists(d / "two" / "run.json"));
  EXPECT_FALSE(fs::exists(d / "two" / ".spp-incomplete.toml"));
}

// A lost rank's range goes again, with its checkpoint, to a rank that is done.
TEST(MpiCli, AKilledRanksFramesAreDrawnAgainFromTheirCheckpoint) {
  TempDir dir;
  const fs::path& d = dir.path();
  const std::string scene = kSource + "/scenes/gravity/zigzag1.toml";
  const std::string common = " --set time.duration=3.0 --size 256x144 -q";
  ASSERT_EQ(runSpp("render " + scene + " -o " + (d / "one").string() + common).exitCode, 0);
  const ProgramResult r = runMpi("render " + scene + " -o " + (d / "two").string() + common,
                                 "SPP_MPI_TIMEOUT=2 SPP_MPI_FAULT=kill:1", "--enable-recovery", 3);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("are dealt again"), std::string::npos) << r.err;
  EXPECT_EQ(expectSameFrames(d / "one", d / "two"), 23u);
}

// The killed rank's runs go to rank 0 after 2 s of silence; mpirun keeps the
// job going only with --enable-recovery.
TEST(MpiCli, AKilledWorkersRunsAreDealtAgainAndTheTableIsTheSame) {
  TempDir dir;
  const fs::path& d = dir.path();
  ASSERT_EQ(runSpp("diagram " + kSmall + " -q -o " + (d / "one.png").string() + " --table " +
                   (d / "one.csv").string())
                .exitCode,
            0);
  const ProgramResult r = runMpi("diagram " + kSmall + " -o " + (d / "two.png").string() +
                                     " --table " + (d / "two.csv").string(),
                                 "SPP_MPI_TIMEOUT=2 SPP_MPI_FAULT=kill:1", "--enable-recovery");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("rank 1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("are dealt again"), std::string::npos) << r.err;
  EXPECT_EQ(readFile(d / "two.csv"), readFile(d / "one.csv"));
  EXPECT_EQ(readFile(d / "two.png"), readFile(d / "one.png"));
}

TEST(MpiCli, AHungWorkersRunsAreDealtAgainAndTheTableIsTheSame) {
  TempDir dir;
  const fs::path& d = dir.path();
  ASSERT_EQ(runSpp("diagram " + kSmall + " -q -o " + (d / "one.png").string() + " --table " +
                   (d / "one.csv").string())
                .exitCode,
            0);
  const ProgramResult r = runMpi("diagram " + kSmall + " -o " + (d / "two.png").string() +
                                     " --table " + (d / "two.csv").string(),
                                 "SPP_MPI_TIMEOUT=2 SPP_MPI_FAULT=hang:1");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("silent for"), std::string::npos) << r.err;
  EXPECT_EQ(readFile(d / "two.csv"), readFile(d / "one.csv"));
}

// Without --enable-recovery mpirun ends the job when a rank dies: rank 0,
// stopped, names what each rank held and keeps the rows it had.
TEST(MpiCli, AJobThatCannotGoOnSaysWhatWasLostAndKeepsTheRows) {
  TempDir dir;
  const fs::path& d = dir.path();
  const std::string sweep = kSource + "/tests/golden/sweeps/diagram_coarse.toml";
  ASSERT_EQ(runSpp("diagram " + sweep + " -q -o " + (d / "one.png").string() + " --table " +
                   (d / "one.csv").string())
                .exitCode,
            0);
  const ProgramResult r = runMpi("diagram " + sweep + " -o " + (d / "two.png").string() +
                                     " --table " + (d / "two.csv").string(),
                                 "SPP_MPI_TIMEOUT=30 SPP_MPI_FAULT=kill:1");
  EXPECT_NE(r.exitCode, 0);
  EXPECT_FALSE(fs::exists(d / "two.csv")) << "never a partial table at the final name";
  EXPECT_NE(r.err.find("stopped by SIGTERM"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("rank 1 ("), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("unfinished"), std::string::npos) << r.err;
  if (fs::exists(d / "two.csv.partial")) {
    const std::string rows = readFile(d / "two.csv.partial");
    EXPECT_EQ(readFile(d / "one.csv").substr(0, rows.size()), rows)
        << "the rows kept are the first ones, in grid order";
    EXPECT_NE(r.err.find("two.csv.partial holds the rows of the first"), std::string::npos)
        << r.err;
  }
}

TEST(MpiCli, BadInputIsReportedOnceWithExitCode2) {
  const ProgramResult r = runMpi("diagram " + kSource + "/tests/fixtures/sweeps/bad_key.toml -o " +
                                 (fs::temp_directory_path() / "never.png").string());
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(count(r.err, "bad_key.toml"), 1u) << "rank 0's message alone:\n" << r.err;
}

}  // namespace
}  // namespace spp::test
