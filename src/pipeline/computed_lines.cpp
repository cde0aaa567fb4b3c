#include "pipeline/computed_lines.h"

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

}  // namespace spp::pipeline
