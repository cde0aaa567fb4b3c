#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "support/png_io.h"
#include "support/run_program.h"

namespace spp::test {
namespace {

namespace fs = std::filesystem;

const std::string kFrame = std::string(SPP_SOURCE_DIR) + "/tests/golden/frame_gravity_zigzag1.png";

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

TEST(CompareCli, AFrameAndItsCopyMatch) {
  TempDir dir;
  fs::copy_file(kFrame, dir.path() / "copy.png");
  const ProgramResult r = runSpp("compare " + q(kFrame) + " " + q(dir.path() / "copy.png"));
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("identical"), std::string::npos) << r.out;
}

TEST(CompareCli, OneChangedPixelBeyondTheThresholdsDiffers) {
  TempDir dir;
  Image image;
  ASSERT_TRUE(readPng(kFrame, image));
  std::uint8_t* p = &image.rgba[(90 * 320 + 40) * 4];
  p[0] = static_cast<std::uint8_t>(255 - p[0]);
  ASSERT_TRUE(writePng((dir.path() / "changed.png").string(), image));
  const std::string args = "compare " + q(kFrame) + " " + q(dir.path() / "changed.png");
  const ProgramResult r = runSpp(args + " --diff " + q(dir.path() / "diff") + " --report " +
                                 q(dir.path() / "report.html"));
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("1 pixels"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir.path() / "diff" / "frame_gravity_zigzag1.diff.png"));
  const std::string html = readFile(dir.path() / "report.html");
  EXPECT_NE(html.find("frame_gravity_zigzag1.expected.png"), std::string::npos);
  EXPECT_NE(html.find("frame_gravity_zigzag1.actual.png"), std::string::npos);
  EXPECT_NE(html.find("frame_gravity_zigzag1.diff.png"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir.path() / "report_images" / "frame_gravity_zigzag1.diff.png"));
  // With thresholds that allow one pixel in a thousand, the same pair matches.
  EXPECT_EQ(runSpp(args + " --fraction 0.001 --rms 10").exitCode, 0);
}

TEST(CompareCli, FoldersAreMatchedByNameAndAMissingFrameIsADifference) {
  TempDir dir;
  fs::create_directories(dir.path() / "a");
  fs::create_directories(dir.path() / "b");
  for (const char* name : {"frame_00000.png", "frame_00001.png"}) {
    fs::copy_file(kFrame, dir.path() / "a" / name);
    fs::copy_file(kFrame, dir.path() / "b" / name);
  }
  EXPECT_EQ(runSpp("compare " + q(dir.path() / "a") + " " + q(dir.path() / "b")).exitCode, 0);
  fs::remove(dir.path() / "b" / "frame_00001.png");
  const ProgramResult r = runSpp("compare " + q(dir.path() / "a") + " " + q(dir.path() / "b"));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.out.find("frame_00001.png: only in the expected folder"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 of 2 images differ"), std::string::npos) << r.out;
}

TEST(CompareCli, BadInputExitsWithCode2) {
  TempDir dir;
  std::ofstream(dir.path() / "not.png") << "text";
  Image image;
  ASSERT_TRUE(readPng(kFrame, image));
  image.height -= 1;
  image.rgba.resize(static_cast<std::size_t>(image.width) * image.height * 4);
  ASSERT_TRUE(writePng((dir.path() / "short.png").string(), image));
  for (const std::string& other : {q(dir.path() / "not.png"), q(dir.path() / "short.png"),
                                   q(dir.path() / "missing.png"), q(dir.path())}) {
    const ProgramResult r = runSpp("compare " + q(kFrame) + " " + other);
    EXPECT_EQ(r.exitCode, 2) << other << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
  }
  EXPECT_EQ(runSpp("compare " + q(kFrame) + " " + q(kFrame) + " --max-diff 300").exitCode, 2);
}

}  // namespace
}  // namespace spp::test
