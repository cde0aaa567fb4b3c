#pragma once

#include <string>
#include <vector>

#include "pipeline/continuation_run.h"
#include "scene/sweep.h"

// `spp continue SCAN.toml`: the orbits and equilibria of a one-parameter
// scan (docs/sweep-format.md) followed by continuation instead of by runs,
// each attractor a scan's initial state falls into at its start value
// followed to both ends of its axis: the branches of the paper's Figs 4, 9
// and 11, with their unstable parts and special points, in one table and one
// bifurcation diagram.
namespace spp::pipeline {

// One attractor followed both ways from where the scan starts.
struct ScanBranch {
  std::string name;           // the classifier's name at the start ("zigzag-1")
  std::size_t initial = 0;    // the scan's initial state it was found from
  double startValue = 0.0;    // where it was found
  ContinuationResult down, up;  // towards the axis's lower and upper end
};

// Every attractor the scan's initial states fall into at each start value
// (the scan's `start`, else its lower end), once: a state that falls into
// an attractor already followed (the same motion and its run's period, or a
// fixed point's speed and deformation) adds no branch and is not continued. A state whose
// attractor cannot be followed is skipped with a warning; InputError where
// none can, or where the scan's x is not a model number.
std::vector<ScanBranch> continueScan(const scene::Sweep& scan);

// The table of writeContinuationTable for all of them: branch k is the k-th
// ScanBranch, in increasing parameter but through folds: its down part's
// rows from the lower end to the start, then its up part's after the start.
void writeScanTable(const std::vector<ScanBranch>& branches, const std::string& path);

// The special points of all of them, as writeSpecialPoints writes one
// branch's, each with its `branch` number; ids run on across branches.
void writeScanSpecialPoints(const std::vector<ScanBranch>& branches, const std::string& path);

}  // namespace spp::pipeline
