#include "frame/bifurcation_diagram.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "frame/phase_portrait.h"
#include "support/frame_shapes.h"

namespace spp::frame {
namespace {

using test::shapesOf;

// A branch stable for p < 0.5 (measure 1) and unstable beyond (measure 2),
// so that a line's points say which part it draws: the stable one low in
// the plot, the unstable one high.
BifurcationDiagram halfStable() {
  BifurcationDiagram d;
  d.paramSymbol = "g";
  d.xLabel = "g";
  d.yLabel = "|v|";
  DiagramBranch b;
  for (int i = 0; i <= 20; ++i) {
    const double p = 0.05 * i;
    b.samples.push_back({p, p < 0.5 ? 1.0 : 2.0, p < 0.5});
  }
  d.branches = {b};
  d.special = {{"hopf", 0.5, 1.5}, {"fold", 0.9, 2.0}};
  return d;
}

Frame described(const BifurcationDiagram& d) {
  Frame f;
  f.width = 800;
  f.height = 640;
  describeBifurcationDiagram(d, {0, 0, 800, 640}, Typesetting{2.0}, f);
  return f;
}

TEST(BifurcationDiagram, UnstablePartsDashedStableOnesSolid) {
  const Frame f = described(halfStable());
  ASSERT_FALSE(f.views.empty());
  const View& plot = f.views.front();
  const double mid = 0.5 * plot.camera.viewport.height;  // measure 1.5: between the parts
  int solid = 0, dashed = 0;
  for (const Polyline* l : shapesOf<Polyline>(plot)) {
    ASSERT_GE(l->points.size(), 2u);
    // Every point but the one shared with the other part lies on its own side.
    int low = 0, high = 0;
    for (const Vec2& q : l->points) (q.y() < mid ? low : high)++;
    if (l->dashPx.empty()) {
      ++solid;
      EXPECT_GT(low, high) << "a solid line over the unstable part";
    } else {
      ++dashed;
      EXPECT_GT(high, low) << "a dashed line over the stable part";
      EXPECT_EQ(l->dashPx.size(), 2u);
    }
  }
  EXPECT_EQ(solid, 1);
  EXPECT_EQ(dashed, 1);
}

TEST(BifurcationDiagram, EverySpecialPointIsMarkedAndNamedInTheLegend) {
  const BifurcationDiagram d = halfStable();
  const Frame f = described(d);
  auto labelled = [&](const std::string& text) {
    return std::any_of(f.labels.begin(), f.labels.end(),
                       [&](const Label& l) { return l.text == text; });
  };
  EXPECT_TRUE(labelled("Hopf, g = 0.5"));
  EXPECT_TRUE(labelled("fold, g = 0.9"));
  EXPECT_TRUE(labelled("stable"));
  EXPECT_TRUE(labelled("unstable"));
  // A marker of each type on the plot and another in the legend.
  for (const BifurcationPoint& p : d.special) {
    int seen = 0;
    for (const View& v : f.views) {
      for (const Marker* m : shapesOf<Marker>(v)) seen += m->kind == specialPointMarker(p.type);
    }
    EXPECT_EQ(seen, 2) << p.type;
  }
  EXPECT_NE(specialPointMarker("hopf"), specialPointMarker("fold"));
}

TEST(BifurcationDiagram, LegendNamesOnlyTheStabilityDrawn) {
  BifurcationDiagram d = halfStable();
  for (BranchSample& s : d.branches[0].samples) s.stable = true;
  const Frame f = described(d);
  const bool unstable = std::any_of(f.labels.begin(), f.labels.end(),
                                    [](const Label& l) { return l.text == "unstable"; });
  EXPECT_FALSE(unstable);
}

TEST(BifurcationDiagram, LabelledBranchesAreNamedInTheirColours) {
  BifurcationDiagram d = halfStable();
  d.branches.push_back(d.branches[0]);
  for (BranchSample& s : d.branches[1].samples) s.measure += 1.0;
  d.branches[0].label = "zigzag-1";
  d.branches[1].label = "zigzag-2";
  const Frame f = described(d);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto label = std::find_if(f.labels.begin(), f.labels.end(),
                                    [&](const Label& l) { return l.text == d.branches[i].label; });
    ASSERT_NE(label, f.labels.end()) << d.branches[i].label;
    // Its sample: a solid line in the branch's colour, left of the words.
    bool sample = false;
    for (const View& v : f.views) {
      for (const Polyline* l : shapesOf<Polyline>(v)) {
        sample |= l->dashPx.empty() && l->colors.size() == 1 && l->colors[0] == curveColor(i) &&
                  l->points.size() == 2 &&
                  std::abs(l->points[0].y() - l->points[1].y()) < 1e-9;
      }
    }
    EXPECT_TRUE(sample) << d.branches[i].label;
  }
  // Unlabelled, no entry: the one-branch diagrams keep their legend.
  const Frame one = described(halfStable());
  EXPECT_EQ(std::count_if(one.labels.begin(), one.labels.end(),
                          [](const Label& l) { return l.text.starts_with("zigzag"); }),
            0);
}

}  // namespace
}  // namespace spp::frame
