#include "frame/phase_diagram.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/frame_shapes.h"

namespace spp::frame {
namespace {

using test::shapesOf;

// A legend's sample is drawn with its line's own dash and width: the dotted
// h* of Fig 6 must not read as the solid h_H.
TEST(PhaseDiagram, LegendSamplesCarryTheirLinesDash) {
  PhaseDiagram d;
  d.x0 = 0;
  d.x1 = 4;
  d.y0 = 0;
  d.y1 = 3;
  const Color solidColor = Color::rgb(0x112233), dottedColor = Color::rgb(0x445566);
  DiagramLine solid{.points = {{0.5, 0.5}, {3.5, 2.5}},
                    .color = solidColor,
                    .widthPt = 3,
                    .label = "h_H",
                    .name = "h_H",
                    .dotted = false,
                    .segments = false};
  DiagramLine dotted{.points = {{0.5, 2.5}, {3.5, 0.5}},
                     .color = dottedColor,
                     .widthPt = 3,
                     .label = "h*",
                     .name = "h*",
                     .dotted = true,
                     .segments = false};
  d.lines = {solid, dotted};
  Frame f;
  f.width = 800;
  f.height = 600;
  describePhaseDiagram(d, {0, 0, 800, 600}, Typesetting{2.0}, f);
  int solidSeen = 0, dottedSeen = 0;
  for (const View& v : f.views) {
    for (const Polyline* p : shapesOf<Polyline>(v)) {
      if (p->colors.size() != 1) continue;
      if (p->colors[0] == solidColor) {
        ++solidSeen;
        EXPECT_TRUE(p->dashPx.empty());
      }
      if (p->colors[0] == dottedColor) {
        ++dottedSeen;
        EXPECT_FALSE(p->dashPx.empty()) << "a dotted line's sample is dotted too";
        EXPECT_EQ(p->widthPx, 3.0 * kScreenPixelsPerPoint);
      }
    }
  }
  EXPECT_EQ(solidSeen, 2) << "the line and its legend sample";
  EXPECT_EQ(dottedSeen, 2);
}

// A line drawn in two pieces under one name (zigzag-2's torus lines, one on
// each side of its band) is one legend entry; another name in the same
// colour, or the same name in another colour, is an entry of its own.
TEST(PhaseDiagram, LinesOfOneNameAndStyleShareOneLegendEntry) {
  const Color green = Color::rgb(0x009e73), orange = Color::rgb(0xd55e00);
  auto lineOf = [](double y, Color c, const std::string& label) {
    return DiagramLine{.points = {{0.5, y}, {3.5, y + 0.5}},
                       .color = c,
                       .widthPt = 1,
                       .label = label,
                       .name = "torus",
                       .dotted = false,
                       .segments = false};
  };
  // The polylines of colour c in the figure: the lines and their samples.
  auto drawn = [](const std::vector<DiagramLine>& lines, Color c) {
    PhaseDiagram d;
    d.x0 = 0;
    d.x1 = 4;
    d.y0 = 0;
    d.y1 = 3;
    d.lines = lines;
    Frame f;
    f.width = 800;
    f.height = 600;
    describePhaseDiagram(d, {0, 0, 800, 600}, Typesetting{2.0}, f);
    int n = 0;
    for (const View& v : f.views) {
      for (const Polyline* p : shapesOf<Polyline>(v))
        n += p->colors.size() == 1 && p->colors[0] == c;
    }
    return n;
  };
  const std::string torus = "zigzag-2 torus (continuation)";
  EXPECT_EQ(drawn({lineOf(1.0, green, torus), lineOf(2.0, green, torus)}, green), 3)
      << "two lines, one sample";
  EXPECT_EQ(drawn({lineOf(1.0, green, torus), lineOf(2.0, green, "zigzag-2 fold")}, green), 4);
  EXPECT_EQ(drawn({lineOf(1.0, green, torus), lineOf(2.0, orange, torus)}, orange), 2);
}

}  // namespace
}  // namespace spp::frame
