// A render folder is compared with the scene by value: a folder written by a
// spp that did not yet know a parameter (its files lack the key) is the same
// run as today's scene with that parameter at its default, and is resumed;
// a folder whose values differ is refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>

#include "support/png_io.h"
#include "support/run_program.h"

namespace spp::test {
namespace {

namespace fs = std::filesystem;

const std::string kScene = std::string(SPP_SOURCE_DIR) + "/scenes/gravity/zigzag1.toml";
// 16 frames at 320x180.
const std::string kShort = " --set time.duration=2 --set render.width=320 --set render.height=180";

void writeFile(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// What an older spp wrote: the file without the line (or JSON member) of `key`.
std::string withoutKey(const std::string& text, const std::string& key) {
  std::string out = std::regex_replace(text, std::regex("\n" + key + " = [^\n]*"), "");
  out = std::regex_replace(out, std::regex(", \"" + key + "\": [^,}]*"), "");
  return out;
}

fs::path renderComplete(const TempDir& dir) {
  const fs::path out = dir.path() / "frames";
  const ProgramResult made = runSpp("render " + kScene + " -o " + out.string() + kShort);
  EXPECT_EQ(made.exitCode, 0) << made.err;
  return out;
}

TEST(RunFolder, ACompleteRunOfAnOlderVersionWithoutAKeyIsThisScene) {
  TempDir dir;
  const fs::path out = renderComplete(dir);
  const std::string sceneToml = readFile(out / "scene.toml");
  ASSERT_NE(sceneToml.find("\nh = 0.0"), std::string::npos) << sceneToml;
  writeFile(out / "scene.toml", withoutKey(sceneToml, "h"));
  writeFile(out / "run.json", withoutKey(readFile(out / "run.json"), "h"));
  ASSERT_EQ(readFile(out / "run.json").find("\"h\""), std::string::npos);

  const ProgramResult again = runSpp("render " + kScene + " -o " + out.string() + kShort);
  EXPECT_EQ(again.exitCode, 0) << again.err;
  const ProgramResult resumed =
      runSpp("render " + kScene + " -o " + out.string() + kShort + " --resume");
  EXPECT_EQ(resumed.exitCode, 0) << resumed.err;
}

TEST(RunFolder, AnInterruptedRunOfAnOlderVersionWithoutAKeyIsResumed) {
  TempDir dir;
  const fs::path out = renderComplete(dir);
  const std::string last = readFile(out / "frame_00030.png");
  const std::string sceneToml = readFile(out / "scene.toml");
  // The folder as a stopped run of an older spp leaves it: the mark (the
  // resolved scene without `h` and `png_level`), frames 0-19, no run.json.
  fs::remove(out / "run.json");
  fs::remove(out / "scene.toml");
  for (int k = 20; k <= 30; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", k);
    fs::remove(out / name);
  }
  const std::string mark = "# An incomplete spp render of this scene.\n" +
                           withoutKey(withoutKey(sceneToml, "h"), "png_level");
  ASSERT_EQ(mark.find("\nh = "), std::string::npos);
  writeFile(out / ".spp-incomplete.toml", mark);

  const ProgramResult refused = runSpp("render " + kScene + " -o " + out.string() + kShort);
  EXPECT_EQ(refused.exitCode, 2) << "an incomplete run wants --resume or --force";
  const ProgramResult resumed =
      runSpp("render " + kScene + " -o " + out.string() + kShort + " --resume");
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  EXPECT_EQ(readFile(out / "frame_00030.png"), last);
  EXPECT_TRUE(fs::exists(out / "run.json"));
}

TEST(RunFolder, AnInterruptedRunWithAnotherValueIsRefused) {
  TempDir dir;
  const fs::path out = renderComplete(dir);
  const std::string sceneToml = readFile(out / "scene.toml");
  fs::remove(out / "run.json");
  fs::remove(out / "scene.toml");
  // The same file with g = 1.3 for 1.2: by value another scene.
  const std::string other = std::regex_replace(sceneToml, std::regex("\ng = 1.2\n"), "\ng = 1.3\n");
  ASSERT_NE(other, sceneToml);
  writeFile(out / ".spp-incomplete.toml", other);
  const ProgramResult resumed =
      runSpp("render " + kScene + " -o " + out.string() + kShort + " --resume");
  EXPECT_EQ(resumed.exitCode, 2);
  EXPECT_NE(resumed.err.find("another scene"), std::string::npos) << resumed.err;
}

// Every file of a folder with its bytes and time of writing.
std::map<std::string, std::pair<std::string, fs::file_time_type>> filesOf(const fs::path& dir) {
  std::map<std::string, std::pair<std::string, fs::file_time_type>> files;
  for (const auto& entry : fs::directory_iterator(dir))
    files[entry.path().filename().string()] = {readFile(entry.path()),
                                               fs::last_write_time(entry.path())};
  return files;
}

TEST(RunFolder, AFolderHoldingThisRunIsNotDrawnAgain) {
  TempDir dir;
  const fs::path out = renderComplete(dir);
  const auto before = filesOf(out);
  ASSERT_EQ(before.count("frame_00015.png"), 1u);
  ASSERT_EQ(before.count("run.json"), 1u);

  const ProgramResult again = runSpp("render " + kScene + " -o " + out.string() + kShort);
  ASSERT_EQ(again.exitCode, 0) << again.err;
  EXPECT_NE(again.err.find("spp: " + out.string() +
                           " holds this run already (16 frames); "
                           "nothing to draw"),
            std::string::npos)
      << again.err;
  EXPECT_EQ(again.out, "") << "nothing written";
  EXPECT_TRUE(filesOf(out) == before) << "every file, run.json too, as it was";

  // The video is made from the frames, as the render that draws them makes it.
  const fs::path video = dir.path() / "v.mp4", drawn = dir.path() / "drawn.mp4";
  const ProgramResult withVideo =
      runSpp("render " + kScene + " -o " + out.string() + kShort + " --video " + video.string());
  ASSERT_EQ(withVideo.exitCode, 0) << withVideo.err;
  EXPECT_NE(withVideo.out.find("from the 16 frames in " + out.string()), std::string::npos)
      << withVideo.out;
  EXPECT_TRUE(filesOf(out) == before);
  ASSERT_EQ(
      runSpp("render " + kScene + " --no-frames" + kShort + " --video " + drawn.string()).exitCode,
      0);
  EXPECT_EQ(readFile(video), readFile(drawn));

  // Another scene is refused as before; --force draws it.
  const ProgramResult other =
      runSpp("render " + kScene + " -o " + out.string() + kShort + " --set model.gamma=2.5");
  EXPECT_EQ(other.exitCode, 2) << other.err;
  EXPECT_NE(other.err.find("holds a complete run of another scene"), std::string::npos)
      << other.err;
  const ProgramResult forced =
      runSpp("render " + kScene + " -o " + out.string() + kShort + " --force");
  ASSERT_EQ(forced.exitCode, 0) << forced.err;
  EXPECT_EQ(forced.err.find("nothing to draw"), std::string::npos) << forced.err;
  EXPECT_NE(forced.out.find("wrote 16 frames"), std::string::npos) << forced.out;
}

}  // namespace
}  // namespace spp::test
