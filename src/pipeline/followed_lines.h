#pragma once

#include <string>
#include <vector>

#include "frame/phase_diagram.h"
#include "scene/sweep.h"

namespace spp::pipeline {

// The lines of special points a sweep asks continuation for
// ([[diagram.follow]]), in the file's order: each attractor found where its
// entry says (the first initial state that reaches the motion named), its
// branch followed in y until its first point of the kind named, and that point
// followed in x to both ends of the grid. Every entry's point is found first,
// then every half of every line followed on a thread of its own. Drawn thin
// in the motion's colour (a branch point's dotted), named "<point>" in
// --lines. A line that stalls (a
// torus line where its complex pair meets the real axis) ends there, and
// `stops` is told why (a line that ends inside the grid), with the entry's
// `at` and `toward`. Throws scene::InputError at the entry's `of` where no
// initial state reaches that motion, at its `point` where the branch has no
// such point or it cannot be followed.
std::vector<frame::DiagramLine> followedLines(const scene::Sweep& sweep,
                                              std::vector<std::string>* stops = nullptr);

}  // namespace spp::pipeline
