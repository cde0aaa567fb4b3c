#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/png_io.h"
#include "support/run_program.h"

namespace spp::test {
namespace {

const std::string kScenes = std::string(SPP_SOURCE_DIR) + "/scenes";
const std::string kSmall = " --set time.duration=1 --set render.width=320 --set render.height=180";

// "key": value in JSON text, whatever the spacing around the colon.
bool jsonHas(const std::string& json, const std::string& key, const std::string& value) {
  const std::string quoted = "\"" + key + "\"";
  for (std::size_t at = json.find(quoted); at != std::string::npos;
       at = json.find(quoted, at + 1)) {
    std::size_t i = at + quoted.size();
    while (i < json.size() && json[i] == ' ') ++i;
    if (i >= json.size() || json[i] != ':') continue;
    ++i;
    while (i < json.size() && json[i] == ' ') ++i;
    if (json.compare(i, value.size(), value) == 0) return true;
  }
  return false;
}

std::vector<std::filesystem::path> frames(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() == ".png") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(RenderCli, WritesNumberedFramesOfTheSceneSizeAndRunJson) {
  TempDir dir;
  const auto out = dir.path() / "frames";
  const ProgramResult r =
      runSpp("render " + kScenes + "/gravity/zigzag1.toml -o " + out.string() + kSmall);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  // duration 1 at speed 4 and 30 fps: t = 500, 500.133, ..., 500.933: 8 frames.
  const auto files = frames(out);
  ASSERT_EQ(files.size(), 8u);
  EXPECT_EQ(files.front().filename(), "frame_00000.png");
  EXPECT_EQ(files.back().filename(), "frame_00007.png");
  for (const auto& f : files) {
    Image image;
    ASSERT_TRUE(readPng(f.string(), image)) << f;
    EXPECT_EQ(image.width, 320);
    EXPECT_EQ(image.height, 180);
  }
  const std::string json = readFile(out / "run.json");
  EXPECT_TRUE(jsonHas(json, "frames", "8")) << json;
  EXPECT_TRUE(jsonHas(json, "g", "1.2")) << json;
  EXPECT_TRUE(jsonHas(json, "duration", "1")) << "the scene after overrides";
  EXPECT_NE(json.find("frames_per_second"), std::string::npos);
  // Nothing but the frames, scene.toml and run.json: no temporary files left.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(out), {}), 10);
}

TEST(RenderCli, TheSameSceneGivesTheSameBytes) {
  TempDir dir;
  const std::string args = "render " + kScenes + "/electric/zigzag1.toml" + kSmall + " -o ";
  ASSERT_EQ(runSpp(args + (dir.path() / "a").string()).exitCode, 0);
  ASSERT_EQ(runSpp(args + (dir.path() / "b").string() + " --set render.camera='\"fit\"'").exitCode,
            0);
  ASSERT_EQ(runSpp(args + (dir.path() / "c").string()).exitCode, 0);
  const auto a = frames(dir.path() / "a"), b = frames(dir.path() / "b"),
             c = frames(dir.path() / "c");
  ASSERT_EQ(a.size(), c.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(readFile(a[i]), readFile(c[i])) << a[i].filename();
  }
  EXPECT_NE(readFile(a[3]), readFile(b[3])) << "a different camera gives a different picture";
}

TEST(RenderCli, InvalidInputWritesNothing) {
  TempDir dir;
  const auto out = dir.path() / "frames";
  for (const std::string& bad :
       {std::string(" --set render.fps=0"), std::string(" --set render.antialias='\"ssaa\"'"),
        std::string(" --png-level 12"), std::string(" --set render.width=100000"),
        std::string(" --set render.fps=1e300"), std::string(" --set time.duration=1e300"),
        std::string(" --set render.layout='\"side\"'")}) {
    const ProgramResult r =
        runSpp("render " + kScenes + "/free/circular.toml -o " + out.string() + bad);
    EXPECT_EQ(r.exitCode, 2) << bad << ": " << r.err;
    EXPECT_TRUE(r.err.find("render.") != std::string::npos ||
                r.err.find("time.duration") != std::string::npos ||
                r.err.find("--png-level") != std::string::npos)
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << bad;
  }
}

TEST(RenderCli, ABlowUpIsFoundBeforeAnyFrameIsWritten) {
  TempDir dir;
  const auto out = dir.path() / "frames";
  const ProgramResult r = runSpp("render " + kScenes + "/free/circular.toml -o " + out.string() +
                                 " --set integrator.method='\"rk4\"' --set integrator.dt=1.5");
  EXPECT_EQ(r.exitCode, 3) << r.err;
  EXPECT_NE(r.err.find("at t = "), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(RenderCli, AFolderThatCannotBeMadeExitsWithCode1) {
  const ProgramResult r =
      runSpp("render " + kScenes + "/free/circular.toml -o /proc/spp-cannot-be-here" + kSmall);
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("/proc/spp-cannot-be-here"), std::string::npos) << r.err;
}

TEST(RenderCli, LayoutBothShowsTheParticleAndItsPortraitSideBySide) {
  TempDir dir;
  const auto out = dir.path() / "frames";
  const ProgramResult r = runSpp("render " + kScenes + "/gravity/zigzag1.toml -o " + out.string() +
                                 kSmall + " --set render.layout='\"both\"'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(jsonHas(readFile(out / "run.json"), "layout", "\"both\""));
  Image image;
  ASSERT_TRUE(readPng((out / "frame_00007.png").string(), image));
  // The right half holds the plot: its frame and the curve are dark.
  int dark = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = image.width / 2; x < image.width; ++x) dark += image.at(x, y)[0] < 128;
  }
  EXPECT_GT(dark, 100);
}

