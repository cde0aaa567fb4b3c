// Golden images of everything spp draws, made by the spp program itself
// (the same code path as the commands) and compared by decoded pixels; and
// tests that the comparison cannot be vacuous. CTest label "golden".
#include "support/golden.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>

#include "compare/image_compare.h"
#include "golden/golden_cases.h"
#include "render/renderer.h"
#include "scene/scene_loader.h"
#include "scene/sweep.h"
#include "support/run_program.h"

namespace spp::test {
namespace {

// Runs a case's command (with extra arguments) and reads the image it made.
output::Image render(const GoldenCase& c, const std::string& extra = "") {
  TempDir dir;
  const fs::path out = dir.path() / (c.produced.empty() ? "figure.png" : "run");
  std::string args = c.args;
  args.replace(args.find("OUT"), 3, out.string());
  const ProgramResult r = runSpp(args + extra);
  if (r.exitCode != 0) {
    ADD_FAILURE() << "spp " << args << extra << " exited " << r.exitCode << ": " << r.err;
    return {};
  }
  return output::readPng((c.produced.empty() ? out : out / c.produced).string());
}

// Each case's image, made once per process (the mutation tests reuse them).
const output::Image& imageOf(const GoldenCase& c) {
  static std::map<std::string, output::Image> made;
  auto it = made.find(c.name);
  if (it == made.end()) it = made.emplace(c.name, render(c)).first;
  return it->second;
}

const GoldenCase& caseNamed(const std::string& name) {
  static const std::vector<GoldenCase> cases = goldenCases();
  for (const GoldenCase& c : cases) {
    if (c.name == name) return c;
  }
  throw std::logic_error("no golden case " + name);
}

class Golden : public testing::TestWithParam<GoldenCase> {};

TEST_P(Golden, MatchesItsGolden) {
  const output::Image& image = imageOf(GetParam());
  ASSERT_GT(image.width, 0);
  EXPECT_TRUE(matchesGolden(GetParam().name, image));
}

INSTANTIATE_TEST_SUITE_P(Images, Golden, testing::ValuesIn(goldenCases()),
                         [](const testing::TestParamInfo<GoldenCase>& p) { return p.param.name; });

// The figures again as PDF, drawn back by poppler (pdftoppm) at the figure's
// own dpi: the vector path has goldens of its own, held to the same
// thresholds, so that a change in what cairo is given shows there even
// where the PNG stays the same. Needs poppler-utils (the test job installs it).
std::vector<GoldenCase> figureCases() {
  std::vector<GoldenCase> out;
  for (const GoldenCase& c : goldenCases()) {
    if (c.produced.empty() && c.kind != "text") out.push_back(c);
  }
  return out;
}

output::Image renderPdf(const GoldenCase& c) {
  TempDir dir;
  const fs::path pdf = dir.path() / "figure.pdf";
  std::string args = c.args;
  args.replace(args.find("OUT"), 3, pdf.string());
  const ProgramResult r = runSpp(args);
  if (r.exitCode != 0) {
    ADD_FAILURE() << "spp " << args << " exited " << r.exitCode << ": " << r.err;
    return {};
  }
  // The PNG's resolution: --dpi N, else 300; a figure sized in pixels is a
  // page of a point a pixel.
  std::string dpi = "300";
  if (const std::size_t at = c.args.find("--dpi "); at != std::string::npos) {
    dpi = c.args.substr(at + 6, c.args.find(' ', at + 6) - at - 6);
  }
  const fs::path png = dir.path() / "drawn";
  const std::string command =
      "pdftoppm -r " + dpi + " -png -singlefile " + pdf.string() + " " + png.string();
  if (std::system(command.c_str()) != 0) {
    ADD_FAILURE() << command << " failed";
    return {};
  }
  return output::readPng(png.string() + ".png");
}

class GoldenPdf : public testing::TestWithParam<GoldenCase> {};

TEST_P(GoldenPdf, DrawnBackMatchesItsGolden) {
  const output::Image image = renderPdf(GetParam());
  ASSERT_GT(image.width, 0);
  EXPECT_TRUE(matchesGolden(GetParam().name + "_pdf", image));
}

INSTANTIATE_TEST_SUITE_P(Figures, GoldenPdf, testing::ValuesIn(figureCases()),
                         [](const testing::TestParamInfo<GoldenCase>& p) { return p.param.name; });

// The renderer alone, on a frame built by hand (body, trail, arrows, a
// label): a change in the render layer shows here even if no figure uses it.
frame::Frame handBuiltFrame() {
  using frame::Color;
  frame::Frame f;
  f.width = 320;
  f.height = 240;
  frame::View view;
  view.camera.center = {0, 0};
  view.camera.pixelsPerUnit = 240 / 6.0;
  view.camera.viewport = {0, 0, 320, 240};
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

TEST(GoldenRenderer, AHandBuiltFrame) {
  render::Renderer renderer(320, 240, render::Antialias::kAnalytic);
  EXPECT_TRUE(matchesGolden("renderer_hand_built",
                            output::fromBottomUp(renderer.draw(handBuiltFrame()), 320, 240)));
}

TEST(GoldenDeterminism, TwoRendersOfOneSceneAreByteIdentical) {
  const GoldenCase& c = caseNamed("frame_gravity_zigzag1");
  const output::Image a = render(c), b = render(c);
  ASSERT_GT(a.width, 0);
  EXPECT_EQ(a.rgba, b.rgba);
}

// ---- The harness cannot be vacuous: every change below must fail. ----

const compare::Thresholds kDefaults;

bool passes(const output::Image& golden, const output::Image& changed) {
  if (golden.width != changed.width || golden.height != changed.height) return false;
  return compare::compareImages(golden, changed, kDefaults.maxDiff).matches(kDefaults);
}

// A one-pixel line across the image, in the colour of text.
output::Image withLine(output::Image image) {
  const int y = image.height / 2 + 3;
  for (int x = 0; x < image.width; ++x) {
    std::uint8_t* p = image.at(x, y);
    p[0] = p[1] = p[2] = 0x22;
  }
  return image;
}

// The pixels that are not the background, in the middle third of the image,
// moved one pixel to the right: a body or a curve one pixel off.
output::Image shiftedByOnePixel(output::Image image) {
  const output::Image original = image;
  for (int y = image.height / 3; y < 2 * image.height / 3; ++y) {
    for (int x = image.width / 3; x < 2 * image.width / 3; ++x) {
      std::copy_n(original.at(x - 1, y), 3, image.at(x, y));
    }
  }
  return image;
}

// The most common colour that is not white or grey, changed by 48 levels in
// its red channel: a palette colour changed.
output::Image withOneColourChanged(output::Image image) {
  std::map<std::uint32_t, int> counts;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.at(x, y);
      if (p[0] == p[1] && p[1] == p[2]) continue;
      ++counts[static_cast<std::uint32_t>(p[0] << 16 | p[1] << 8 | p[2])];
    }
  }
  std::uint32_t colour = 0;
  int most = 0;
  for (const auto& [c, n] : counts) {
    if (n > most) colour = c, most = n;
  }
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      std::uint8_t* p = image.at(x, y);
      if (static_cast<std::uint32_t>(p[0] << 16 | p[1] << 8 | p[2]) == colour)
        p[0] = static_cast<std::uint8_t>(p[0] >= 128 ? p[0] - 48 : p[0] + 48);
    }
  }
  return image;
}

