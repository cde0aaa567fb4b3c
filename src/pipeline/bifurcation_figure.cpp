#include "pipeline/bifurcation_figure.h"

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
  }
  return p.vMean;
}

std::string axisLabel(BranchMeasure m, bool orbits) {
  switch (m) {
    case BranchMeasure::kVMean:
      return orbits ? "mean |v| over a period" : "|v|";
    case BranchMeasure::kSMean:
      return orbits ? "mean s over a period" : "s";
    case BranchMeasure::kPeriod:
      return "period T";
  }
  return "";
}

}  // namespace

std::optional<BranchMeasure> parseBranchMeasure(const std::string& name) {
  if (name == "v_mean") return BranchMeasure::kVMean;
  if (name == "s_mean") return BranchMeasure::kSMean;
  if (name == "period") return BranchMeasure::kPeriod;
  return std::nullopt;
}

std::string measureProblem(const ContinuationResult& result, BranchMeasure measure) {
  if (measure == BranchMeasure::kPeriod && result.equilibria) {
    return "period is an orbit's; this branch is of equilibria (use v_mean or s_mean)";
  }
  return "";
}

frame::BifurcationDiagram bifurcationDiagram(const ContinuationResult& result,
                                             BranchMeasure measure, const std::string& title) {
  frame::BifurcationDiagram d;
  d.title = title;
  d.paramSymbol = std::string(result.parameter->symbol);
  d.xLabel = d.paramSymbol;
  d.yLabel = axisLabel(measure, result.orbits.has_value());
  frame::DiagramBranch branch;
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
  d.branches.push_back(std::move(branch));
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
