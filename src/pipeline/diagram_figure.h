#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "frame/phase_diagram.h"
#include "pipeline/figure_output.h"
#include "pipeline/sweep_run.h"

namespace spp::pipeline {

// The analytic lines of the sweep's plane: over gamma-g the Hopf line g* of
// Eq. 48; over gamma-h h_H, h* and h_p. Each has its name for the table.
std::vector<frame::DiagramLine> analyticLines(const scene::Sweep& sweep);

// The distinct motions found at each grid point (i, k), as diagram symbols.
std::map<std::pair<int, int>, std::vector<frame::DiagramSymbol>> symbolsAtPoints(
    const std::vector<SweepPoint>& points, bool straightByElongation);

// Whether the sweep's diagram tells straight motions apart by the body's
// elongation against a field (which the table does not hold).
bool straightByElongation(const scene::Sweep& sweep);

// The dynamical phase diagram of a two-parameter sweep (the paper's Figs 1
// and 6): a symbol for every motion found at every grid point (side by side
// where they coexist), and the lines given.
frame::PhaseDiagram describeDiagram(const scene::Sweep& sweep,
                                    const std::vector<SweepPoint>& points,
                                    const std::vector<frame::DiagramLine>& lines);
void writeDiagramFigure(const frame::PhaseDiagram& diagram, const std::string& path,
                        const FigureSize& size);

// A diagram's or scan's default size: a journal's column, the plot and
// the legend's rows under it.
FigureShape diagramShape();

// A one-parameter scan (the paper's Figs 4, 5, 9, 11): the sweep's measure
// against x, a symbol for the motion at each run; over h, v_pf (Eq. 71)
// where the measure is the speed; for eta, its zero.
frame::PhaseDiagram describeScan(const scene::Sweep& sweep, const std::vector<SweepPoint>& points);

// That plot, written; returns the lines it drew.
std::vector<frame::DiagramLine> writeScanFigure(const scene::Sweep& sweep,
                                                const std::vector<SweepPoint>& points,
                                                const std::string& path, const FigureSize& size);

// Every line drawn, as name,x,y rows (a row without x and y breaks a line):
// what `spp diagram --lines` writes, to check and plot them again.
void writeLinesTable(const std::vector<frame::DiagramLine>& lines, const std::string& path);

}  // namespace spp::pipeline
