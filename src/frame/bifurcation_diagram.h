#pragma once

#include <string>
#include <vector>

#include "frame/frame.h"
#include "frame/typesetting.h"

// The bifurcation diagram of `spp continue -o`: a measure of the solution
// (the speed, the deformation, an orbit's period) against the parameter
// followed, stable parts of a branch solid and unstable ones dashed, each
// special point marked and named in the legend with its value. Plain data:
// the continuation's points as (parameter, measure, stable).
namespace spp::frame {

struct BranchSample {
  double param = 0, measure = 0;
  bool stable = false;
};

struct DiagramBranch {
  std::vector<BranchSample> samples;  // in the order the branch was followed
  // In the legend, in the branch's colour ("zigzag-1"); empty: no entry.
  std::string label;
};

struct BifurcationPoint {
  // As docs/continuation.md names them: "hopf", "fold", "branch-point",
  // "fold-of-cycles", "period-doubling", "torus", "homoclinic".
  std::string type;
  double param = 0, measure = 0;
};

struct BifurcationDiagram {
  std::string title, xLabel, yLabel;
  std::string paramSymbol;  // in the legend: "Hopf, g = 0.6847"
  std::vector<DiagramBranch> branches;
  std::vector<BifurcationPoint> special;
};

// "Hopf", "fold", "branch point", "fold of cycles", ...: the legend's word.
std::string specialPointName(const std::string& type);
// One marker kind a type, told apart in the legend.
Marker::Kind specialPointMarker(const std::string& type);

// The unstable parts' dashes, points: long enough to read as dashes, not the
// dots of a phase diagram's analytic line.
inline constexpr double kUnstableDashPt = 3.0, kUnstableGapPt = 2.0;

// Axes over the branches' extent, the branches (a colour each; a polyline a
// run of points of one stability, the run's last point shared with the next
// so the branch is unbroken), a marker at each special point, and a legend
// under the plot: each labelled branch in its colour, "stable", "unstable",
// then one entry a special point.
void describeBifurcationDiagram(const BifurcationDiagram& d, const PixelRect& rect,
                                const Typesetting& type, Frame& out);

}  // namespace spp::frame
