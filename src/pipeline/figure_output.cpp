#include "pipeline/figure_output.h"

#include <cstdio>
#include <optional>

#include "frame/palette.h"
#include "output/atomic_file.h"
#include "output/io_error.h"
#include "output/png_writer.h"
#include "render/renderer.h"
#include "render/vector_figure.h"

namespace spp::pipeline {

frame::Frame blankFigure(const FigureSize& size) {
  frame::Frame f;
  f.width = size.width;
  f.height = size.height;
  f.background = frame::palette::kBackground;
  return f;
}

void writeFigure(const frame::Frame& figure, const std::string& path) {
  if (const std::optional<render::VectorFormat> format = render::vectorFormatOf(path)) {
    render::GlyphAtlas atlas(render::defaultFontPath());
    const std::string document = render::vectorFigure(figure, {.format = *format}, atlas);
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
