// The SVG writer against the renderer: the same frame description, drawn
// both ways, is the same picture. Needs a GL context (label "gl"), xmllint
// (libxml2-utils) to parse the document and rsvg-convert (librsvg2-bin) to
// draw it; scripts/setup.sh installs both for the tests.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "compare/image_compare.h"
#include "output/image.h"
#include "output/png_reader.h"
#include "render/renderer.h"
#include "render/svg_document.h"

namespace spp::render {
namespace {

using frame::Color;
using frame::Marker;
using frame::Vec2;

// Every kind of shape, opaque and translucent, and a view clipping what
// crosses its edge; no text (its rasterisers differ by design: the PNG's
// glyphs are hinted to the pixel grid, the SVG's are not).
frame::Frame shapesFrame() {
  frame::Frame f;
  f.width = 480;
  f.height = 320;
  frame::View view;
  view.camera.pixelsPerUnit = 40;
  view.camera.viewport = {20, 20, 300, 280};
  view.camera.center = {0.5, 0};
  view.shapes.emplace_back(frame::Box{{-3, -3}, {-1, 3}, Color::rgb(0xe3e3e3)});
  view.shapes.emplace_back(frame::Ellipse{
      {0, 0}, 1.6, 0.8, 0.5, Color::rgb(0x56b4e9, 0.85f), Color::rgb(0x0072b2), 2.0});
  view.shapes.emplace_back(
      frame::Arrow{{0, 0}, {2.5, 1.5}, Color::rgb(0xd55e00), 3, 14, 11, false});
  view.shapes.emplace_back(
      frame::Arrow{{-2.5, -2.5}, {1.0, -2.5}, Color::rgb(0x555555, 0.6f), 2, 10, 8, true});
  frame::Polyline line;
  for (int i = 0; i <= 80; ++i) line.points.push_back({-3.5 + 0.1 * i, 2.5 * std::sin(0.3 * i)});
  line.colors = {Color::rgb(0x009e73)};
  line.widthPx = 2.5;
  view.shapes.emplace_back(line);
  f.views.push_back(view);
  frame::View marks;
  marks.camera.pixelsPerUnit = 1;
  marks.camera.viewport = {330, 0, 150, 320};
  marks.camera.center = {405, -160};
  int row = 0;
  for (const Marker::Kind kind :
       {Marker::Kind::kFilledSquare, Marker::Kind::kOpenCircle, Marker::Kind::kCross,
        Marker::Kind::kFilledCircle, Marker::Kind::kOpenSquare, Marker::Kind::kDiamond,
        Marker::Kind::kTriangleUp, Marker::Kind::kTriangleDown}) {
    marks.shapes.emplace_back(Marker{{405, -25.0 - 36 * row++}, kind, 18, Color::rgb(0x222222), 2});
  }
  f.views.push_back(marks);
  return f;
}

std::string temporaryPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("spp-svg-" + std::to_string(::getpid()) + "-" + name))
      .string();
}

TEST(SvgRoundTripGl, TheSvgParsesAndDrawsTheSamePictureAsThePng) {
  const frame::Frame f = shapesFrame();
  Renderer renderer(f.width, f.height, Antialias::kAnalytic);
  const output::Image png = output::fromBottomUp(renderer.draw(f), f.width, f.height);

  const std::string svg = temporaryPath("shapes.svg"), back = temporaryPath("shapes.png");
  {
    std::ofstream out(svg);
    out << svgDocument(f, renderer.atlas());
  }
  ASSERT_EQ(std::system(("xmllint --noout " + svg).c_str()), 0) << "well-formed XML";
  ASSERT_EQ(std::system(("rsvg-convert -o " + back + " " + svg).c_str()), 0);
  const output::Image drawn = output::readPng(back);
  std::filesystem::remove(svg);
  std::filesystem::remove(back);

  // Looser than the golden tests, for the edges: two rasterisers put an
  // antialiased edge's pixels up to half their contrast apart (cairo's
  // coverage against the renderer's one-pixel feather), so a pixel counts as
  // different beyond 128 levels. Measured here: 0.009 % of the pixels beyond
  // that (mitre tips), rms 1.8; with the body moved by 3 pixels, 0.28 % and
  // rms 8.8.
  const compare::Comparison c = compare::compareImages(png, drawn, 128);
  std::printf("svg against png: %s\n", c.summary().c_str());
  EXPECT_TRUE(c.sameSize);
  EXPECT_LE(c.fraction, 5e-4) << c.summary();
  EXPECT_LE(c.rms, 3.0) << c.summary();

  // A shape moved by 3 pixels is a different picture by the same measure.
  frame::Frame moved = f;
  std::get<frame::Ellipse>(moved.views[0].shapes[1]).center.x() += 3.0 / 40.0;
  const output::Image other = output::fromBottomUp(renderer.draw(moved), f.width, f.height);
  const compare::Comparison d = compare::compareImages(other, drawn, 128);
  std::printf("svg against a png with the body 3 px off: %s\n", d.summary().c_str());
  EXPECT_TRUE(d.fraction > 5e-4 || d.rms > 3.0) << d.summary();
}

}  // namespace
}  // namespace spp::render
