#pragma once

#include <string>

#include "frame/frame.h"

namespace spp::pipeline {

// A figure's size in pixels and its typographic scale (frame/figure_axes.h):
// at scale 2 and twice the size, the same figure, sharper.
struct FigureSize {
  int width = 1400;
  int height = 1000;
  double scale = 1.0;
};

// Draws a figure and writes it, atomically: a PDF, SVG or EPS where the path
// ends in .pdf, .svg or .eps (any case; render/vector_figure.h, a pixel a
// point), else a PNG (zlib level 6, worth it for a still).
void writeFigure(const frame::Frame& figure, const std::string& path);

// A blank figure of that size, white.
frame::Frame blankFigure(const FigureSize& size);

}  // namespace spp::pipeline
