#include <gtest/gtest.h>

#include <string>
#include <vector>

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

// [[diagram.follow]]: a line of special points computed by continuation.
const std::string kTorus =
    "[[diagram.follow]]\npoint = \"torus\"\nof = \"zigzag-1\"\nat = [2.5, 0.8]\ntoward = 0.2\n";

TEST(SweepDiagram, AFollowedLineIsReadWithItsStartAndDefaultLabel) {
  const Sweep s = parseSweep(kPlane + kTorus, kPath);
  ASSERT_EQ(s.follow.size(), 1u);
  const FollowedLine& f = s.follow[0];
  EXPECT_EQ(f.point, FollowedPoint::kTorus);
  EXPECT_EQ(f.of, analysis::Motion::kZigzag1);
  EXPECT_EQ(f.x, 2.5);
  EXPECT_EQ(f.y, 0.8);
  EXPECT_EQ(f.toward, 0.2);
  EXPECT_EQ(f.label, "zigzag-1 torus (continuation)");
  EXPECT_EQ(f.keyOf, "diagram.follow[0].of");
  EXPECT_EQ(f.whereOf.line, 7);
  const Sweep labelled = parseSweep(kPlane + kTorus + "label = \"zigzag-1 unstable\"\n", kPath);
  EXPECT_EQ(labelled.follow[0].label, "zigzag-1 unstable");
}

// Each mistake is one error at its key, as any other key's.
TEST(SweepDiagram, AFollowedLineOffTheDiagramOrMisnamedIsRefusedAtItsKey) {
  struct Case {
    std::string text, key, words;
  };
  const std::string head = "[[diagram.follow]]\npoint = \"torus\"\nof = \"zigzag-1\"\n";
  const std::vector<Case> cases = {
      {"[[diagram.follow]]\npoint = \"tours\"\nof = \"zigzag-1\"\nat = [2.5, 0.8]\ntoward = 0.2\n",
       "diagram.follow[0].point", "expected"},
      {"[[diagram.follow]]\npoint = \"torus\"\nof = \"zigzag1\"\nat = [2.5, 0.8]\ntoward = 0.2\n",
       "diagram.follow[0].of", "expected"},
      {head + "at = [4.5, 0.8]\ntoward = 0.2\n", "diagram.follow[0].at",
       "must lie on the diagram"},
      {head + "at = [2.5, 0.8]\ntoward = 0.8\n", "diagram.follow[0].toward",
       "must be another value"},
      {head + "at = [2.5, 0.8]\ntoward = 1.5\n", "diagram.follow[0].toward",
       "must be another value"},
      {head + "at = [2.5, 0.8]\n", "diagram.follow[0].toward", "required key is missing"},
      {head + "toward = 0.2\n", "diagram.follow[0].at", "required key is missing"},
      {head + "at = [2.5, 0.8]\ntoward = 0.2\nlabl = \"x\"\n", "diagram.follow[0].labl", ""},
  };
  for (const Case& c : cases) {
    try {
      parseSweep(kPlane + c.text, kPath);
      ADD_FAILURE() << "accepted:\n" << c.text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), c.key) << c.text;
      EXPECT_GT(e.where().line, 4) << c.text;
      EXPECT_NE(e.message().find(c.words), std::string::npos) << e.message();
    }
  }
}

TEST(SweepDiagram, AFollowedLineNeedsTwoAxesAndTheFullEquations) {
  const std::string scan =
      "base = \"../gravity/zigzag1.toml\"\n[sweep]\n"
      "x = { key = \"model.g\", from = 0.5, to = 1.0, steps = 3 }\n";
  EXPECT_THROW(parseSweep(scan + kTorus, kPath), InputError);
  try {
    std::string reduced = kPlane;
    reduced.replace(reduced.find("../gravity/zigzag1.toml"), 23, "fig10c_reduced_g0245132.toml");
    parseSweep(reduced + kTorus, kPath);
    FAIL() << "a reduced base accepted";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("full equations"), std::string::npos) << e.message();
  }
}

}  // namespace
}  // namespace spp::scene