// Two columns cropped off the right: a border lost.
output::Image cropped(const output::Image& image) {
  output::Image out;
  out.width = image.width - 2;
  out.height = image.height;
  for (int y = 0; y < image.height; ++y) {
    out.rgba.insert(out.rgba.end(), image.at(0, y), image.at(0, y) + 4 * out.width);
  }
  return out;
}

// The title with its first letter (or digit) changed: the smallest change of
// a label, where a long title cut short with an ellipsis still shows it. As a
// --set argument, quoted for the shell.
std::string titleChangedByOneLetter(const GoldenCase& c) {
  const std::size_t from = c.args.find(' ') + 1;
  const std::string file = c.args.substr(from, c.args.find(' ', from) - from);
  std::string title = c.kind == "diagram" || c.kind == "scan" ? scene::loadSweep(file).title
                                                              : scene::loadScene(file).title;
  const std::size_t last = title.find_first_of("abcdefghijklmnopqrstuvwxyz0123456789");
  if (last == std::string::npos) return "";
  title[last] = title[last] == 'e' ? 'o' : title[last] == '5' ? '6' : 'e';
  std::string quoted = "'\"";
  for (const char ch : title) quoted += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return quoted + "\"'";
}

class GoldenMutation : public testing::TestWithParam<std::string> {};

TEST_P(GoldenMutation, EveryChangeFailsTheComparison) {
  const GoldenCase& c = caseNamed(GetParam());
  const output::Image& golden = imageOf(c);
  ASSERT_GT(golden.width, 0);
  ASSERT_TRUE(passes(golden, golden));
  EXPECT_FALSE(passes(golden, withLine(golden))) << "a one-pixel line";
  EXPECT_FALSE(passes(golden, shiftedByOnePixel(golden))) << "a part shifted by one pixel";
  EXPECT_FALSE(passes(golden, withOneColourChanged(golden))) << "one colour changed";
  EXPECT_FALSE(passes(golden, cropped(golden))) << "a border cropped";
  const std::string title = titleChangedByOneLetter(c);
  ASSERT_FALSE(title.empty()) << "a title with a letter or digit to change";
  const output::Image relabelled = render(c, " --set title=" + title);
  ASSERT_GT(relabelled.width, 0);
  EXPECT_FALSE(passes(golden, relabelled)) << "one letter of the title changed";
  // What each change measures, for docs/golden-images.md.
  for (const auto& [what, changed] :
       std::vector<std::pair<const char*, output::Image>>{{"line", withLine(golden)},
                                                          {"shift", shiftedByOnePixel(golden)},
                                                          {"colour", withOneColourChanged(golden)},
                                                          {"label", relabelled}}) {
    std::printf("%s %s: %s\n", c.name.c_str(), what,
                compare::compareImages(golden, changed, kDefaults.maxDiff).summary().c_str());
  }
}

INSTANTIATE_TEST_SUITE_P(EachKind, GoldenMutation,
                         testing::Values("frame_gravity_zigzag1", "layout_both", "portrait_gravity",
                                         "diagram_coarse", "scan_coarse", "text_sample"));

}  // namespace
}  // namespace spp::test

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  testing::AddGlobalTestEnvironment(new spp::test::GoldenReport);
  return RUN_ALL_TESTS();
}
