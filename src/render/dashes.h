#pragma once

#include <vector>

#include "frame/frame.h"

namespace spp::render {

// A piece of a path in pixels, with a colour per point or one for all.
struct PixelPath {
  std::vector<frame::Vec2> points;
  std::vector<frame::Color> colors;
};

// The pieces of a path that a dash pattern (on, off, on, ... pixels from its
// start) leaves on, as a vector viewer strokes them: the pattern runs on
// across the bends, and a dash over a bend stays one piece, joined there.
// Colours given per point are interpolated at the cuts. An empty pattern, or
// one that is all zeros, leaves the path whole.
std::vector<PixelPath> cutDashes(const PixelPath& path, const std::vector<double>& dashPx);

}  // namespace spp::render
