#include "frame/region_outline.h"

#include <array>
#include <map>
#include <tuple>
#include <utility>

namespace spp::frame {
namespace {

// An edge of the grid: horizontal from node (i, k) to (i + 1, k), or vertical
// from (i, k) to (i, k + 1).
struct Edge {
  int i, k;
  bool vertical;
  bool operator<(const Edge& o) const {
    return std::tie(i, k, vertical) < std::tie(o.i, o.k, o.vertical);
  }
};

constexpr int kBisections = 16;

}  // namespace

std::vector<std::vector<Vec2>> regionOutline(const std::function<bool(double, double)>& inside,
                                             const Vec2& lo, const Vec2& hi, int nx, int ny) {
  const Vec2 step((hi.x() - lo.x()) / nx, (hi.y() - lo.y()) / ny);
  auto node = [&](int i, int k) { return Vec2(lo.x() + i * step.x(), lo.y() + k * step.y()); };
  auto real = [&](int i, int k) { return i >= 0 && i <= nx && k >= 0 && k <= ny; };
  std::vector<char> value(static_cast<std::size_t>((nx + 1) * (ny + 1)));
  for (int k = 0; k <= ny; ++k) {
    for (int i = 0; i <= nx; ++i) {
      const Vec2 p = node(i, k);
      value[static_cast<std::size_t>(k * (nx + 1) + i)] = inside(p.x(), p.y()) ? 1 : 0;
    }
  }
  auto at = [&](int i, int k) {
    return real(i, k) && value[static_cast<std::size_t>(k * (nx + 1) + i)] != 0;
  };
  // Where the region's boundary crosses an edge whose ends differ: by
  // bisection between real nodes, half-way where one end is beyond the box.
  auto crossing = [&](const Edge& e) {
    const int i2 = e.vertical ? e.i : e.i + 1, k2 = e.vertical ? e.k + 1 : e.k;
    Vec2 a = node(e.i, e.k), b = node(i2, k2);
    if (!real(e.i, e.k) || !real(i2, k2)) return Vec2(0.5 * (a + b));
    const bool aInside = at(e.i, e.k);
    for (int n = 0; n < kBisections; ++n) {
      const Vec2 m = 0.5 * (a + b);
      (inside(m.x(), m.y()) == aInside ? a : b) = m;
    }
    return Vec2(0.5 * (a + b));
  };
  // Each crossed edge joins two segments, one in each cell beside it.
  std::map<Edge, std::vector<Edge>> joins;
  auto join = [&](const Edge& a, const Edge& b) {
    joins[a].push_back(b);
    joins[b].push_back(a);
  };
  for (int k = -1; k <= ny; ++k) {
    for (int i = -1; i <= nx; ++i) {
      // Corners 0 (i, k), 1 (i + 1, k), 2 (i + 1, k + 1), 3 (i, k + 1);
      // edges 0 bottom, 1 right, 2 top, 3 left.
      const std::array<bool, 4> c = {at(i, k), at(i + 1, k), at(i + 1, k + 1), at(i, k + 1)};
      const std::array<Edge, 4> e = {Edge{i, k, false}, Edge{i + 1, k, true}, Edge{i, k + 1, false},
                                     Edge{i, k, true}};
      std::vector<int> crossed;
      for (int s = 0; s < 4; ++s)
        if (c[static_cast<std::size_t>(s)] != c[static_cast<std::size_t>((s + 1) % 4)])
          crossed.push_back(s);
      if (crossed.size() == 2) {
        join(e[static_cast<std::size_t>(crossed[0])], e[static_cast<std::size_t>(crossed[1])]);
      } else if (crossed.size() == 4) {
        // A saddle cell: the inside corners kept apart.
        if (c[0]) {
          join(e[3], e[0]);
          join(e[1], e[2]);
        } else {
          join(e[0], e[1]);
          join(e[2], e[3]);
        }
      }
    }
  }
  std::vector<std::vector<Vec2>> rings;
  std::map<Edge, bool> used;
  for (const auto& [start, next] : joins) {
    if (used[start]) continue;
    std::vector<Vec2> ring;
    Edge current = start;
    used[start] = true;
    ring.push_back(crossing(start));
    Edge ahead = next.front();
    while (!(ahead.i == start.i && ahead.k == start.k && ahead.vertical == start.vertical)) {
      used[ahead] = true;
      ring.push_back(crossing(ahead));
      const std::vector<Edge>& links = joins[ahead];
      const Edge& other = (links[0].i == current.i && links[0].k == current.k &&
                           links[0].vertical == current.vertical)
                              ? links[1]
                              : links[0];
      current = ahead;
      ahead = other;
      if (used[ahead] &&
          !(ahead.i == start.i && ahead.k == start.k && ahead.vertical == start.vertical))
        break;  // never on a grid whose every crossed edge joins two segments
    }
    if (ring.size() >= 3) rings.push_back(std::move(ring));
  }
  return rings;
}

}  // namespace spp::frame
