// Every kind of figure spp writes, as a PNG and as a PDF and an SVG drawn
// back at a pixel a point (pdftoppm -r 72, rsvg-convert at 72 dpi), compared
// by spp's own image comparison; and the PDF read by poppler's tools.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <regex>

#include "compare/image_compare.h"
#include "output/png_reader.h"
#include "support/command_output.h"
#include "support/run_program.h"

namespace spp::test {
namespace {

namespace fs = std::filesystem;

const std::string kScenes = std::string(SPP_SOURCE_DIR) + "/scenes/";
const std::string kGolden = std::string(SPP_SOURCE_DIR) + "/tests/golden/";

struct FigureCase {
  const char* name;
  std::string args;  // the command with OUT for the figure's path
  const char* word;  // a word of the figure's text, for pdftotext
  int dpi = 72;      // of the PNG, and of the drawings back: a figure of a physical size
};

void PrintTo(const FigureCase& c, std::ostream* os) { *os << c.name; }

std::vector<FigureCase> figureCases() {
  return {
      {"portrait",
       "portrait " + kScenes + "gravity/zigzag1.toml " + kScenes +
           "gravity/circular_drift.toml -o OUT --width 800 --height 400 --scale 0.5",
       "Zigzag"},
      {"diagram",
       "diagram " + kGolden + "sweeps/diagram_coarse.toml -o OUT --width 640 --height 400",
       "coarse"},
      {"still_with_trail",
       "render " + kScenes + "gravity/zigzag1.toml --size 640x360 --still 510 -o OUT", "Zigzag"},
      {"text_sample", "render " + kGolden + "scenes/text_sample.toml --still 0 -o OUT",
       "0123456789"},
      // Physical sizes: the page the length, the PNG at its dpi.
      {"trace_physical",
       "trace " + kScenes + "paper/fig2d_trace_circular_drift.toml -o OUT --width 8.6cm --dpi 144",
       "x", 144},
      {"scan_physical",
       "diagram " + kGolden + "sweeps/scan_coarse.toml -o OUT --width 8.6cm --height 6cm --dpi 144",
       "circular", 144},
      // 144 dpi: a pixel is half a point, so that the page's size is whole
      // pixels again in the drawing back (rsvg-convert rounds a fraction up).
      {"figure_physical", "figure " + kScenes + "figures/fig8.toml -o OUT --width 12cm --dpi 144",
       "(a)", 144},
  };
}

std::string make(const FigureCase& c, const fs::path& out) {
  std::string args = c.args;
  args.replace(args.find("OUT"), 3, out.string());
  const ProgramResult r = runSpp(args + " -q");
  EXPECT_EQ(r.exitCode, 0) << args << ": " << r.err;
  return out.string();
}

class VectorFigureCli : public testing::TestWithParam<FigureCase> {};

TEST_P(VectorFigureCli, ThePdfAndTheSvgDrawTheSamePictureAsThePng) {
  TempDir dir;
  const std::string png = make(GetParam(), dir.path() / "f.png");
  const std::string pdf = make(GetParam(), dir.path() / "f.pdf");
  const std::string svg = make(GetParam(), dir.path() / "f.svg");
  const std::string dpi = std::to_string(GetParam().dpi);
  ASSERT_EQ(std::system(("pdftoppm -r " + dpi + " -png -singlefile " + pdf + " " +
                         (dir.path() / "pdf").string())
                            .c_str()),
            0);
  ASSERT_EQ(std::system(("rsvg-convert --dpi-x " + dpi + " --dpi-y " + dpi + " -o " +
                         (dir.path() / "svg.png").string() + " " + svg)
                            .c_str()),
            0);
  const output::Image expected = output::readPng(png);
  for (const char* back : {"pdf.png", "svg.png"}) {
    const output::Image drawn = output::readPng((dir.path() / back).string());
    ASSERT_EQ(drawn.width, expected.width) << back;
    ASSERT_EQ(drawn.height, expected.height) << back;
    // The golden thresholds (16 levels) see every antialiased edge and glyph
    // that the two rasterisers draw differently (the PNG's glyphs hinted by
    // FreeType, the viewer's its own way; a feather against exact coverage);
    // printed for the record. What is held: beyond half the contrast, about
    // a pixel in a hundred at most. Measured: PDF (pdftoppm, which snaps thin
    // strokes to whole pixels) 0.85 % portrait, 0.26 % diagram, 0.05 % still,
    // 0.013 % text; SVG (rsvg-convert) 0.16, 0.05, 0.004, 0.011 %.
    const compare::Comparison golden = compare::compareImages(expected, drawn, 16);
    const compare::Comparison c = compare::compareImages(expected, drawn, 128);
    std::printf("%s %s: beyond 16: %s; beyond 128: %s\n", GetParam().name, back,
                golden.summary().c_str(), c.summary().c_str());
    EXPECT_LE(c.fraction, 0.012) << back << ": " << c.summary();
    EXPECT_LE(c.rms, 20.0) << back << ": " << c.summary();
  }
}

TEST_P(VectorFigureCli, ThePdfEmbedsItsFontHasNoImageAndItsTextIsText) {
  TempDir dir;
  const std::string pdf = make(GetParam(), dir.path() / "f.pdf");
  const std::string fonts = commandOutput("pdffonts " + pdf);
  EXPECT_EQ(fonts.find(" no "), std::string::npos) << "every font embedded: " << fonts;
  EXPECT_NE(fonts.find("DejaVuSans"), std::string::npos) << fonts;
  EXPECT_EQ(commandOutput("pdfimages -list " + pdf).find("\n", 200), std::string::npos)
      << "no image";
  std::smatch m;
  const std::string info = commandOutput("pdfinfo " + pdf);
  ASSERT_TRUE(std::regex_search(info, m, std::regex(R"(Page size:\s+([0-9.]+) x ([0-9.]+) pts)")));
  const output::Image png = output::readPng(make(GetParam(), dir.path() / "f.png"));
  // A pixel a point at 72 dpi; at N dpi the page is the PNG's pixels at N an inch.
  const double points = 72.0 / GetParam().dpi;
  EXPECT_NEAR(std::stod(m[1]), png.width * points, 0.28) << "to 0.1 mm";
  EXPECT_NEAR(std::stod(m[2]), png.height * points, 0.28);
  EXPECT_NE(commandOutput("pdftotext " + pdf + " -").find(GetParam().word), std::string::npos);
  EXPECT_EQ(readFile(pdf), readFile(make(GetParam(), dir.path() / "again.pdf"))) << "same bytes";
}

INSTANTIATE_TEST_SUITE_P(Kinds, VectorFigureCli, testing::ValuesIn(figureCases()),
                         [](const testing::TestParamInfo<FigureCase>& p) { return p.param.name; });

}  // namespace
}  // namespace spp::test
