// Tests that need a GL context (OSMesa, llvmpipe): CTest label "gl".
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <set>

#include "render/render_error.h"
#include "render/renderer.h"
#include "render/shader_program.h"
#include "support/png_io.h"

namespace spp::render {
namespace {

using frame::Color;
using frame::Vec2;

frame::Frame sampleFrame(int width, int height) {
  frame::Frame f;
  f.width = width;
  f.height = height;
  frame::View view;
  view.camera.center = {0, 0};
  view.camera.pixelsPerUnit = height / 6.0;
  view.camera.viewport = {0, 0, static_cast<double>(width), static_cast<double>(height)};
  frame::Polyline trail;
  for (int i = 0; i <= 60; ++i) {
    const double t = i / 60.0;
    trail.points.push_back({-3.0 + 3.0 * t, -1.5 * std::sin(4 * t)});
    trail.colors.push_back(Color::rgb(0x0072b2, static_cast<float>(0.9 * t)));
  }
  trail.widthPx = 3;
  view.shapes.emplace_back(trail);
  view.shapes.emplace_back(frame::Ellipse{
      {0, 0}, 1.2, 0.6, 0.5, Color::rgb(0x56b4e9, 0.85f), Color::rgb(0x0072b2), 2.0});
  view.shapes.emplace_back(
      frame::Arrow{{0, 0}, {2.0, 1.0}, Color::rgb(0xd55e00), 3, 14, 11, false});
  view.shapes.emplace_back(
      frame::Arrow{{-2.5, 2.3}, {-0.5, 2.3}, Color::rgb(0x555555), 2, 10, 8, true});
  f.views.push_back(view);
  f.labels.push_back({"\u03c6, \u03c8, \u03b3 = 3, \u03ba = 0.2",
                      {10, 24},
                      18,
                      Color::rgb(0x222222),
                      frame::Anchor::kLeft});
  return f;
}

TEST(RendererGl, BackgroundIsOpaqueWhiteAndEveryPixelOpaque) {
  Renderer r(320, 240, render::Antialias::kAnalytic);
  const test::Image image = test::fromBottomUp(r.draw(sampleFrame(320, 240)), 320, 240);
  const std::uint8_t* corner = image.at(319, 239);
  EXPECT_EQ(corner[0], 255);
  EXPECT_EQ(corner[1], 255);
  EXPECT_EQ(corner[2], 255);
  for (std::size_t i = 3; i < image.rgba.size(); i += 4)
    ASSERT_EQ(image.rgba[i], 255) << "pixel " << i / 4;
  // Inside the body, clear of the arrow: its fill colour (alpha 0.85) over white.
  const std::uint8_t* centre = image.at(142, 130);
  EXPECT_NEAR(centre[2], 0.85 * 0xe9 + 0.15 * 255, 2);
}

TEST(RendererGl, ACircleStaysRoundInAWideImage) {
  for (auto [w, h] : {std::pair{400, 200}, std::pair{200, 400}, std::pair{1000, 300}}) {
    frame::Frame f;
    f.width = w;
    f.height = h;
    frame::View view;
    view.camera.pixelsPerUnit = std::min(w, h) / 4.0;
    view.camera.viewport = {0, 0, static_cast<double>(w), static_cast<double>(h)};
    view.shapes.emplace_back(
        frame::Ellipse{{0, 0}, 1, 1, 0.3, Color{0, 0, 0, 1}, Color{0, 0, 0, 0}, 0});
    f.views.push_back(view);
    Renderer r(w, h, render::Antialias::kAnalytic);
    const test::Image image = test::fromBottomUp(r.draw(f), w, h);
    // Coverage summed along the row and the column through the centre: the
    // diameter in pixels, with sub-pixel precision from the feather.
    double across = 0, down = 0;
    for (int x = 0; x < w; ++x) across += (255 - image.at(x, h / 2)[0]) / 255.0;
    for (int y = 0; y < h; ++y) down += (255 - image.at(w / 2, y)[0]) / 255.0;
    EXPECT_NEAR(across, 2 * view.camera.pixelsPerUnit, 1.0) << w << "x" << h;
    EXPECT_NEAR(down, across, 1.0) << w << "x" << h;
  }
}

TEST(RendererGl, SameFrameSameBytesInEveryMode) {
  for (render::Antialias aa :
       {render::Antialias::kAnalytic, render::Antialias::kMsaa4, render::Antialias::kNone}) {
    Renderer a(320, 240, aa);
    const std::vector<std::uint8_t> first = a.draw(sampleFrame(320, 240));
    EXPECT_EQ(a.draw(sampleFrame(320, 240)), first) << util::nameOf(render::kAntialiasNames, aa);
    Renderer b(320, 240, aa);
    EXPECT_EQ(b.draw(sampleFrame(320, 240)), first)
        << util::nameOf(render::kAntialiasNames, aa) << ", a new context";
  }
}

TEST(RendererGl, AntialiasingLeavesIntermediateShadesOnlyWhenOn) {
  auto shades = [](render::Antialias aa) {
    Renderer r(320, 240, aa);
    // Opaque shapes only: a translucent trail and FreeType's text have
    // intermediate shades in every mode.
    frame::Frame f = sampleFrame(320, 240);
    f.labels.clear();
    f.views[0].shapes.erase(f.views[0].shapes.begin());
    std::get<frame::Ellipse>(f.views[0].shapes[0]).fill.a = 1.0f;
    const test::Image image = test::fromBottomUp(r.draw(f), 320, 240);
    std::set<std::uint32_t> colours;
    for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
      colours.insert(image.rgba[i] << 16 | image.rgba[i + 1] << 8 | image.rgba[i + 2]);
    }
    return colours.size();
  };
  const std::size_t none = shades(render::Antialias::kNone);
  EXPECT_GT(shades(render::Antialias::kAnalytic), 3 * none);
  EXPECT_GT(shades(render::Antialias::kMsaa4), 2 * none);
}

// Each renderer draws into its own context: alternating two (of different
// sizes and antialiasing) gives each its own image, and destroying either
// first leaves the other drawing as before.
TEST(RendererGl, TwoRenderersInOneProcessKeepToTheirOwnContexts) {
  const frame::Frame small = sampleFrame(160, 120), large = sampleFrame(320, 240);
  std::vector<std::uint8_t> aloneSmall, aloneLarge;
  {
    Renderer r(160, 120, render::Antialias::kAnalytic);
    aloneSmall = r.draw(small);
  }
  {
    Renderer r(320, 240, render::Antialias::kMsaa4);
    aloneLarge = r.draw(large);
  }
  for (const bool firstGoesFirst : {true, false}) {
    auto a = std::make_unique<Renderer>(160, 120, render::Antialias::kAnalytic);
    auto b = std::make_unique<Renderer>(320, 240, render::Antialias::kMsaa4);
    for (int round = 0; round < 3; ++round) {
      EXPECT_EQ(a->draw(small), aloneSmall) << "round " << round;
      EXPECT_EQ(b->draw(large), aloneLarge) << "round " << round;
    }
    if (firstGoesFirst) {
      a.reset();
      EXPECT_EQ(b->draw(large), aloneLarge) << "after the other was destroyed";
    } else {
      b.reset();
      EXPECT_EQ(a->draw(small), aloneSmall) << "after the other was destroyed";
    }
  }
}

TEST(RendererGl, AShaderThatDoesNotCompileNamesItsFile) {
  Renderer r(64, 64, render::Antialias::kAnalytic);  // a current context
  try {
    buildProgramFromSource("ok.vert", "void main() { gl_Position = vec4(0.0); }", "broken.frag",
                           "out vec4 c; void main() { c = undefined_thing; }");
    FAIL() << "compiled";
  } catch (const RenderError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("broken.frag"), std::string::npos) << what;
    EXPECT_NE(what.find("undefined_thing"), std::string::npos) << "the info log: " << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line";
  }
}

TEST(RendererGl, ContextIsCoreProfile) {
  Renderer r(64, 64, render::Antialias::kAnalytic);
  EXPECT_NE(r.description().find("Core Profile"), std::string::npos) << r.description();
}

}  // namespace
}  // namespace spp::render
