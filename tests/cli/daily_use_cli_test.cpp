// What a new user trips on, second round: advice that runs as printed, one
// writer per output, one policy for missing folders, default folders of
// one's own scenes, and every command-line error in spp's own words.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "support/run_program.h"

namespace spp::test {
namespace {

namespace fs = std::filesystem;

const std::string kSource = SPP_SOURCE_DIR;
const std::string kZigzag = kSource + "/scenes/gravity/zigzag1.toml";
const std::string kSweep = kSource + "/tests/golden/sweeps/diagram_coarse.toml";
const std::string kScan = kSource + "/tests/golden/sweeps/scan_coarse.toml";
// Long enough at 1280x720 to be stopped halfway on any machine.
const std::string kLong = " --size 1280x720 --from 500 --to 1500";
// 601 frames at 640x360: stopped after its first frames, then finished by the advice.
const std::string kResumable = " --size 640x360 --from 500 --to 540";

// The line after "continue with: " or "run it again with: ", run with the
// built spp for its first word.
std::string advisedArguments(const std::string& err, const std::string& lead) {
  const std::size_t at = err.find(lead);
  if (at == std::string::npos) return "";
  std::string line = err.substr(at + lead.size());
  line = line.substr(0, line.find('\n'));
  if (!line.starts_with("spp ")) return "";
  return line.substr(4);
}

void waitFor(const fs::path& path) {
  for (int i = 0; i < 3000 && !fs::exists(path); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

// Stopped by `signal` once its first frames are there.
std::string stopRender(const std::string& args, const fs::path& firstFile, int signal) {
  RunningSpp run(args);
  waitFor(firstFile);
  run.signal(signal);
  const int code = run.wait();
  EXPECT_EQ(code, signal == SIGINT ? 130 : 143) << run.err();
  return run.err();
}

TEST(DailyUse, StoppedRenderAdviceRunsAsPrinted) {
  for (const int signal : {SIGINT, SIGTERM}) {
    TempDir dir;
    const fs::path out = dir.path() / "rv2", video = dir.path() / "vids" / "rv2.mp4";
    const std::string err = stopRender(
        "render " + kZigzag + " -o " + out.string() + " --video " + video.string() + kResumable,
        out / "frame_00002.png", signal);
    EXPECT_NE(err.find(out.string() + " keeps the whole frames drawn"), std::string::npos) << err;
    const std::string again = advisedArguments(err, "continue with: ");
    ASSERT_NE(again.find("--size 640x360"), std::string::npos) << err;
    ASSERT_NE(again.find("--resume"), std::string::npos) << err;
    const ProgramResult r = runSpp(again + " -q");
    ASSERT_EQ(r.exitCode, 0) << again << "\n" << r.err;
    EXPECT_TRUE(fs::exists(out / "run.json"));
    EXPECT_TRUE(fs::exists(video));
  }
}

TEST(DailyUse, StoppedVideoOnlyRenderSaysNothingWasKept) {
  for (const int signal : {SIGINT, SIGTERM}) {
    TempDir dir;
    const fs::path video = dir.path() / "a.mp4";
    RunningSpp run("render " + kZigzag + " --no-frames --video " + video.string() + kLong);
    // The video is there once whole only: its lock file says the run is on.
    waitFor(dir.path() / ".a.mp4.spp-lock");
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    run.signal(signal);
    EXPECT_EQ(run.wait(), signal == SIGINT ? 130 : 143);
    const std::string err = run.err();
    EXPECT_EQ(err.find("whole frames"), std::string::npos) << err;
    EXPECT_EQ(err.find("--resume"), std::string::npos) << err;
    EXPECT_NE(err.find("nothing was kept"), std::string::npos) << err;
    const std::string again = advisedArguments(err, "run it again with: ");
    ASSERT_FALSE(again.empty()) << err;
    EXPECT_FALSE(fs::exists(video));
  }
}

TEST(DailyUse, StrayFramesAreNotCalledAnInterruptedRun) {
  TempDir dir;
  const fs::path out = dir.path() / "stray";
  fs::create_directories(out);
  std::ofstream(out / "frame_00000.png") << "not spp's";
  const ProgramResult plain = runSpp("render " + kZigzag + " -o " + out.string());
  EXPECT_EQ(plain.exitCode, 2);
  EXPECT_NE(plain.err.find("no run of spp's"), std::string::npos) << plain.err;
  EXPECT_EQ(plain.err.find("--resume"), std::string::npos) << plain.err;
  const ProgramResult resume = runSpp("render " + kZigzag + " -o " + out.string() + " --resume");
  EXPECT_EQ(resume.exitCode, 2);
  EXPECT_NE(resume.err.find("no run of spp's"), std::string::npos) << resume.err;
}

TEST(DailyUse, ASecondRunIntoABusyFolderIsTurnedAwayEvenWithForce) {
  TempDir dir;
  const fs::path out = dir.path() / "x";
  RunningSpp first("render " + kZigzag + " -o " + out.string() + kLong);
  waitFor(out / "frame_00001.png");
  for (const std::string extra : {"", " --force"}) {
    const ProgramResult second = runSpp("render " + kSource +
                                        "/scenes/gravity/zigzag2.toml --size 320x180 "
                                        "--set time.duration=1 -o " +
                                        out.string() + extra);
    EXPECT_EQ(second.exitCode, 1) << second.err;
    EXPECT_NE(second.err.find("being written by a running spp (pid"), std::string::npos)
        << second.err;
    EXPECT_NE(second.err.find("zigzag1.toml"), std::string::npos) << "names the running one";
  }
  first.signal(SIGINT);
  EXPECT_EQ(first.wait(), 130);
  // Nothing of the second run is in the folder: still the first one's to resume.
  EXPECT_TRUE(fs::exists(out / ".spp-incomplete.toml"));
  EXPECT_NE(readFile(out / ".spp-incomplete.toml").find("\ng = 1.2\n"), std::string::npos)
      << "zigzag-1's g";
  EXPECT_FALSE(fs::exists(dir.path() / ".x.spp-lock")) << "released on the way out";
}

TEST(DailyUse, ADeadHoldersLockIsTakenOver) {
  TempDir dir;
  const fs::path out = dir.path() / "x";
  // What a killed run leaves: the file, but no flock on it.
  std::ofstream(dir.path() / ".x.spp-lock") << "999999: spp render gone.toml\n";
  const ProgramResult r =
      runSpp("render " + kZigzag + " -o " + out.string() + " --size 320x180 --set time.duration=1");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "run.json"));
  EXPECT_FALSE(fs::exists(dir.path() / ".x.spp-lock"));
}

TEST(DailyUse, EveryOutputOptionMakesItsMissingFolders) {
  TempDir dir;
  const fs::path d = dir.path();
  const std::string small = " --size 320x180 --set time.duration=1";
  for (const std::string& args :
       {"render " + kZigzag + small + " --no-frames --video " + (d / "v1/a/x.mp4").string(),
        "render " + kZigzag + small + " -o " + (d / "f1/a/b").string(),
        "render " + kZigzag + " --size 320x180 --still 500.4 -o " + (d / "s1/a/x.png").string(),
        "portrait " + kZigzag + " --size 320x240 -o " + (d / "p1/a/x.png").string(),
        "trace " + kZigzag + " --from 500 --to 510 -o " + (d / "t1/a/x.png").string(),
        "diagram " + kScan + " -o " + (d / "g1/a/x.png").string() + " --table " +
            (d / "g2/a/t.csv").string() + " --lines " + (d / "g3/a/l.csv").string(),
        "simulate " + kZigzag + " --set time.duration=1 --csv " + (d / "c1/a/x.csv").string()}) {
    const ProgramResult r = runSpp(args + " -q");
    EXPECT_EQ(r.exitCode, 0) << args << "\n" << r.err;
  }
  for (const char* made : {"v1/a/x.mp4", "f1/a/b/run.json", "s1/a/x.png", "p1/a/x.png",
                           "t1/a/x.png", "g1/a/x.png", "g2/a/t.csv", "g3/a/l.csv", "c1/a/x.csv"})
    EXPECT_TRUE(fs::exists(d / made)) << made;
}

TEST(DailyUse, AnExistingFigureOrTableIsReplacedRunAfterRun) {
  TempDir dir;
  const fs::path png = dir.path() / "d.png", table = dir.path() / "t.csv";
  for (int i = 0; i < 2; ++i) {
    const ProgramResult r =
        runSpp("diagram " + kScan + " -q -o " + png.string() + " --table " + table.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }
  EXPECT_TRUE(fs::exists(png));
  for (const auto& e : fs::directory_iterator(dir.path()))
    EXPECT_TRUE(e.path() == png || e.path() == table) << "left behind: " << e.path();
}

TEST(DailyUse, OwnScenesRenderIntoOutAndTheirStem) {
  TempDir dir;
  fs::copy_file(kZigzag, dir.path() / "mycircle.toml");
  const ProgramResult own = runSpp("render mycircle.toml -q --size 320x180 --set time.duration=1",
                                   "cd '" + dir.path().string() + "';");
  ASSERT_EQ(own.exitCode, 0) << own.err;
  EXPECT_TRUE(fs::exists(dir.path() / "out/mycircle/run.json"));
  // A render folder's run.json renders again where it came from.
  const ProgramResult again =
      runSpp("render out/mycircle/run.json -q", "cd '" + dir.path().string() + "';");
  ASSERT_EQ(again.exitCode, 0) << again.err;
  std::size_t folders = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir.path() / "out"))
    folders += e.is_directory();
  EXPECT_EQ(folders, 1u) << "out/mycircle only";
}

struct Message {
  const char* args;
  int code;
  const char* says;
};

class Messages : public testing::TestWithParam<Message> {};

TEST_P(Messages, OneLineInSppsVoice) {
  std::string args = GetParam().args;
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"ZIGZAG", kZigzag}, {"SWEEP", kSweep}}) {
    for (std::size_t at; (at = args.find(from)) != std::string::npos;)
      args.replace(at, from.size(), to);
  }
  TempDir dir;
  const ProgramResult r = runSpp(args, "cd '" + dir.path().string() + "';");
  EXPECT_EQ(r.exitCode, GetParam().code) << r.err;
  EXPECT_NE(r.err.find(GetParam().says), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Cli, Messages,
    testing::Values(
        Message{"render ZIGZAG --fps abc", 2,
                "--fps: error: expected a number, got \"abc\" (see spp render --help)"},
        Message{"render ZIGZAG a=1 b=2", 2,
                "spp render: error: unexpected arguments \"a=1 b=2\" (see spp render --help)"},
        Message{"render ZIGZAG -o a -o b", 2, "-o/--output: error: takes one value, got 2"},
        Message{"portrait ZIGZAG", 2, "-o/--output is required (see spp portrait --help)"},
        Message{"render ZIGZAG --fps", 2, "--fps: error: expects a value after it"},
        Message{"diagram SWEEP -o d.png --refine 1.5", 2,
                "--refine: error: expected a whole number, got \"1.5\" (see spp diagram --help)"},
        Message{"render ZIGZAG --from 0 --to 1e6", 2, "--to 1e+06: error: time.duration"},
        Message{"diagram ZIGZAG -o d.png", 2, "is a scene file, not a sweep"},
        Message{"diagram SWEEP -o d.png --set model.g=1", 2,
                "--set model.g: error: model.g: a sweep file has no [model]"},
        Message{"--bogus", 2, "spp: error: a command is needed first (render,"}),
    [](const testing::TestParamInfo<Message>& p) { return "Case" + std::to_string(p.index); });

