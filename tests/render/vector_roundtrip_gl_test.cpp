// The vector writer against the renderer: the same frame description, drawn
// both ways, is the same picture. Needs a GL context (label "gl"), xmllint
// (libxml2-utils) to parse the SVG, rsvg-convert (librsvg2-bin) and pdftoppm
// (poppler-utils) to draw the SVG and the PDF back; scripts/setup.sh
// installs them for the tests.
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
#include "frame/shapes.h"
#include "render/vector_figure.h"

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
  // A fading trail and a dotted line over a bend.
  frame::Polyline trail;
  for (int i = 0; i <= 600; ++i) {
    const double s = i / 600.0;
    trail.points.push_back({-3.4 + 6 * s, -1.5 + std::cos(9 * s)});
    trail.colors.push_back(Color::rgb(0xcc79a7, static_cast<float>(0.9 * s)));
  }
  trail.widthPx = 3;
  view.shapes.emplace_back(trail);
  view.shapes.emplace_back(
      frame::dottedLine({{-3.5, 3.2}, {0, 0.5}, {4.5, 3.0}}, Color::rgb(0x333333), 1.5, 5.5));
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
          ("spp-vector-" + std::to_string(::getpid()) + "-" + name))
      .string();
}

// The frame written as `format` and drawn back at 72 dpi by `draw` (a pixel a point).
output::Image drawnBack(const frame::Frame& f, GlyphAtlas& atlas, VectorFormat format,
                        const std::string& extension, const std::string& draw) {
  const std::string path = temporaryPath("shapes" + extension), back = temporaryPath("back.png");
  {
    std::ofstream out(path, std::ios::binary);
    out << vectorFigure(f, {.format = format}, atlas);
  }
  if (format == VectorFormat::kSvg) {
    EXPECT_EQ(std::system(("xmllint --noout " + path).c_str()), 0) << "well-formed XML";
  }
  EXPECT_EQ(std::system((draw + " " + path + " " + back).c_str()), 0) << draw;
  const output::Image drawn = output::readPng(back);
  std::filesystem::remove(path);
  std::filesystem::remove(back);
  return drawn;
}

struct RoundTrip {
  VectorFormat format;
  const char* extension;
  const char* draw;  // a command that takes the document and the PNG to write
  double fraction, rms;  // the most the drawing may differ from the PNG, beyond 128 levels
};

class VectorRoundTripGl : public testing::TestWithParam<RoundTrip> {};

TEST_P(VectorRoundTripGl, TheDocumentDrawsTheSamePictureAsThePng) {
  const frame::Frame f = shapesFrame();
  Renderer renderer(f.width, f.height, Antialias::kAnalytic);
  const output::Image png = output::fromBottomUp(renderer.draw(f), f.width, f.height);
  const output::Image drawn =
      drawnBack(f, renderer.atlas(), GetParam().format, GetParam().extension, GetParam().draw);

  // Looser than the golden tests, for the edges: two rasterisers put an
  // antialiased edge's pixels up to half their contrast apart (the
  // viewer's coverage against the renderer's one-pixel feather), so a pixel
  // counts as different beyond 128 levels; what the golden thresholds
  // measure is printed beside it.
  const compare::Comparison c = compare::compareImages(png, drawn, 128);
  std::printf("%s against png: %s; beyond 16: %s\n", GetParam().extension, c.summary().c_str(),
              compare::compareImages(png, drawn, 16).summary().c_str());
  EXPECT_TRUE(c.sameSize) << c.summary();
  EXPECT_LE(c.fraction, GetParam().fraction) << c.summary();
  EXPECT_LE(c.rms, GetParam().rms) << c.summary();

  // A shape moved by 3 pixels is a different picture by the same measure.
  frame::Frame moved = f;
  std::get<frame::Ellipse>(moved.views[0].shapes[1]).center.x() += 3.0 / 40.0;
  const output::Image other = output::fromBottomUp(renderer.draw(moved), f.width, f.height);
  const compare::Comparison d = compare::compareImages(other, drawn, 128);
  std::printf("%s against a png with the body 3 px off: %s\n", GetParam().extension,
              d.summary().c_str());
  EXPECT_TRUE(d.fraction > GetParam().fraction || d.rms > GetParam().rms) << d.summary();
}

// Measured on this frame (480x320): the SVG through rsvg-convert, no pixel
// beyond 128 levels (largest 98), rms 1.84; the PDF through pdftoppm, none
// (largest 117), rms 3.0 (poppler snaps thin strokes to the pixel grid). The
// body 3 px off: 0.26 % beyond 128, rms 8.6 and 9.0.
INSTANTIATE_TEST_SUITE_P(
    Formats, VectorRoundTripGl,
    testing::Values(RoundTrip{VectorFormat::kSvg, ".svg",
                              "sh -c 'rsvg-convert --dpi-x 72 --dpi-y 72 -o \"$1\" \"$0\"'",
                              5e-4, 3.0},
                    RoundTrip{VectorFormat::kPdf, ".pdf",
                              "sh -c 'pdftoppm -r 72 -png -singlefile \"$0\" \"${1%.png}\"'",
                              5e-4, 4.0}),
    [](const testing::TestParamInfo<RoundTrip>& p) { return std::string(p.param.extension + 1); });

}  // namespace
}  // namespace spp::render
