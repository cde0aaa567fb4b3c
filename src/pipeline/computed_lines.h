#pragma once

#include <vector>

#include "frame/phase_diagram.h"
#include "scene/sweep.h"

namespace spp::pipeline {

// The lines of the reduced equations a sweep asks for ([diagram] lines), in
// the file's order, styled as the paper draws them: the saddle-homoclinic
// line thin solid (Figs 1(a), 1(b)), the circular / zigzag-1 line thin dotted
// (Fig 6); each with its legend entry and its name for --lines. They join the
// analytic lines in the one list a diagram draws and writes. Columns run on
// `threads` threads (0: one a core).
std::vector<frame::DiagramLine> computedLines(const scene::Sweep& sweep, unsigned threads);

// The lines with a point inside the plotted range of a two-parameter sweep
// (its grid and half a cell around it): a legend entry or a --lines row for
// a line that is not drawn there would promise what the figure lacks.
std::vector<frame::DiagramLine> linesInPlot(std::vector<frame::DiagramLine> lines,
                                            const scene::Sweep& sweep);

}  // namespace spp::pipeline
