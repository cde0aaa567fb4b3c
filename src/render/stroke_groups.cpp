#include "render/stroke_groups.h"

#include <algorithm>
#include <cmath>

#include "render/tessellate.h"

namespace spp::render {

using frame::Color;
using frame::Vec2;

namespace {

constexpr double kPathResolutionPx = 0.25;

float step(float v) {
  return static_cast<float>(std::lround(std::clamp(v, 0.0f, 1.0f) * kColorSteps)) / kColorSteps;
}

// The segment's colour: the renderer blends its ends' colours along it.
Color segmentColor(const Color& a, const Color& b) {
  return {step(0.5f * (a.r + b.r)), step(0.5f * (a.g + b.g)), step(0.5f * (a.b + b.b)),
          step(0.5f * (a.a + b.a))};
}

bool near(const Vec2& a, const Vec2& b, double reach, const frame::PixelRect& r) {
  return std::max(a.x(), b.x()) + reach >= r.x && std::min(a.x(), b.x()) - reach <= r.x + r.width &&
         std::max(a.y(), b.y()) + reach >= r.y && std::min(a.y(), b.y()) - reach <= r.y + r.height;
}

}  // namespace

std::vector<StrokeGroup> strokeGroups(const PixelPath& path, double widthPx,
                                      const frame::PixelRect& canvas, bool keepAll) {
  const bool perPoint = path.colors.size() == path.points.size() && path.colors.size() >= 2;
  const Color single = path.colors.empty() ? Color{} : path.colors[0];
  std::vector<Vec2> p;
  std::vector<Color> c;
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    const bool last = i + 1 == path.points.size();
    if (!p.empty() && (path.points[i] - p.back()).norm() < (last ? 1e-6 : kPathResolutionPx)) {
      continue;
    }
    p.push_back(path.points[i]);
    c.push_back(perPoint ? path.colors[i] : single);
  }
  if (p.size() < 2) return {};
  p.front() -= (p[1] - p[0]).normalized() * kFeatherMarginPx;
  p.back() += (p.back() - p[p.size() - 2]).normalized() * kFeatherMarginPx;

  std::vector<StrokeGroup> groups;
  std::size_t previous = groups.max_size();  // the group the last segment went to; none
  const double reach = 0.5 * widthPx + kFeatherMarginPx;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    if (!keepAll && !near(p[i], p[i + 1], reach, canvas)) {
      previous = groups.max_size();
      continue;
    }
    const Color color = perPoint ? segmentColor(c[i], c[i + 1]) : single;
    auto it = std::find_if(groups.begin(), groups.end(),
                           [&](const StrokeGroup& g) { return g.color == color; });
    if (it == groups.end()) it = groups.insert(groups.end(), {.color = color, .subpaths = {}});
    const auto g = static_cast<std::size_t>(it - groups.begin());
    if (g == previous) {
      it->subpaths.back().push_back(p[i + 1]);
    } else {
      it->subpaths.push_back({p[i], p[i + 1]});
    }
    previous = g;
  }
  std::erase_if(groups, [](const StrokeGroup& g) { return g.color.a <= 0.0f; });
  return groups;
}

}  // namespace spp::render
