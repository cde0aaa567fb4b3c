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

}  // namespace
}  // namespace spp::test
