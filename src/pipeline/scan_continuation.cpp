#include "pipeline/scan_continuation.h"

#include <algorithm>
#include <cmath>

#include "output/atomic_file.h"
#include "scene/input_error.h"
#include "util/warn.h"

namespace spp::pipeline {
namespace {

// Two starts on one attractor give the same branch (or its mirror image,
// drawn on top of it): the same motion, and period and measure within this.
constexpr double kSameAttractor = 1e-6;

bool close(double a, double b) {
  return std::abs(a - b) <= kSameAttractor * std::max({1.0, std::abs(a), std::abs(b)});
}

bool sameAttractor(const ContinuationResult& a, const ContinuationResult& b) {
  if (a.attractor.motion != b.attractor.motion) return false;
  if (a.equilibria && b.equilibria) {
    const analysis::EquilibriumPoint &p = a.equilibria->points.front(),
                                     &q = b.equilibria->points.front();
    return close(p.speed, q.speed) && close(p.deformation, q.deformation);
  }
  if (a.orbits && b.orbits) {
    const analysis::OrbitPoint &p = a.orbits->points.front(), &q = b.orbits->points.front();
    return close(p.period, q.period) && close(p.vMean, q.vMean);
  }
  return false;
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
      ScanBranch b;
      b.initial = k;
      b.startValue = at;
      try {
        b.up = continueAttractor(scene, parameter, hi);
      } catch (const scene::InputError& e) {
        // Not an equilibrium or an orbit (quasi-periodic, say): the other
        // states may still give branches.
        util::warn("initial state " + std::to_string(k + 1) + " at " +
                   std::string(parameter.symbol) + " = " + std::to_string(at) + ": " +
                   e.message() + "; no branch from it");
        continue;
      }
      const bool known = std::any_of(branches.begin(), branches.end(), [&](const ScanBranch& o) {
        return sameAttractor(o.up, b.up);
      });
      if (known) continue;
      b.down = continueAttractor(scene, parameter, lo);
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
