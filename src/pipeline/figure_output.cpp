#include "pipeline/figure_output.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "frame/palette.h"
#include "output/atomic_file.h"
#include "output/io_error.h"
#include "output/png_writer.h"
#include "render/font_metrics.h"
#include "render/glyph_atlas.h"
#include "render/renderer.h"
#include "render/vector_figure.h"
#include "scene/limits.h"

namespace spp::pipeline {

std::optional<FigureSize> resolveFigureSize(const FigureSizeRequest& r, const FigureShape& shape,
                                            std::string& why) {
  const bool physicalWidth = r.width && r.width->physical;
  const bool physicalHeight = r.height && r.height->physical;
  if (r.width && r.height && physicalWidth != physicalHeight) {
    why = "give both sides in pixels or both as lengths, got " + r.width->text + " by " +
          r.height->text;
    return std::nullopt;
  }
  const bool physical = (!r.width && !r.height) || physicalWidth || physicalHeight;
  const double perPoint = physical ? r.dpi / 72.0 : 1.0;
  // Sides in the request's own unit (points or pixels).
  double w = r.width ? r.width->value : 0, h = r.height ? r.height->value : 0;
  if (!r.width && !r.height) {
    w = shape.widthPt;
    h = shape.widthPt * shape.heightOverWidth;
  } else if (!r.height) {
    h = w * shape.heightOverWidth;
  } else if (!r.width) {
    w = h / shape.heightOverWidth;
  }
  const long pw = std::lround(w * perPoint), ph = std::lround(h * perPoint);
  if (pw > scene::kMaxImageSide || ph > scene::kMaxImageSide || pw < scene::kMinImageSide ||
      ph < scene::kMinImageSide) {
    char buffer[160];
    std::snprintf(buffer, sizeof buffer,
                  "the figure would be %ldx%ld pixels at %d dpi; each side must be from %d to %d",
                  pw, ph, r.dpi, scene::kMinImageSide, scene::kMaxImageSide);
    why = buffer;
    return std::nullopt;
  }
  FigureSize size;
  size.width = static_cast<int>(pw);
  size.height = static_cast<int>(ph);
  size.pagePixelsPerPoint = physical ? perPoint : 0;
  size.pixelsPerPoint = (physical ? perPoint : frame::kScreenPixelsPerPoint) * r.scale;
  return size;
}

std::string describeSize(const FigureSize& size) {
  char text[120];
  if (size.pagePixelsPerPoint > 0) {
    const double cm = 2.54 / 72 / size.pagePixelsPerPoint;
    std::snprintf(text, sizeof text, "%.3g x %.3g cm, %dx%d px at %.0f dpi", size.width * cm,
                  size.height * cm, size.width, size.height, size.pagePixelsPerPoint * 72);
  } else {
    std::snprintf(text, sizeof text, "%dx%d px", size.width, size.height);
  }
  return text;
}

FigureType::FigureType()
    : atlas_(std::make_unique<render::GlyphAtlas>(render::defaultFontPath())),
      metrics_(std::make_unique<render::FontMetrics>(*atlas_)) {}

FigureType::~FigureType() = default;

frame::Typesetting FigureType::at(const FigureSize& size) const { return at(size.pixelsPerPoint); }

frame::Typesetting FigureType::at(double pixelsPerPoint) const {
  return {.pixelsPerPoint = pixelsPerPoint, .metrics = metrics_.get()};
}

frame::Frame blankFigure(const FigureSize& size) {
  frame::Frame f;
  f.width = size.width;
  f.height = size.height;
  f.pagePixelsPerPoint = size.pagePixelsPerPoint;
  f.background = frame::palette::kBackground;
  return f;
}

void writeFigure(const frame::Frame& figure, const std::string& path) {
  if (const std::optional<render::VectorFormat> format = render::vectorFormatOf(path)) {
    render::GlyphAtlas atlas(render::defaultFontPath());
    const render::VectorPage page{
        .format = *format,
        .pixelsPerPoint = figure.pagePixelsPerPoint > 0 ? figure.pagePixelsPerPoint : 1.0};
    const std::string document = render::vectorFigure(figure, page, atlas);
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
