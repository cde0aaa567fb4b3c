#pragma once

#include <variant>
#include <vector>

#include "frame/frame.h"

namespace spp::test {

// The shapes of one kind in a view, in drawing order.
template <class T>
std::vector<const T*> shapesOf(const frame::View& view) {
  std::vector<const T*> out;
  for (const frame::Shape& s : view.shapes) {
    if (const T* t = std::get_if<T>(&s)) out.push_back(t);
  }
  return out;
}

}  // namespace spp::test
