#pragma once

#include <functional>
#include <vector>

#include "frame/frame.h"

namespace spp::frame {

// The outline of where `inside(x, y)` holds over the box [lo, hi], as closed
// rings (a hole is a ring of its own: fill them even-odd): marching squares
// on an nx x ny grid of nodes, each crossing of a cell's edge placed by
// bisection along it, so that the outline follows the region's true boundary
// between the nodes, not the grid's staircase. Beyond the box `inside` is
// taken to be false, so that every ring closes (along the box's edge or
// just outside it, where a view clips it).
std::vector<std::vector<Vec2>> regionOutline(const std::function<bool(double, double)>& inside,
                                             const Vec2& lo, const Vec2& hi, int nx, int ny);

}  // namespace spp::frame
