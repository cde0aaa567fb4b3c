#include <gtest/gtest.h>

#include <string>

#include "scene/input_error.h"
#include "scene/overrides.h"
#include "scene/sweep.h"

namespace spp::scene {
namespace {

const std::string kPath = std::string(SPP_SOURCE_DIR) + "/scenes/paper/test.toml";
const std::string kPlane =
    "base = \"../gravity/zigzag1.toml\"\n[sweep]\n"
    "x = { key = \"model.gamma\", from = 2.0, to = 3.0, steps = 2 }\n"
    "y = { key = \"model.g\", from = 0.0, to = 1.0, steps = 2 }\n";

TEST(SweepDiagram, NoComputedLinesUnlessAskedFor) {
  EXPECT_TRUE(parseSweep(kPlane, kPath).lines.empty());
  EXPECT_TRUE(parseSweep(kPlane + "[diagram]\nlines = []\n", kPath).lines.empty());
}

TEST(SweepDiagram, LinesInTheFilesOrder) {
  const Sweep s = parseSweep(
      kPlane + "[diagram]\nlines = [\"circular-zigzag1\", \"saddle-homoclinic\"]\n", kPath);
  EXPECT_EQ(s.lines, (std::vector<ReducedLine>{ReducedLine::kCircularZigzag1,
                                               ReducedLine::kSaddleHomoclinic}));
}

TEST(SweepDiagram, LinesCanBeSetFromTheCommandLine) {
  const Sweep s =
      parseSweep(kPlane, kPath, {parseOverride("diagram.lines=[\"saddle-homoclinic\"]")});
  EXPECT_EQ(s.lines, std::vector<ReducedLine>{ReducedLine::kSaddleHomoclinic});
}

TEST(SweepDiagram, AnUnknownLineIsNamedWithTheNearestName) {
  try {
    parseSweep(kPlane + "[diagram]\nlines = [\"saddle-homoclinc\"]\n", kPath);
    FAIL() << "accepted an unknown line";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "diagram.lines[0]");
    EXPECT_EQ(e.where().line, 6);
    EXPECT_NE(e.message().find("did you mean \"saddle-homoclinic\"?"), std::string::npos)
        << e.message();
  }
}

}  // namespace
}  // namespace spp::scene
