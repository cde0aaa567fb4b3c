#include "pipeline/basins_json.h"

#include "output/json_writer.h"

namespace spp::pipeline {
namespace {

std::string pairJson(const Eigen::Vector2d& v) {
  return "[" + output::JsonObject::number(v[0]) + ", " + output::JsonObject::number(v[1]) + "]";
}

std::string initialJson(const simulation::InitialState& s, simulation::Equations equations) {
  output::JsonObject o;
  if (equations == simulation::Equations::kFull) {
    o.raw("v", pairJson(s.v)).raw("S", pairJson(s.S));
  } else {
    o.field("phi", s.phi).field("psi", s.psi);
    if (equations == simulation::Equations::kReducedS) o.field("s", s.s);
  }
  return o.str();
}

}  // namespace

std::string basinsJson(const Basins& basins, simulation::Equations equations) {
  // One entry a line: an array a script reads whole and a person reads by eye.
  std::string out = "[\n";
  for (std::size_t i = 0; i < basins.attractors.size(); ++i) {
    const Attractor& a = basins.attractors[i];
    output::JsonObject entry(10);
    entry.field("motion", analysis::toString(a.motion.motion))
        .field("period", a.motion.period)
        .field("fraction", a.fraction)
        .field("count", static_cast<long long>(a.count))
        .field("omega_over_omega0", a.motion.omegaRatio())
        .field("v_mean", a.motion.vMean)
        .field("eta", a.motion.eta)
        .field("elongation", a.motion.elongation)
        .field("settled", a.motion.settled)
        .raw("initial", initialJson(a.initial, equations));
    out += "  " + entry.str() + (i + 1 < basins.attractors.size() ? ",\n" : "\n");
  }
  return out + "]\n";
}

}  // namespace spp::pipeline