TEST(DailyUse, SppAloneShowsTheHelp) {
  const ProgramResult r = runSpp("");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.out.find("Usage: spp"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("render"), std::string::npos);
}

TEST(DailyUse, AFullDiskIsNamedAndFfmpegKeptQuiet) {
  TempDir dir;
  // An ffmpeg that fails as a full disk makes it fail.
  const fs::path bin = dir.path() / "bin";
  fs::create_directories(bin);
  std::ofstream(bin / "ffmpeg")
      << "#!/bin/sh\ncat >/dev/null\necho 'av_interleaved_write_frame(): No space left on device' "
         ">&2\necho 'Conversion failed!' >&2\nexit 1\n";
  fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
  const ProgramResult r =
      runSpp("render " + kZigzag + " --size 320x180 --set time.duration=1 --no-frames --video " +
                 (dir.path() / "a.mp4").string(),
             "PATH='" + bin.string() + "':$PATH;");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("a.mp4: no space left on device"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("av_interleaved"), std::string::npos) << "ffmpeg's lines stay out";
  EXPECT_EQ(r.err.find("Conversion failed"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir.path() / "a.mp4"));
}

std::string probe(const fs::path& video, const std::string& entries) {
  TempDir dir;
  const fs::path out = dir.path() / "probe";
  const std::string command =
      "ffprobe -v error -select_streams v:0 -show_entries stream=" + entries + " -of csv=p=0 '" +
      video.string() + "' > '" + out.string() + "'";
  if (std::system(command.c_str()) != 0) return "";
  std::string text = readFile(out);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

TEST(DailyUse, QualityLowIs854x480At15FramesASecond) {
  TempDir dir;
  const fs::path video = dir.path() / "low.mp4";
  const ProgramResult r =
      runSpp("render " + kZigzag + " --quality low --set time.duration=2 --no-frames --video " +
             video.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(probe(video, "width,height,r_frame_rate"), "854,480,15/1");
  EXPECT_NE(r.out.find("(854x480 at 15 frames/s; rendered at "), std::string::npos) << r.out;
  // --size and --fps win over it.
  const ProgramResult own = runSpp("render " + kZigzag +
                                   " --quality high --size 320x180 --fps 24 --set "
                                   "time.duration=1 --no-frames --video " +
                                   video.string());
  ASSERT_EQ(own.exitCode, 0) << own.err;
  EXPECT_EQ(probe(video, "width,height,r_frame_rate"), "320,180,24/1");
  const ProgramResult bad = runSpp("render " + kZigzag + " --quality best");
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("--quality: error: is low (854x480"), std::string::npos) << bad.err;
}

TEST(DailyUse, CrfSetsTheVideosQuality) {
  TempDir dir;
  const std::string base =
      "render " + kZigzag + " --size 320x180 --set time.duration=2 -q --no-frames --video ";
  const fs::path best = dir.path() / "best.mp4", worst = dir.path() / "worst.mp4";
  ASSERT_EQ(runSpp(base + best.string() + " --crf 0").exitCode, 0);
  ASSERT_EQ(runSpp(base + worst.string() + " --crf 51").exitCode, 0);
  EXPECT_GT(fs::file_size(best), 2 * fs::file_size(worst));
  const ProgramResult gif = runSpp(base + (dir.path() / "a.gif").string() + " --crf 20");
  EXPECT_EQ(gif.exitCode, 2);
  EXPECT_NE(gif.err.find("--crf: error:"), std::string::npos) << gif.err;
  const ProgramResult far = runSpp(base + best.string() + " --crf 52");
  EXPECT_EQ(far.exitCode, 2);
  EXPECT_NE(far.err.find("0 (best) to 51"), std::string::npos) << far.err;
}

// The legend and --lines list the lines drawn: none where the closed form
// has no point in the plotted range, every one where it has.
TEST(DailyUse, LinesOutsideThePlotAreNeitherListedNorWritten) {
  TempDir dir;
  const fs::path sweep = dir.path() / "s.toml";
  std::ofstream(sweep) << "title = \"5x5\"\nbase = \"" << kZigzag
                       << "\"\n[sweep]\nx = { key = \"model.gamma\", from = 0.5, to = 4.0, steps = "
                          "5 }\ny = { key = \"model.g\", from = 0.0, to = 0.3, steps = 5 }\n"
                          "[time]\ntransient = 50.0\nduration = 50.0\n";
  const fs::path lines = dir.path() / "l.csv";
  ASSERT_EQ(runSpp("diagram " + sweep.string() + " -q -o " + (dir.path() / "d.png").string() +
                   " --lines " + lines.string())
                .exitCode,
            0);
  EXPECT_EQ(readFile(lines), "name,x,y\n");
  const fs::path all = dir.path() / "all.csv";
  ASSERT_EQ(runSpp("diagram " + kSweep + " -q --set sweep.x.steps=3 --set sweep.y.steps=2 -o " +
                   (dir.path() / "d2.png").string() + " --lines " + all.string())
                .exitCode,
            0);
  EXPECT_NE(readFile(all).find("\ng*,"), std::string::npos) << "g* crosses that plot";
}

}  // namespace
}  // namespace spp::test
