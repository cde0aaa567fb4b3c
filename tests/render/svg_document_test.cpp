#include "render/svg_document.h"

#include <gtest/gtest.h>

#include <regex>

namespace spp::render {
namespace {

using frame::Color;

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

std::vector<double> attributes(const std::string& text, const std::string& name) {
  std::vector<double> out;
  const std::regex re(" " + name + "=\"([-0-9.]+)\"");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator();
       ++it) {
    out.push_back(std::stod((*it)[1]));
  }
  return out;
}

frame::Frame labelled() {
  frame::Frame f;
  f.width = 640;
  f.height = 400;
  frame::View a, b;
  a.camera.viewport = {10, 10, 300, 300};
  b.camera.viewport = {320, 10, 300, 300};
  a.shapes.emplace_back(frame::Ellipse{{0, 0}, 1, 0.5, 0, Color::rgb(0x56b4e9), Color{}, 0});
  f.views = {a, b};
  f.labels.push_back({"$h_H$ = |b|(\u03b3 \u2212 \u03b3$_c$) & more",
                      {100, 50},
                      20,
                      Color::rgb(0x222222),
                      frame::Anchor::kLeft});
  frame::Label long_{
      std::string(200, 'x'), {20, 380}, 15, Color::rgb(0x666666), frame::Anchor::kLeft};
  long_.maxWidthPx = 200;
  f.labels.push_back(long_);
  f.labels.push_back({"t = 1.00", {600, 30}, 18, Color::rgb(0x222222), frame::Anchor::kRight});
  return f;
}

TEST(SvgDocument, TextIsTextSetInTheRunsTheRendererSets) {
  GlyphAtlas atlas(defaultFontPath());
  const frame::Frame f = labelled();
  const std::string svg = svgDocument(f, atlas);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("width=\"640\" height=\"400\" viewBox=\"0 0 640 400\""), std::string::npos);
  EXPECT_EQ(count(svg, "<text"), 3) << "one text element a label";
  EXPECT_EQ(count(svg, "<clipPath"), 2) << "one clip a view";
  EXPECT_NE(svg.find("font-family=\"DejaVu Sans\""), std::string::npos);
  EXPECT_NE(svg.find("&amp; more"), std::string::npos) << "escaped";
  EXPECT_EQ(svg.find("$"), std::string::npos) << "the markup is set, not printed";
  EXPECT_NE(svg.find("\u2026</tspan>"), std::string::npos) << "the long label ends in an ellipsis";

  // The first label: h, H as a subscript, " = |b|(γ − γ", c as a subscript, ") & more".
  const std::size_t first = svg.find("<text"), end = svg.find("</text>", first);
  const std::string text = svg.substr(first, end - first);
  EXPECT_EQ(count(text, "<tspan"), 5);
  const std::vector<double> sizes = attributes(text, "font-size");
  const std::vector<double> ys = attributes(text, "y");
  const std::vector<double> xs = attributes(text, "x");
  ASSERT_EQ(sizes.size(), 5u);
  EXPECT_EQ(sizes[0], 20);
  EXPECT_EQ(sizes[1], 14) << "0.7 of the size";
  EXPECT_GT(ys[1], ys[0]) << "a subscript sits lower (y down)";
  EXPECT_EQ(ys[2], ys[0]);
  EXPECT_EQ(xs[0], 100);
  for (std::size_t i = 1; i < xs.size(); ++i) EXPECT_GT(xs[i], xs[i - 1]);

  // The right-anchored label ends at its position: where the renderer puts it.
  const std::vector<LabelRun> runs = labelRuns(atlas, f.labels[2]);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_NEAR(runs[0].x + labelWidth(atlas, "t = 1.00", 18), 600, 1.0);
  EXPECT_NE(svg.find("x=\"" + std::to_string(static_cast<int>(runs[0].x)) + "\""),
            std::string::npos);
}

TEST(SvgDocument, TheSameFrameGivesTheSameDocument) {
  GlyphAtlas atlas(defaultFontPath());
  EXPECT_EQ(svgDocument(labelled(), atlas), svgDocument(labelled(), atlas));
  frame::Frame other = labelled();
  other.labels[0].text = "something else";
  EXPECT_NE(svgDocument(other, atlas), svgDocument(labelled(), atlas));
}

}  // namespace
}  // namespace spp::render
