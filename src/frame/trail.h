#pragma once

#include <cstddef>
#include <vector>

#include "frame/frame.h"

namespace spp::frame {

// The recent path of the particle: a ring buffer of (time, position) that
// keeps what lies within `span` time units of the newest point, so that memory
// does not grow with the length of the run.
class Trail {
 public:
  struct Point {
    double t;
    Vec2 position;
  };

  // `spacing`: the time between pushes; fixes the capacity.
  Trail(double span, double spacing);

  void push(double t, const Vec2& position);
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return points_.size(); }
  // i = 0 is the oldest point kept.
  const Point& operator[](std::size_t i) const;
  double span() const { return span_; }

 private:
  double span_;
  std::vector<Point> points_;
  std::size_t head_ = 0;  // index of the oldest point
  std::size_t size_ = 0;
};

}  // namespace spp::frame
