// A run that fails or is stopped loses nothing and leaves nothing half made.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

#include "support/png_io.h"
#include "support/run_program.h"

namespace spp::test {
namespace {

namespace fs = std::filesystem;

const std::string kScene = std::string(SPP_SOURCE_DIR) + "/scenes/gravity/zigzag1.toml";
// 451 frames at 640x360: long enough to be stopped part of the way.
const std::string kLong = " --set time.duration=60 --set render.width=640 --set render.height=360";

std::vector<fs::path> framesIn(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().starts_with("frame_")) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> temporariesIn(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.find(".part-") != std::string::npos) out.push_back(name);
  }
  return out;
}

// The uninterrupted render, made once.
const fs::path& referenceRun() {
  static TempDir dir;
  static const fs::path out = dir.path() / "reference";
  static const bool made = runSpp("render " + kScene + " -o " + out.string() + kLong).exitCode == 0;
  EXPECT_TRUE(made);
  return out;
}

class StoppedRender : public testing::TestWithParam<int> {};

TEST_P(StoppedRender, LeavesWholeFramesOnlyAndResumesToTheSameBytes) {
  const int signal = GetParam();
  const fs::path& reference = referenceRun();
  TempDir dir;
  const fs::path out = dir.path() / "frames";
  // A random point of the render; the seed is printed so that a failure repeats.
  const unsigned seed = std::random_device{}();
  std::mt19937 random(seed);
  const int delayMs = std::uniform_int_distribution<int>(300, 1500)(random);
  SCOPED_TRACE("seed " + std::to_string(seed) + ", signal after " + std::to_string(delayMs) +
               " ms");
  RunningSpp spp("render " + kScene + " -o " + out.string() + kLong + " --video " +
                 (dir.path() / "movie.mp4").string());
  std::this_thread::sleep_for(std::chrono::milliseconds(delayMs));
  spp.signal(signal);
  const int code = spp.wait();
  if (code == 0) GTEST_SKIP() << "the render finished before the signal";
  const std::string err = spp.err();
  EXPECT_EQ(code, 128 + signal) << err;
  EXPECT_NE(err.find("--resume"), std::string::npos) << "says how to continue: " << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  ASSERT_TRUE(fs::exists(out));
  EXPECT_TRUE(temporariesIn(out).empty()) << temporariesIn(out).front();
  EXPECT_FALSE(fs::exists(out / "run.json")) << "run.json marks complete runs only";
  EXPECT_FALSE(fs::exists(dir.path() / "movie.mp4")) << "no video under its final name";
  for (const auto& e : fs::directory_iterator(dir.path())) {
    EXPECT_EQ(e.path().filename().string().find(".part-"), std::string::npos) << e.path();
  }
  for (const fs::path& f : framesIn(out)) {
    Image image;
    EXPECT_TRUE(readPng(f.string(), image)) << f << " is whole";
  }
  // Without --resume the folder is refused; with it the run completes.
  EXPECT_EQ(runSpp("render " + kScene + " -o " + out.string() + kLong).exitCode, 2);
  const ProgramResult resumed =
      runSpp("render " + kScene + " -o " + out.string() + kLong + " --resume");
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  const std::vector<fs::path> a = framesIn(reference), b = framesIn(out);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(readFile(a[i]), readFile(b[i]))
        << b[i] << ": the same bytes as an uninterrupted render";
  }
  EXPECT_TRUE(fs::exists(out / "run.json"));
  EXPECT_FALSE(fs::exists(out / ".spp-incomplete.toml"));
}

INSTANTIATE_TEST_SUITE_P(Signals, StoppedRender, testing::Values(SIGINT, SIGTERM),
                         [](const testing::TestParamInfo<int>& p) {
                           return p.param == SIGINT ? "SIGINT" : "SIGTERM";
                         });

TEST(Reliability, AFullDiskStopsWithOneLineAndNoPartialFile) {
  TempDir dir;
  const fs::path out = dir.path() / "frames";
  // ulimit -f caps each file: 8 blocks (4 or 8 KB by the shell), less than a frame.
  const ProgramResult r =
      runSpp("render " + kScene + " -o " + out.string() + kLong, "ulimit -f 8;");
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("File too large"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--resume"), std::string::npos) << r.err;
  ASSERT_TRUE(fs::exists(out));
  EXPECT_TRUE(temporariesIn(out).empty());
  EXPECT_FALSE(fs::exists(out / "run.json"));
  for (const fs::path& f : framesIn(out)) {
    Image image;
    EXPECT_TRUE(readPng(f.string(), image)) << f << " is whole";
  }
}

TEST(Reliability, AFullDiskForTheCsvStopsWithOneLine) {
  TempDir dir;
  const ProgramResult r =
      runSpp("simulate " + kScene + " --every 0.001 --csv " + (dir.path() / "t.csv").string(),
             "ulimit -f 64;");
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "t.csv"));
  EXPECT_TRUE(temporariesIn(dir.path()).empty());
}

