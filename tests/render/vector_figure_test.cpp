// The cairo writer's documents, read back by the tools a reader would use:
// poppler's pdfinfo, pdffonts, pdfimages and pdftotext, libxml2's xmllint
// (scripts/setup.sh installs them for the tests). No GL.
#include "render/vector_figure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "frame/shapes.h"
#include "render/render_error.h"
#include "render/stroke_groups.h"
#include "support/command_output.h"
#include "support/temp_dir.h"

namespace spp::render {
namespace {

using frame::Color;
using test::commandOutput;

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

frame::Frame labelled() {
  frame::Frame f;
  f.width = 640;
  f.height = 400;
  frame::View a, b;
  a.camera.viewport = {10, 10, 300, 300};
  b.camera.viewport = {320, 10, 300, 300};
  a.shapes.emplace_back(frame::Ellipse{.center = {0, 0},
                                       .semiMajor = 1,
                                       .semiMinor = 0.5,
                                       .angle = 0,
                                       .fill = Color::rgb(0x56b4e9, 0.8f),
                                       .stroke = Color{},
                                       .strokePx = 0});
  f.views = {a, b};
  f.labels.push_back({.text = "$h_H$ = |b|(\u03b3 \u2212 \u03b3$_c$) & more",
                      .position = {100, 50},
                      .sizePx = 20,
                      .color = Color::rgb(0x222222),
                      .anchor = frame::Anchor::kLeft});
  f.labels.push_back({.text = std::string(200, 'x'),
                      .position = {20, 380},
                      .sizePx = 15,
                      .color = Color::rgb(0x666666),
                      .anchor = frame::Anchor::kLeft,
                      .maxWidthPx = 200});
  f.labels.push_back({.text = "Phase diagram",
                      .position = {600, 30},
                      .sizePx = 18,
                      .color = Color::rgb(0x222222),
                      .anchor = frame::Anchor::kRight});
  return f;
}

// A fading trail of `n` points, as particle_view.cpp draws it, partly off the canvas.
frame::Frame trail(int n) {
  frame::Frame f;
  f.width = 320;
  f.height = 200;
  frame::View v;
  v.camera.viewport = {0, 0, 320, 200};
  v.camera.pixelsPerUnit = 40;
  frame::Polyline line;
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / (n - 1);
    line.points.push_back({-5 + 10 * s, 2 * std::sin(12 * s)});
    line.colors.push_back(Color::rgb(0x0072b2, static_cast<float>(0.9 * s)));
  }
  line.widthPx = 3;
  v.shapes.emplace_back(line);
  f.views.push_back(v);
  return f;
}

struct Written {
  test::TempDir dir;
  std::string path;
};

std::unique_ptr<Written> written(const frame::Frame& f, VectorFormat format, const char* name,
                                 double pixelsPerPoint = 1.0) {
  GlyphAtlas atlas(defaultFontPath());
  auto w = std::make_unique<Written>();
  w->path = (w->dir.path() / name).string();
  const std::string bytes =
      vectorFigure(f, {.format = format, .pixelsPerPoint = pixelsPerPoint}, atlas);
  std::FILE* file = std::fopen(w->path.c_str(), "wb");
  std::fwrite(bytes.data(), 1, bytes.size(), file);
  std::fclose(file);
  return w;
}

std::string bytesOf(const frame::Frame& f, VectorFormat format) {
  GlyphAtlas atlas(defaultFontPath());
  return vectorFigure(f, {.format = format}, atlas);
}

TEST(VectorFormat, IsTheExtensionInAnyCase) {
  EXPECT_EQ(vectorFormatOf("a/b.pdf"), VectorFormat::kPdf);
  EXPECT_EQ(vectorFormatOf("B.PDF"), VectorFormat::kPdf);
  EXPECT_EQ(vectorFormatOf("x.Svg"), VectorFormat::kSvg);
  EXPECT_EQ(vectorFormatOf("x.eps"), VectorFormat::kEps);
  EXPECT_FALSE(vectorFormatOf("x.png"));
  EXPECT_FALSE(vectorFormatOf("x.pdf/y"));
  EXPECT_FALSE(vectorFormatOf("pdf"));
}

TEST(VectorFigure, PdfEmbedsEveryFontKeepsTheTextAsTextAndHasNoImage) {
  const auto pdf = written(labelled(), VectorFormat::kPdf, "f.pdf");
  int status = 0;
  const std::string fonts = commandOutput("pdffonts " + pdf->path, &status);
  ASSERT_EQ(status, 0) << fonts;
  // Two header lines, then a font a line: "name type encoding emb sub uni object ID".
  const std::regex row(R"(\n(\S+)\s+.*\s(yes|no)\s+(yes|no)\s+(yes|no)\s+\d+\s+\d+)");
  int rows = 0;
  for (auto it = std::sregex_iterator(fonts.begin(), fonts.end(), row);
       it != std::sregex_iterator(); ++it, ++rows) {
    EXPECT_EQ((*it)[2], "yes") << "embedded: " << (*it)[0];
    EXPECT_NE((*it)[1].str().find("DejaVuSans"), std::string::npos) << (*it)[0];
  }
  EXPECT_GE(rows, 1) << fonts;

  const std::string images = commandOutput("pdfimages -list " + pdf->path);
  EXPECT_EQ(count(images, "\n"), 2) << "the header only: " << images;

  const std::string text = commandOutput("pdftotext " + pdf->path + " -");
  for (const char* word : {"Phase diagram", "more", "\u03b3", "\u2026"}) {
    EXPECT_NE(text.find(word), std::string::npos) << word << " in: " << text;
  }
}

// pdfinfo's "Page size: 153.6 x 96 pts".
std::pair<double, double> pageSize(const std::string& pdf) {
  const std::string info = commandOutput("pdfinfo " + pdf);
  std::smatch m;
  if (!std::regex_search(info, m, std::regex(R"(Page size:\s+([0-9.]+) x ([0-9.]+) pts)"))) {
    ADD_FAILURE() << info;
    return {};
  }
  return {std::stod(m[1]), std::stod(m[2])};
}

TEST(VectorFigure, ThePageIsTheFrameAtTheGivenPixelsPerPoint) {
  constexpr double kPointsPerMm = 72.0 / 25.4;
  const auto [w, h] = pageSize(written(labelled(), VectorFormat::kPdf, "a.pdf")->path);
  EXPECT_NEAR(w, 640, 0.1 * kPointsPerMm);
  EXPECT_NEAR(h, 400, 0.1 * kPointsPerMm);
  // 300 pixels an inch: 640 pixels are 54.19 mm.
  const auto [w3, h3] =
      pageSize(written(labelled(), VectorFormat::kPdf, "b.pdf", 300.0 / 72.0)->path);
  EXPECT_NEAR(w3 / kPointsPerMm, 640 / 300.0 * 25.4, 0.1);
  EXPECT_NEAR(h3 / kPointsPerMm, 400 / 300.0 * 25.4, 0.1);

  const std::string svg = bytesOf(labelled(), VectorFormat::kSvg);
  EXPECT_NE(svg.find("width=\"640pt\" height=\"400pt\" viewBox=\"0 0 640 400\""),
            std::string::npos);
  GlyphAtlas atlas(defaultFontPath());
  EXPECT_THROW(vectorFigure(labelled(), {.format = VectorFormat::kPdf, .pixelsPerPoint = 0}, atlas),
               RenderError);
}

TEST(VectorFigure, EpsIsEncapsulatedPageSizedAndWithoutImagesOrDate) {
  const std::string eps = bytesOf(labelled(), VectorFormat::kEps);
  EXPECT_EQ(eps.rfind("%!PS-Adobe-3.0 EPSF-3.0\n", 0), 0u);
  EXPECT_NE(eps.find("\n%%BoundingBox: 0 0 640 400\n"), std::string::npos);
  EXPECT_EQ(eps.find("%%CreationDate"), std::string::npos);
  // Translucency laid over the background, not rasterised as a fallback.
  EXPECT_EQ(eps.find("Fallback Image"), std::string::npos);
  EXPECT_NE(eps.find("DejaVuSans"), std::string::npos) << "the font embedded";
}

TEST(VectorFigure, SvgParsesAndDrawsItsGlyphsAsOutlines) {
  const auto svg = written(labelled(), VectorFormat::kSvg, "f.svg");
  int status = 0;
  commandOutput("xmllint --noout " + svg->path, &status);
  EXPECT_EQ(status, 0);
  const std::string text = test::readFile(svg->path);
  EXPECT_EQ(text.find("<text"), std::string::npos) << "no font needed to view it";
  EXPECT_GT(count(text, "<symbol"), 10) << "a symbol a glyph";
}

TEST(VectorFigure, TheSameFrameGivesTheSameBytes) {
  for (const VectorFormat format : {VectorFormat::kPdf, VectorFormat::kSvg, VectorFormat::kEps}) {
    const std::string first = bytesOf(labelled(), format);
    EXPECT_EQ(first, bytesOf(labelled(), format)) << static_cast<int>(format);
    frame::Frame other = labelled();
    other.labels[0].text = "something else";
    EXPECT_NE(first, bytesOf(other, format)) << static_cast<int>(format);
  }
}

TEST(VectorFigure, AFadingTrailIsAFewPathsNotOneASegment) {
  const std::string svg = bytesOf(trail(2000), VectorFormat::kSvg);
  const int paths = count(svg, "<path");
  EXPECT_LE(paths, kColorSteps) << "one path a step of the fade";
  EXPECT_GE(paths, kColorSteps / 2);
  std::printf("a trail of 2000 points: %d paths, %zu bytes of SVG\n", paths, svg.size());
}

TEST(VectorFigure, ADottedLineIsOnePathWithADashPattern) {
  frame::Frame f;
  f.width = 300;
  f.height = 100;
  frame::View v = frame::pixelView({0, 0, 300, 100});
  v.shapes.emplace_back(frame::dottedLine(
      {frame::toWorld({10, 50}), frame::toWorld({150, 20}), frame::toWorld({290, 80})},
      Color::rgb(0x444444), 1.5, 5.5));
  f.views.push_back(v);
  const std::string svg = bytesOf(f, VectorFormat::kSvg);
  EXPECT_EQ(count(svg, "<path"), 1) << svg;
  // The renderer's dots reach a margin beyond both ends: 1.5 + 2 on, 2 off.
  EXPECT_NE(svg.find("stroke-dasharray:3.5,2;"), std::string::npos) << svg;
}

}  // namespace
}  // namespace spp::render