TEST(PortraitCli, WritesOneFigureWithAPanelPerScene) {
  TempDir dir;
  const auto png = dir.path() / "fig.png";
  const ProgramResult r = runSpp("portrait " + kScenes + "/gravity/zigzag1.toml " + kScenes +
                                 "/gravity/circular_drift.toml -o " + png.string() +
                                 " --width 800 --height 300 --set time.duration=30");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  Image image;
  ASSERT_TRUE(readPng(png.string(), image));
  EXPECT_EQ(image.width, 800);
  EXPECT_EQ(image.height, 300);
  const ProgramResult again =
      runSpp("portrait " + kScenes + "/gravity/zigzag1.toml " + kScenes +
             "/gravity/circular_drift.toml -o " + (dir.path() / "b.png").string() +
             " --width 800 --height 300 --set time.duration=30");
  EXPECT_EQ(readFile(png), readFile(dir.path() / "b.png")) << "deterministic";
  const ProgramResult bad = runSpp("portrait " + kScenes + "/gravity/zigzag1.toml -o " +
                                   (dir.path() / "c.png").string() + " --width 5");
  EXPECT_EQ(bad.exitCode, 2) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "c.png"));
}

TEST(RenderCli, AFolderWithAnIncompleteRunIsRefusedUnlessForced) {
  TempDir dir;
  const auto out = dir.path() / "frames";
  std::filesystem::create_directories(out);
  std::ofstream(out / "frame_00099.png") << "stale";
  std::ofstream(out / "notes.txt") << "mine";
  const std::string args = "render " + kScenes + "/free/circular.toml -o " + out.string() + kSmall;
  const ProgramResult refused = runSpp(args);
  EXPECT_EQ(refused.exitCode, 2) << refused.err;
  EXPECT_NE(refused.err.find("--force"), std::string::npos) << refused.err;
  EXPECT_TRUE(std::filesystem::exists(out / "frame_00099.png")) << "nothing touched";
  ASSERT_EQ(runSpp(args + " --force").exitCode, 0);
  EXPECT_FALSE(std::filesystem::exists(out / "frame_00099.png"));
  EXPECT_TRUE(std::filesystem::exists(out / "notes.txt")) << "other files are left alone";
  EXPECT_TRUE(std::filesystem::exists(out / "run.json"));
}

TEST(RenderCli, AnotherScenesCompleteRunIsRefusedAndTheSameSceneRendersAgain) {
  TempDir dir;
  const auto out = dir.path() / "frames";
  const std::string args = "render " + kScenes + "/free/circular.toml -o " + out.string() + kSmall;
  ASSERT_EQ(runSpp(args + " --set time.duration=2").exitCode, 0);
  EXPECT_TRUE(std::filesystem::exists(out / "frame_00015.png"));
  EXPECT_EQ(runSpp(args + " --set time.duration=2").exitCode, 0) << "the same scene: again";
  const ProgramResult other = runSpp(args);
  EXPECT_EQ(other.exitCode, 2) << other.err;
  EXPECT_NE(other.err.find("another scene"), std::string::npos) << other.err;
  ASSERT_EQ(runSpp(args + " --force").exitCode, 0);
  EXPECT_FALSE(std::filesystem::exists(out / "frame_00015.png"))
      << "frames of the longer run are gone";
  EXPECT_EQ(frames(out).size(), 8u);
}

}  // namespace
}  // namespace spp::test
