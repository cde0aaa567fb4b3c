#include <gtest/gtest.h>

#include <string>

#include "support/run_program.h"

namespace spp::test {
namespace {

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

}  // namespace
}  // namespace spp::test
