#pragma once

#include "frame/frame.h"

// Colours from the Okabe-Ito palette: distinct for the common forms of colour
// blindness and in greyscale print.
namespace spp::frame::palette {

inline constexpr Color kBackground = Color::rgb(0xffffff);
inline constexpr Color kGrid = Color::rgb(0xe4e4e4);
inline constexpr Color kGridAxis = Color::rgb(0xc8c8c8);
// The body in bluish green against the blue trail: told apart by hue, and in
// greyscale by lightness.
inline constexpr Color kBodyFill = Color::rgb(0x009e73, 0.8f);  // bluish green
inline constexpr Color kBodyEdge = Color::rgb(0x005a41);        // its dark edge
inline constexpr Color kAxis = Color::rgb(0x1a1a1a);             // the long axis n
inline constexpr Color kVelocity = Color::rgb(0xd55e00);         // vermillion
inline constexpr Color kTrail = Color::rgb(0x0072b2);
inline constexpr Color kForce = Color::rgb(0x555555);
inline constexpr Color kText = Color::rgb(0x222222);
inline constexpr Color kSubtleText = Color::rgb(0x666666);
inline constexpr Color kInsetBackground = Color::rgb(0xffffff, 0.85f);

}  // namespace spp::frame::palette
