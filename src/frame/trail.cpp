#include "frame/trail.h"

#include <cmath>

namespace spp::frame {

Trail::Trail(double span, double spacing)
    : span_(span), points_(static_cast<std::size_t>(std::ceil(span / spacing * (1 + 1e-9))) + 2) {}

void Trail::push(double t, const Vec2& position) {
  const std::size_t slot = (head_ + size_) % points_.size();
  points_[slot] = {t, position};
  if (size_ < points_.size()) {
    ++size_;
  } else {
    head_ = (head_ + 1) % points_.size();
  }
  // Drop what has aged beyond the span (with slack for rounding of t).
  while (size_ > 1 && t - points_[head_].t > span_ * (1 + 1e-9)) {
    head_ = (head_ + 1) % points_.size();
    --size_;
  }
}

const Trail::Point& Trail::operator[](std::size_t i) const {
  return points_[(head_ + i) % points_.size()];
}

}  // namespace spp::frame
