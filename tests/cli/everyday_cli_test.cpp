// What users do all day: videos in every format, stills, windows, previews,
// default folders that never collide, progress where a person watches.
#include <gtest/gtest.h>

#include <filesystem>

#include "support/png_io.h"
#include "support/run_program.h"

namespace spp::test {
namespace {

namespace fs = std::filesystem;

const std::string kScenes = std::string(SPP_SOURCE_DIR) + "/scenes/";
const std::string kZigzag = kScenes + "gravity/zigzag1.toml";
// 320x180, duration 2: 16 frames.
const std::string kSmall = " --size 320x180 --set time.duration=2";

std::string ffprobe(const fs::path& video, const std::string& entries) {
  TempDir dir;
  const fs::path out = dir.path() / "probe";
  const std::string command =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=" +
      entries + " -of csv=p=0 '" + video.string() + "' > '" + out.string() + "'";
  if (std::system(command.c_str()) != 0) return "";
  std::string text = readFile(out);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

std::vector<fs::path> framesIn(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().starts_with("frame_")) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

struct VideoCase {
  const char* extension;
  const char* codec;
};

class VideoFormats : public testing::TestWithParam<VideoCase> {};

TEST_P(VideoFormats, EachExtensionGetsItsCodecAndEveryFrame) {
  TempDir dir;
  const fs::path video = dir.path() / (std::string("v") + GetParam().extension);
  const ProgramResult r = runSpp("render " + kZigzag + " -o " + (dir.path() / "f").string() +
                                 kSmall + " --video " + video.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(ffprobe(video, "codec_name"), GetParam().codec);
  EXPECT_EQ(ffprobe(video, "width,height"), "320,180");
  EXPECT_EQ(ffprobe(video, "nb_read_frames"), "16") << "as many frames as run.json says";
  EXPECT_NE(readFile(dir.path() / "f" / "run.json").find("\"frames\": 16"), std::string::npos);
  const std::string rate = ffprobe(video, "r_frame_rate");
  // GIF counts time in hundredths of a second: 30 fps comes out as 3 or 4 of them.
  EXPECT_TRUE(rate == "30/1" || std::string(GetParam().extension) == ".gif") << rate;
}

INSTANTIATE_TEST_SUITE_P(Render, VideoFormats,
                         testing::Values(VideoCase{".mp4", "h264"}, VideoCase{".webm", "vp9"},
                                         VideoCase{".gif", "gif"}),
                         [](const testing::TestParamInfo<VideoCase>& p) {
                           return std::string(p.param.extension + 1);
                         });

TEST(Everyday, UnknownExtensionsAreRefusedBeforeAnyWork) {
  TempDir dir;
  for (const std::string& args :
       {"render " + kZigzag + " -o " + (dir.path() / "f").string() + " --video " +
            (dir.path() / "v.avi").string(),
        "render " + kZigzag + " --still 510 -o " + (dir.path() / "s.jpg").string(),
        "portrait " + kZigzag + " -o " + (dir.path() / "p.jpg").string(),
        "diagram " + std::string(SPP_SOURCE_DIR) + "/tests/golden/sweeps/scan_coarse.toml -o " +
            (dir.path() / "d.jpg").string()}) {
    const ProgramResult r = runSpp(args);
    EXPECT_EQ(r.exitCode, 2) << args << ": " << r.err;
  }
  EXPECT_TRUE(fs::is_empty(dir.path())) << "nothing written";
}

TEST(Everyday, FiguresAreVectorWhereTheNameSaysSoInEitherCase) {
  TempDir dir;
  const std::string sweep = std::string(SPP_SOURCE_DIR) + "/tests/golden/sweeps/scan_coarse.toml";
  const fs::path portrait = dir.path() / "p.svg", diagram = dir.path() / "d.SVG",
                 pdf = dir.path() / "d.Pdf", eps = dir.path() / "p.EPS", png = dir.path() / "d.PNG",
                 still = dir.path() / "s.pdf";
  ASSERT_EQ(runSpp("portrait " + kZigzag + " -o " + portrait.string() + " -q").exitCode, 0);
  ASSERT_EQ(runSpp("portrait " + kZigzag + " -o " + eps.string() + " -q").exitCode, 0);
  ASSERT_EQ(runSpp("diagram " + sweep + " -o " + diagram.string() + " -q").exitCode, 0);
  ASSERT_EQ(runSpp("diagram " + sweep + " -o " + pdf.string() + " -q").exitCode, 0);
  ASSERT_EQ(runSpp("diagram " + sweep + " -o " + png.string() + " -q").exitCode, 0);
  ASSERT_EQ(runSpp("render " + kZigzag + " --size 320x180 --still 502 -o " + still.string())
                .exitCode,
            0);
  for (const fs::path& svg : {portrait, diagram}) {
    const std::string text = readFile(svg);
    EXPECT_EQ(text.rfind("<?xml", 0), 0u) << svg;
    EXPECT_NE(text.find("<symbol"), std::string::npos) << "glyphs as outlines";
    EXPECT_EQ(std::system(("xmllint --noout '" + svg.string() + "'").c_str()), 0) << svg;
  }
  EXPECT_EQ(readFile(pdf).substr(0, 5), "%PDF-");
  EXPECT_EQ(readFile(still).substr(0, 5), "%PDF-");
  EXPECT_EQ(readFile(eps).substr(0, 23), "%!PS-Adobe-3.0 EPSF-3.0");
  EXPECT_EQ(readFile(png).substr(1, 3), "PNG");
  // Nothing but the figures: no temporary left beside them.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 6);
}

TEST(Everyday, AFigureThatCannotBeWrittenLeavesNothing) {
  TempDir dir;
  fs::create_directories(dir.path() / "taken.pdf");  // a folder where the figure would go
  const ProgramResult r =
      runSpp("portrait " + kZigzag + " -o " + (dir.path() / "taken.pdf").string() + " -q");
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("taken.pdf"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_directory(dir.path() / "taken.pdf"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1)
      << "no temporary left";
}

TEST(Everyday, NoFramesWritesOnlyTheVideo) {
  TempDir dir;
  const ProgramResult r =
      runSpp("render " + kZigzag + " -o " + (dir.path() / "f").string() + kSmall +
             " --no-frames --video " + (dir.path() / "v.mp4").string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "f"));
  EXPECT_EQ(ffprobe(dir.path() / "v.mp4", "nb_read_frames"), "16");
}

TEST(Everyday, AStillIsByteIdenticalToThatFrameOfAWholeRender) {
  TempDir dir;
  ASSERT_EQ(runSpp("render " + kZigzag + " -o " + (dir.path() / "f").string() +
                   " --size 320x180 --set time.duration=4")
                .exitCode,
            0);
  // Frame 20 is at t = 500 + 20 * 4 / 30.
  const ProgramResult r =
      runSpp("render " + kZigzag + " --size 320x180 --still 502.6666666666666667 -o " +
             (dir.path() / "s.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(readFile(dir.path() / "s.png"), readFile(dir.path() / "f" / "frame_00020.png"));
  EXPECT_NE(r.out.find("wrote " + (dir.path() / "s.png").string()), std::string::npos) << r.out;
}

TEST(Everyday, ATimeWindowIsTheSameFramesAsInTheWholeRender) {
  TempDir dir;
  const std::string size = " --size 320x180";
  ASSERT_EQ(runSpp("render " + kZigzag + " -o " + (dir.path() / "f").string() + size +
                   " --set time.duration=4")
                .exitCode,
            0);
  // Frames 15 .. 30: t = 502 .. 504.
  const ProgramResult r = runSpp("render " + kZigzag + " -o " + (dir.path() / "w").string() + size +
                                 " --from 502 --to 504");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto window = framesIn(dir.path() / "w");
  ASSERT_EQ(window.size(), 16u);
  for (std::size_t i = 0; i < window.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05zu.png", 15 + i);
    EXPECT_EQ(readFile(window[i]), readFile(dir.path() / "f" / name)) << window[i];
  }
  EXPECT_EQ(runSpp("render " + kZigzag + " --from 504 --to 502").exitCode, 2);
  EXPECT_EQ(runSpp("render " + kZigzag + " --from 504").exitCode, 2);
}

TEST(Everyday, SizeFpsAndPreview) {
  TempDir dir;
  ASSERT_EQ(runSpp("render " + kZigzag + " -o " + (dir.path() / "a").string() +
                   " --size 200x120 --fps 15 --set time.duration=2")
                .exitCode,
            0);
  EXPECT_EQ(framesIn(dir.path() / "a").size(), 8u) << "2 time units at speed 4 and 15 fps";
  Image image;
  ASSERT_TRUE(readPng(framesIn(dir.path() / "a").front().string(), image));
  EXPECT_EQ(image.width, 200);
  EXPECT_EQ(image.height, 120);
  ASSERT_EQ(runSpp("render " + kZigzag + " -o " + (dir.path() / "p").string() +
                   " --size 640x360 --preview --set time.duration=0")
                .exitCode,
            0);
  ASSERT_TRUE(readPng((dir.path() / "p" / "frame_00000.png").string(), image));
  EXPECT_EQ(image.width, 320) << "a preview is half the sides";
  EXPECT_EQ(image.height, 180);
  EXPECT_EQ(runSpp("render " + kZigzag + " --size 640").exitCode, 2);
  EXPECT_EQ(runSpp("render " + kZigzag + " --size 8x8").exitCode, 2);
}

TEST(Everyday, TwoScenesOfOneNameGetTheirOwnDefaultFolders) {
  TempDir dir;
  const std::string in = "cd '" + dir.path().string() + "' &&";
  for (const char* scene : {"gravity/zigzag1.toml", "electric/zigzag1.toml"}) {
    const ProgramResult r =
        runSpp("render " + kScenes + scene + " --size 160x90 --set time.duration=0", in);
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }
  EXPECT_TRUE(fs::exists(dir.path() / "out/gravity/zigzag1/frame_00000.png"));
  EXPECT_TRUE(fs::exists(dir.path() / "out/electric/zigzag1/frame_00000.png"));
}

TEST(Everyday, RunJsonRendersTheSameFramesAgain) {
  TempDir dir;
  ASSERT_EQ(runSpp("render " + kZigzag + " -o " + (dir.path() / "a").string() + kSmall +
                   " --set render.trail=10")
                .exitCode,
            0);
  const ProgramResult r = runSpp("render " + (dir.path() / "a" / "run.json").string() + " -o " +
                                 (dir.path() / "b").string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto a = framesIn(dir.path() / "a"), b = framesIn(dir.path() / "b");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(readFile(a[i]), readFile(b[i]));
  const std::string json = readFile(dir.path() / "a" / "run.json");
  EXPECT_NE(json.find("\"kappa\": 0.2,"), std::string::npos) << "shortest numbers: " << json;
  EXPECT_NE(json.find("\"method\": \"dopri5\""), std::string::npos) << "the integrator too";
  EXPECT_NE(json.find("\"command_line\": "), std::string::npos);
  EXPECT_NE(json.find("\"spp_version\": "), std::string::npos);
}

TEST(Everyday, ProgressShowsOnATerminalOnlyAndQuietSilencesIt) {
  TempDir dir;
  const std::string render = std::string("'") + SPP_EXECUTABLE + "' render " + kZigzag + " -o " +
                             (dir.path() / "f").string() + " --size 320x180 --set time.duration=30";
  // `script` gives spp a terminal; its output file holds what the terminal showed.
  const fs::path typescript = dir.path() / "typescript";
  ASSERT_EQ(
      std::system(
          ("script -qec \"" + render + "\" '" + typescript.string() + "' >/dev/null").c_str()),
      0);
  EXPECT_NE(readFile(typescript).find("frames/s"), std::string::npos)
      << "the progress line: " << readFile(typescript);
  EXPECT_NE(readFile(typescript).find("ETA"), std::string::npos);
  const ProgramResult piped = runSpp("render " + kZigzag + " -o " + (dir.path() / "g").string() +
                                     " --size 320x180 --set time.duration=30");
  EXPECT_EQ(piped.err, "") << "nothing on a pipe";
  std::system(
      ("script -qec \"" + render + " --force --quiet\" '" + typescript.string() + "' >/dev/null")
          .c_str());
  EXPECT_EQ(readFile(typescript).find("ETA"), std::string::npos) << readFile(typescript);
}

TEST(Everyday, VersionNamesWhatDrawsAndWrites) {
  const ProgramResult r = runSpp("--version");
  EXPECT_EQ(r.exitCode, 0);
  for (const char* part : {"spp ", "Mesa", "libpng ", "FreeType ", "ffmpeg "})
    EXPECT_NE(r.out.find(part), std::string::npos) << part << " in " << r.out;
}

TEST(Everyday, AMistypedCommandIsNamedWithTheNearestOne) {
  const ProgramResult r = runSpp("renderr x");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("did you mean \"render\""), std::string::npos) << r.err;
}

TEST(Everyday, EveryCommandsHelpListsExitCodesAndPointsToTheDocs) {
  for (const char* command :
       {"render", "portrait", "trace", "classify", "diagram", "basins", "simulate", "compare"}) {
    const ProgramResult r = runSpp(std::string(command) + " --help");
    EXPECT_EQ(r.exitCode, 0) << command;
    EXPECT_NE(r.out.find("Exit codes"), std::string::npos) << command;
    EXPECT_NE(r.out.find("docs/"), std::string::npos) << command;
    EXPECT_NE(r.out.find("--quiet"), std::string::npos) << command;
    EXPECT_EQ(r.out.find("SPEC"), std::string::npos) << command;
  }
}

}  // namespace
}  // namespace spp::test
