#pragma once

#include <vector>

#include "frame/frame.h"
#include "render/dashes.h"

// A polyline as the few paths a vector figure strokes: cairo and SVG stroke
// a path in one colour, so a fading trail is drawn as one path per step of
// its fade, not one per segment. Plain geometry, no cairo.
namespace spp::render {

// Colours given per point are rounded to this many steps a channel: a trail
// fading from 0.9 to 0 comes out as at most this many paths, each within
// half a step (3 % of the trail's contrast) of the renderer's smooth fade.
inline constexpr int kColorSteps = 16;

struct StrokeGroup {
  frame::Color color;
  std::vector<std::vector<frame::Vec2>> subpaths;  // each of two points or more
};

// The path's segments by colour, in pixels. Points closer than a quarter
// pixel to the last one kept are left out (a trajectory sampled every 0.01
// has thousands a viewer cannot see); the ends reach out as the renderer's
// do (kFeatherMarginPx beyond the first and last point); segments that come
// nowhere near `canvas` are dropped unless `keepAll` (a dashed line, whose
// pattern would restart after a gap). Groups come in the order their first
// segment does; a group of colour alpha 0 is left out.
std::vector<StrokeGroup> strokeGroups(const PixelPath& path, double widthPx,
                                      const frame::PixelRect& canvas, bool keepAll);

}  // namespace spp::render