TEST(Reliability, AnUnwritableVideoTargetIsFoundBeforeAnyWork) {
  TempDir dir;
  const fs::path out = dir.path() / "frames";
  fs::create_directories(dir.path() / "folder.mp4");
  // A missing folder is made (docs/outputs.md); one below a file cannot be.
  std::ofstream(dir.path() / "file") << "a file";
  for (const fs::path& target : {dir.path() / "folder.mp4", dir.path() / "file" / "such.mp4"}) {
    const ProgramResult r = runSpp("render " + kScene + " -o " + out.string() +
                                   " --set time.duration=1 --video " + target.string());
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out)) << "checked before any frame";
  }
  if (::geteuid() == 0) GTEST_SKIP() << "root writes read-only files: the rest needs a user";
  const fs::path readOnly = dir.path() / "locked.mp4";
  std::ofstream(readOnly) << "keep";
  fs::permissions(readOnly, fs::perms::owner_read);
  const ProgramResult r = runSpp("render " + kScene + " -o " + out.string() +
                                 " --set time.duration=1 --video " + readOnly.string());
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("read-only"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(readFile(readOnly), "keep");
}

TEST(Reliability, FigureAndTablePathsAreCheckedBeforeTheRuns) {
  TempDir dir;
  const std::string sweep =
      std::string(SPP_SOURCE_DIR) + "/tests/golden/sweeps/diagram_coarse.toml";
  // A missing folder is made (docs/outputs.md); one below a file cannot be.
  std::ofstream(dir.path() / "file") << "a file";
  for (const std::string& args :
       {"diagram " + sweep + " -o " + (dir.path() / "file/d.png").string(),
        "diagram " + sweep + " -o " + (dir.path() / "d.png").string() + " --table " +
            dir.path().string(),
        "portrait " + kScene + " -o " + (dir.path() / "file/p.png").string()}) {
    const ProgramResult r = runSpp(args);
    EXPECT_EQ(r.exitCode, 1) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), {}), 1) << "the file alone";
}

TEST(Reliability, TemporariesOfAKilledProcessAreRemovedByTheNextRun) {
  TempDir dir;
  const fs::path out = dir.path() / "frames";
  fs::create_directories(out);
  // PID 4194304 is beyond Linux's pid_max: no process has it.
  std::ofstream(out / "frame_00003.png.part-4194304") << "half";
  std::ofstream(out / ".part-4194304-movie.mp4") << "half";
  // This test's own PID is alive: a file of a running process stays.
  const std::string mine = "frame_00004.png.part-" + std::to_string(::getpid());
  std::ofstream(out / mine) << "in use";
  const ProgramResult r =
      runSpp("render " + kScene + " -o " + out.string() + " --set time.duration=1");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_FALSE(fs::exists(out / "frame_00003.png.part-4194304"));
  EXPECT_FALSE(fs::exists(out / ".part-4194304-movie.mp4"));
  EXPECT_TRUE(fs::exists(out / mine));
}

TEST(Reliability, AKilledRenderIsRefusedThenResumed) {
  const fs::path& reference = referenceRun();
  TempDir dir;
  const fs::path out = dir.path() / "frames";
  RunningSpp spp("render " + kScene + " -o " + out.string() + kLong);
  std::this_thread::sleep_for(std::chrono::milliseconds(900));
  spp.signal(SIGKILL);
  if (spp.wait() == 0) GTEST_SKIP() << "finished first";
  const ProgramResult resumed =
      runSpp("render " + kScene + " -o " + out.string() + kLong + " --resume");
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  EXPECT_TRUE(temporariesIn(out).empty());
  const std::vector<fs::path> a = framesIn(reference), b = framesIn(out);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(readFile(a[i]), readFile(b[i])) << b[i];
}

TEST(Reliability, AClosedPipeStopsQuietly) {
  const ProgramResult r =
      runSpp("simulate " + kScene + " --every 0.001 | head -3 >/dev/null; exit ${PIPESTATUS:-0}");
  EXPECT_EQ(r.err, "") << "no message for a reader that went away";
}

}  // namespace
}  // namespace spp::test
