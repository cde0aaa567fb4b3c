#include "frame/basins_figure.h"

#include <gtest/gtest.h>

#include <regex>

#include "frame/phase_portrait.h"
#include "support/frame_shapes.h"

namespace spp::frame {
namespace {

using test::shapesOf;

// 64 states: 40, 17 and 6 in three basins, one failed run.
BasinsFigure threeBasins() {
  BasinsFigure f;
  f.title = "basins";
  f.samples = 64;
  const int counts[] = {40, 17, 6};
  const char* names[] = {"zigzag-1", "zigzag-2", "circular"};
  for (int g = 0; g < 3; ++g) {
    BasinGroup group{names[g], {}};
    // Some outside [0, 2 pi) x [0, pi): folded onto the plot.
    for (int i = 0; i < counts[g]; ++i) group.starts.emplace_back(0.3 * i - 1.0, 0.05 * i + g);
    f.groups.push_back(group);
  }
  f.failed = {{1.0, 1.0}};
  return f;
}

TEST(BasinsFigure, TheLegendsSharesSumToTheSamples) {
  const BasinsFigure f = threeBasins();
  const std::vector<std::string> texts = basinLegendTexts(f);
  ASSERT_EQ(texts.size(), 4u);
  EXPECT_EQ(texts[0], "zigzag-1: 62.5 % (40 of 64)");
  EXPECT_EQ(texts[3], "failed numerically: 1.56 % (1 of 64)");
  const std::regex share(R"(: ([0-9.]+) % \(([0-9]+) of 64\)$)");
  long sum = 0;
  double percent = 0;
  for (const std::string& t : texts) {
    std::smatch m;
    ASSERT_TRUE(std::regex_search(t, m, share)) << t;
    sum += std::stol(m[2]);
    percent += std::stod(m[1]);
  }
  EXPECT_EQ(sum, 64);
  EXPECT_NEAR(percent, 100.0, 0.05);
}

TEST(BasinsFigure, DrawsAMarkerAStateInItsBasinsColourOnThePlot) {
  const BasinsFigure f = threeBasins();
  Frame out;
  out.width = 800;
  out.height = 640;
  describeBasinsFigure(f, {0, 0, 800, 640}, Typesetting{2.0}, out);
  std::vector<int> byColor(3, 0);
  int failed = 0, total = 0;
  for (const View& v : out.views) {
    if (v.camera.pixelsPerUnit == 1) continue;  // the pixel view: ticks, the legend's samples
    for (const Marker* m : shapesOf<Marker>(v)) {
      ++total;
      EXPECT_GE(m->center.x(), 0.0);
      EXPECT_LT(m->center.x(), 2 * 3.141592653589793);
      EXPECT_GE(m->center.y(), 0.0);
      EXPECT_LT(m->center.y(), 3.141592653589793);
      for (int g = 0; g < 3; ++g)
        byColor[static_cast<std::size_t>(g)] += m->color == curveColor(static_cast<std::size_t>(g));
      failed += m->kind == Marker::Kind::kCross;
    }
  }
  EXPECT_EQ(total, 64);
  EXPECT_EQ(byColor, (std::vector<int>{40, 17, 6}));
  EXPECT_EQ(failed, 1);
  int legendTexts = 0;
  for (const Label& l : out.labels)
    for (const std::string& t : basinLegendTexts(f)) legendTexts += l.text == t;
  EXPECT_EQ(legendTexts, 4) << "every share in the legend";
}

}  // namespace
}  // namespace spp::frame
