#include "pipeline/computed_lines.h"

#include <gtest/gtest.h>

#include <string>

#include "pipeline/diagram_figure.h"
#include "pipeline/reduced_lines.h"
#include "scene/sweep.h"

namespace spp::pipeline {
namespace {

scene::Sweep sweepOf(const std::string& base, const std::string& rest) {
  return scene::parseSweep("base = \"" + base + "\"\n[sweep]\n" + rest,
                           std::string(SPP_SOURCE_DIR) + "/scenes/paper/test.toml");
}

// Gamma 3, g 0.2 and 0.3 (kappa 0.75): the saddle-homoclinic line between.
const std::string kColumn =
    "x = { key = \"model.gamma\", from = 3.0, to = 3.0, steps = 1 }\n"
    "y = { key = \"model.g\", from = 0.2, to = 0.3, steps = 2 }\n";

TEST(ComputedLines, NoneUnlessTheSweepAsks) {
  EXPECT_TRUE(
      computedLines(sweepOf("../gravity/circular_drift_kappa075.toml", kColumn), 1).empty());
}

// The paper's styles: the saddle-homoclinic line thin solid (Fig 1), the
// circular / zigzag-1 line thin dotted (Fig 6), thinner than the analytic
// lines; each in the legend and named as in the sweep file.
TEST(ComputedLines, ThinSolidAndThinDottedWithLegendEntries) {
  const scene::Sweep sweep =
      sweepOf("../gravity/circular_drift_kappa075.toml",
              kColumn + "[diagram]\nlines = [\"saddle-homoclinic\", \"circular-zigzag1\"]\n");
  const std::vector<frame::DiagramLine> lines = computedLines(sweep, 2);
  ASSERT_EQ(lines.size(), 2u);
  const double analyticWidth = analyticLines(sweep).at(0).widthPt;
  EXPECT_EQ(lines[0].name, "saddle-homoclinic");
  EXPECT_FALSE(lines[0].dotted);
  EXPECT_EQ(lines[1].name, "circular-zigzag1");
  EXPECT_TRUE(lines[1].dotted);
  for (const frame::DiagramLine& l : lines) {
    EXPECT_LT(l.widthPt, analyticWidth) << l.name;
    EXPECT_FALSE(l.label.empty()) << l.name;
    ASSERT_EQ(l.points.size(), 1u) << l.name;
  }
  const ComputedLine direct = saddleHomoclinicLine(sweep, 1);
  EXPECT_EQ(lines[0].points[0], direct.points[0]);
  // Under gravity there is no circular motion near g = 0.25: no point.
  EXPECT_TRUE(std::isnan(lines[1].points[0].y()));
}

}  // namespace
}  // namespace spp::pipeline
