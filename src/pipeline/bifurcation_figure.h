#pragma once

#include <optional>
#include <string>

#include "frame/bifurcation_diagram.h"
#include "pipeline/continuation_run.h"
#include "pipeline/figure_output.h"
#include "pipeline/scan_continuation.h"

// The figure of `spp continue -o`: the branch followed as a bifurcation
// diagram (frame/bifurcation_diagram.h), a measure of it against the
// parameter.
namespace spp::pipeline {

// What the diagram's y axis shows: |v| (an orbit's mean over a period), s
// (likewise), an orbit's period, or its frequency against the free circular
// motion's (the paper's Figs 4 and 9).
enum class BranchMeasure { kVMean, kSMean, kPeriod, kOmegaRatio };

// "v_mean", "s_mean", "period", "omega_over_omega0": the --measure names, as
// the table's columns.
std::optional<BranchMeasure> parseBranchMeasure(const std::string& name);

// Empty where the measure fits the branch; else why not (a period asked of
// equilibria), for the option's error.
std::string measureProblem(const ContinuationResult& result, BranchMeasure measure);

frame::BifurcationDiagram bifurcationDiagram(const ContinuationResult& result,
                                             BranchMeasure measure, const std::string& title);

// Every branch of a scan in one diagram, each a colour and named in the
// legend by its motion where it was found, from the axis's lower end to its
// upper.
frame::BifurcationDiagram scanBifurcationDiagram(const std::vector<ScanBranch>& branches,
                                                 BranchMeasure measure, const std::string& title);

// A journal's column, a plot a little wider than tall with a row or two of legend.
inline constexpr FigureShape kBifurcationShape{.widthPt = scene::kColumnWidthPt,
                                               .heightOverWidth = 0.8};

void writeBifurcationFigure(const frame::BifurcationDiagram& diagram, const std::string& path,
                            const FigureSize& size);

}  // namespace spp::pipeline
