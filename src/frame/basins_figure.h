#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "frame/frame.h"
#include "frame/typesetting.h"

namespace spp::frame {

// One attractor's basin as `spp basins -o` draws it: the initial states that
// reach it, in the initial phi-psi plane.
struct BasinGroup {
  std::string name;          // "zigzag-1"; told apart where two share a motion
  std::vector<Vec2> starts;  // (phi, psi), any range: folded onto [0, 2 pi) x [0, pi)
};

// The sampled initial states, coloured by the attractor each reaches.
struct BasinsFigure {
  std::string title;
  std::string subtitle;            // under the plot: the parameters
  std::vector<BasinGroup> groups;  // the largest basin first
  std::vector<Vec2> failed;        // states whose runs failed numerically
  std::int64_t samples = 0;        // every state drawn, failed ones too
};

// The legend's texts, one a group and one for the failed runs where there
// are any: "zigzag-1: 62.5 % (40 of 64)". Their counts sum to `samples`.
std::vector<std::string> basinLegendTexts(const BasinsFigure& figure);

// The plot within `rect` (pixels): one marker a state, a colour (and past
// five groups, a shape) a basin, phi and psi ticks at multiples of pi/2,
// title, parameters and the legend under the plot.
void describeBasinsFigure(const BasinsFigure& figure, const PixelRect& rect,
                          const Typesetting& type, Frame& out);

}  // namespace spp::frame
