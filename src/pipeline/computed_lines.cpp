#include "pipeline/computed_lines.h"

#include <algorithm>
#include <cmath>

#include "frame/palette.h"
#include "pipeline/reduced_lines.h"

namespace spp::pipeline {

std::vector<frame::DiagramLine> computedLines(const scene::Sweep& sweep, unsigned threads) {
  std::vector<frame::DiagramLine> lines;
  for (const scene::ReducedLine kind : sweep.lines) {
    const bool homoclinic = kind == scene::ReducedLine::kSaddleHomoclinic;
    const ComputedLine computed =
        homoclinic ? saddleHomoclinicLine(sweep, threads) : circularZigzagLine(sweep, threads);
    frame::DiagramLine line;
    line.color = frame::palette::kText;
    // Thin, as h_p: the thick lines are the closed forms.
    line.widthPt = 0.75;
    line.dotted = !homoclinic;
    line.label = homoclinic ? "saddle-homoclinic (reduced eqs)" : "circular/zigzag-1 (reduced eqs)";
    line.name = computed.name;
    line.points.assign(computed.points.begin(), computed.points.end());
    lines.push_back(std::move(line));
  }
  return lines;
}

std::vector<frame::DiagramLine> linesInPlot(std::vector<frame::DiagramLine> lines,
                                            const scene::Sweep& sweep) {
  if (!sweep.y) return lines;
  const double dx = 0.5 * sweep.x.spacing(), dy = 0.5 * sweep.y->spacing();
  const double x0 = std::min(sweep.x.from, sweep.x.to) - std::abs(dx);
  const double x1 = std::max(sweep.x.from, sweep.x.to) + std::abs(dx);
  const double y0 = std::min(sweep.y->from, sweep.y->to) - std::abs(dy);
  const double y1 = std::max(sweep.y->from, sweep.y->to) + std::abs(dy);
  std::erase_if(lines, [&](const frame::DiagramLine& line) {
    return std::none_of(line.points.begin(), line.points.end(), [&](const frame::Vec2& p) {
      return p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1;  // false for a break (NaN)
    });
  });
  return lines;
}

}  // namespace spp::pipeline
