#include "pipeline/bifurcation_figure.h"

#include <algorithm>
#include <cmath>

namespace spp::pipeline {
namespace {

double measureOf(const analysis::EquilibriumPoint& p, BranchMeasure m) {
  return m == BranchMeasure::kSMean ? p.deformation : p.speed;
}

double measureOf(const analysis::OrbitPoint& p, BranchMeasure m) {
  switch (m) {
    case BranchMeasure::kVMean:
      return p.vMean;
    case BranchMeasure::kSMean:
      return p.sMean;
    case BranchMeasure::kPeriod:
      return p.period;
    case BranchMeasure::kOmegaRatio:
      return omegaRatio(p);
  }
  return p.vMean;
}

// Short, so that the plot keeps its width at a column's: the means are over
// a period (docs/continuation.md).
std::string axisLabel(BranchMeasure m, bool orbits) {
  switch (m) {
    case BranchMeasure::kVMean:
      return orbits ? "mean |v|" : "|v|";
    case BranchMeasure::kSMean:
      return orbits ? "mean s" : "s";
    case BranchMeasure::kPeriod:
      return "T";
    case BranchMeasure::kOmegaRatio:
      return "ω/ω$_0$";
  }
  return "";
}

// The branch's samples and special points, added to d.
void addBranch(const ContinuationResult& result, BranchMeasure measure,
               frame::DiagramBranch& branch, frame::BifurcationDiagram& d) {
  if (result.equilibria) {
    for (const analysis::EquilibriumPoint& p : result.equilibria->points)
      branch.samples.push_back({p.param, measureOf(p, measure), p.stable});
    for (const analysis::SpecialPoint& s : result.equilibria->special) {
      d.special.push_back(
          {std::string(analysis::toString(s.type)), s.at.param, measureOf(s.at, measure)});
    }
  } else {
    for (const analysis::OrbitPoint& p : result.orbits->points)
      branch.samples.push_back({p.param, measureOf(p, measure), p.stable});
    for (const analysis::OrbitSpecialPoint& s : result.orbits->special) {
      d.special.push_back(
          {std::string(analysis::toString(s.type)), s.at.param, measureOf(s.at, measure)});
    }
  }
}

frame::BifurcationDiagram emptyDiagram(const model::ParameterInfo& parameter, BranchMeasure measure,
                                       bool orbits, const std::string& title) {
  frame::BifurcationDiagram d;
  d.title = title;
  d.paramSymbol = std::string(parameter.symbol);
  d.xLabel = d.paramSymbol;
  d.yLabel = axisLabel(measure, orbits);
  return d;
}

}  // namespace

std::optional<BranchMeasure> parseBranchMeasure(const std::string& name) {
  if (name == "v_mean") return BranchMeasure::kVMean;
  if (name == "s_mean") return BranchMeasure::kSMean;
  if (name == "period") return BranchMeasure::kPeriod;
  if (name == "omega_over_omega0") return BranchMeasure::kOmegaRatio;
  return std::nullopt;
}

std::string measureProblem(const ContinuationResult& result, BranchMeasure measure) {
  if (result.equilibria && (measure == BranchMeasure::kPeriod ||
                            measure == BranchMeasure::kOmegaRatio)) {
    return std::string(measure == BranchMeasure::kPeriod ? "period" : "omega_over_omega0") +
           " is an orbit's; this branch is of equilibria (use v_mean or s_mean)";
  }
  return "";
}

frame::BifurcationDiagram bifurcationDiagram(const ContinuationResult& result,
                                             BranchMeasure measure, const std::string& title) {
  frame::BifurcationDiagram d =
      emptyDiagram(*result.parameter, measure, result.orbits.has_value(), title);
  frame::DiagramBranch branch;
  addBranch(result, measure, branch, d);
  d.branches.push_back(std::move(branch));
  return d;
}

frame::BifurcationDiagram scanBifurcationDiagram(const std::vector<ScanBranch>& branches,
                                                 BranchMeasure measure, const std::string& title) {
  const bool orbits = std::all_of(branches.begin(), branches.end(),
                                  [](const ScanBranch& b) { return b.up.orbits.has_value(); });
  frame::BifurcationDiagram d = emptyDiagram(*branches.front().up.parameter, measure, orbits, title);
  for (const ScanBranch& b : branches) {
    // One line from the lower end to the upper: the down part reversed, then
    // the up part without its first point (the start, the down part's too).
    frame::DiagramBranch down, up;
    addBranch(b.down, measure, down, d);
    addBranch(b.up, measure, up, d);
    frame::DiagramBranch line{.samples = {down.samples.rbegin(), down.samples.rend()},
                              .label = b.name};
    if (!up.samples.empty()) line.samples.insert(line.samples.end(), up.samples.begin() + 1,
                                                 up.samples.end());
    d.branches.push_back(std::move(line));
  }
  return d;
}

void writeBifurcationFigure(const frame::BifurcationDiagram& diagram, const std::string& path,
                            const FigureSize& size) {
  writeOnePlot(
      size, path,
      [&](const frame::PixelRect& rect, const frame::Typesetting& type, frame::Frame& out) {
        frame::describeBifurcationDiagram(diagram, rect, type, out);
      });
}

}  // namespace spp::pipeline
