#pragma once

#include <optional>
#include <string>
#include <string_view>

// A figure's side as a user gives it: pixels (a bare number, "1400") or a
// length with its unit ("8.6cm", "86mm", "3.4in", "244pt"), as journals size
// figures. The same text on the command line (--width, --height) and in
// files (portrait.width, a figure file's width).
namespace spp::scene {

struct FigureLength {
  double value = 0;       // pixels, or points (1/72 in) where `physical`
  bool physical = false;  // a length, not pixels
  std::string text;       // as given: what a resolved scene writes back

  static FigureLength points(double pt, std::string text) { return {pt, true, std::move(text)}; }
  static FigureLength pixels(int px) {
    return {static_cast<double>(px), false, std::to_string(px)};
  }
};

// The journal's widths: one column, and the page for figures of several panels.
inline constexpr double kColumnWidthPt = 8.6 / 2.54 * 72;
inline constexpr double kPageWidthPt = 17.8 / 2.54 * 72;

// Lengths from 1 cm to 1 m (a poster), in points; pixels 16 to 16384.
inline constexpr double kMinLengthPt = 72 / 2.54, kMaxLengthPt = 100 / 2.54 * 72;

// The length `text` says, or why it is not one ("expected a length with its
// unit (8.6cm, 86mm, 3.4in, 244pt) or pixels (1400)").
std::optional<FigureLength> parseFigureLength(std::string_view text, std::string& why);

// --dpi: from a screen's 72 to a print shop's 2400.
inline constexpr int kMinDpi = 72, kMaxDpi = 2400;

}  // namespace spp::scene
