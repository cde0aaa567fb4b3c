#pragma once

#include <memory>
#include <optional>
#include <string>

#include "frame/frame.h"
#include "frame/typesetting.h"
#include "scene/figure_length.h"

namespace spp::render {
class GlyphAtlas;
class FontMetrics;
}  // namespace spp::render

namespace spp::pipeline {

// A figure's size in pixels and its resolution (frame/typesetting.h): a
// figure of a physical size has `pagePixelsPerPoint` = dpi / 72, and its PDF,
// SVG or EPS page is that size in points; a figure sized in pixels has 0
// there (a vector page of a point a pixel). `pixelsPerPoint` sets text, lines
// and markers: the page's resolution times --scale.
struct FigureSize {
  int width = 1400;
  int height = 1000;
  double pixelsPerPoint = frame::kScreenPixelsPerPoint;
  double pagePixelsPerPoint = 0;
};

// What the command line or a file asked for: each side pixels or a length,
// or nothing (the kind's default).
struct FigureSizeRequest {
  std::optional<scene::FigureLength> width, height;
  int dpi = 300;
  double scale = 1;
};

// A kind of figure's default size: the journal's column and a height in
// proportion to it.
struct FigureShape {
  double widthPt = scene::kColumnWidthPt;
  double heightOverWidth = 0.75;
};

// The size asked for, a missing side from the other and the shape, both
// missing the shape's. Sides in pixels and a length together are refused
// (the message is `why`, for the option's error).
std::optional<FigureSize> resolveFigureSize(const FigureSizeRequest& request,
                                            const FigureShape& shape, std::string& why);

// Text measured in the labels' font, for laying a figure out
// (frame/figure_axes.h): one a figure, its glyph cache kept while it lasts.
class FigureType {
 public:
  FigureType();
  ~FigureType();
  FigureType(const FigureType&) = delete;
  FigureType& operator=(const FigureType&) = delete;
  frame::Typesetting at(const FigureSize& size) const;
  frame::Typesetting at(double pixelsPerPoint) const;

 private:
  std::unique_ptr<render::GlyphAtlas> atlas_;
  std::unique_ptr<render::FontMetrics> metrics_;
};

// "8.6 x 6.45 cm, 1016x762 px at 300 dpi" or "1400x1000 px": for summaries.
std::string describeSize(const FigureSize& size);

// Draws a figure and writes it, atomically: a PDF, SVG or EPS where the path
// ends in .pdf, .svg or .eps (any case; render/vector_figure.h, the page the
// figure's physical size), else a PNG (zlib level 6, worth it for a still).
void writeFigure(const frame::Frame& figure, const std::string& path);

// A blank figure of that size, white.
frame::Frame blankFigure(const FigureSize& size);

// A figure of one plot over the whole of it: `describe(rect, type, frame)`
// lays it out with measured text, then writeFigure writes it.
template <class Describe>
void writeOnePlot(const FigureSize& size, const std::string& path, Describe&& describe) {
  const FigureType type;
  frame::Frame figure = blankFigure(size);
  describe(
      frame::PixelRect{0, 0, static_cast<double>(size.width), static_cast<double>(size.height)},
      type.at(size), figure);
  writeFigure(figure, path);
}

}  // namespace spp::pipeline
