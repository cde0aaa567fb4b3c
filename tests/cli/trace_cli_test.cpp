#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/png_io.h"
#include "support/run_program.h"

namespace spp::test {
namespace {

namespace fs = std::filesystem;

const std::string kScenes = std::string(SPP_SOURCE_DIR) + "/scenes/";

TEST(TraceCli, WritesAPngOfTheSizeAskedFor) {
  TempDir dir;
  const auto png = dir.path() / "t.png";
  const ProgramResult r = runSpp("trace " + kScenes + "paper/fig2b_trace_zigzag1.toml -o " +
                                 png.string() + " --width 640 --height 480");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out, "spp: wrote " + png.string() + " (640x480 px, t from 500 to 525)\n");
  EXPECT_EQ(r.err, "");
  Image image;
  ASSERT_TRUE(readPng(png.string(), image));
  EXPECT_EQ(image.width, 640);
  EXPECT_EQ(image.height, 480);
}

TEST(TraceCli, OneSideGivenTheOtherFollowsThePath) {
  TempDir dir;
  const auto png = dir.path() / "t.png";
  // A zigzag falling: taller than wide.
  ASSERT_EQ(runSpp("trace " + kScenes + "gravity/zigzag1.toml -o " + png.string() +
                   " --from 500 --to 520 --width 500 -q")
                .exitCode,
            0);
  Image image;
  ASSERT_TRUE(readPng(png.string(), image));
  EXPECT_EQ(image.width, 500);
  EXPECT_GT(image.height, image.width);
}

TEST(TraceCli, ABadWindowIsExit2WithOneLineNamingTheOptionAndWritesNothing) {
  const struct {
    std::string args, option;
  } cases[] = {
      {"--from 530 --to 520", "--to"},  {"--from 520 --to 520", "--to"},
      {"--from -5 --to 520", "--from"}, {"--from 500 --to 2e9", "--to"},
      {"--from 900", "--from"},         {"--to 100", "--to"},
  };
  for (const auto& c : cases) {
    TempDir dir;
    const auto png = dir.path() / "t.png";
    const ProgramResult r =
        runSpp("trace " + kScenes + "gravity/zigzag1.toml -o " + png.string() + " " + c.args);
    EXPECT_EQ(r.exitCode, 2) << c.args << ": " << r.err;
    EXPECT_TRUE(r.err.starts_with(c.option + ": error: ")) << c.args << ": " << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_TRUE(fs::is_empty(dir.path())) << c.args << ": nothing written";
  }
}

}  // namespace
}  // namespace spp::test
