#pragma once

#include <vector>

#include "frame/frame.h"

namespace spp::frame {

// A "nice" step (1, 2 or 5 times a power of ten) near span / targetCount.
double niceStep(double span, double targetCount);

// Grid lines over the camera's visible world, at a nice step: thin, light, and
// the two axes through the origin a little darker.
std::vector<Shape> worldGrid(const Camera& camera, double lineWidthPx);

}  // namespace spp::frame
