#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/png_io.h"
#include "support/run_program.h"

namespace spp::test {
namespace {

namespace fs = std::filesystem;

const std::string kScenes = std::string(SPP_SOURCE_DIR) + "/scenes";

TEST(ClassifyCli, PrintsOneJsonObject) {
  for (const char* flag : {"", " --json"}) {
    const ProgramResult r = runSpp("classify " + kScenes + "/electric/zigzag1.toml" + flag);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out.front(), '{');
    EXPECT_EQ(r.out.substr(r.out.size() - 2), "}\n");
    EXPECT_EQ(r.out.find('\n'), r.out.size() - 1) << "one line";
    EXPECT_NE(r.out.find("\"motion\": \"zigzag-1\""), std::string::npos) << r.out;
  }
}

TEST(ClassifyCli, BadInputAndBlowUpsHaveTheirExitCodes) {
  const std::string scene = kScenes + "/free/circular.toml";
  EXPECT_EQ(runSpp("classify " + scene + " --set model.kappa=0").exitCode, 2);
  EXPECT_EQ(runSpp("classify").exitCode, 2);
  const ProgramResult blowUp =
      runSpp("classify " + scene + " --set integrator.method='\"rk4\"' --set integrator.dt=1.5");
  EXPECT_EQ(blowUp.exitCode, 3) << blowUp.err;
  EXPECT_EQ(blowUp.out, "") << "no JSON for a failed run";
}

TEST(BasinsCli, PrintsOneEntryPerAttractorAndIsReproducible) {
  const std::string args = "basins " + std::string(SPP_SOURCE_DIR) +
                           "/scenes/gravity/zigzag1.toml --set model.gamma=0.7 --set model.g=0.15 "
                           "--set time.transient=1500 --set time.duration=500 --samples 16";
  const ProgramResult r = runSpp(args);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out.front(), '[');
  for (const char* key : {"\"motion\": ", "\"period\": ", "\"fraction\": ", "\"initial\": "})
    EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
  EXPECT_NE(r.out.find("\"zigzag-1\""), std::string::npos) << r.out;
  EXPECT_EQ(runSpp(args).out, r.out) << "the same seed, the same answer";
  EXPECT_NE(runSpp(args + " --seed 9").out, r.out) << "another seed, other states";
}

TEST(BasinsCli, DrawsTheStatesByAttractorAndPrintsTheSameJson) {
  TempDir dir;
  const std::string args = "basins " + kScenes +
                           "/gravity/zigzag1.toml --set model.gamma=0.7 --set model.g=0.15 "
                           "--set time.transient=1500 --set time.duration=500 --samples 16";
  const fs::path png = dir.path() / "figs" / "b.png", pdf = dir.path() / "b.pdf";
  const ProgramResult r = runSpp(args + " -o " + png.string() + " --size 640x512");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out, runSpp(args).out) << "the JSON as without a figure";
  EXPECT_NE(r.err.find("; wrote " + png.string()), std::string::npos) << r.err;
  Image image;
  ASSERT_TRUE(readPng(png.string(), image));
  EXPECT_EQ(image.width, 640);
  EXPECT_EQ(image.height, 512);
  // Both basins' colours (frame::curveColor's first two) are on it.
  auto has = [&](int r0, int g0, int b0) {
    for (std::size_t i = 0; i + 3 < image.rgba.size(); i += 4)
      if (image.rgba[i] == r0 && image.rgba[i + 1] == g0 && image.rgba[i + 2] == b0) return true;
    return false;
  };
  EXPECT_TRUE(has(0x00, 0x72, 0xb2));
  EXPECT_TRUE(has(0xd5, 0x5e, 0x00));
  ASSERT_EQ(runSpp(args + " -o " + pdf.string()).exitCode, 0);
  EXPECT_EQ(readFile(pdf).rfind("%PDF", 0), 0u);
  const ProgramResult bad = runSpp(args + " -o " + (dir.path() / "b.jpg").string());
  EXPECT_EQ(bad.exitCode, 2) << bad.err;
  EXPECT_EQ(bad.out, "") << "refused before the runs";
}

}  // namespace
}  // namespace spp::test
