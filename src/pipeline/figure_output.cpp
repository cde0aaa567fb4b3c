#include "pipeline/figure_output.h"

#include <cctype>
#include <cstdio>

#include "frame/palette.h"
#include "output/atomic_file.h"
#include "output/io_error.h"
#include "output/png_writer.h"
#include "render/renderer.h"
#include "render/svg_document.h"

namespace spp::pipeline {

frame::Frame blankFigure(const FigureSize& size) {
  frame::Frame f;
  f.width = size.width;
  f.height = size.height;
  f.background = frame::palette::kBackground;
  return f;
}

namespace {

// FILE.svg or FILE.SVG: the command line accepts either case.
bool endsWith(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  for (std::size_t i = 0; i < suffix.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[s.size() - suffix.size() + i]);
    if (std::tolower(c) != suffix[i]) return false;
  }
  return true;
}

}  // namespace

void writeFigure(const frame::Frame& figure, const std::string& path) {
  if (endsWith(path, ".svg")) {
    render::GlyphAtlas atlas(render::defaultFontPath());
    const std::string document = render::svgDocument(figure, atlas);
    output::AtomicFile file(path);
    if (std::fwrite(document.data(), 1, document.size(), file.handle()) != document.size()) {
      throw output::IoError("cannot write " + path);
    }
    file.commit();
    return;
  }
  render::Renderer renderer(figure.width, figure.height, render::Antialias::kAnalytic);
  const std::vector<std::uint8_t>& pixels = renderer.draw(figure);
  output::writePng(path, pixels.data(), figure.width, figure.height, 6);
}

}  // namespace spp::pipeline
