#include "pipeline/scan_continuation.h"

#include <algorithm>
#include <cmath>

#include "output/atomic_file.h"
#include "scene/input_error.h"
#include "util/warn.h"

namespace spp::pipeline {
namespace {

// Two starts on one attractor give the same branch (or its mirror image,
// drawn on top of it), which is continued once: the same motion, and the
// same period (an orbit's, placed to about 1e-8 by the run) or, for a fixed
// point, the same speed and deformation. Not an orbit's means: over a window
// of whole and part periods they differ by 1e-3 between two runs on one
// orbit (Fig 9(b)'s two circular starts at h = 0.53).
constexpr double kSamePeriod = 1e-5, kSameMeans = 1e-4;

bool close(const std::optional<double>& a, const std::optional<double>& b, double tolerance) {
  if (!a || !b) return a.has_value() == b.has_value();
  return std::abs(*a - *b) <= tolerance * std::max({1.0, std::abs(*a), std::abs(*b)});
}

bool sameAttractor(const analysis::Classification& a, const analysis::Classification& b) {
  if (a.motion != b.motion) return false;
  if (a.period || b.period) return close(a.period, b.period, kSamePeriod);
  return close(a.vMean, b.vMean, kSameMeans) && close(a.sMean, b.sMean, kSameMeans);
}

}  // namespace

std::vector<ScanBranch> continueScan(const scene::Sweep& scan) {
  if (!scan.isScan()) {
    throw scene::InputError({.origin = scan.path}, "sweep.y",
                            "continuation follows the branches of a scan, a sweep without y");
  }
  const model::ParameterInfo& parameter = continuationParameter(scan.x.key.name, "sweep.x");
  const double lo = std::min(scan.x.from, scan.x.to), hi = std::max(scan.x.from, scan.x.to);
  std::vector<double> starts = scan.start;
  if (starts.empty()) starts.push_back(lo);
  std::vector<ScanBranch> branches;
  for (const double start : starts) {
    const double at = std::clamp(start, lo, hi);
    for (std::size_t k = 0; k < scan.initialCount(); ++k) {
      scene::Scene scene = scan.base;
      scene.run = scan.runAtValues(at, 0.0, k);
      const FoundAttractor found = findAttractor(scene);
      const bool known = std::any_of(branches.begin(), branches.end(), [&](const ScanBranch& o) {
        return sameAttractor(o.up.attractor, found.classification);
      });
      if (known) continue;
      ScanBranch b;
      b.initial = k;
      b.startValue = at;
      try {
        b.up = continueAttractor(scene, found, parameter, hi);
      } catch (const scene::InputError& e) {
        // Not an equilibrium or an orbit (quasi-periodic, say): the other
        // states may still give branches.
        util::warn("initial state " + std::to_string(k + 1) + " at " +
                   std::string(parameter.symbol) + " = " + std::to_string(at) + ": " +
                   e.message() + "; no branch from it");
        continue;
      }
      b.down = continueAttractor(scene, found, parameter, lo);
      b.name = std::string(analysis::toString(b.up.attractor.motion));
      branches.push_back(std::move(b));
    }
  }
  if (branches.empty()) {
    throw scene::InputError({.origin = scan.path}, "initial",
                            "no initial state falls into an equilibrium or a periodic orbit: "
                            "nothing to follow");
  }
  return branches;
}

void writeScanTable(const std::vector<ScanBranch>& branches, const std::string& path) {
  output::AtomicFile file(path);
  writeContinuationHeader(file.handle());
  for (std::size_t k = 0; k < branches.size(); ++k) {
    const int number = static_cast<int>(k);
    writeContinuationRows(file.handle(), branches[k].down, number, RowOrder::kReversed);
    writeContinuationRows(file.handle(), branches[k].up, number, RowOrder::kAfterTheFirst);
  }
  file.commit();
}

void writeScanSpecialPoints(const std::vector<ScanBranch>& branches, const std::string& path) {
  std::string list;
  int id = 0;
  for (std::size_t k = 0; k < branches.size(); ++k) {
    appendSpecialPoints(branches[k].down, static_cast<int>(k), id, list);
    appendSpecialPoints(branches[k].up, static_cast<int>(k), id, list);
  }
  writeSpecialPointList(list, path);
}

}  // namespace spp::pipeline
