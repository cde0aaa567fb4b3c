#pragma once

#include <string>

// How a figure's sizes become pixels and how wide its text is set. Every
// size a figure description takes (text, lines, markers, gaps) is in points
// (1/72 in), as a journal gives them; `pixelsPerPoint` is the figure's
// resolution: dpi / 72 for a figure of a physical size (300 dpi: 4.17), and
// kScreenPixelsPerPoint times --scale for one sized in pixels.
//
// The widths of text come from the font the labels are set in (a
// TextMetrics the caller supplies: render/font_metrics.h reads FreeType's
// advances), so that a layout places labels by what they measure. Without
// one, widths are estimated, near enough for tests that do not look at text.
namespace spp::frame {

class TextMetrics {
 public:
  virtual ~TextMetrics() = default;
  // The advance width in pixels of `text` (math_text.h markup) set at `sizePx`.
  virtual double width(const std::string& text, double sizePx) const = 0;
};

// A pixel figure at scale 1: 7 pt tick labels are 14 px, as a screen figure
// at 144 dpi.
inline constexpr double kScreenPixelsPerPoint = 2.0;

struct Typesetting {
  double pixelsPerPoint = kScreenPixelsPerPoint;
  const TextMetrics* metrics = nullptr;  // null: estimated widths

  // A length in points, in pixels.
  double px(double points) const { return points * pixelsPerPoint; }
  // The width in pixels of `text` at `sizePt` points.
  double textWidth(const std::string& text, double sizePt) const;
};

// 0.56 em a character, sub- and superscripts smaller: for where no font is at hand.
double estimatedTextWidth(const std::string& text, double sizePx);

}  // namespace spp::frame
