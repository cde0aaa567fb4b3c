#pragma once

#include "frame/frame.h"
#include "model/force_field.h"

// How a force is drawn wherever spp draws one (the animation's inset, the
// trace figure's key), from its ForceField alone: a force on v as an arrow
// along it; a tensor on S as double-headed lines along its axis, since
// Q = h (E E - I/2) does not change with the sign of E.
namespace spp::frame {

// The unit direction of the force on v at this strength (its sign turns it).
Vec2 forceDirection(const model::ForceField& force, double strength);

// Three double-headed lines along the axis of the force's tensor on S,
// 0.7 of `side` long and 0.22 of it apart, centred on `centre` (a view whose
// world unit is a pixel): their far corners stay within 0.42 side of the
// centre, inside a cell of that side at every angle.
void appendFieldLines(const model::ForceField& force, const Vec2& centre, double side,
                      const Color& color, double u, View& view);

}  // namespace spp::frame
